// RSL's math family in GLSL 4.50 (RISpec 3.2 section 15.1): trigonometry,
// exponentials, rounding, min/max/clamp/mix, the steps, filterstep, spline
// and the derivatives Du, Dv and Deriv.
//
// The file is a list of items (see noise.glsl): `//@ NAME` names an item,
// `//@ requires NAME...` lists the items above it that it uses. Public
// functions are named by preludeName() (compiler/backend/prelude.cpp); helpers start
// with `rslmath_`. color, point, vector and normal are vec3.
//
// Where GLSL leaves a result undefined and RSL (C) defines it, the function
// says what it returns: clamp and smoothstep with crossed edges, atan(0, 0),
// pow of a negative base, asin/acos outside [-1, 1], sqrt of a negative.

// ---- Trigonometry ----------------------------------------------------------

//@ rsl_radians_f_f
float rsl_radians_f_f(float degrees) { return radians(degrees); }

//@ rsl_degrees_f_f
float rsl_degrees_f_f(float r) { return degrees(r); }

// Reduces an angle to [-pi, pi], where Vulkan bounds sin and cos (absolute
// error 2^-11); outside it their precision is undefined. 2*pi is split in
// three (Cody-Waite): k * C1 is exact for |k| < 2^16, so the reduction is
// good to about 1e-7 for |a| up to about 4e5. Larger angles still give a
// value in [-1, 1], but a float that large holds no angle worth the name.
//@ rslmath_reduceAngle
float rslmath_reduceAngle(float a)
{
    if (abs(a) <= 3.14159265) return a;
    const float C1 = 6.28125;                 // 201/32: 8 significant bits
    const float C2 = 1.9353071693331003e-3;   // 2*pi - C1, rounded to float
    const float C3 = 1.0253131677e-11;        // what C2 misses
    float k = floor(a * 0.15915494309189535 + 0.5);
    return ((a - k * C1) - k * C2) - k * C3;
}

//@ requires rslmath_reduceAngle
//@ rsl_sin_f_f
float rsl_sin_f_f(float a) { return sin(rslmath_reduceAngle(a)); }

//@ requires rslmath_reduceAngle
//@ rsl_cos_f_f
float rsl_cos_f_f(float a) { return cos(rslmath_reduceAngle(a)); }

//@ requires rslmath_reduceAngle
//@ rsl_tan_f_f
float rsl_tan_f_f(float a) { return tan(rslmath_reduceAngle(a)); }

// Outside [-1, 1] (where C gives NaN and GLSL is undefined) the argument is
// clamped: rounding in a shader's arithmetic often lands a hair past 1.
//@ rsl_asin_f_f
float rsl_asin_f_f(float a) { return asin(clamp(a, -1.0, 1.0)); }

//@ rsl_acos_f_f
float rsl_acos_f_f(float a) { return acos(clamp(a, -1.0, 1.0)); }

//@ rsl_atan_f_f
float rsl_atan_f_f(float yoverx) { return atan(yoverx); }

// atan2; GLSL leaves (0, 0) undefined, C's atan2 gives 0 there.
//@ rsl_atan_f_ff
float rsl_atan_f_ff(float y, float x) { return (x == 0.0 && y == 0.0) ? 0.0 : atan(y, x); }

// ---- Powers, exponentials, logarithms ---------------------------------------

// GLSL's pow is undefined for x < 0 and for x == 0, y <= 0. As C: a negative
// base with a whole exponent gives the signed power, 0^0 = 1; a negative base
// with a fractional exponent (NaN in C) gives 0.
//@ rsl_pow_f_ff
float rsl_pow_f_ff(float x, float y)
{
    if (x > 0.0) return pow(x, y);
    if (y == 0.0) return 1.0;
    if (x == 0.0) return y > 0.0 ? 0.0 : 1.0 / x;  // 1/0: +inf, as C
    if (floor(y) != y) return 0.0;
    float p = pow(-x, y);
    return mod(y, 2.0) == 1.0 ? -p : p;
}

//@ rsl_exp_f_f
float rsl_exp_f_f(float x) { return exp(x); }

// C gives NaN below 0; 0 is the nearest meaningful root.
//@ rsl_sqrt_f_f
float rsl_sqrt_f_f(float x) { return sqrt(max(x, 0.0)); }

//@ rsl_inversesqrt_f_f
float rsl_inversesqrt_f_f(float x) { return inversesqrt(x); }

