// RSL's colour functions (RISpec 3.2, 15.3) in GLSL 4.50: comp, setcomp
// (on every triple and on matrices) and ctransform, with the colour-space
// conversions that colour casts (`color "hsv" (h, s, v)`) also use.
//
// Items as in noise.glsl: each starts with its comment block holding
// `//@ NAME` and `//@ requires NAME...`; public functions are named by
// preludeName() (compiler/backend/prelude.cpp), helpers start with `rslcolor_`.
// Colour spaces are string ids (rsl_str_rgb, ... from the ABI prologue).
//
// The spaces, as Aqsis defines them (libs/math/color.cpp, after Foley, van
// Dam et al., 2nd ed., pp. 592-596), hue in [0, 1) rather than degrees:
//   hsv  hue, saturation, value          hsl  hue, saturation, lightness
//   YIQ  NTSC, Aqsis's forward matrix     XYZ  CIE 1931, linear Rec.709/sRGB
//   xyY  chromaticity x, y and luminance Y of that XYZ
// Where Aqsis leaves a value undefined we choose: the hue of a grey is 0;
// hues outside [0, 1) wrap; the xy of black is the white point's.

// ---- comp and setcomp ----------------------------------------------------------

// A component by a float index, truncated toward zero as Aqsis does; an index
// outside 0..2 reads 0 (GLSL leaves an out-of-range index undefined).
//@ rslcolor_comp
float rslcolor_comp(vec3 c, float index)
{
    int i = int(index);
    return i == 0 ? c.x : i == 1 ? c.y : i == 2 ? c.z : 0.0;
}

// An index outside 0..2 writes nothing.
//@ rslcolor_setcomp
void rslcolor_setcomp(inout vec3 c, float index, float value)
{
    int i = int(index);
    if (i == 0) c.x = value;
    else if (i == 1) c.y = value;
    else if (i == 2) c.z = value;
}

//@ requires rslcolor_comp
//@ rsl_comp_f_cf
float rsl_comp_f_cf(vec3 c, float index) { return rslcolor_comp(c, index); }

//@ requires rslcolor_comp
//@ rsl_comp_f_pf
float rsl_comp_f_pf(vec3 c, float index) { return rslcolor_comp(c, index); }

//@ requires rslcolor_comp
//@ rsl_comp_f_vf
float rsl_comp_f_vf(vec3 c, float index) { return rslcolor_comp(c, index); }

//@ requires rslcolor_comp
//@ rsl_comp_f_nf
float rsl_comp_f_nf(vec3 c, float index) { return rslcolor_comp(c, index); }

// RSL's element (row, column) is GLSL's m[column][row]; outside 0..3 reads 0.
//@ rsl_comp_f_mff
float rsl_comp_f_mff(mat4 m, float row, float column)
{
    int r = int(row), c = int(column);
    return r >= 0 && r < 4 && c >= 0 && c < 4 ? m[c][r] : 0.0;
}

//@ requires rslcolor_setcomp
//@ rsl_setcomp_x_ocff
void rsl_setcomp_x_ocff(inout vec3 c, float index, float value) { rslcolor_setcomp(c, index, value); }

//@ requires rslcolor_setcomp
//@ rsl_setcomp_x_opff
void rsl_setcomp_x_opff(inout vec3 c, float index, float value) { rslcolor_setcomp(c, index, value); }

//@ requires rslcolor_setcomp
//@ rsl_setcomp_x_ovff
void rsl_setcomp_x_ovff(inout vec3 c, float index, float value) { rslcolor_setcomp(c, index, value); }

//@ requires rslcolor_setcomp
//@ rsl_setcomp_x_onff
void rsl_setcomp_x_onff(inout vec3 c, float index, float value) { rslcolor_setcomp(c, index, value); }

// Outside 0..3 writes nothing.
//@ rsl_setcomp_x_omfff
void rsl_setcomp_x_omfff(inout mat4 m, float row, float column, float value)
{
    int r = int(row), c = int(column);
    if (r >= 0 && r < 4 && c >= 0 && c < 4) m[c][r] = value;
}

// ---- Colour spaces -------------------------------------------------------------

// The hue shared by hsv and hsl (Foley): which component is largest picks the
// sextant; 0 for a grey (max == min), where hue is undefined.
//@ rslcolor_hue
float rslcolor_hue(vec3 c, float maxc, float minc)
{
    float d = maxc - minc;
    if (d <= 0.0) return 0.0;
    vec3 dist = (vec3(maxc) - c) / d;
    float h = c.r == maxc ? dist.b - dist.g : c.g == maxc ? 2.0 + dist.r - dist.b : 4.0 + dist.g - dist.r;
    h /= 6.0;
    return h < 0.0 ? h + 1.0 : h;
}

