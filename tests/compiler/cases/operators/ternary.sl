// c ? a : b; the branches meet at the wider type (a float promotes, point-likes mix).
// check-dot: [label="color d"
// check-dot: [label="? :"
// check-dot-NEXT: [label=">"
// check-dot-NEXT: [label="s"
// check-dot-NEXT: [label="0.5"
// check-dot-NEXT: [label="color (...)"
// check-dot: [label="? :"
// check-dot-NEXT: [label=">"
// check-dot-NEXT: [label="t"
// check-dot-NEXT: [label="0.5"
// check-dot-NEXT: [label="Cs"
// check-dot-NEXT: [label="color (...)"
// check-glsl: float v_f = ((ternary_g_s > 0.5) ? 1.0 : 0.0);
// check-glsl: vec3 v_c = ((ternary_g_t > 0.5) ? ternary_g_Cs : vec3(0.5));
// check-glsl: vec3 v_v = ((ternary_g_u > 0.5) ? ternary_g_N : vec3(0.0, 1.0, 0.0));
// check-glsl: vec3 v_p = ((ternary_g_s > 0.0) ? ternary_g_P : v_v);
// check-glsl: vec3 v_d = ((ternary_g_Cs * ((ternary_g_s > 0.5) ? vec3(0.0, 0.0, 1.0) : ternary_g_Cs)) + (ternary_g_Os * ((ternary_g_t > 0.5) ? ternary_g_Cs : vec3(1.0, 0.0, 0.0))));
surface ternary(float Kd = 0.5)
{
    float f = s > 0.5 ? 1 : 0;
    color c = t > 0.5 ? Cs : 0.5;
    vector v = u > 0.5 ? N : vector(0, 1, 0);
    point p = s > 0 ? P : v;
    color d = Cs * (s > 0.5 ? (0, 0, 1) : Cs) + Os * (t > 0.5 ? Cs : (1, 0, 0));  /* a bare tuple takes the other side's type */
    Ci = (Kd > 0 ? c : color(1, 0, 0)) * f * xcomp(p) + d;
}