//@ rsl_log_f_f
float rsl_log_f_f(float x) { return log(x); }

//@ rsl_log_f_ff
float rsl_log_f_ff(float x, float base) { return log(x) / log(base); }

// ---- Rounding and the like ---------------------------------------------------

// Floored modulo: the result has the sign of b (RISpec), unlike C's fmod.
// a - b*floor(a/b) loses everything once a/b passes 2^24, so the truncated
// remainder is found by long division instead: subtracting |b| * 2^k, the
// largest that fits, is exact each time (Sterbenz), so r is |a| mod |b|
// exactly, in at most one step per binade between them. Only the final
// r + b rounds, which may give b itself for a tiny negative r. mod(a, 0) is 0.
//@ rsl_mod_f_ff
float rsl_mod_f_ff(float a, float b)
{
    float bb = abs(b), r = abs(a);
    if (!(bb > 0.0) || isinf(r)) return 0.0;
    int eb;
    frexp(bb, eb);
    for (int i = 0; i < 300 && r >= bb; ++i) {
        int er;
        frexp(r, er);
        float d = ldexp(bb, er - eb);
        if (d > r) d *= 0.5;
        r -= d;
    }
    if (a < 0.0) r = -r;
    return (r != 0.0 && (r < 0.0) != (b < 0.0)) ? r + b : r;
}

//@ rsl_abs_f_f
float rsl_abs_f_f(float x) { return abs(x); }

// -1, 0 or 1 (sign(0) is 0, as GLSL).
//@ rsl_sign_f_f
float rsl_sign_f_f(float x) { return sign(x); }

//@ rsl_floor_f_f
float rsl_floor_f_f(float x) { return floor(x); }

//@ rsl_ceil_f_f
float rsl_ceil_f_f(float x) { return ceil(x); }

// Halves round away from zero (C's round); GLSL's round() may pick either
// way. floor(x + 0.5) is wrong at 0.49999997 and past 2^23, so this takes the
// fraction, which is exact.
//@ rsl_round_f_f
float rsl_round_f_f(float x)
{
    float t = trunc(x);
    return abs(x - t) >= 0.5 ? t + sign(x) : t;
}

// 0 when x < edge, else 1.
//@ rsl_step_f_ff
float rsl_step_f_ff(float edge, float x) { return step(edge, x); }

// RISpec: 0 below edge0, 1 from edge1 on, a Hermite blend between. Written
// out because GLSL's smoothstep is undefined for edge0 >= edge1 (here a step).
//@ rsl_smoothstep_f_fff
float rsl_smoothstep_f_fff(float edge0, float edge1, float x)
{
    if (x < edge0) return 0.0;
    if (x >= edge1) return 1.0;
    float t = (x - edge0) / (edge1 - edge0);
    return t * t * (3.0 - 2.0 * t);
}

// ---- min, max, clamp, mix -----------------------------------------------------
// min and max take two arguments; the emitter folds min(a, b, c, ...) into
// nested calls. Triples are per component.

//@ rsl_min_f_ffr
float rsl_min_f_ffr(float a, float b) { return min(a, b); }
//@ rsl_min_c_ccr
vec3 rsl_min_c_ccr(vec3 a, vec3 b) { return min(a, b); }
//@ rsl_min_p_ppr
vec3 rsl_min_p_ppr(vec3 a, vec3 b) { return min(a, b); }
//@ rsl_min_v_vvr
vec3 rsl_min_v_vvr(vec3 a, vec3 b) { return min(a, b); }
//@ rsl_min_n_nnr
vec3 rsl_min_n_nnr(vec3 a, vec3 b) { return min(a, b); }

//@ rsl_max_f_ffr
float rsl_max_f_ffr(float a, float b) { return max(a, b); }
//@ rsl_max_c_ccr
vec3 rsl_max_c_ccr(vec3 a, vec3 b) { return max(a, b); }
//@ rsl_max_p_ppr
vec3 rsl_max_p_ppr(vec3 a, vec3 b) { return max(a, b); }
//@ rsl_max_v_vvr
vec3 rsl_max_v_vvr(vec3 a, vec3 b) { return max(a, b); }
//@ rsl_max_n_nnr
vec3 rsl_max_n_nnr(vec3 a, vec3 b) { return max(a, b); }

