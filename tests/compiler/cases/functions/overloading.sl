// User functions may be overloaded on their formals' types.
// check-glsl-dag: float [[FLOAT:overloading_f_brightness\w*]](in float v_x);
// check-glsl-dag: float [[COLOR:overloading_f_brightness\w*]](in vec3 v_c);
// check-glsl-dag: float [[POINT:overloading_f_brightness\w*]](in vec3 v_p, in float v_scale);
// check-glsl: (overloading_g_Ci = vec3((([[FLOAT]](overloading_g_s) + [[COLOR]](overloading_g_Cs)) + [[POINT]](overloading_g_P, 2.0))));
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
