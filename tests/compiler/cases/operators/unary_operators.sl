// Unary - on floats, triples and matrices; ! on floats.
// check-glsl: float v_a = (-unary_operators_g_s);
// check-glsl: vec3 v_c = (-unary_operators_g_Cs);
// check-glsl: vec3 v_v = (-rsl_normalize_v_v(unary_operators_g_I));
// check-glsl: mat4 v_m = (-mat4(1.0));
// check-glsl: float v_n = float((!(v_a != 0.0)));
// check-glsl: (unary_operators_g_Ci = {{.*}} - vec3((-1.0))));
surface unary_operators()
{
    float a = -s;
    color c = -Cs;
    vector v = -normalize(I);
    matrix m = -matrix(1);
    float n = !a;
    Ci = a + c + (v . v) + comp(m, 0, 0) + n - -1;
}