// min(max(a, lo), hi), which is defined (hi wins) when lo > hi; GLSL's
// clamp is not.
//@ rsl_clamp_f_fff
float rsl_clamp_f_fff(float a, float lo, float hi) { return min(max(a, lo), hi); }
//@ rsl_clamp_c_ccc
vec3 rsl_clamp_c_ccc(vec3 a, vec3 lo, vec3 hi) { return min(max(a, lo), hi); }
//@ rsl_clamp_p_ppp
vec3 rsl_clamp_p_ppp(vec3 a, vec3 lo, vec3 hi) { return min(max(a, lo), hi); }
//@ rsl_clamp_v_vvv
vec3 rsl_clamp_v_vvv(vec3 a, vec3 lo, vec3 hi) { return min(max(a, lo), hi); }
//@ rsl_clamp_n_nnn
vec3 rsl_clamp_n_nnn(vec3 a, vec3 lo, vec3 hi) { return min(max(a, lo), hi); }

// x*(1 - alpha) + y*alpha, also outside [0, 1] (GLSL's mix is the same).
//@ rsl_mix_f_fff
float rsl_mix_f_fff(float x, float y, float alpha) { return mix(x, y, alpha); }
//@ rsl_mix_c_ccf
vec3 rsl_mix_c_ccf(vec3 x, vec3 y, float alpha) { return mix(x, y, alpha); }
//@ rsl_mix_p_ppf
vec3 rsl_mix_p_ppf(vec3 x, vec3 y, float alpha) { return mix(x, y, alpha); }
//@ rsl_mix_v_vvf
vec3 rsl_mix_v_vvf(vec3 x, vec3 y, float alpha) { return mix(x, y, alpha); }
//@ rsl_mix_n_nnf
vec3 rsl_mix_n_nnf(vec3 x, vec3 y, float alpha) { return mix(x, y, alpha); }
//@ rsl_mix_c_ccc
vec3 rsl_mix_c_ccc(vec3 x, vec3 y, vec3 alpha) { return mix(x, y, alpha); }
//@ rsl_mix_p_ppp
vec3 rsl_mix_p_ppp(vec3 x, vec3 y, vec3 alpha) { return mix(x, y, alpha); }
//@ rsl_mix_v_vvv
vec3 rsl_mix_v_vvv(vec3 x, vec3 y, vec3 alpha) { return mix(x, y, alpha); }
//@ rsl_mix_n_nnn
vec3 rsl_mix_n_nnn(vec3 x, vec3 y, vec3 alpha) { return mix(x, y, alpha); }

// ---- Derivatives -----------------------------------------------------------
// Du and Dv come from the screen-space derivatives (fx, fy) of a value and
// rsl_uvGrad = (du/dx, du/dy, dv/dx, dv/dy) by the chain rule, fx = fu*ux +
// fv*vx and fy = fu*uy + fv*vy, solved for fu and fv. A degenerate (u, v)
// mapping (det 0) gives 0. Without RSL_HAS_DERIVATIVES (stages other than
// fragment) all of them are 0.

//@ rslmath_duFromScreen
float rslmath_duFromScreen(float fx, float fy, vec4 uvGrad)
{
    float det = uvGrad.x * uvGrad.w - uvGrad.y * uvGrad.z;
    return det == 0.0 ? 0.0 : (fx * uvGrad.w - fy * uvGrad.z) / det;
}

//@ rslmath_dvFromScreen
float rslmath_dvFromScreen(float fx, float fy, vec4 uvGrad)
{
    float det = uvGrad.x * uvGrad.w - uvGrad.y * uvGrad.z;
    return det == 0.0 ? 0.0 : (fy * uvGrad.x - fx * uvGrad.y) / det;
}

//@ rslmath_duFromScreen3
vec3 rslmath_duFromScreen3(vec3 fx, vec3 fy, vec4 uvGrad)
{
    float det = uvGrad.x * uvGrad.w - uvGrad.y * uvGrad.z;
    return det == 0.0 ? vec3(0.0) : (fx * uvGrad.w - fy * uvGrad.z) / det;
}

//@ rslmath_dvFromScreen3
vec3 rslmath_dvFromScreen3(vec3 fx, vec3 fy, vec4 uvGrad)
{
    float det = uvGrad.x * uvGrad.w - uvGrad.y * uvGrad.z;
    return det == 0.0 ? vec3(0.0) : (fy * uvGrad.x - fx * uvGrad.y) / det;
}

