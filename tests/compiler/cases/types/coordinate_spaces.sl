// point, vector and normal casts name a coordinate system: the standard ones or a user one.
// check-glsl: const int rsl_str_current = [[CURRENT:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_camera = [[CAMERA:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_object = [[OBJECT:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_shader = [[SHADER:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_world = [[WORLD:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_screen = [[SCREEN:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_raster = [[RASTER:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_NDC = [[NDC:[0-9]+]];
// check-glsl: vec3 v_a = rsl_transform_p_ssp([[CURRENT]], rsl_str_current, vec3(0.0, 0.0, 0.0));
// check-glsl: vec3 v_b = rsl_transform_p_ssp([[OBJECT]], rsl_str_current, vec3(1.0, 0.0, 0.0));
// check-glsl: vec3 v_c = rsl_transform_p_ssp([[SHADER]], rsl_str_current, vec3(0.0, 1.0, 0.0));
// check-glsl: vec3 v_d = rsl_transform_p_ssp([[WORLD]], rsl_str_current, vec3(0.0, 0.0, 1.0));
// check-glsl: vec3 v_e = rsl_transform_p_ssp([[CAMERA]], rsl_str_current, vec3(1.0, 1.0, 0.0));
// check-glsl: vec3 v_f = rsl_transform_p_ssp([[SCREEN]], rsl_str_current, vec3(0.0, 1.0, 1.0));
// check-glsl: vec3 v_g = rsl_transform_p_ssp([[RASTER]], rsl_str_current, vec3(1.0, 0.0, 1.0));
// check-glsl: vec3 v_h = rsl_transform_p_ssp([[NDC]], rsl_str_current, vec3(0.5, 0.5, 0.0));
// check-glsl: vec3 v_k = rsl_transform_p_ssp({{[0-9]+}}, rsl_str_current, vec3(1.0, 1.0, 1.0));
// check-glsl: vec3 v_v = rsl_vtransform_v_ssv([[WORLD]], rsl_str_current, vec3(0.0, 1.0, 0.0));
// check-glsl: vec3 v_n = rsl_ntransform_n_ssn([[OBJECT]], rsl_str_current, vec3(0.0, 0.0, 1.0));
surface coordinate_spaces()
{
    point a = point "current" (0, 0, 0);
    point b = point "object" (1, 0, 0);
    point c = point "shader" (0, 1, 0);
    point d = point "world" (0, 0, 1);
    point e = point "camera" (1, 1, 0);
    point f = point "screen" (0, 1, 1);
    point g = point "raster" (1, 0, 1);
    point h = point "NDC" (0.5, 0.5, 0);
    point k = point "mycoordsys" (1, 1, 1);
    vector v = vector "world" (0, 1, 0);
    normal n = normal "object" (0, 0, 1);
    Ci = distance(a, b) + distance(c, d) + distance(e, f) + distance(g, h) + xcomp(k) + (v . n);
}
