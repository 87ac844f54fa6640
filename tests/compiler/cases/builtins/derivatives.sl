// Du, Dv and Deriv(num, den) on floats and triples.
// check-glsl: float v_a = (((derivatives_site0 = rsl_Du_f_f(derivatives_g_s)) + (derivatives_site1 = rsl_Dv_f_f(derivatives_g_t))) + (derivatives_site2 = rsl_Deriv_f_ff(derivatives_g_s, derivatives_g_u)));
// check-glsl: vec3 v_dp = ((derivatives_site3 = rsl_Du_p_p(derivatives_g_P)) + (derivatives_site4 = rsl_Dv_p_p(derivatives_g_P)));
// check-glsl: vec3 v_dc = ((derivatives_site5 = rsl_Du_c_c(derivatives_g_Cs)) + (derivatives_site6 = rsl_Deriv_c_cf(derivatives_g_Cs, derivatives_g_v)));
surface derivatives()
{
    float a = Du(s) + Dv(t) + Deriv(s, u);
    vector dp = Du(P) + Dv(P);
    color dc = Du(Cs) + Deriv(Cs, v);
    Ci = a + dc + length(dp);
}
