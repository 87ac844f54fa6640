// The math built-ins of RISpec 15.1: trigonometry, powers, logarithms, rounding, min/max/clamp/mix.
// check-glsl: float v_a = ((3.14159274 + rsl_radians_f_f(90.0)) + rsl_degrees_f_f(3.14159274));
// check-glsl: float v_b = ((((((rsl_sin_f_f(math_functions_p_x) + rsl_asin_f_f(math_functions_p_x)) + rsl_cos_f_f(math_functions_p_x)) + rsl_acos_f_f(math_functions_p_x)) + rsl_tan_f_f(math_functions_p_x)) + rsl_atan_f_f(math_functions_p_x)) + rsl_atan_f_ff(math_functions_p_x, 2.0));
// check-glsl: float v_c = (((((rsl_pow_f_ff(math_functions_p_x, 2.0) + rsl_exp_f_f(math_functions_p_x)) + rsl_sqrt_f_f(math_functions_p_x)) + rsl_inversesqrt_f_f(math_functions_p_x)) + rsl_log_f_f(math_functions_p_x)) + rsl_log_f_ff(math_functions_p_x, 10.0));
// check-glsl: float v_d = ((rsl_mod_f_ff(math_functions_g_s, 0.25) + rsl_abs_f_f((-math_functions_p_x))) + rsl_sign_f_f((math_functions_g_t - 0.5)));
// check-glsl: float v_e = ((rsl_floor_f_f((math_functions_g_s * 4.0)) + rsl_ceil_f_f((math_functions_g_t * 4.0))) + rsl_round_f_f(math_functions_p_x));
// check-glsl: float v_f = (((rsl_min_f_ffr(math_functions_g_s, math_functions_g_t) + rsl_max_f_ffr(rsl_max_f_ffr(math_functions_g_s, math_functions_g_t), math_functions_p_x)) + rsl_min_f_ffr(rsl_min_f_ffr(rsl_min_f_ffr(1.0, 2.0), 3.0), 4.0)) + rsl_clamp_f_fff(math_functions_g_s, 0.200000003, 0.800000012));
// check-glsl: float v_g = ((rsl_mix_f_fff(math_functions_g_s, math_functions_g_t, math_functions_p_x) + rsl_step_f_ff(0.5, math_functions_g_s)) + rsl_smoothstep_f_fff(0.200000003, 0.800000012, math_functions_g_t));
// check-glsl: vec3 v_h = (((rsl_min_c_ccr(math_functions_g_Cs, vec3(0.5)) + rsl_max_c_ccr(rsl_max_c_ccr(math_functions_g_Cs, vec3(0.200000003)), vec3(0.100000001))) + rsl_clamp_c_ccc(math_functions_g_Cs, vec3(0.0), vec3(1.0))) + rsl_mix_c_ccf(math_functions_g_Cs, vec3(1.0), math_functions_p_x));
// check-glsl: vec3 v_p = ((rsl_max_p_ppr(math_functions_g_P, vec3(0.0)) + rsl_min_p_ppr(math_functions_g_P, vec3(1.0))) + rsl_clamp_p_ppp(math_functions_g_P, vec3((-1.0)), vec3(1.0)));
// check-glsl: vec3 v_k = rsl_mix_c_ccc(math_functions_g_Cs, vec3(1.0, 0.0, 0.0), vec3(0.5, 0.5, 0.0));
surface math_functions(float x = 0.5)
{
    float a = PI + radians(90) + degrees(PI);
    float b = sin(x) + asin(x) + cos(x) + acos(x) + tan(x) + atan(x) + atan(x, 2);
    float c = pow(x, 2) + exp(x) + sqrt(x) + inversesqrt(x) + log(x) + log(x, 10);
    float d = mod(s, 0.25) + abs(-x) + sign(t - 0.5);
    float e = floor(s * 4) + ceil(t * 4) + round(x);
    float f = min(s, t) + max(s, t, x) + min(1, 2, 3, 4) + clamp(s, 0.2, 0.8);
    float g = mix(s, t, x) + step(0.5, s) + smoothstep(0.2, 0.8, t);
    color h = min(Cs, color(0.5)) + max(Cs, 0.2, color(0.1)) + clamp(Cs, 0, 1) + mix(Cs, 1, x);
    point p = max(P, point(0)) + min(P, point(1)) + clamp(P, point(-1), point(1));
    color k = mix(Cs, color(1, 0, 0), color(0.5, 0.5, 0));
    Ci = a + b + c + d + e + f + g + h + k + xcomp(p);
}
