// transform, vtransform, ntransform: to a space, from one space to another, or by a matrix.
// check-glsl: const int rsl_str_camera = [[CAMERA:[0-9]+]];
// check-glsl: const int rsl_str_object = [[OBJECT:[0-9]+]];
// check-glsl: const int rsl_str_shader = [[SHADER:[0-9]+]];
// check-glsl: const int rsl_str_world = [[WORLD:[0-9]+]];
// check-glsl: mat4 v_m = (mat4(1.0) * rsl_toCurrent([[WORLD]]));
// check-glsl: vec3 v_a = rsl_transform_p_sp([[WORLD]], transforms_g_P);
// check-glsl: vec3 v_b = rsl_transform_p_ssp([[OBJECT]], [[WORLD]], transforms_g_P);
// check-glsl: vec3 v_c = rsl_transform_p_mp(v_m, transforms_g_P);
// check-glsl: vec3 v_d = rsl_transform_p_smp([[SHADER]], v_m, transforms_g_P);
// check-glsl: vec3 v_e = (((rsl_vtransform_v_sv([[CAMERA]], transforms_g_I) + rsl_vtransform_v_ssv([[OBJECT]], [[WORLD]], transforms_g_I)) + rsl_vtransform_v_mv(v_m, transforms_g_I)) + rsl_vtransform_v_smv([[WORLD]], v_m, transforms_g_I));
// check-glsl: vec3 v_f = (((rsl_ntransform_n_sn([[OBJECT]], transforms_g_N) + rsl_ntransform_n_ssn([[OBJECT]], [[WORLD]], transforms_g_N)) + rsl_ntransform_n_mn(v_m, transforms_g_N)) + rsl_ntransform_n_smn([[SHADER]], v_m, transforms_g_N));
surface transforms()
{
    matrix m = matrix "world" 1;
    point a = transform("world", P);
    point b = transform("object", "world", P);
    point c = transform(m, P);
    point d = transform("shader", m, P);
    vector e = vtransform("camera", I) + vtransform("object", "world", I) + vtransform(m, I) +
               vtransform("world", m, I);
    normal f = ntransform("object", N) + ntransform("object", "world", N) + ntransform(m, N) +
               ntransform("shader", m, N);
    Ci = distance(a, b) + distance(c, d) + length(e) + length(f);
}
