// The emitter meets operands and arguments in source order, whichever
// compiler built it: derivative sites, string ids (and so the texture list),
// string calls and the suffixes of overloaded functions are numbered in the
// order the shader names them (docs/abi.md).
// check-glsl: float source_order_f_pick(in float v_x);
// check-glsl-NEXT: float source_order_f_pick_1(in vec3 v_c_1);
// check-glsl: vec3 v_c = ((source_order_site0 = rsl_texture_c_sk([[#ATEX:]], 0,
// check-glsl-SAME: )) + (source_order_site1 = rsl_texture_c_sk([[#ATEX+1]], 0,
// check-glsl: float v_d = ((source_order_site2 = rsl_Du_f_f(source_order_g_s)) * (source_order_site3 = rsl_Dv_f_f(source_order_g_t)));
// check-glsl: float v_e = (((source_order_site4 = rsl_Du_f_f(source_order_g_u)) > 0.0) ? (source_order_site5 = rsl_Du_f_f(source_order_g_t)) : (source_order_site6 = rsl_Dv_f_f(source_order_g_s)));
// check-glsl: float v_f = (rsl_min_f_ffr(rsl_min_f_ffr((source_order_site7 = rsl_Du_f_f(source_order_g_v)), (source_order_site8 = rsl_Dv_f_f(source_order_g_v))), (source_order_site9 = rsl_Dv_f_f(source_order_g_u))) + dot((source_order_site10 = rsl_Du_p_p(source_order_g_P)), (source_order_site11 = rsl_Dv_p_p(source_order_g_P))));
// check-glsl: float v_k = (((dot((source_order_site12 = rsl_Du_c_c(source_order_g_Cs)), (source_order_site13 = rsl_Dv_c_c(source_order_g_Cs))) > 0.0) && ((source_order_site14 = rsl_Deriv_f_ff(source_order_g_s, source_order_g_u)) > 0.0)) ? 1.0 : 0.0);
// check-glsl: float v_g = (source_order_f_pick(source_order_g_s) + source_order_f_pick_1(source_order_g_Cs));
// check-glsl: float v_h = (float(source_order_rsl_stringCall[0]) + float(source_order_rsl_stringCall[1]));
// check-glsl: for (; ((v_i < 4.0) && (float(source_order_rsl_stringCall[2]) != 0.0)); (v_i += float(source_order_rsl_stringCall[3])))
float pick(float x) { return x; }
float pick(color c) { return comp(c, 0); }

surface source_order(string name = "")
{
    color c = color texture("a.tex") + color texture("b.tex");
    float d = Du(s) * Dv(t);
    float e = Du(u) > 0 ? Du(t) : Dv(s);
    float f = min(Du(v), Dv(v), Dv(u)) + (Du(P) . Dv(P));
    float k = (Du(Cs) . Dv(Cs) > 0 && Deriv(s, u) > 0) ? 1 : 0;
    float g = pick(s) + pick(Cs);
    float h = match("one", name) + match("two", name);
    float i;
    for (i = 0; i < 4 && match("x", name); i += match("y", name)) { }
    Ci = c * d * e * f * g * h * k;
}
