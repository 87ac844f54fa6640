// A parameter's default may use earlier parameters and built-ins.
// check-glsl: const int rsl_str_shader = [[SHADER:[0-9]+]];
// check-glsl: #define default_uses_earlier_params_RSL_DEFAULTS_USED 0xffffffffu
// check-glsl: void default_uses_earlier_params_body()
// check-glsl-NOT: default_uses_earlier_params_p_Ka =
// check-glsl: if ((default_uses_earlier_params_rsl_defaults & default_uses_earlier_params_RSL_DEFAULTS_USED & 1u) != 0u) default_uses_earlier_params_p_Kd = (default_uses_earlier_params_p_Ka * 0.5);
// check-glsl: if ((default_uses_earlier_params_rsl_defaults & default_uses_earlier_params_RSL_DEFAULTS_USED & 2u) != 0u) default_uses_earlier_params_p_angle = rsl_radians_f_f(30.0);
// check-glsl: if ((default_uses_earlier_params_rsl_defaults & default_uses_earlier_params_RSL_DEFAULTS_USED & 4u) != 0u) default_uses_earlier_params_p_spread = (rsl_cos_f_f(default_uses_earlier_params_p_angle) + default_uses_earlier_params_p_Kd);
// check-glsl: if ((default_uses_earlier_params_rsl_defaults & default_uses_earlier_params_RSL_DEFAULTS_USED & 8u) != 0u) default_uses_earlier_params_p_origin = rsl_transform_p_ssp([[SHADER]], rsl_str_current, vec3(0.0, 0.0, 0.0));
// check-glsl: if ((default_uses_earlier_params_rsl_defaults & default_uses_earlier_params_RSL_DEFAULTS_USED & 16u) != 0u) default_uses_earlier_params_p_map = default_uses_earlier_params_rsl_stringCall[0];
// check-glsl: (default_uses_earlier_params_g_Ci =
surface default_uses_earlier_params(float Ka = 1;
                                    float Kd = Ka * 0.5;
                                    float angle = radians(30);
                                    float spread = cos(angle) + Kd;
                                    point origin = point "shader" (0, 0, 0);
                                    string map = concat("base", ".tex"))
{
    Ci = Ka + Kd + spread + xcomp(origin);
    if (map != "")
        Oi = 1;
}
