// ?: evaluates both sides, so derivatives there are fine even with a varying condition.
// check-glsl: vec3 v_c = ((derivative_in_ternary_g_s > 0.5) ? (derivative_in_ternary_site0 = rsl_texture_c_sffk(derivative_in_ternary_p_map, 0, derivative_in_ternary_g_s, derivative_in_ternary_g_t, {{.*}})) : vec3((derivative_in_ternary_site1 = rsl_Du_f_f(derivative_in_ternary_g_t))));
// check-glsl: vec3 v_c = ((derivative_in_ternary_g_s > 0.5) ? derivative_in_ternary_site0 : vec3(derivative_in_ternary_site1));
surface derivative_in_ternary(string map = "grid.tex")
{
    color c = s > 0.5 ? texture(map, s, t) : color(Du(t));
    Ci = c;
}
