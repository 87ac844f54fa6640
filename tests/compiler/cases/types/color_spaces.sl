// color (r,g,b) and color "space" (a,b,c) for every colour space RSL names.
// check-glsl: const int rsl_str_rgb = [[RGB:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_hsv = [[HSV:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_hsl = [[HSL:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_XYZ = [[XYZ:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_xyY = [[XYY:[0-9]+]];
// check-glsl-NEXT: const int rsl_str_YIQ = [[YIQ:[0-9]+]];
// check-glsl: vec3 v_a = vec3(1.0, 0.5, 0.25);
// check-glsl: vec3 v_b = rslcolor_toRgb([[RGB]], vec3(1.0, 0.0, 0.0));
// check-glsl: vec3 v_c = rslcolor_toRgb([[HSV]], vec3(color_spaces_p_h, 1.0, 1.0));
// check-glsl: vec3 v_d = rslcolor_toRgb([[HSL]], vec3(color_spaces_p_h, 0.5, 0.5));
// check-glsl: vec3 v_e = rslcolor_toRgb([[XYZ]], vec3(0.400000006, 0.300000012, 0.200000003));
// check-glsl: vec3 v_f = rslcolor_toRgb([[XYY]], vec3(0.300000012, 0.300000012, 1.0));
// check-glsl: vec3 v_g = rslcolor_toRgb([[YIQ]], vec3(0.5, 0.100000001, 0.100000001));
// check-glsl: vec3 v_k = vec3(0.5);
surface color_spaces(float h = 0.3)
{
    color a = color(1, 0.5, 0.25);
    color b = color "rgb" (1, 0, 0);
    color c = color "hsv" (h, 1, 1);
    color d = color "hsl" (h, 0.5, 0.5);
    color e = color "XYZ" (0.4, 0.3, 0.2);
    color f = color "xyY" (0.3, 0.3, 1);
    color g = color "YIQ" (0.5, 0.1, 0.1);
    color k = color (0.5);
    Ci = a + b + c + d + e + f + g + k;
}
