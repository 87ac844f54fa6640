// Casts between point, vector and normal, and of a float to any triple.
// check-dot: [label="vector v"
// check-dot-NEXT: [label="vector"
// check-dot-NEXT: [label="point -> vector"
// check-dot: [label="normal n"
// check-dot-NEXT: [label="normal"
// check-dot-NEXT: [label="vector -> normal"
// check-dot: [label="point p"
// check-dot-NEXT: [label="point"
// check-dot-NEXT: [label="vector -> point"
// check-dot: [label="color c"
// check-dot-NEXT: [label="color"
// check-dot-NEXT: [label="float -> color"
// check-dot: [label="vector up"
// check-dot-NEXT: [label="vector\n\"world\""
// check-dot-NEXT: [label="float -> vector"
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
