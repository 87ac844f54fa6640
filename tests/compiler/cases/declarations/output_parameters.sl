// output parameters are written by the shader and read back by message passing.
// check-glsl: (output_parameters_p_Cdiffuse = rsl_diffuse_c_n(rsl_normalize_n_n(output_parameters_g_N), output_parameters_g_P));
// check-glsl: (output_parameters_p_depthout = rsl_depth_f_p(output_parameters_g_P));
// check-glsl: (output_parameters_p_coverage = 1.0);
// check-glsl: void output_parameters_shade(
// check-glsl: p.p_Cdiffuse = output_parameters_p_Cdiffuse;
// check-glsl-NEXT: p.p_coverage = output_parameters_p_coverage;
// check-glsl-NEXT: p.p_depthout = output_parameters_p_depthout;
surface output_parameters(output varying color Cdiffuse = 0;
                          output float coverage = 0;
                          output varying float depthout = 0)
{
    Cdiffuse = diffuse(normalize(N));
    depthout = depth(P);
    coverage = 1;
    Ci = Cdiffuse;
}
