// . is the dot product (on vectors and on colors); ^ the cross product (on point-like triples).
// check-glsl: float v_d = (((dot(v_a, v_b) + dot(v_n, v_a)) + dot(dot_and_cross_g_P, v_n)) + dot(dot_and_cross_g_Cs, dot_and_cross_g_Cs));
// check-glsl: vec3 v_c = cross(v_a, v_b);
// check-glsl: vec3 v_m = cross(v_n, v_n);
// check-glsl: vec3 v_e = cross(v_n, v_a);
surface dot_and_cross()
{
    vector a = vector(1, 0, 0), b = vector(0, 1, 0);
    normal n = normalize(N);
    float d = a . b + n . a + P . n + Cs . Cs;
    vector c = a ^ b;
    normal m = n ^ n;
    vector e = n ^ a;
    Ci = d + length(c) + length(m) + length(e);
}