// RISpec 3.2: Deriv(num, den) = Du(num)/Du(den) + Dv(num)/Dv(den), the
// derivative of num with respect to den along u plus along v. A direction in
// which den does not change (Du(den) or Dv(den) 0) adds nothing.
// (nx, ny) and (dx, dy) are the screen derivatives of num and den.
//@ requires rslmath_duFromScreen rslmath_dvFromScreen
//@ rslmath_derivFromScreen
float rslmath_derivFromScreen(float nx, float ny, float dx, float dy, vec4 uvGrad)
{
    float du = rslmath_duFromScreen(dx, dy, uvGrad);
    float dv = rslmath_dvFromScreen(dx, dy, uvGrad);
    float r = 0.0;
    if (du != 0.0) r += rslmath_duFromScreen(nx, ny, uvGrad) / du;
    if (dv != 0.0) r += rslmath_dvFromScreen(nx, ny, uvGrad) / dv;
    return r;
}

//@ requires rslmath_duFromScreen rslmath_dvFromScreen rslmath_duFromScreen3 rslmath_dvFromScreen3
//@ rslmath_derivFromScreen3
vec3 rslmath_derivFromScreen3(vec3 nx, vec3 ny, float dx, float dy, vec4 uvGrad)
{
    float du = rslmath_duFromScreen(dx, dy, uvGrad);
    float dv = rslmath_dvFromScreen(dx, dy, uvGrad);
    vec3 r = vec3(0.0);
    if (du != 0.0) r += rslmath_duFromScreen3(nx, ny, uvGrad) / du;
    if (dv != 0.0) r += rslmath_dvFromScreen3(nx, ny, uvGrad) / dv;
    return r;
}

//@ requires rslmath_duFromScreen
//@ rsl_Du_f_f
float rsl_Du_f_f(float p)
{
#ifdef RSL_HAS_DERIVATIVES
    return rslmath_duFromScreen(rsl_dx(p), rsl_dy(p), rsl_uvGrad);
#else
    return 0.0;
#endif
}

//@ requires rslmath_duFromScreen3
//@ rslmath_du3
vec3 rslmath_du3(vec3 p)
{
#ifdef RSL_HAS_DERIVATIVES
    return rslmath_duFromScreen3(rsl_dx(p), rsl_dy(p), rsl_uvGrad);
#else
    return vec3(0.0);
#endif
}

//@ requires rslmath_du3
//@ rsl_Du_c_c
vec3 rsl_Du_c_c(vec3 p) { return rslmath_du3(p); }
//@ requires rslmath_du3
//@ rsl_Du_p_p
vec3 rsl_Du_p_p(vec3 p) { return rslmath_du3(p); }
//@ requires rslmath_du3
//@ rsl_Du_v_v
vec3 rsl_Du_v_v(vec3 p) { return rslmath_du3(p); }
//@ requires rslmath_du3
//@ rsl_Du_n_n
vec3 rsl_Du_n_n(vec3 p) { return rslmath_du3(p); }

//@ requires rslmath_dvFromScreen
//@ rsl_Dv_f_f
float rsl_Dv_f_f(float p)
{
#ifdef RSL_HAS_DERIVATIVES
    return rslmath_dvFromScreen(rsl_dx(p), rsl_dy(p), rsl_uvGrad);
#else
    return 0.0;
#endif
}

//@ requires rslmath_dvFromScreen3
//@ rslmath_dv3
vec3 rslmath_dv3(vec3 p)
{
#ifdef RSL_HAS_DERIVATIVES
    return rslmath_dvFromScreen3(rsl_dx(p), rsl_dy(p), rsl_uvGrad);
#else
    return vec3(0.0);
#endif
}

//@ requires rslmath_dv3
//@ rsl_Dv_c_c
vec3 rsl_Dv_c_c(vec3 p) { return rslmath_dv3(p); }
//@ requires rslmath_dv3
//@ rsl_Dv_p_p
vec3 rsl_Dv_p_p(vec3 p) { return rslmath_dv3(p); }
//@ requires rslmath_dv3
//@ rsl_Dv_v_v
vec3 rsl_Dv_v_v(vec3 p) { return rslmath_dv3(p); }
//@ requires rslmath_dv3
//@ rsl_Dv_n_n
vec3 rsl_Dv_n_n(vec3 p) { return rslmath_dv3(p); }

