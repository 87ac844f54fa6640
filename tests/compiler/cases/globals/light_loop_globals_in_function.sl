// Inside a function, L and Cl are allowed: the function may be called from an illuminance loop.
// check-glsl: vec3 light_loop_globals_in_function_f_lambert(in vec3 [[NN:v_Nn_[0-9]+]]){{$}}
// check-glsl-NEXT: {
// check-glsl: return (light_loop_globals_in_function_g_Cl * vec3(rsl_max_f_ffr(0.0, dot(rsl_normalize_v_v(light_loop_globals_in_function_g_L), [[NN]]))));
// check-glsl: for (int rsl_light0 = 0; rsl_light0 < rsl_lightCount(); ++rsl_light0)
// check-glsl: light_loop_globals_in_function_g_L = -rsl_Lfrom;
// check-glsl-NEXT: light_loop_globals_in_function_g_Cl = rsl_Clight;
// check-glsl: (v_c += light_loop_globals_in_function_f_lambert(v_Nn));
color lambert(normal Nn)
{
    return Cl * max(0, normalize(L) . Nn);
}

surface light_loop_globals_in_function()
{
    normal Nn = normalize(N);
    color c = 0;
    illuminance(P, Nn, PI / 2) {
        c += lambert(Nn);
    }
    Ci = c;
}
