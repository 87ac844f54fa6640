// One float promotes to any triple (and to a matrix, as f times the identity).
// check-dot: [label="color c"
// check-dot-NEXT: [label="float -> color"
// check-dot: [label="point p"
// check-dot-NEXT: [label="float -> point"
// check-dot: [label="vector v"
// check-dot-NEXT: [label="float -> vector"
// check-dot: [label="normal n"
// check-dot-NEXT: [label="float -> normal"
// check-dot: [label="matrix m"
// check-dot-NEXT: [label="float -> matrix"
// check-glsl: vec3 v_c = vec3(0.5);
// check-glsl: vec3 v_p = vec3(1.0);
// check-glsl: vec3 v_v = vec3(2.0);
// check-glsl: vec3 v_n = vec3(3.0);
// check-glsl: mat4 v_m = mat4(1.0);
// check-glsl: (v_c = ((v_c * vec3(2.0)) + vec3(1.0)));
// check-glsl: (v_p = (float_promotes_g_P + vec3(1.0)));
// check-glsl: (v_v = (v_v / vec3(2.0)));
// check-glsl: float_promotes_f_tint(vec3(0.25))
color tint(color c)
{
    return c;
}

surface float_promotes()
{
    color c = 0.5;
    point p = 1;
    vector v = 2;
    normal n = 3;
    matrix m = 1;
    c = c * 2 + 1;
    p = P + 1;
    v = v / 2;
    n = -n;
    Ci = c + tint(0.25) + comp(m, 1, 1) * (v . n) * xcomp(p);
}
