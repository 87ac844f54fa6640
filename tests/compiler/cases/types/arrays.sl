// Fixed-size arrays of every type, with {...} initializers; a length may come from a #define.
// check-glsl: struct arrays_Params
// check-glsl-NEXT: {
// check-glsl-NEXT: float p_weights[4];
// check-glsl-NEXT: int p_maps[2];
// check-glsl: float v_a[4] = float[4](1.0, 2.0, 3.0, 4.0);
// check-glsl: vec3 v_cs[2] = vec3[2](vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0));
// check-glsl: vec3 v_ps[4] = vec3[4](vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0));
// check-glsl: vec3 v_vs[2] = vec3[2](vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0));
// check-glsl: vec3 v_ns[1] = vec3[1](vec3(0.0, 0.0, 1.0));
// check-glsl: mat4 v_ms[2] = mat4[2](mat4(1.0), mat4(2.0));
// check-glsl: int v_ss[3] = int[3]({{[0-9]+, [0-9]+, [0-9]+}});
// check-glsl: (v_ps[int(v_i)] = vec3(v_a[int(v_i)], arrays_p_weights[int(v_i)], 0.0));
// check-glsl: v_a[int((4.0 - 1.0))]
// check-glsl: if ((v_ss[int(1.0)] == arrays_p_maps[int(0.0)]))
#define N 4
surface arrays(float weights[N] = {1, 2, 3, 4}; string maps[2] = {"a.tex", "b.tex"})
{
    float a[4] = {1, 2, 3, 4};
    color cs[2] = {color(1, 0, 0), color(0, 1, 0)};
    point ps[N];
    vector vs[2] = {vector(1, 0, 0), vector(0, 1, 0)};
    normal ns[1] = {normal(0, 0, 1)};
    matrix ms[2] = {matrix(1), 2};
    string ss[3] = {"x", "y", "z"};
    uniform float i;
    for (i = 0; i < N; i += 1)
        ps[i] = point(a[i], weights[i], 0);
    Ci = cs[0] * a[N - 1] + cs[1] * (vs[0] . ns[0]) + comp(ms[1], 0, 0) + xcomp(ps[2]);
    if (ss[1] == maps[0])
        Oi = 0;
}
