// An inner block may declare a name again; it hides the outer one there.
// check-glsl: float v_x = shadowing_p_Kd;
// check-glsl: vec3 [[COLOR_X:v_x_[0-9]+]] = shadowing_g_Cs;
// check-glsl: (shadowing_g_Ci = [[COLOR_X]]);
// check-glsl: if ((v_x > 0.0))
// check-glsl: float [[INNER_X:v_x_[0-9]+]] = 2.0;
// check-glsl: (shadowing_g_Oi = vec3([[INNER_X]]));
surface shadowing(float Kd = 1)
{
    float x = Kd;
    {
        color x = Cs;
        Ci = x;
    }
    if (x > 0) {
        float x = 2;
        Oi = x;
    }
}
