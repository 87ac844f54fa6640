// = += -= *= /= on floats, triples and matrices; an assignment is an expression (right-associative).
// check-glsl: (v_a = (v_b = 2.0));
// check-glsl: (v_a += 1.0);
// check-glsl: (v_a -= 0.5);
// check-glsl: (v_a *= 3.0);
// check-glsl: (v_a /= 2.0);
// check-glsl: (v_c += vec3(0.100000001, 0.0, 0.0));
// check-glsl: (v_c -= vec3(0.0500000007));
// check-glsl: (v_c *= vec3(v_a));
// check-glsl: (v_c /= vec3(2.0));
// check-glsl: (v_p += vec3(0.0, 1.0, 0.0));
// check-glsl: (v_p -= (assignment_operators_g_N * vec3(0.100000001)));
// check-glsl: (v_m *= 2.0);
// check-glsl: (v_m = v_m * rslmatrix_inverse(mat4(2.0)));
surface assignment_operators()
{
    float a, b;
    color c = Cs;
    point p = P;
    matrix m = 1;
    a = b = 2;
    a += 1;
    a -= 0.5;
    a *= 3;
    a /= 2;
    c += color(0.1, 0, 0);
    c -= 0.05;
    c *= a;
    c /= 2;
    p += vector(0, 1, 0);
    p -= N * 0.1;
    m *= 2;
    m /= matrix(2);
    Ci = c * comp(m, 0, 0) * xcomp(p) * b;
}
