// RSL's noise family in GLSL 4.50: noise, pnoise, cellnoise and random.
//
// noise and pnoise are Perlin's Improved Noise exactly as ../shared/docs/noise.md
// defines it (the reference renderer's definition); docs/noise.md describes our
// choices: the cellnoise hash, the pnoise rule for negative coordinates, and
// where float32 differs from the double-precision reference of the tests.
//
// The file is a list of items. Each starts with its comment block, which holds
// `//@ NAME` (the item's name) and, when it uses other items, `//@ requires
// NAME...`; the emitter copies only the items a shader calls, with what they
// require, in file order (so an item only requires items above it). Public
// functions are named by preludeName() in compiler/backend/prelude.cpp; helpers start
// with `rslnoise_`. RSL's color, point and vector are vec3.

// Perlin's reference permutation of 0..255. Indexing it with `& 255` is the
// definition's 512-entry table (the same 256 values twice). A global that is
// never written rather than `const`: glslang copies a dynamically indexed
// const array into a local one at every access, which made a 3-D noise take
// lavapipe 45 s to compile; a global is initialized once per invocation.
//@ rslnoise_perm
int rslnoise_perm[256] = int[256](
    151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225,
    140, 36, 103, 30, 69, 142, 8, 99, 37, 240, 21, 10, 23, 190, 6, 148,
    247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219, 203, 117, 35, 11, 32,
    57, 177, 33, 88, 237, 149, 56, 87, 174, 20, 125, 136, 171, 168, 68, 175,
    74, 165, 71, 134, 139, 48, 27, 166, 77, 146, 158, 231, 83, 111, 229, 122,
    60, 211, 133, 230, 220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54,
    65, 25, 63, 161, 1, 216, 80, 73, 209, 76, 132, 187, 208, 89, 18, 169,
    200, 196, 135, 130, 116, 188, 159, 86, 164, 100, 109, 198, 173, 186, 3, 64,
    52, 217, 226, 250, 124, 123, 5, 202, 38, 147, 118, 126, 255, 82, 85, 212,
    207, 206, 59, 227, 47, 16, 58, 17, 182, 189, 28, 42, 223, 183, 170, 213,
    119, 248, 152, 2, 44, 154, 163, 70, 221, 153, 101, 155, 167, 43, 172, 9,
    129, 22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232, 178, 185, 112, 104,
    218, 246, 97, 228, 251, 34, 242, 193, 238, 210, 144, 12, 191, 179, 162, 241,
    81, 51, 145, 235, 249, 14, 239, 107, 49, 192, 214, 31, 181, 199, 106, 157,
    184, 84, 204, 176, 115, 121, 50, 45, 127, 4, 150, 254, 138, 236, 205, 93,
    222, 114, 67, 29, 24, 72, 243, 141, 128, 195, 78, 66, 215, 61, 156, 180);

//@ requires rslnoise_perm
//@ rslnoise_hash
int rslnoise_hash(int i) { return rslnoise_perm[i & 255]; }

