// Overloads are chosen by argument types and by the expected result type.
// The prelude names each overload rsl_NAME_RESULT_ARGS (c color, f float, p point):
// check-glsl: vec3 v_c = rsl_noise_c_p(overload_by_result_g_P);
// check-glsl: float v_f = rsl_noise_f_p(overload_by_result_g_P);
// check-glsl: vec3 v_q = rsl_noise_p_pf(overload_by_result_g_P, 1.0);
// check-glsl: vec3 v_d = rsl_noise_c_ff(overload_by_result_g_s, overload_by_result_g_t);
// check-glsl: float v_g = (rsl_noise_f_p(overload_by_result_g_P) + rsl_cellnoise_f_p(overload_by_result_g_P));
// check-glsl: (overload_by_result_g_Ci = {{.*}} = rsl_texture_c_sk({{[0-9]+}}, 0, overload_by_result_g_s, overload_by_result_g_t,
surface overload_by_result()
{
    color c = noise(P);
    float f = noise(P);
    point q = noise(P, 1);
    color d = color noise(s, t);
    float g = float noise(P) + float cellnoise(P);
    Ci = c * f + d * g + color texture("map.tex") * comp(q, 0);
}
