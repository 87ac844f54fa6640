// A bare (a, b, c) takes the triple type its context wants: variable, formal, assignment, cast.
// check-dot: [label="color c"
// check-dot-NEXT: [label="color (...)"
// check-dot: [label="normal n"
// check-dot-NEXT: [label="normal (...)"
// check-dot: [label="="
// check-dot-NEXT: [label="color (...)"
// check-dot: [label="Oi"
// check-dot: [label="red"
// check-dot-NEXT: [label="color (...)"
// check-dot: [label="color",
// check-dot-NEXT: [label="color (...)"
// check-dot: [label="distance"
// check-dot-NEXT: [label="point (...)"
// check-glsl: (tuple_takes_context_g_Oi = vec3(1.0, 1.0, 1.0));
// check-glsl: tuple_takes_context_f_red(vec3(1.0, 0.0, 0.0))
float red(color c)
{
    return comp(c, 0);
}

surface tuple_takes_context()
{
    color c = (1, 0, 0);
    normal n = (0, 0, 1);
    Oi = (1, 1, 1);
    Ci = c * red((1, 0, 0)) + color (0.5, 0.5, 0.5) * (n . (0, 1, 0)) * distance((0, 0, 0), P);
}
