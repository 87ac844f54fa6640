// Uniform variables may be assigned under uniform conditions and in uniform loops.
// check-glsl: for (; (v_i < uniform_loop_is_fine_p_octaves); (v_i += 1.0))
// check-glsl-NEXT: {
// check-glsl: if ((v_i > 2.0))
// check-glsl-NEXT: {
// check-glsl: (v_f *= 0.5);
// check-glsl-NEXT: }
// check-glsl: (v_sum += v_f);
// check-glsl: (v_n += (v_f * rsl_noise_f_p((uniform_loop_is_fine_g_P * vec3(v_f)))));
// check-glsl: while ((v_sum > 10.0))
// check-glsl-NEXT: {
// check-glsl: (v_sum -= 1.0);
surface uniform_loop_is_fine(float octaves = 4)
{
    uniform float i, sum = 0, f = 1;
    float n = 0;
    for (i = 0; i < octaves; i += 1) {
        if (i > 2)
            f *= 0.5;
        sum += f;
        n += f * noise(P * f);
    }
    while (sum > 10)
        sum -= 1;
    Ci = n / sum;
}