//@ requires rslcolor_hue
//@ rslcolor_rgbToHsv
vec3 rslcolor_rgbToHsv(vec3 c)
{
    float maxc = max(c.r, max(c.g, c.b));
    float minc = min(c.r, min(c.g, c.b));
    float s = maxc != 0.0 ? (maxc - minc) / maxc : 0.0;
    return vec3(rslcolor_hue(c, maxc, minc), s, maxc);
}

// A hue in sextants, wrapped to [0, 6]: fract rounds a tiny negative hue up
// to 1.0, and 6 is the end of the last sextant (the same colour as 0), which
// the conversions below handle.
//@ rslcolor_sextant
float rslcolor_sextant(float h) { return fract(h) * 6.0; }

//@ requires rslcolor_sextant
//@ rslcolor_hsvToRgb
vec3 rslcolor_hsvToRgb(vec3 c)
{
    float h = rslcolor_sextant(c.x), s = c.y, v = c.z;
    float i = min(floor(h), 5.0);
    float f = h - i;
    float p = v * (1.0 - s);
    float q = v * (1.0 - s * f);
    float t = v * (1.0 - s * (1.0 - f));
    if (i == 0.0) return vec3(v, t, p);
    if (i == 1.0) return vec3(q, v, p);
    if (i == 2.0) return vec3(p, v, t);
    if (i == 3.0) return vec3(p, q, v);
    if (i == 4.0) return vec3(t, p, v);
    return vec3(v, p, q);
}

// Foley's RGB_TO_HLS with the components in RSL's order (h, s, l). A grey
// keeps its lightness (Aqsis sets it to 0 there). The saturation's divisor
// is 0 only for colours outside [0, 1]; there s = 0.
//@ requires rslcolor_hue
//@ rslcolor_rgbToHsl
vec3 rslcolor_rgbToHsl(vec3 c)
{
    float maxc = max(c.r, max(c.g, c.b));
    float minc = min(c.r, min(c.g, c.b));
    float d = maxc - minc;
    float l = 0.5 * (maxc + minc);
    float den = l <= 0.5 ? maxc + minc : 2.0 - maxc - minc;
    float s = d > 0.0 && den != 0.0 ? d / den : 0.0;
    return vec3(rslcolor_hue(c, maxc, minc), s, l);
}

// Foley's HLS value: the ramp of one component around the hue circle
// (h in sextants, wrapped).
//@ rslcolor_hslValue
float rslcolor_hslValue(float m1, float m2, float h)
{
    h = h >= 6.0 ? h - 6.0 : h;
    if (h < 1.0) return m1 + (m2 - m1) * h;
    if (h < 3.0) return m2;
    if (h < 4.0) return m1 + (m2 - m1) * (4.0 - h);
    return m1;
}

//@ requires rslcolor_sextant rslcolor_hslValue
//@ rslcolor_hslToRgb
vec3 rslcolor_hslToRgb(vec3 c)
{
    float h = rslcolor_sextant(c.x), s = c.y, l = c.z;
    float m2 = l <= 0.5 ? l * (1.0 + s) : l + s - l * s;
    float m1 = 2.0 * l - m2;
    return vec3(rslcolor_hslValue(m1, m2, h + 2.0), rslcolor_hslValue(m1, m2, h),
                rslcolor_hslValue(m1, m2, h >= 2.0 ? h - 2.0 : h + 4.0));
}

// CIE XYZ of linear rgb with the Rec.709 (sRGB) primaries and D65 white
// (x, y) = (0.3127, 0.3290), the matrix derived from those chromaticities
// (Aqsis leaves XYZ unimplemented). No transfer curve: RSL colours are linear.
// Written as dot products rather than a const matrix (see noise.glsl on
// glslang and const arrays).
//@ rslcolor_rgbToXyz
vec3 rslcolor_rgbToXyz(vec3 c)
{
    return vec3(dot(vec3(0.41239080, 0.35758434, 0.18048079), c),
                dot(vec3(0.21263901, 0.71516868, 0.07219232), c),
                dot(vec3(0.01933082, 0.11919478, 0.95053215), c));
}

// The exact inverse of rslcolor_rgbToXyz's matrix.
//@ rslcolor_xyzToRgb
vec3 rslcolor_xyzToRgb(vec3 c)
{
    return vec3(dot(vec3(3.24096994, -1.53738318, -0.49861076), c),
                dot(vec3(-0.96924364, 1.87596750, 0.04155506), c),
                dot(vec3(0.05563008, -0.20397696, 1.05697151), c));
}

