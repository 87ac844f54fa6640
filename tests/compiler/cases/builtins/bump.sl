// bump() (RISpec 3.1, deprecated) still appears in old shaders.
// check-glsl: vec3 v_Pb = rsl_bump_p_snvvk(bump_p_map, 0, rsl_normalize_n_n(bump_g_N), bump_g_dPdu, bump_g_dPdv, bump_g_s, bump_g_t, rsl_textureOptions(
// check-glsl: vec3 v_Pc = rsl_bump_p_snvvffk(bump_p_map, 0, rsl_normalize_n_n(bump_g_N), bump_g_dPdu, bump_g_dPdv, bump_g_s, bump_g_t, rsl_textureOptions(0.00999999978, 0.00999999978,
// check-glsl: (bump_g_P += (vec3(bump_p_Km) * (v_Pb + v_Pc)));
displacement bump(string map = "bumps.tex"; float Km = 0.1)
{
    point Pb = bump(map, normalize(N), dPdu, dPdv);
    point Pc = bump(map, normalize(N), dPdu, dPdv, s, t, "blur", 0.01);
    P += Km * (Pb + Pc);
    N = calculatenormal(P);
}
