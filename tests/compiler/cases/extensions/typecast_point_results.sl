// normal and vector typecasts of functions that return points.
// check-dot: [label="normal n"
// check-dot-NEXT: [label="normal"
// check-dot-NEXT: [label="point -> normal"
// check-dot-NEXT: [label="transform"
// check-dot: [label="vector v"
// check-dot-NEXT: [label="vector"
// check-dot-NEXT: [label="point -> vector"
// check-dot-NEXT: [label="transform"
// check-glsl: const int rsl_str_object = [[OBJECT:[0-9]+]];
// check-glsl: const int rsl_str_world = [[WORLD:[0-9]+]];
// check-glsl: vec3 v_n = rsl_transform_p_sp([[OBJECT]], typecast_point_results_g_P);
// check-glsl: vec3 v_v = rsl_transform_p_ssp([[WORLD]], [[OBJECT]], typecast_point_results_g_P);
// check-glsl: vec3 v_w = rsl_noise_v_p(typecast_point_results_g_P);
// check-glsl: vec3 v_m = rsl_normalize_n_n(rsl_rotate_p_pfpp(typecast_point_results_g_P, 1.0,
surface typecast_point_results()
{
    normal n = normal transform("object", P);
    vector v = vector transform("world", "object", P);
    vector w = vector noise(P);
    normal m = normalize(normal rotate(P, 1, point(0), point(0, 0, 1)));
    Ci = (n . v) + length(w) + length(m);
}
