// Casts between point, vector and normal, and of a float to any triple.
// check-dot: [label="vector v"
// check-dot-next: [label="vector"
// check-dot-next: [label="point -> vector"
// check-dot: [label="normal n"
// check-dot-next: [label="normal"
// check-dot-next: [label="vector -> normal"
// check-dot: [label="point p"
// check-dot-next: [label="point"
// check-dot-next: [label="vector -> point"
// check-dot: [label="color c"
// check-dot-next: [label="color"
// check-dot-next: [label="float -> color"
// check-dot: [label="vector up"
// check-dot-next: [label="vector\n\"world\""
// check-dot-next: [label="float -> vector"
// check-glsl: const int rsl_str_world = [[WORLD:[0-9]+]];
// check-glsl: vec3 v_up = rsl_vtransform_v_ssv([[WORLD]], rsl_str_current, vec3(1.0));
surface cast_between_pointlikes()
{
    vector v = vector P;
    normal n = normal v;
    point p = point (n + v);
    color c = color 0.5;
    vector up = vector "world" 1;
    Ci = c * (v . n) * xcomp(p) * ycomp(up);
}
