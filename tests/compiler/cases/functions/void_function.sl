// A void function returns nothing; it may return early.
// check-glsl: void void_function_f_clampto(inout float v_x, in float v_hi){{$}}
// check-glsl-next: {
// check-glsl: if ((v_x < v_hi))
// check-glsl-next: {
// check-glsl: return;
// check-glsl-next: }
// check-glsl: (v_x = v_hi);
// check-glsl-next: }
// check-glsl: void_function_f_clampto(v_v, 1.0);
void clampto(output float x; float hi)
{
    if (x < hi)
        return;
    x = hi;
}

surface void_function()
{
    float v = s * 2;
    clampto(v, 1);
    Ci = v;
}
