// Functions may be nested in shaders and in functions; they see the variables around them.
// check-glsl: float nested_functions_f_shade(in float v_k, inout float v_base, inout float nested_functions_p_Kd){{$}}
// check-glsl-NEXT: {
// check-glsl: return ((v_k * v_base) * nested_functions_p_Kd);
// check-glsl: float nested_functions_f_inner(in float v_y, inout float v_scale){{$}}
// check-glsl-NEXT: {
// check-glsl: return (v_y * v_scale);
// check-glsl: float nested_functions_f_outer(in float v_x){{$}}
// check-glsl-NEXT: {
// check-glsl: float v_scale = 2.0;
// check-glsl: return (nested_functions_f_inner(v_x, v_scale) + 1.0);
// check-glsl: float v_base = nested_functions_g_s;
// check-glsl: (nested_functions_g_Ci = vec3(nested_functions_f_shade(nested_functions_f_outer(nested_functions_g_t), v_base, nested_functions_p_Kd)));
float outer(float x)
{
    float scale = 2;
    float inner(float y)
    {
        return y * scale;
    }
    return inner(x) + 1;
}

surface nested_functions(float Kd = 0.5)
{
    float base = s;
    float shade(float k)
    {
        return k * base * Kd;
    }
    Ci = shade(outer(t));
}
