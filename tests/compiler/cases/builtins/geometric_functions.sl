// The geometric built-ins of RISpec 15.2.
// check-glsl: float v_a = ((rsl_xcomp_f_p(v_p) + rsl_ycomp_f_n(geometric_functions_g_N)) + rsl_zcomp_f_v(geometric_functions_g_I));
// check-glsl: rsl_setxcomp_x_opf(v_p, 1.0);
// check-glsl: rsl_setycomp_x_opf(v_p, 2.0);
// check-glsl: rsl_setzcomp_x_opf(v_p, 3.0);
// check-glsl: float v_b = ((((rsl_length_f_v(v_v) + rsl_distance_f_pp(geometric_functions_g_P, v_p)) + rsl_ptlined_f_ppp(vec3(0.0), vec3(1.0), geometric_functions_g_P)) + rsl_depth_f_p(geometric_functions_g_P)) + (geometric_functions_site0 = rsl_area_f_p(geometric_functions_g_P,
// check-glsl: vec3 v_r = rsl_rotate_p_pfpp(geometric_functions_g_P, rsl_radians_f_f(45.0), vec3(0.0), vec3(0.0, 0.0, 1.0));
// check-glsl: vec3 v_f1 = rsl_faceforward_n_nv(v_n, geometric_functions_g_I, geometric_functions_g_Ng);
// check-glsl: vec3 v_f2 = rsl_faceforward_n_nvv(v_n, geometric_functions_g_I, geometric_functions_g_Ng);
// check-glsl: vec3 v_rf = (rsl_reflect_v_vn(v_v, v_n) + rsl_refract_v_vnf(v_v, v_n, (1.0 / geometric_functions_p_eta)));
// check-glsl: rsl_fresnel_x_vnfofof(v_v, v_n, (1.0 / geometric_functions_p_eta), v_kr, v_kt);
// check-glsl: rsl_fresnel_x_vnfofofovov(v_v, v_n, (1.0 / geometric_functions_p_eta), v_kr, v_kt, v_R, v_T);
// check-glsl: vec3 v_cn = (geometric_functions_site1 = rsl_calculatenormal_n_p(geometric_functions_g_P));
surface geometric_functions(float eta = 1.3)
{
    point p = P;
    float a = xcomp(p) + ycomp(N) + zcomp(I);
    setxcomp(p, 1);
    setycomp(p, 2);
    setzcomp(p, 3);
    vector v = normalize(I);
    normal n = normalize(N);
    float b = length(v) + distance(P, p) + ptlined(point(0), point(1), P) + depth(P) + area(P);
    point r = rotate(P, radians(45), point(0), point(0, 0, 1));
    normal f1 = faceforward(n, I);
    normal f2 = faceforward(n, I, Ng);
    vector rf = reflect(v, n) + refract(v, n, 1 / eta);
    float kr, kt;
    vector R, T;
    fresnel(v, n, 1 / eta, kr, kt);
    fresnel(v, n, 1 / eta, kr, kt, R, T);
    normal cn = calculatenormal(P);
    Ci = a + b + kr + kt + xcomp(r) + (f1 . f2) + length(rf + R + T) + length(cn);
}