//@ requires rslmath_derivFromScreen
//@ rsl_Deriv_f_ff
float rsl_Deriv_f_ff(float num, float den)
{
#ifdef RSL_HAS_DERIVATIVES
    return rslmath_derivFromScreen(rsl_dx(num), rsl_dy(num), rsl_dx(den), rsl_dy(den), rsl_uvGrad);
#else
    return 0.0;
#endif
}

//@ requires rslmath_derivFromScreen3
//@ rslmath_deriv3
vec3 rslmath_deriv3(vec3 num, float den)
{
#ifdef RSL_HAS_DERIVATIVES
    return rslmath_derivFromScreen3(rsl_dx(num), rsl_dy(num), rsl_dx(den), rsl_dy(den), rsl_uvGrad);
#else
    return vec3(0.0);
#endif
}

//@ requires rslmath_deriv3
//@ rsl_Deriv_c_cf
vec3 rsl_Deriv_c_cf(vec3 num, float den) { return rslmath_deriv3(num, den); }
//@ requires rslmath_deriv3
//@ rsl_Deriv_p_pf
vec3 rsl_Deriv_p_pf(vec3 num, float den) { return rslmath_deriv3(num, den); }
//@ requires rslmath_deriv3
//@ rsl_Deriv_v_vf
vec3 rsl_Deriv_v_vf(vec3 num, float den) { return rslmath_deriv3(num, den); }
//@ requires rslmath_deriv3
//@ rsl_Deriv_n_nf
vec3 rsl_Deriv_n_nf(vec3 num, float den) { return rslmath_deriv3(num, den); }

// ---- filterstep --------------------------------------------------------------

// The "width" and "filter" parameters; the emitter fills the fields it is
// given and leaves the defaults (RISpec: width 1, filter "catmull-rom").
// `filter` is a reserved word in GLSL, hence `filterName` (as texture.glsl).
//@ rsl_filterstepOptions
struct rsl_filterstepOptions { float width; int filterName; };

// erf to about 1.5e-7 (Abramowitz & Stegun 7.1.26); GLSL has none.
//@ rslmath_erf
float rslmath_erf(float x)
{
    float t = 1.0 / (1.0 + 0.3275911 * abs(x));
    float y = 1.0 - t * (0.254829592 + t * (-0.284496736 + t * (1.421413741
              + t * (-1.453152027 + t * 1.061405429)))) * exp(-x * x);
    return x < 0.0 ? -y : y;
}

// The share of a filter kernel, normalized to [-1, 1], that lies below t:
// its integral from -1 to t over its integral. The kernels are RISpec
// Appendix E's: box; triangle; catmull-rom (radius 2 in its own units, so
// t maps to r = 2t; its negative lobes make the share dip below 0 and rise
// above 1 by 1/24 near the ends, as an analytic filter should); gaussian
// exp(-2 t^2), cut at |t| = 1. Any other name is the default, catmull-rom.
//@ requires rslmath_erf
//@ rslmath_filterCdf
float rslmath_filterCdf(float t, int filterName)
{
    t = clamp(t, -1.0, 1.0);
    if (filterName == rsl_str_box) return 0.5 * (t + 1.0);
    if (filterName == rsl_str_triangle) {
        float a = 1.0 - abs(t);
        return t < 0.0 ? 0.5 * a * a : 1.0 - 0.5 * a * a;
    }
    if (filterName == rsl_str_gaussian) {
        const float s = 1.41421356;  // exp(-2 t^2) = exp(-(s t)^2)
        return 0.5 * (1.0 + rslmath_erf(s * t) / rslmath_erf(s));
    }
    // catmull-rom: G(a) = integral of RISpec's kernel from 0 to a; G(2) = 1.
    float a = 2.0 * abs(t);
    float g;
    if (a <= 1.0) {
        g = a * (2.0 + a * a * (-5.0 / 3.0 + a * 0.75));
    } else {
        float b = a - 1.0;  // integral from 1 of -r^3 + 5r^2 - 8r + 4, in powers of b
        g = 13.0 / 12.0 + b * (0.0 + b * (-0.5 + b * (2.0 / 3.0 - b * 0.25)));
    }
    return t < 0.0 ? 0.5 - 0.5 * g : 0.5 + 0.5 * g;
}

