// A light-loop body is not a varying condition for derivatives: they are the surface's.
// check-glsl: for (int rsl_light0 = 0; rsl_light0 < rsl_lightCount(); ++rsl_light0)
// check-glsl: (v_c += ((derivative_in_light_loop_g_Cl * vec3(rsl_texture_{{[fc]}}_sffk(derivative_in_light_loop_p_map, 0, derivative_in_light_loop_g_s, derivative_in_light_loop_g_t, {{.*}})) * vec3(rsl_area_f_p(derivative_in_light_loop_g_P, derivative_in_light_loop_g_du, derivative_in_light_loop_g_dv))));
surface derivative_in_light_loop(string map = "grid.tex")
{
    color c = 0;
    illuminance(P, N, PI / 2) {
        c += Cl * texture(map, s, t) * area(P);
    }
    Ci = c;
}
