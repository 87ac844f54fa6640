// noise (1 to 4 dimensions), pnoise (periodic), cellnoise and random, with float, color, point and vector results.
// check-glsl: float v_a = (((rsl_noise_f_f(noise_functions_g_s) + rsl_noise_f_ff(noise_functions_g_s, noise_functions_g_t)) + rsl_noise_f_p(noise_functions_g_P)) + rsl_noise_f_pf(noise_functions_g_P, noise_functions_g_time));
// check-glsl: vec3 v_b = {{.*}} + rsl_noise_c_ff(noise_functions_g_s, noise_functions_g_t)) + rsl_noise_c_p(noise_functions_g_P)) + rsl_noise_c_pf(noise_functions_g_P, noise_functions_g_time));
// check-glsl: vec3 v_c = rsl_noise_p_p(noise_functions_g_P);
// check-glsl: vec3 v_d = rsl_noise_v_pf(noise_functions_g_P, 1.0);
// check-glsl: float v_e = (((rsl_pnoise_f_ff(noise_functions_g_s, noise_functions_p_period) + rsl_pnoise_f_ffff(noise_functions_g_s, noise_functions_g_t, noise_functions_p_period, noise_functions_p_period)) + rsl_pnoise_f_pp(noise_functions_g_P, vec3(noise_functions_p_period))) + rsl_pnoise_f_pfpf(noise_functions_g_P, noise_functions_g_time, vec3(noise_functions_p_period), 1.0));
// check-glsl: vec3 v_f = rsl_pnoise_c_pp(noise_functions_g_P, vec3(noise_functions_p_period));
// check-glsl: float v_g = (((rsl_cellnoise_f_f(noise_functions_g_s) + rsl_cellnoise_f_ff(noise_functions_g_s, noise_functions_g_t)) + rsl_cellnoise_f_p(noise_functions_g_P)) + rsl_cellnoise_f_pf(noise_functions_g_P, noise_functions_g_time));
// check-glsl: vec3 v_h = rsl_cellnoise_p_p(noise_functions_g_P);
// check-glsl: float v_r = rsl_random_f();
// check-glsl: vec3 v_rc = rsl_random_c();
// check-glsl: vec3 v_rp = rsl_random_p();
surface noise_functions(float period = 4)
{
    float a = noise(s) + noise(s, t) + noise(P) + noise(P, time);
    color b = noise(s) + color noise(s, t) + color noise(P) + color noise(P, time);
    point c = noise(P);
    vector d = vector noise(P, 1);
    float e = pnoise(s, period) + pnoise(s, t, period, period) + pnoise(P, point(period)) +
              pnoise(P, time, point(period), 1);
    color f = color pnoise(P, point(period));
    float g = cellnoise(s) + cellnoise(s, t) + cellnoise(P) + cellnoise(P, time);
    point h = cellnoise(P);
    float r = random();
    color rc = color random();
    point rp = point random();
    Ci = a + b + e + f + g + r + rc + xcomp(c) + length(d) + xcomp(h) + xcomp(rp);
}
