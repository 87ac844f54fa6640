// User functions may be overloaded on their formals' types.
// check-glsl-DAG: float [[FLOAT:overloading_f_brightness[_0-9]*]](in float v_x);
// check-glsl-DAG: float [[COLOR:overloading_f_brightness[_0-9]*]](in vec3 v_c);
// check-glsl-DAG: float [[POINT:overloading_f_brightness[_0-9]*]](in vec3 v_p, in float v_scale);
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
