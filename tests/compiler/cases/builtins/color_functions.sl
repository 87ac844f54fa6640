// comp, setcomp and ctransform([from,] to, c) on colors.
// check-glsl: const int rsl_str_rgb = [[RGB:[0-9]+]];
// check-glsl: const int rsl_str_hsv = [[HSV:[0-9]+]];
// check-glsl: float v_r = rsl_comp_f_cf(v_c, 0.0);
// check-glsl: rsl_setcomp_x_ocff(v_c, 1.0, (v_r * 0.5));
// check-glsl: vec3 v_hsv = rsl_ctransform_c_sc([[HSV]], v_c);
// check-glsl: vec3 v_back = rsl_ctransform_c_ssc([[HSV]], [[RGB]], v_hsv);
// check-glsl: (color_functions_g_Ci = (v_back + vec3(rsl_comp_f_cf(v_hsv, 2.0))));
surface color_functions()
{
    color c = Cs;
    float r = comp(c, 0);
    setcomp(c, 1, r * 0.5);
    color hsv = ctransform("hsv", c);
    color back = ctransform("hsv", "rgb", hsv);
    Ci = back + comp(hsv, 2);
}
