// extern declares, in a nested function, a variable of an enclosing function or a global.
// check-glsl: vec3 extern_in_nested_f_tinted(in vec3 v_c, inout float v_base, inout float extern_in_nested_p_Kd){{$}}
// check-glsl-NEXT: {
// check-glsl: return (((v_c * vec3(v_base)) * vec3(extern_in_nested_p_Kd)) * vec3(dot(rsl_normalize_n_n(extern_in_nested_g_N), vec3(0.0, 0.0, 1.0))));
// check-glsl: float v_base = extern_in_nested_g_s;
// check-glsl: (extern_in_nested_g_Ci = extern_in_nested_f_tinted(extern_in_nested_g_Cs, v_base, extern_in_nested_p_Kd));
surface extern_in_nested(float Kd = 0.5)
{
    float base = s;
    color tinted(color c)
    {
        extern float base;
        extern float Kd;
        extern normal N;
        return c * base * Kd * (normalize(N) . vector(0, 0, 1));
    }
    Ci = tinted(Cs);
}