// x = X / (X + Y + Z), y = Y / (X + Y + Z); black has no chromaticity and
// gets the white point's.
//@ requires rslcolor_rgbToXyz
//@ rslcolor_rgbToXyy
vec3 rslcolor_rgbToXyy(vec3 c)
{
    vec3 xyz = rslcolor_rgbToXyz(c);
    float sum = xyz.x + xyz.y + xyz.z;
    return sum != 0.0 ? vec3(xyz.x / sum, xyz.y / sum, xyz.y) : vec3(0.3127, 0.3290, xyz.y);
}

// y = 0 has no finite XYZ unless Y = 0: black.
//@ requires rslcolor_xyzToRgb
//@ rslcolor_xyyToRgb
vec3 rslcolor_xyyToRgb(vec3 c)
{
    if (c.y == 0.0) return vec3(0.0);
    float k = c.z / c.y;
    return rslcolor_xyzToRgb(vec3(c.x * k, c.z, (1.0 - c.x - c.y) * k));
}

// Aqsis's (NTSC) YIQ matrix. Its rows for I and Q sum to 0, so greys have
// I = Q = 0.
//@ rslcolor_rgbToYiq
vec3 rslcolor_rgbToYiq(vec3 c)
{
    return vec3(dot(vec3(0.299, 0.587, 0.114), c), dot(vec3(0.596, -0.274, -0.322), c),
                dot(vec3(0.212, -0.523, 0.311), c));
}

// The exact inverse of that matrix, rather than Aqsis's 3-digit one (1,
// 0.956, 0.621 / 1, -0.272, -0.647 / 1, -1.105, 1.702), which is off by up to
// 2e-3 and would make rgb -> YIQ -> rgb drift.
//@ rslcolor_yiqToRgb
vec3 rslcolor_yiqToRgb(vec3 c)
{
    return vec3(dot(vec3(1.0, 0.95488920, 0.62210394), c), dot(vec3(1.0, -0.27135478, -0.64751203), c),
                dot(vec3(1.0, -1.10725101, 1.70246037), c));
}

// A colour in `space` to rgb; an unknown space id (not a colour space)
// leaves the colour unchanged, as "rgb" does.
//@ requires rslcolor_hsvToRgb rslcolor_hslToRgb rslcolor_xyzToRgb rslcolor_xyyToRgb rslcolor_yiqToRgb
//@ rslcolor_toRgb
vec3 rslcolor_toRgb(int space, vec3 c)
{
    switch (space) {
        case rsl_str_hsv: return rslcolor_hsvToRgb(c);
        case rsl_str_hsl: return rslcolor_hslToRgb(c);
        case rsl_str_XYZ: return rslcolor_xyzToRgb(c);
        case rsl_str_xyY: return rslcolor_xyyToRgb(c);
        case rsl_str_YIQ: return rslcolor_yiqToRgb(c);
        default: return c;
    }
}

// rgb to `space`; an unknown space id leaves the colour unchanged.
//@ requires rslcolor_rgbToHsv rslcolor_rgbToHsl rslcolor_rgbToXyz rslcolor_rgbToXyy rslcolor_rgbToYiq
//@ rslcolor_fromRgb
vec3 rslcolor_fromRgb(int space, vec3 c)
{
    switch (space) {
        case rsl_str_hsv: return rslcolor_rgbToHsv(c);
        case rsl_str_hsl: return rslcolor_rgbToHsl(c);
        case rsl_str_XYZ: return rslcolor_rgbToXyz(c);
        case rsl_str_xyY: return rslcolor_rgbToXyy(c);
        case rsl_str_YIQ: return rslcolor_rgbToYiq(c);
        default: return c;
    }
}

// ctransform(tospace, c): c is rgb.
//@ requires rslcolor_fromRgb
//@ rsl_ctransform_c_sc
vec3 rsl_ctransform_c_sc(int tospace, vec3 c) { return rslcolor_fromRgb(tospace, c); }

// fromspace -> rgb -> tospace; equal spaces return c untouched (no rounding).
//@ requires rslcolor_toRgb rslcolor_fromRgb
//@ rsl_ctransform_c_ssc
vec3 rsl_ctransform_c_ssc(int fromspace, int tospace, vec3 c)
{
    return fromspace == tospace ? c : rslcolor_fromRgb(tospace, rslcolor_toRgb(fromspace, c));
}
