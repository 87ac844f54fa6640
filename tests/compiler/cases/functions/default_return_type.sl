// A function without a return type returns a float.
// check-glsl: float default_return_type_f_half(in float v_x){{$}}
// check-glsl-NEXT: {
// check-glsl: return (v_x / 2.0);
// check-glsl: float v_h = default_return_type_f_half(default_return_type_g_s);
half(float x)
{
    return x / 2;
}

surface default_return_type()
{
    float h = half(s);
    Ci = h + half(t) * 2;
}
