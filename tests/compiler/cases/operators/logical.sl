// && || ! on floats and relations.
// check-glsl: float v_a = float(((logical_g_s > 0.5) && (logical_g_t > 0.5)));
// check-glsl: float v_b = float(((logical_g_s < 0.100000001) || (!(logical_g_t < 0.100000001))));
// check-glsl: float v_c = float(((!(v_a != 0.0)) && ((v_b != 0.0) || (1.0 != 0.0))));
surface logical()
{
    float a = s > 0.5 && t > 0.5;
    float b = s < 0.1 || !(t < 0.1);
    float c = !a && (b || 1);
    Ci = a + b + c;
}
