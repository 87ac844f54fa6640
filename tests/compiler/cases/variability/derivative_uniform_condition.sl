// Under uniform conditions and in uniform loops, derivatives are fine.
// check-glsl: if (((derivative_uniform_condition_p_usetex > 0.0) && (derivative_uniform_condition_p_map != 0)))
// check-glsl-NEXT: {
// check-glsl: (v_c = (derivative_uniform_condition_site0 = rsl_texture_c_sffk(derivative_uniform_condition_p_map, 0, derivative_uniform_condition_g_s, derivative_uniform_condition_g_t,
// check-glsl: for (; (v_i < derivative_uniform_condition_p_octaves); (v_i += 1.0))
// check-glsl-NEXT: {
// check-glsl: (v_c += vec3((rsl_Du_f_f(derivative_uniform_condition_g_s) * v_i)));
surface derivative_uniform_condition(float usetex = 1; string map = "grid.tex"; float octaves = 3)
{
    uniform float i;
    color c = Cs;
    if (usetex > 0 && map != "")
        c = texture(map, s, t);
    for (i = 0; i < octaves; i += 1)
        c += Du(s) * i;
    Ci = c;
}
