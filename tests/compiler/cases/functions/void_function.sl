// A void function returns nothing; it may return early.
// check-glsl: void void_function_f_clampto(inout float v_x, in float v_hi){{$}}
// check-glsl-NEXT: {
// check-glsl: if ((v_x < v_hi))
// check-glsl-NEXT: {
// check-glsl: return;
// check-glsl-NEXT: }
// check-glsl: (v_x = v_hi);
// check-glsl-NEXT: }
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
