// Formals are passed by reference: output formals may be assigned and the caller sees it.
// check-glsl: void output_formal_f_split(in vec3 v_c, inout float [[R:v_r_[0-9]+]], inout float [[G:v_g_[0-9]+]], inout float [[B:v_b_[0-9]+]])
// check-glsl: ([[R]] = rsl_comp_f_cf(v_c, 0.0));
// check-glsl: ([[G]] = rsl_comp_f_cf(v_c, 1.0));
// check-glsl: ([[B]] = rsl_comp_f_cf(v_c, 2.0));
// check-glsl: void output_formal_f_bump(inout float v_values[3])
// check-glsl: (v_values[int(0.0)] += 1.0);
// check-glsl: output_formal_f_split(output_formal_g_Cs, v_r, v_g, v_b);
// check-glsl: output_formal_f_bump(v_a);
// check-glsl: (output_formal_g_Ci = (vec3(v_b, v_g, v_r) * vec3(v_a[int(0.0)])));
void split(color c; output float r; output float g; output float b)
{
    r = comp(c, 0);
    g = comp(c, 1);
    b = comp(c, 2);
}

void bump(output float values[3])
{
    values[0] += 1;
}

surface output_formal()
{
    float r, g, b;
    float a[3] = {0, 0, 0};
    split(Cs, r, g, b);
    bump(a);
    Ci = color(b, g, r) * a[0];
}