// The step at `edge` filtered over [lo, hi], the full support of the
// filter: the share of the filter above the edge. An empty interval is the
// plain step(edge, lo). This is filterstep once the width is known, so
// compute-shader tests call it directly.
//@ requires rslmath_filterCdf
//@ rslmath_filterstepRange
float rslmath_filterstepRange(float edge, float lo, float hi, int filterName)
{
    float half_ = 0.5 * (hi - lo);
    if (!(abs(half_) > 0.0)) return step(edge, lo);
    float c = 0.5 * (lo + hi);
    return 1.0 - rslmath_filterCdf((edge - c) / abs(half_), filterName);
}

// filterstep(edge, s1): the filter spans s1's change over the pixel,
// |ds1/dx| + |ds1/dy| (the screen derivatives stand for RISpec's
// |Du(s1) du| + |Dv(s1) dv|), times "width", centred on s1. Without
// derivatives the width is 0: a plain step.
//@ requires rsl_filterstepOptions rslmath_filterstepRange
//@ rsl_filterstep_f_ffk
float rsl_filterstep_f_ffk(float edge, float s1, rsl_filterstepOptions o)
{
#ifdef RSL_HAS_DERIVATIVES
    float w = o.width * (abs(rsl_dx(s1)) + abs(rsl_dy(s1)));
#else
    float w = 0.0;
#endif
    return rslmath_filterstepRange(edge, s1 - 0.5 * w, s1 + 0.5 * w, o.filterName);
}

// filterstep(edge, s1, s2): the filter spans [s1, s2] (RISpec), widened or
// narrowed about its middle by "width". Needs no derivatives.
//@ requires rsl_filterstepOptions rslmath_filterstepRange
//@ rsl_filterstep_f_fffk
float rsl_filterstep_f_fffk(float edge, float s1, float s2, rsl_filterstepOptions o)
{
    float c = 0.5 * (s1 + s2), h = 0.5 * o.width * (s2 - s1);
    return rslmath_filterstepRange(edge, c - h, c + h, o.filterName);
}

// ---- spline --------------------------------------------------------------------
// RISpec: spline([basis,] value, f1 ... fn) fits a spline through uniformly
// spaced control values; with the bases of RiBasis, a basis with step k
// has (n - 4)/k + 1 segments, segment i using values i*k .. i*k + 3. value
// is clamped to [0, 1] and spread evenly over the segments, so catmull-rom
// gives f2 at 0 and f(n-1) at 1. "linear" is the polyline through f2 ..
// f(n-1) (f1 and fn only pad it, as in catmull-rom); "constant" holds
// f(i+2) over segment i (as OSL). An unknown basis is catmull-rom. Fewer
// than 4 values (possible only through an array) reuse the last one.
// The values arrive as T cv[RSL_MAX_ARRAY] and a count.

// Step between segments.
//@ rslmath_splineStep
int rslmath_splineStep(int basis)
{
    if (basis == rsl_str_bezier) return 3;
    if (basis == rsl_str_hermite) return 2;
    if (basis == rsl_str_power) return 4;
    return 1;
}

// The weights of a segment's four values at t in [0, 1]: the power basis
// (t^3, t^2, t, 1) times the basis matrix, written out per basis rather
// than as a table (see noise.glsl on constant arrays).
//@ rslmath_splineWeights
vec4 rslmath_splineWeights(int basis, float t)
{
    float t2 = t * t, t3 = t2 * t, s = 1.0 - t;
    if (basis == rsl_str_bezier) return vec4(s * s * s, 3.0 * t * s * s, 3.0 * t2 * s, t3);
    if (basis == rsl_str_bspline)
        return vec4(s * s * s, 3.0 * t3 - 6.0 * t2 + 4.0, -3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0, t3) / 6.0;
    if (basis == rsl_str_hermite)  // (P0, T0, P1, T1)
        return vec4(2.0 * t3 - 3.0 * t2 + 1.0, t3 - 2.0 * t2 + t, -2.0 * t3 + 3.0 * t2, t3 - t2);
    if (basis == rsl_str_linear) return vec4(0.0, s, t, 0.0);
    if (basis == rsl_str_power) return vec4(t3, t2, t, 1.0);
    // catmull-rom
    return 0.5 * vec4(-t3 + 2.0 * t2 - t, 3.0 * t3 - 5.0 * t2 + 2.0, -3.0 * t3 + 4.0 * t2 + t, t3 - t2);
}

