// point, vector and normal convert to each other (also for function arguments).
// check-dot: [label="point p"
// check-dot-NEXT: [label="normal -> point"
// check-dot-NEXT: [label="N"
// check-dot: [label="vector v"
// check-dot-NEXT: [label="point -> vector"
// check-dot-NEXT: [label="P"
// check-dot: [label="normal n"
// check-dot-NEXT: [label="vector -> normal"
// check-dot: [label="size"
// check-dot-NEXT: [label="point -> vector"
// check-dot-NEXT: [label="P"
// check-dot: [label="size"
// check-dot-NEXT: [label="normal -> vector"
// check-dot-NEXT: [label="N"
// check-glsl: float pointlike_convert_f_size(in vec3 v_v_1)
// check-glsl: pointlike_convert_f_size(pointlike_convert_g_P) + pointlike_convert_f_size(pointlike_convert_g_N)) + pointlike_convert_f_size(v_v)
float size(vector v)
{
    return length(v);
}

surface pointlike_convert()
{
    point p = N;
    vector v = P;
    normal n = v;
    p = n;
    v = p - P;
    Ci = size(P) + size(N) + size(v) + (n . v) + (v . p);
}
