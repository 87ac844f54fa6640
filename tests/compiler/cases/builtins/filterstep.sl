// filterstep(edge, s1 [, s2] [, "width", w, "filter", name]): an antialiased step.
// check-glsl: const int rsl_str_catmull_rom = [[CATMULL_ROM:[0-9]+]];
// check-glsl: float v_a = (filterstep_site0 = rsl_filterstep_f_ffk(filterstep_p_edge, filterstep_g_s, rsl_filterstepOptions(1.0, rsl_str_catmull_rom)));
// check-glsl: float v_b = (filterstep_site1 = rsl_filterstep_f_fffk(filterstep_p_edge, filterstep_g_s, (filterstep_g_s + filterstep_g_du), rsl_filterstepOptions(1.0,
// check-glsl: float v_c = (filterstep_site2 = rsl_filterstep_f_ffk(filterstep_p_edge, filterstep_g_t, rsl_filterstepOptions(2.0,
// check-glsl: float v_d = (filterstep_site3 = rsl_filterstep_f_fffk(filterstep_p_edge, filterstep_g_t, (filterstep_g_t + filterstep_g_dv), rsl_filterstepOptions(1.5, [[CATMULL_ROM]])));
surface filterstep(float edge = 0.5)
{
    float a = filterstep(edge, s);
    float b = filterstep(edge, s, s + du);
    float c = filterstep(edge, t, "width", 2);
    float d = filterstep(edge, t, t + dv, "width", 1.5, "filter", "catmull-rom");
    Ci = a + b + c + d;
}
