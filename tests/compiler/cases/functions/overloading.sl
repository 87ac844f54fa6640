// User functions may be overloaded on their formals' types.
// check-glsl: float overloading_f_brightness(in float v_x);
// check-glsl-NEXT: float overloading_f_brightness_1(in vec3 v_c);
// check-glsl-NEXT: float overloading_f_brightness_2(in vec3 v_p, in float v_scale);
// check-glsl: (overloading_g_Ci = vec3(((overloading_f_brightness(overloading_g_s) + overloading_f_brightness_1(overloading_g_Cs)) + overloading_f_brightness_2(overloading_g_P, 2.0))));
float brightness(float x)
{
    return x;
}

float brightness(color c)
{
    return (comp(c, 0) + comp(c, 1) + comp(c, 2)) / 3;
}

float brightness(point p; float scale)
{
    return length(vector p) * scale;
}

surface overloading() { Ci = brightness(s) + brightness(Cs) + brightness(P, 2); }
