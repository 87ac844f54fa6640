// < <= > >= on floats; == and != on floats, triples (a float promotes), matrices and strings.
// check-glsl: float v_a = float((comparisons_g_s < comparisons_g_t));
// check-glsl-NEXT: float v_b = float((comparisons_g_s <= comparisons_g_t));
// check-glsl-NEXT: float v_c = float((comparisons_g_s > comparisons_g_t));
// check-glsl-NEXT: float v_d = float((comparisons_g_s >= comparisons_g_t));
// check-glsl: float v_e = float((comparisons_g_s == comparisons_g_t));
// check-glsl-NEXT: float v_f = float((comparisons_g_s != comparisons_g_t));
// check-glsl: float v_g = float((comparisons_g_Cs == vec3(1.0, 0.0, 0.0)));
// check-glsl-NEXT: float v_h = float((comparisons_g_N != vec3(0.0)));
// check-glsl-NEXT: float v_k = float((comparisons_g_P == comparisons_g_N));
// check-glsl: float v_l = float((v_m == mat4(1.0)));
// check-glsl-NEXT: float v_n = float((comparisons_p_mode == {{[0-9]+}}));
// check-glsl-NEXT: float v_o = float((comparisons_p_mode != {{[0-9]+}}));
surface comparisons(string mode = "fast")
{
    matrix m = 1;
    float a = s < t, b = s <= t, c = s > t, d = s >= t;
    float e = s == t, f = s != t;
    float g = Cs == color(1, 0, 0), h = N != 0, k = P == N;
    float l = m == matrix(1), n = mode == "fast", o = mode != "slow";
    Ci = a + b + c + d + e + f + g + h + k + l + n + o;
}
