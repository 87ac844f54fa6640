// #include <...> searches the -I folders.
// args: -I inc
// check-dot: [label="{surface include_path|{<p0>float Kd|<p1>body}}"
// check-dot-NEXT: [label="0.8"
// check-glsl: #line 6 "{{.*}}preprocessor/inc/shading.h"
// check-glsl-NEXT: float include_path_f_lambert(in vec3 v_n, in vec3 v_l)
// check-glsl: return rsl_max_f_ffr(0.0, dot(rsl_normalize_n_n(v_n), rsl_normalize_v_v(v_l)));
// check-glsl: (include_path_g_Ci = vec3(((include_path_p_Kd * (((0.300000012 * rsl_comp_f_cf(include_path_g_Cs, 0.0)) + (0.589999974 * rsl_comp_f_cf(include_path_g_Cs, 1.0))) + (0.109999999 * rsl_comp_f_cf(include_path_g_Cs, 2.0)))) * include_path_f_lambert(include_path_g_N, (-include_path_g_I)))));
#include <shading.h>

surface include_path(float Kd = KD_DEFAULT)
{
    Ci = Kd * LUMINANCE(Cs) * lambert(N, -I);
}