// The segment that value falls in and the first value it uses (x), and the
// position t in it (y); for "constant", x is the value to return.
//@ requires rslmath_splineStep
//@ rslmath_splineSegment
vec2 rslmath_splineSegment(int basis, float value, int n)
{
    int step_ = rslmath_splineStep(basis);
    int segments = max(n - 4, 0) / step_ + 1;
    float x = clamp(value, 0.0, 1.0) * float(segments);
    int seg = min(int(x), segments - 1);
    if (basis == rsl_str_constant) return vec2(float(seg + 1), 0.0);
    return vec2(float(seg * step_), x - float(seg));
}

//@ requires rslmath_splineSegment rslmath_splineWeights
//@ rslmath_splineF
float rslmath_splineF(int basis, float value, float cv[RSL_MAX_ARRAY], int n)
{
    if (n < 1) return 0.0;
    vec2 st = rslmath_splineSegment(basis, value, n);
    int i = int(st.x);
    if (basis == rsl_str_constant) return cv[min(i, n - 1)];
    vec4 w = rslmath_splineWeights(basis, st.y);
    return w.x * cv[min(i, n - 1)] + w.y * cv[min(i + 1, n - 1)] + w.z * cv[min(i + 2, n - 1)]
         + w.w * cv[min(i + 3, n - 1)];
}

//@ requires rslmath_splineSegment rslmath_splineWeights
//@ rslmath_splineV
vec3 rslmath_splineV(int basis, float value, vec3 cv[RSL_MAX_ARRAY], int n)
{
    if (n < 1) return vec3(0.0);
    vec2 st = rslmath_splineSegment(basis, value, n);
    int i = int(st.x);
    if (basis == rsl_str_constant) return cv[min(i, n - 1)];
    vec4 w = rslmath_splineWeights(basis, st.y);
    return w.x * cv[min(i, n - 1)] + w.y * cv[min(i + 1, n - 1)] + w.z * cv[min(i + 2, n - 1)]
         + w.w * cv[min(i + 3, n - 1)];
}

//@ requires rslmath_splineF
//@ rsl_spline_f_fffffr
float rsl_spline_f_fffffr(float value, float cv[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineF(rsl_str_catmull_rom, value, cv, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_c_fccccr
vec3 rsl_spline_c_fccccr(float value, vec3 cv[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(rsl_str_catmull_rom, value, cv, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_p_fppppr
vec3 rsl_spline_p_fppppr(float value, vec3 cv[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(rsl_str_catmull_rom, value, cv, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_v_fvvvvr
vec3 rsl_spline_v_fvvvvr(float value, vec3 cv[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(rsl_str_catmull_rom, value, cv, n);
}

//@ requires rslmath_splineF
//@ rsl_spline_f_sfffffr
float rsl_spline_f_sfffffr(int basis, float value, float cv[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineF(basis, value, cv, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_c_sfccccr
vec3 rsl_spline_c_sfccccr(int basis, float value, vec3 cv[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(basis, value, cv, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_p_sfppppr
vec3 rsl_spline_p_sfppppr(int basis, float value, vec3 cv[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(basis, value, cv, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_v_sfvvvvr
vec3 rsl_spline_v_sfvvvvr(int basis, float value, vec3 cv[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(basis, value, cv, n);
}

//@ requires rslmath_splineF
//@ rsl_spline_f_ffa
float rsl_spline_f_ffa(float value, float values[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineF(rsl_str_catmull_rom, value, values, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_c_fca
vec3 rsl_spline_c_fca(float value, vec3 values[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(rsl_str_catmull_rom, value, values, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_p_fpa
vec3 rsl_spline_p_fpa(float value, vec3 values[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(rsl_str_catmull_rom, value, values, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_v_fva
vec3 rsl_spline_v_fva(float value, vec3 values[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(rsl_str_catmull_rom, value, values, n);
}

//@ requires rslmath_splineF
//@ rsl_spline_f_sffa
float rsl_spline_f_sffa(int basis, float value, float values[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineF(basis, value, values, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_c_sfca
vec3 rsl_spline_c_sfca(int basis, float value, vec3 values[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(basis, value, values, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_p_sfpa
vec3 rsl_spline_p_sfpa(int basis, float value, vec3 values[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(basis, value, values, n);
}
//@ requires rslmath_splineV
//@ rsl_spline_v_sfva
vec3 rsl_spline_v_sfva(int basis, float value, vec3 values[RSL_MAX_ARRAY], int n)
{
    return rslmath_splineV(basis, value, values, n);
}
