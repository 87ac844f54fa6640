// #include "..." searches the including file's folder first; #pragma once keeps a second inclusion out.
// check-glsl: #line 6 "{{.*}}preprocessor/inc/shading.h"
// check-glsl-NEXT: float include_relative_f_lambert(in vec3 v_n, in vec3 v_l)
// check-glsl-NOT: include_relative_f_lambert_
// check-glsl: (include_relative_g_Ci = vec3((0.800000012 * include_relative_f_lambert(include_relative_g_N, (-include_relative_g_I)))));
#include "inc/shading.h"
#include "inc/shading.h"

surface include_relative() { Ci = KD_DEFAULT * lambert(N, -I); }
