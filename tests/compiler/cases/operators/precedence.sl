// RSL's precedence: . binds tighter than * and /, which bind tighter than ^, then + -.
// check-glsl: vec3 v_c = (precedence_g_Cs * vec3(dot(v_a, v_b)));
// check-glsl: vec3 v_d = cross(v_a, (v_b * vec3(2.0)));
// check-glsl: vec3 v_e = (v_a + cross(v_a, v_b));
// check-glsl: float v_f = float((((1.0 + (2.0 * 3.0)) == 7.0) && (1.0 != 0.0)));
surface precedence()
{
    vector a = vector(1, 0, 0), b = vector(0, 1, 0);
    color c = Cs * a . b;              /* Cs * (a . b) */
    vector d = a ^ b * 2;             /* a ^ (b * 2) */
    vector e = a + a ^ b;             /* a + (a ^ b) */
    float f = 1 + 2 * 3 == 7 && 1;    /* ((1 + (2 * 3)) == 7) && 1 */
    Ci = c * f + length(d) + length(e);
}
