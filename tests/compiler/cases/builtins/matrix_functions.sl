// comp(m, row, col), setcomp, determinant, translate, rotate and scale on matrices.
// check-glsl: mat4 v_m = mat4(1.0);
// check-glsl: rsl_setcomp_x_omfff(v_m, 0.0, 3.0, 2.0);
// check-glsl: float v_d = (rsl_determinant_f_m(v_m) + rsl_comp_f_mff(v_m, 0.0, 3.0));
// check-glsl: (v_m = rsl_translate_m_mv(v_m, vec3(1.0, 0.0, 0.0)));
// check-glsl: (v_m = rsl_rotate_m_mfv(v_m, rsl_radians_f_f(30.0), vec3(0.0, 0.0, 1.0)));
// check-glsl: (v_m = rsl_scale_m_mp(v_m, vec3(2.0, 2.0, 2.0)));
surface matrix_functions()
{
    matrix m = 1;
    setcomp(m, 0, 3, 2);
    float d = determinant(m) + comp(m, 0, 3);
    m = translate(m, vector(1, 0, 0));
    m = rotate(m, radians(30), vector(0, 0, 1));
    m = scale(m, point(2, 2, 2));
    Ci = d + comp(m, 1, 1);
}