// Quintic fade: the blend has continuous second derivatives across cells.
//@ rslnoise_fade
float rslnoise_fade(float t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// Written out rather than mix() so that the rounding is the definition's.
//@ rslnoise_lerp
float rslnoise_lerp(float t, float a, float b) { return a + t * (b - a); }

//@ rslnoise_grad1
float rslnoise_grad1(int hash, float x)
{
    int h = hash & 15;
    float g = float(1 + (h & 7));
    return (h & 8) != 0 ? -g * x : g * x;
}

//@ rslnoise_grad2
float rslnoise_grad2(int hash, float x, float y)
{
    int h = hash & 7;
    float u = h < 4 ? x : y;
    float v = h < 4 ? y : x;
    return ((h & 1) != 0 ? -u : u) + ((h & 2) != 0 ? -2.0 * v : 2.0 * v);
}

//@ rslnoise_grad3
float rslnoise_grad3(int hash, float x, float y, float z)
{
    int h = hash & 15;
    float u = h < 8 ? x : y;
    float v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
    return ((h & 1) != 0 ? -u : u) + ((h & 2) != 0 ? -v : v);
}

//@ rslnoise_grad4
float rslnoise_grad4(int hash, float x, float y, float z, float t)
{
    int h = hash & 31;
    float u = h < 24 ? x : y;
    float v = h < 16 ? y : z;
    float w = h < 8 ? z : t;
    return ((h & 1) != 0 ? -u : u) + ((h & 2) != 0 ? -v : v) + ((h & 4) != 0 ? -w : w);
}

// Signed noise n on one cell: i0 and i1 are the near and far lattice indices
// (already wrapped to 0..255, by 256 or by a period), f the fraction in [0, 1].
//@ requires rslnoise_hash rslnoise_fade rslnoise_lerp rslnoise_grad1
//@ rslnoise_signed1
float rslnoise_signed1(int i0, int i1, float f)
{
    float n0 = rslnoise_grad1(rslnoise_hash(i0), f);
    float n1 = rslnoise_grad1(rslnoise_hash(i1), f - 1.0);
    return 0.188 * rslnoise_lerp(rslnoise_fade(f), n0, n1);
}

//@ requires rslnoise_hash rslnoise_fade rslnoise_lerp rslnoise_grad2
//@ rslnoise_signed2
float rslnoise_signed2(ivec2 i0, ivec2 i1, vec2 f)
{
    vec2 g = f - 1.0;
    int h0 = rslnoise_hash(i0.y);
    int h1 = rslnoise_hash(i1.y);
    float n00 = rslnoise_grad2(rslnoise_hash(i0.x + h0), f.x, f.y);
    float n01 = rslnoise_grad2(rslnoise_hash(i0.x + h1), f.x, g.y);
    float n10 = rslnoise_grad2(rslnoise_hash(i1.x + h0), g.x, f.y);
    float n11 = rslnoise_grad2(rslnoise_hash(i1.x + h1), g.x, g.y);
    float sy = rslnoise_fade(f.y);
    return 0.507 * rslnoise_lerp(rslnoise_fade(f.x), rslnoise_lerp(sy, n00, n01),
                                 rslnoise_lerp(sy, n10, n11));
}

// One corner of a 3-D cell; `far` picks i1 (offset f - 1) per axis.
//@ requires rslnoise_hash rslnoise_grad3
//@ rslnoise_corner3
float rslnoise_corner3(ivec3 i0, ivec3 i1, vec3 f, bvec3 far)
{
    ivec3 i = mix(i0, i1, far);
    vec3 d = f - vec3(far);
    int h = rslnoise_hash(i.x + rslnoise_hash(i.y + rslnoise_hash(i.z)));
    return rslnoise_grad3(h, d.x, d.y, d.z);
}

//@ requires rslnoise_fade rslnoise_lerp rslnoise_corner3
//@ rslnoise_signed3
float rslnoise_signed3(ivec3 i0, ivec3 i1, vec3 f)
{
    const bool lo = false, hi = true;  // near or far corner per axis
    float sz = rslnoise_fade(f.z);
    float sy = rslnoise_fade(f.y);
    float n00 = rslnoise_lerp(sz, rslnoise_corner3(i0, i1, f, bvec3(lo, lo, lo)),
                              rslnoise_corner3(i0, i1, f, bvec3(lo, lo, hi)));
    float n01 = rslnoise_lerp(sz, rslnoise_corner3(i0, i1, f, bvec3(lo, hi, lo)),
                              rslnoise_corner3(i0, i1, f, bvec3(lo, hi, hi)));
    float n10 = rslnoise_lerp(sz, rslnoise_corner3(i0, i1, f, bvec3(hi, lo, lo)),
                              rslnoise_corner3(i0, i1, f, bvec3(hi, lo, hi)));
    float n11 = rslnoise_lerp(sz, rslnoise_corner3(i0, i1, f, bvec3(hi, hi, lo)),
                              rslnoise_corner3(i0, i1, f, bvec3(hi, hi, hi)));
    return 0.936 * rslnoise_lerp(rslnoise_fade(f.x), rslnoise_lerp(sy, n00, n01),
                                 rslnoise_lerp(sy, n10, n11));
}

// One (x, y, z) corner of a 4-D cell, already blended along t (the innermost
// coordinate both in the hash and in the blend).
//@ requires rslnoise_hash rslnoise_fade rslnoise_lerp rslnoise_grad4
//@ rslnoise_edge4
float rslnoise_edge4(ivec4 i0, ivec4 i1, vec4 f, bvec3 far)
{
    ivec3 i = mix(i0.xyz, i1.xyz, far);
    vec3 d = f.xyz - vec3(far);
    int h0 = rslnoise_hash(i.x + rslnoise_hash(i.y + rslnoise_hash(i.z + rslnoise_hash(i0.w))));
    int h1 = rslnoise_hash(i.x + rslnoise_hash(i.y + rslnoise_hash(i.z + rslnoise_hash(i1.w))));
    return rslnoise_lerp(rslnoise_fade(f.w), rslnoise_grad4(h0, d.x, d.y, d.z, f.w),
                         rslnoise_grad4(h1, d.x, d.y, d.z, f.w - 1.0));
}

//@ requires rslnoise_fade rslnoise_lerp rslnoise_edge4
//@ rslnoise_signed4
float rslnoise_signed4(ivec4 i0, ivec4 i1, vec4 f)
{
    const bool lo = false, hi = true;  // near or far corner per axis
    float sz = rslnoise_fade(f.z);
    float sy = rslnoise_fade(f.y);
    float n00 = rslnoise_lerp(sz, rslnoise_edge4(i0, i1, f, bvec3(lo, lo, lo)),
                              rslnoise_edge4(i0, i1, f, bvec3(lo, lo, hi)));
    float n01 = rslnoise_lerp(sz, rslnoise_edge4(i0, i1, f, bvec3(lo, hi, lo)),
                              rslnoise_edge4(i0, i1, f, bvec3(lo, hi, hi)));
    float n10 = rslnoise_lerp(sz, rslnoise_edge4(i0, i1, f, bvec3(hi, lo, lo)),
                              rslnoise_edge4(i0, i1, f, bvec3(hi, lo, hi)));
    float n11 = rslnoise_lerp(sz, rslnoise_edge4(i0, i1, f, bvec3(hi, hi, lo)),
                              rslnoise_edge4(i0, i1, f, bvec3(hi, hi, hi)));
    return 0.87 * rslnoise_lerp(rslnoise_fade(f.x), rslnoise_lerp(sy, n00, n01),
                                rslnoise_lerp(sy, n10, n11));
}

// The offsets of triple-valued noise, (x, y, z, t): k = 0 none, 1 O1, 2 O2.
// Kept as whole part and fraction, so that x + O is never rounded in float
// (at x = 1e5 a float sum would keep only 7 bits of its fraction).
//@ rslnoise_offset_whole
ivec4 rslnoise_offset_whole(int k)
{
    return k == 0 ? ivec4(0) : (k == 1 ? ivec4(19, 7, 3, 2) : ivec4(5, 17, 11, 13));
}

//@ rslnoise_offset_frac
vec4 rslnoise_offset_frac(int k)
{
    return k == 0 ? vec4(0.0) : (k == 1 ? vec4(0.34, 0.66, 0.23, 0.77) : vec4(0.47, 0.85, 0.04, 0.19));
}

// Splits x + fraction(O_k) into its cell (whole, an integer-valued float) and
// the fraction f in [0, 1). Every step is exact in float: x - floor(x) is
// exact, and a carry can only happen where |x| < 2^23, where whole + 1 is.
//@ requires rslnoise_offset_frac
//@ rslnoise_split
void rslnoise_split(vec4 x, int k, out vec4 whole, out vec4 f)
{
    whole = floor(x);
    vec4 frac = (x - whole) + rslnoise_offset_frac(k);
    vec4 carry = step(vec4(1.0), frac);
    f = frac - carry;
    whole += carry;
}

// noise's lattice indices of x + O_k. whole mod 256 is computed in float,
// where it is exact for every float (both terms are representable integers),
// so even huge coordinates get the right indices.
//@ requires rslnoise_offset_whole rslnoise_split
//@ rslnoise_lattice
void rslnoise_lattice(vec4 x, int k, out ivec4 i0, out ivec4 i1, out vec4 f)
{
    vec4 whole;
    rslnoise_split(x, k, whole, f);
    ivec4 w = ivec4(whole - 256.0 * floor(whole * (1.0 / 256.0)));
    i0 = (w + rslnoise_offset_whole(k)) & 255;
    i1 = (i0 + 1) & 255;
}

// i mod p in [0, p) for either sign of i: the mathematical modulo, so that
// pnoise repeats across zero (GLSL's % is undefined for negative operands).
// For i < 0 it uses ~i = -1 - i >= 0: i mod p = p - 1 - (~i % p).
//@ rslnoise_mod
ivec4 rslnoise_mod(ivec4 i, ivec4 p)
{
    bvec4 negative = lessThan(i, ivec4(0));
    ivec4 r = mix(i, ~i, negative) % p;
    return mix(r, p - 1 - r, negative);
}

// pnoise's lattice indices of x + O_k with the periods of noise.md:
// p = max(floor(period + 0.5), 1), i0 = (i mod p) & 255, i1 = ((i + 1) mod p) & 255.
// Cells are clamped to int's range: periodic noise is exact for |x| < 2^31.
//@ requires rslnoise_offset_whole rslnoise_split rslnoise_mod
//@ rslnoise_plattice
void rslnoise_plattice(vec4 x, vec4 period, int k, out ivec4 i0, out ivec4 i1, out vec4 f)
{
    vec4 whole;
    rslnoise_split(x, k, whole, f);
    ivec4 p = ivec4(clamp(floor(period + 0.5), 1.0, 2147483520.0));
    ivec4 i = ivec4(clamp(whole, -2147483648.0, 2147483520.0)) + rslnoise_offset_whole(k);
    ivec4 r = rslnoise_mod(i, p);
    i0 = r & 255;
    i1 = mix(r + 1, ivec4(0), equal(r + 1, p)) & 255;
}

// Float noise 0.5 * (1 + n) of x + O_k, one function per dimension.
//@ requires rslnoise_lattice rslnoise_signed1
//@ rslnoise_noise1
float rslnoise_noise1(float x, int k)
{
    ivec4 i0, i1;
    vec4 f;
    rslnoise_lattice(vec4(x, 0.0, 0.0, 0.0), k, i0, i1, f);
    return 0.5 * (1.0 + rslnoise_signed1(i0.x, i1.x, f.x));
}

//@ requires rslnoise_lattice rslnoise_signed2
//@ rslnoise_noise2
float rslnoise_noise2(vec2 x, int k)
{
    ivec4 i0, i1;
    vec4 f;
    rslnoise_lattice(vec4(x, 0.0, 0.0), k, i0, i1, f);
    return 0.5 * (1.0 + rslnoise_signed2(i0.xy, i1.xy, f.xy));
}

//@ requires rslnoise_lattice rslnoise_signed3
//@ rslnoise_noise3
float rslnoise_noise3(vec3 x, int k)
{
    ivec4 i0, i1;
    vec4 f;
    rslnoise_lattice(vec4(x, 0.0), k, i0, i1, f);
    return 0.5 * (1.0 + rslnoise_signed3(i0.xyz, i1.xyz, f.xyz));
}

//@ requires rslnoise_lattice rslnoise_signed4
//@ rslnoise_noise4
float rslnoise_noise4(vec4 x, int k)
{
    ivec4 i0, i1;
    vec4 f;
    rslnoise_lattice(x, k, i0, i1, f);
    return 0.5 * (1.0 + rslnoise_signed4(i0, i1, f));
}

// Periodic float noise of x + O_k.
//@ requires rslnoise_plattice rslnoise_signed1
//@ rslnoise_pnoise1
float rslnoise_pnoise1(float x, float period, int k)
{
    ivec4 i0, i1;
    vec4 f;
    rslnoise_plattice(vec4(x, 0.0, 0.0, 0.0), vec4(period, 1.0, 1.0, 1.0), k, i0, i1, f);
    return 0.5 * (1.0 + rslnoise_signed1(i0.x, i1.x, f.x));
}

//@ requires rslnoise_plattice rslnoise_signed2
//@ rslnoise_pnoise2
float rslnoise_pnoise2(vec2 x, vec2 period, int k)
{
    ivec4 i0, i1;
    vec4 f;
    rslnoise_plattice(vec4(x, 0.0, 0.0), vec4(period, 1.0, 1.0), k, i0, i1, f);
    return 0.5 * (1.0 + rslnoise_signed2(i0.xy, i1.xy, f.xy));
}

//@ requires rslnoise_plattice rslnoise_signed3
//@ rslnoise_pnoise3
float rslnoise_pnoise3(vec3 x, vec3 period, int k)
{
    ivec4 i0, i1;
    vec4 f;
    rslnoise_plattice(vec4(x, 0.0), vec4(period, 1.0), k, i0, i1, f);
    return 0.5 * (1.0 + rslnoise_signed3(i0.xyz, i1.xyz, f.xyz));
}

//@ requires rslnoise_plattice rslnoise_signed4
//@ rslnoise_pnoise4
float rslnoise_pnoise4(vec4 x, vec4 period, int k)
{
    ivec4 i0, i1;
    vec4 f;
    rslnoise_plattice(x, period, k, i0, i1, f);
    return 0.5 * (1.0 + rslnoise_signed4(i0, i1, f));
}

// Triple-valued noise: noise(x), noise(x + O1), noise(x + O2).
//@ requires rslnoise_noise1
//@ rslnoise_triple1
vec3 rslnoise_triple1(float x)
{
    return vec3(rslnoise_noise1(x, 0), rslnoise_noise1(x, 1), rslnoise_noise1(x, 2));
}

//@ requires rslnoise_noise2
//@ rslnoise_triple2
vec3 rslnoise_triple2(vec2 x)
{
    return vec3(rslnoise_noise2(x, 0), rslnoise_noise2(x, 1), rslnoise_noise2(x, 2));
}

//@ requires rslnoise_noise3
//@ rslnoise_triple3
vec3 rslnoise_triple3(vec3 x)
{
    return vec3(rslnoise_noise3(x, 0), rslnoise_noise3(x, 1), rslnoise_noise3(x, 2));
}

//@ requires rslnoise_noise4
//@ rslnoise_triple4
vec3 rslnoise_triple4(vec4 x)
{
    return vec3(rslnoise_noise4(x, 0), rslnoise_noise4(x, 1), rslnoise_noise4(x, 2));
}

//@ requires rslnoise_pnoise1
//@ rslnoise_ptriple1
vec3 rslnoise_ptriple1(float x, float period)
{
    return vec3(rslnoise_pnoise1(x, period, 0), rslnoise_pnoise1(x, period, 1),
                rslnoise_pnoise1(x, period, 2));
}

//@ requires rslnoise_pnoise2
//@ rslnoise_ptriple2
vec3 rslnoise_ptriple2(vec2 x, vec2 period)
{
    return vec3(rslnoise_pnoise2(x, period, 0), rslnoise_pnoise2(x, period, 1),
                rslnoise_pnoise2(x, period, 2));
}

//@ requires rslnoise_pnoise3
//@ rslnoise_ptriple3
vec3 rslnoise_ptriple3(vec3 x, vec3 period)
{
    return vec3(rslnoise_pnoise3(x, period, 0), rslnoise_pnoise3(x, period, 1),
                rslnoise_pnoise3(x, period, 2));
}

//@ requires rslnoise_pnoise4
//@ rslnoise_ptriple4
vec3 rslnoise_ptriple4(vec4 x, vec4 period)
{
    return vec3(rslnoise_pnoise4(x, period, 0), rslnoise_pnoise4(x, period, 1),
                rslnoise_pnoise4(x, period, 2));
}

// MurmurHash3's 32-bit finalizer: a bijection of uint in which every output
// bit depends on every input bit, so neighbouring cells look unrelated.
//@ rslnoise_mix32
uint rslnoise_mix32(uint h)
{
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return h;
}

// The top 24 bits as a float in [0, 1): exact in float, never 1.0.
//@ rslnoise_unit
float rslnoise_unit(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

// cellnoise: a chain of mix32 over the integer cell's first d coordinates
// (x, y, z, t), seeded by the dimension d and the result component k, so the
// three components of a triple and the 1- to 4-D forms are independent.
// Cells are clamped to int's range (past 2^31 every float is a whole number).
//@ requires rslnoise_mix32 rslnoise_unit
//@ rslnoise_cellnoise
float rslnoise_cellnoise(vec4 x, int d, int k)
{
    ivec4 cell = ivec4(clamp(floor(x), -2147483648.0, 2147483520.0));
    uint h = rslnoise_mix32(uint(4 * k + d) * 0x9e3779b9u);
    for (int j = 0; j < d; ++j) h = rslnoise_mix32(h ^ uint(cell[j]));
    return rslnoise_unit(h);
}

//@ requires rslnoise_cellnoise
//@ rslnoise_celltriple
vec3 rslnoise_celltriple(vec4 x, int d)
{
    return vec3(rslnoise_cellnoise(x, d, 0), rslnoise_cellnoise(x, d, 1), rslnoise_cellnoise(x, d, 2));
}

// random()'s generator state, private to each invocation. The shader's entry
// point calls rslnoise_random_seed once, with a key that differs per sample
// (pixel, sample index, frame); until then every invocation draws the same.
//@ rslnoise_random_state
uint rslnoise_random_state = 0u;

//@ requires rslnoise_random_state rslnoise_mix32
//@ rslnoise_random_seed
void rslnoise_random_seed(uvec4 key)
{
    uint h = rslnoise_mix32(key.w);
    h = rslnoise_mix32(key.z ^ h);
    h = rslnoise_mix32(key.y ^ h);
    rslnoise_random_state = rslnoise_mix32(key.x ^ h);
}

// A full-period 32-bit LCG step (the multiplier is 1 mod 4, the increment odd),
// whitened by mix32: uniform in [0, 1).
//@ requires rslnoise_random_state rslnoise_mix32 rslnoise_unit
//@ rslnoise_random_next
float rslnoise_random_next()
{
    rslnoise_random_state = rslnoise_random_state * 747796405u + 2891336453u;
    return rslnoise_unit(rslnoise_mix32(rslnoise_random_state));
}

// ---- The built-ins, one function per overload of compiler/frontend/builtins.cpp ----

//@ requires rslnoise_random_next
//@ rsl_random_f
float rsl_random_f() { return rslnoise_random_next(); }

// Three statements: the order of the draws is fixed (r, g, b).
//@ requires rslnoise_random_next
//@ rsl_random_c
vec3 rsl_random_c()
{
    float r = rslnoise_random_next();
    float g = rslnoise_random_next();
    float b = rslnoise_random_next();
    return vec3(r, g, b);
}

//@ requires rsl_random_c
//@ rsl_random_p
vec3 rsl_random_p() { return rsl_random_c(); }

//@ requires rslnoise_noise1
//@ rsl_noise_f_f
float rsl_noise_f_f(float v) { return rslnoise_noise1(v, 0); }

//@ requires rslnoise_triple1
//@ rsl_noise_c_f
vec3 rsl_noise_c_f(float v) { return rslnoise_triple1(v); }

//@ requires rslnoise_triple1
//@ rsl_noise_p_f
vec3 rsl_noise_p_f(float v) { return rslnoise_triple1(v); }

//@ requires rslnoise_triple1
//@ rsl_noise_v_f
vec3 rsl_noise_v_f(float v) { return rslnoise_triple1(v); }

//@ requires rslnoise_noise2
//@ rsl_noise_f_ff
float rsl_noise_f_ff(float u, float v) { return rslnoise_noise2(vec2(u, v), 0); }

//@ requires rslnoise_triple2
//@ rsl_noise_c_ff
vec3 rsl_noise_c_ff(float u, float v) { return rslnoise_triple2(vec2(u, v)); }

//@ requires rslnoise_triple2
//@ rsl_noise_p_ff
vec3 rsl_noise_p_ff(float u, float v) { return rslnoise_triple2(vec2(u, v)); }

//@ requires rslnoise_triple2
//@ rsl_noise_v_ff
vec3 rsl_noise_v_ff(float u, float v) { return rslnoise_triple2(vec2(u, v)); }

//@ requires rslnoise_noise3
//@ rsl_noise_f_p
float rsl_noise_f_p(vec3 pt) { return rslnoise_noise3(pt, 0); }

//@ requires rslnoise_triple3
//@ rsl_noise_c_p
vec3 rsl_noise_c_p(vec3 pt) { return rslnoise_triple3(pt); }

//@ requires rslnoise_triple3
//@ rsl_noise_p_p
vec3 rsl_noise_p_p(vec3 pt) { return rslnoise_triple3(pt); }

//@ requires rslnoise_triple3
//@ rsl_noise_v_p
vec3 rsl_noise_v_p(vec3 pt) { return rslnoise_triple3(pt); }

//@ requires rslnoise_noise4
//@ rsl_noise_f_pf
float rsl_noise_f_pf(vec3 pt, float t) { return rslnoise_noise4(vec4(pt, t), 0); }

//@ requires rslnoise_triple4
//@ rsl_noise_c_pf
vec3 rsl_noise_c_pf(vec3 pt, float t) { return rslnoise_triple4(vec4(pt, t)); }

//@ requires rslnoise_triple4
//@ rsl_noise_p_pf
vec3 rsl_noise_p_pf(vec3 pt, float t) { return rslnoise_triple4(vec4(pt, t)); }

//@ requires rslnoise_triple4
//@ rsl_noise_v_pf
vec3 rsl_noise_v_pf(vec3 pt, float t) { return rslnoise_triple4(vec4(pt, t)); }

//@ requires rslnoise_pnoise1
//@ rsl_pnoise_f_ff
float rsl_pnoise_f_ff(float v, float period) { return rslnoise_pnoise1(v, period, 0); }

//@ requires rslnoise_ptriple1
//@ rsl_pnoise_c_ff
vec3 rsl_pnoise_c_ff(float v, float period) { return rslnoise_ptriple1(v, period); }

//@ requires rslnoise_ptriple1
//@ rsl_pnoise_p_ff
vec3 rsl_pnoise_p_ff(float v, float period) { return rslnoise_ptriple1(v, period); }

//@ requires rslnoise_ptriple1
//@ rsl_pnoise_v_ff
vec3 rsl_pnoise_v_ff(float v, float period) { return rslnoise_ptriple1(v, period); }

//@ requires rslnoise_pnoise2
//@ rsl_pnoise_f_ffff
float rsl_pnoise_f_ffff(float u, float v, float uperiod, float vperiod)
{
    return rslnoise_pnoise2(vec2(u, v), vec2(uperiod, vperiod), 0);
}

//@ requires rslnoise_ptriple2
//@ rsl_pnoise_c_ffff
vec3 rsl_pnoise_c_ffff(float u, float v, float uperiod, float vperiod)
{
    return rslnoise_ptriple2(vec2(u, v), vec2(uperiod, vperiod));
}

//@ requires rslnoise_ptriple2
//@ rsl_pnoise_p_ffff
vec3 rsl_pnoise_p_ffff(float u, float v, float uperiod, float vperiod)
{
    return rslnoise_ptriple2(vec2(u, v), vec2(uperiod, vperiod));
}

//@ requires rslnoise_ptriple2
//@ rsl_pnoise_v_ffff
vec3 rsl_pnoise_v_ffff(float u, float v, float uperiod, float vperiod)
{
    return rslnoise_ptriple2(vec2(u, v), vec2(uperiod, vperiod));
}

//@ requires rslnoise_pnoise3
//@ rsl_pnoise_f_pp
float rsl_pnoise_f_pp(vec3 pt, vec3 pperiod) { return rslnoise_pnoise3(pt, pperiod, 0); }

//@ requires rslnoise_ptriple3
//@ rsl_pnoise_c_pp
vec3 rsl_pnoise_c_pp(vec3 pt, vec3 pperiod) { return rslnoise_ptriple3(pt, pperiod); }

//@ requires rslnoise_ptriple3
//@ rsl_pnoise_p_pp
vec3 rsl_pnoise_p_pp(vec3 pt, vec3 pperiod) { return rslnoise_ptriple3(pt, pperiod); }

//@ requires rslnoise_ptriple3
//@ rsl_pnoise_v_pp
vec3 rsl_pnoise_v_pp(vec3 pt, vec3 pperiod) { return rslnoise_ptriple3(pt, pperiod); }

//@ requires rslnoise_pnoise4
//@ rsl_pnoise_f_pfpf
float rsl_pnoise_f_pfpf(vec3 pt, float t, vec3 pperiod, float tperiod)
{
    return rslnoise_pnoise4(vec4(pt, t), vec4(pperiod, tperiod), 0);
}

//@ requires rslnoise_ptriple4
//@ rsl_pnoise_c_pfpf
vec3 rsl_pnoise_c_pfpf(vec3 pt, float t, vec3 pperiod, float tperiod)
{
    return rslnoise_ptriple4(vec4(pt, t), vec4(pperiod, tperiod));
}

//@ requires rslnoise_ptriple4
//@ rsl_pnoise_p_pfpf
vec3 rsl_pnoise_p_pfpf(vec3 pt, float t, vec3 pperiod, float tperiod)
{
    return rslnoise_ptriple4(vec4(pt, t), vec4(pperiod, tperiod));
}

//@ requires rslnoise_ptriple4
//@ rsl_pnoise_v_pfpf
vec3 rsl_pnoise_v_pfpf(vec3 pt, float t, vec3 pperiod, float tperiod)
{
    return rslnoise_ptriple4(vec4(pt, t), vec4(pperiod, tperiod));
}

//@ requires rslnoise_cellnoise
//@ rsl_cellnoise_f_f
float rsl_cellnoise_f_f(float v) { return rslnoise_cellnoise(vec4(v, 0.0, 0.0, 0.0), 1, 0); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_c_f
vec3 rsl_cellnoise_c_f(float v) { return rslnoise_celltriple(vec4(v, 0.0, 0.0, 0.0), 1); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_p_f
vec3 rsl_cellnoise_p_f(float v) { return rslnoise_celltriple(vec4(v, 0.0, 0.0, 0.0), 1); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_v_f
vec3 rsl_cellnoise_v_f(float v) { return rslnoise_celltriple(vec4(v, 0.0, 0.0, 0.0), 1); }

//@ requires rslnoise_cellnoise
//@ rsl_cellnoise_f_ff
float rsl_cellnoise_f_ff(float u, float v) { return rslnoise_cellnoise(vec4(u, v, 0.0, 0.0), 2, 0); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_c_ff
vec3 rsl_cellnoise_c_ff(float u, float v) { return rslnoise_celltriple(vec4(u, v, 0.0, 0.0), 2); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_p_ff
vec3 rsl_cellnoise_p_ff(float u, float v) { return rslnoise_celltriple(vec4(u, v, 0.0, 0.0), 2); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_v_ff
vec3 rsl_cellnoise_v_ff(float u, float v) { return rslnoise_celltriple(vec4(u, v, 0.0, 0.0), 2); }

//@ requires rslnoise_cellnoise
//@ rsl_cellnoise_f_p
float rsl_cellnoise_f_p(vec3 pt) { return rslnoise_cellnoise(vec4(pt, 0.0), 3, 0); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_c_p
vec3 rsl_cellnoise_c_p(vec3 pt) { return rslnoise_celltriple(vec4(pt, 0.0), 3); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_p_p
vec3 rsl_cellnoise_p_p(vec3 pt) { return rslnoise_celltriple(vec4(pt, 0.0), 3); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_v_p
vec3 rsl_cellnoise_v_p(vec3 pt) { return rslnoise_celltriple(vec4(pt, 0.0), 3); }

//@ requires rslnoise_cellnoise
//@ rsl_cellnoise_f_pf
float rsl_cellnoise_f_pf(vec3 pt, float t) { return rslnoise_cellnoise(vec4(pt, t), 4, 0); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_c_pf
vec3 rsl_cellnoise_c_pf(vec3 pt, float t) { return rslnoise_celltriple(vec4(pt, t), 4); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_p_pf
vec3 rsl_cellnoise_p_pf(vec3 pt, float t) { return rslnoise_celltriple(vec4(pt, t), 4); }

//@ requires rslnoise_celltriple
//@ rsl_cellnoise_v_pf
vec3 rsl_cellnoise_v_pf(vec3 pt, float t) { return rslnoise_celltriple(vec4(pt, t), 4); }
