// spline([basis,] value, f1 ... fn) and spline([basis,] value, array), for floats, colors and points.
// check-glsl: const int rsl_str_catmull_rom = [[CATMULL_ROM:[0-9]+]];
// check-glsl: const int rsl_str_bezier = [[BEZIER:[0-9]+]];
// check-glsl: const int rsl_str_bspline = [[BSPLINE:[0-9]+]];
// check-glsl: const int rsl_str_hermite = [[HERMITE:[0-9]+]];
// check-glsl: const int rsl_str_linear = [[LINEAR:[0-9]+]];
// check-glsl: float v_f = rsl_spline_f_fffffr(spline_g_s, float[RSL_MAX_ARRAY](0.0, 0.200000003, 0.699999988, 1.0, 0.0,{{.*}}), 4);
// check-glsl: vec3 v_c = rsl_spline_c_fccccr(spline_g_t, vec3[RSL_MAX_ARRAY](vec3(0.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), vec3(1.0), vec3(1.0), vec3(0.0),{{.*}}), 5);
// check-glsl: vec3 v_p = rsl_spline_p_sfppppr([[BEZIER]], spline_g_s, vec3[RSL_MAX_ARRAY](spline_g_P, (spline_g_P + vec3(1.0)), (spline_g_P + vec3(2.0)), (spline_g_P + vec3(3.0)), vec3(0.0),{{.*}}), 4);
// check-glsl: float v_g = (rsl_spline_f_sffa([[CATMULL_ROM]], spline_g_s, rsl_pad_f6_0(v_w), 6) + rsl_spline_f_ffa(spline_g_t, rsl_pad_f6_0(v_w), 6));
// check-glsl: vec3 v_d = (rsl_spline_c_sfca([[BSPLINE]], spline_g_s, rsl_pad_v4_1(v_cs), 4) + rsl_spline_c_sfca([[LINEAR]], spline_g_t, rsl_pad_v4_1(v_cs), 4));
// check-glsl: float v_h = rsl_spline_f_sfffffr([[HERMITE]], spline_g_s, float[RSL_MAX_ARRAY](0.0, 1.0, 1.0, 0.0, 0.0,{{.*}}), 4);
surface spline()
{
    float f = spline(s, 0, 0.2, 0.7, 1);
    color c = spline(t, color(0), color(1, 0, 0), color(0, 1, 0), color(1), color(1));
    point p = spline("bezier", s, P, P + 1, P + 2, P + 3);
    float w[6] = {0, 0.1, 0.4, 0.6, 0.9, 1};
    color cs[4] = {color(0), color(0.2), color(0.8), color(1)};
    float g = spline("catmull-rom", s, w) + spline(t, w);
    color d = spline("bspline", s, cs) + spline("linear", t, cs);
    float h = spline("hermite", s, 0, 1, 1, 0);
    Ci = f + c * g + d + xcomp(p) + h;
}
