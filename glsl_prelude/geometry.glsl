// RSL's geometric functions (RISpec 3.2, 15.2) in GLSL 4.50.
//
// Items as in noise.glsl: each starts with its comment block holding
// `//@ NAME` and `//@ requires NAME...`; public functions are named by
// preludeName() (compiler/backend/prelude.cpp), helpers start with `rslgeometry_`.
// point, vector and normal are vec3; matrices are mat4 holding RSL's matrix,
// which multiplies row vectors: a point goes through `vec4(p, 1.0) * M`.
//
// The stage declares the hooks before the prelude (docs/abi.md):
//   mat4 rsl_toCurrent(int space)    space -> current (camera) coordinates
//   mat4 rsl_fromCurrent(int space)  its inverse
//   vec2 rsl_clipping()              (near, far), for depth()
//   vec4 rsl_uvGrad                  (du/dx, du/dy, dv/dx, dv/dy), fragment stages
//
// Precision: length, normalize, distance and ptlined scale by the largest
// component first, so vectors from 1e-30 to 1e38 neither overflow nor
// underflow in the squares. The other functions are the RISpec's formulas
// evaluated in float, valid while their products stay below 3.4e38.

// The largest |component|: the scale that keeps squares finite.
//@ rslgeometry_maxAbs
float rslgeometry_maxAbs(vec3 v)
{
    vec3 a = abs(v);
    return max(a.x, max(a.y, a.z));
}

// |v| without overflow or underflow of the squares; 0 for the zero vector.
//@ requires rslgeometry_maxAbs
//@ rslgeometry_length
float rslgeometry_length(vec3 v)
{
    float m = rslgeometry_maxAbs(v);
    return m > 0.0 ? m * length(v / m) : 0.0;
}

// v / |v|; the zero vector stays the zero vector (RISpec leaves it undefined,
// and a NaN would spread through the shading).
//@ requires rslgeometry_maxAbs
//@ rslgeometry_normalize
vec3 rslgeometry_normalize(vec3 v)
{
    float m = rslgeometry_maxAbs(v);
    return m > 0.0 ? normalize(v / m) : vec3(0.0);
}

// ---- Components ----------------------------------------------------------

//@ rsl_xcomp_f_p
float rsl_xcomp_f_p(vec3 p) { return p.x; }

//@ rsl_xcomp_f_v
float rsl_xcomp_f_v(vec3 p) { return p.x; }

//@ rsl_xcomp_f_n
float rsl_xcomp_f_n(vec3 p) { return p.x; }

//@ rsl_ycomp_f_p
float rsl_ycomp_f_p(vec3 p) { return p.y; }

//@ rsl_ycomp_f_v
float rsl_ycomp_f_v(vec3 p) { return p.y; }

//@ rsl_ycomp_f_n
float rsl_ycomp_f_n(vec3 p) { return p.y; }

//@ rsl_zcomp_f_p
float rsl_zcomp_f_p(vec3 p) { return p.z; }

//@ rsl_zcomp_f_v
float rsl_zcomp_f_v(vec3 p) { return p.z; }

//@ rsl_zcomp_f_n
float rsl_zcomp_f_n(vec3 p) { return p.z; }

//@ rsl_setxcomp_x_opf
void rsl_setxcomp_x_opf(inout vec3 p, float x) { p.x = x; }

//@ rsl_setxcomp_x_ovf
void rsl_setxcomp_x_ovf(inout vec3 p, float x) { p.x = x; }

//@ rsl_setxcomp_x_onf
void rsl_setxcomp_x_onf(inout vec3 p, float x) { p.x = x; }

//@ rsl_setycomp_x_opf
void rsl_setycomp_x_opf(inout vec3 p, float y) { p.y = y; }

//@ rsl_setycomp_x_ovf
void rsl_setycomp_x_ovf(inout vec3 p, float y) { p.y = y; }

//@ rsl_setycomp_x_onf
void rsl_setycomp_x_onf(inout vec3 p, float y) { p.y = y; }

//@ rsl_setzcomp_x_opf
void rsl_setzcomp_x_opf(inout vec3 p, float z) { p.z = z; }

//@ rsl_setzcomp_x_ovf
void rsl_setzcomp_x_ovf(inout vec3 p, float z) { p.z = z; }

//@ rsl_setzcomp_x_onf
void rsl_setzcomp_x_onf(inout vec3 p, float z) { p.z = z; }

// ---- Lengths and distances -------------------------------------------------

//@ requires rslgeometry_length
//@ rsl_length_f_p
float rsl_length_f_p(vec3 v) { return rslgeometry_length(v); }

//@ requires rslgeometry_length
//@ rsl_length_f_v
float rsl_length_f_v(vec3 v) { return rslgeometry_length(v); }

//@ requires rslgeometry_length
//@ rsl_length_f_n
float rsl_length_f_n(vec3 v) { return rslgeometry_length(v); }

//@ requires rslgeometry_normalize
//@ rsl_normalize_p_p
vec3 rsl_normalize_p_p(vec3 v) { return rslgeometry_normalize(v); }

//@ requires rslgeometry_normalize
//@ rsl_normalize_v_v
vec3 rsl_normalize_v_v(vec3 v) { return rslgeometry_normalize(v); }

//@ requires rslgeometry_normalize
//@ rsl_normalize_n_n
vec3 rsl_normalize_n_n(vec3 v) { return rslgeometry_normalize(v); }

//@ requires rslgeometry_length
//@ rsl_distance_f_pp
float rsl_distance_f_pp(vec3 p1, vec3 p2) { return rslgeometry_length(p1 - p2); }

// Distance from Q to the segment P0-P1: the nearest point is P0 + t (P1 - P0)
// with t clamped to [0, 1]. The segment is scaled to unit size first so that
// dot(d, d) cannot overflow; a segment of length 0 is its point.
//@ requires rslgeometry_maxAbs rslgeometry_length
//@ rsl_ptlined_f_ppp
float rsl_ptlined_f_ppp(vec3 P0, vec3 P1, vec3 Q)
{
    vec3 d = P1 - P0;
    vec3 q = Q - P0;
    float m = rslgeometry_maxAbs(d);
    float t = 0.0;
    if (m > 0.0) {
        vec3 ds = d / m;
        t = clamp(dot(q / m, ds) / dot(ds, ds), 0.0, 1.0);
    }
    return rslgeometry_length(q - t * d);
}

// ---- Derivatives -----------------------------------------------------------

// Du and Dv of a triple from its screen derivatives (fx, fy) by the chain
// rule (docs/abi.md); 0 where the (u, v) -> screen map is singular.
//@ rslgeometry_duFromScreen
vec3 rslgeometry_duFromScreen(vec3 fx, vec3 fy, vec4 uvGrad)
{
    float det = uvGrad.x * uvGrad.w - uvGrad.y * uvGrad.z;
    return det != 0.0 ? (fx * uvGrad.w - fy * uvGrad.z) / det : vec3(0.0);
}

//@ rslgeometry_dvFromScreen
vec3 rslgeometry_dvFromScreen(vec3 fx, vec3 fy, vec4 uvGrad)
{
    float det = uvGrad.x * uvGrad.w - uvGrad.y * uvGrad.z;
    return det != 0.0 ? (fy * uvGrad.x - fx * uvGrad.y) / det : vec3(0.0);
}

// area(P) = length(Du(P)*du ^ Dv(P)*dv), from P's screen derivatives.
//@ requires rslgeometry_duFromScreen rslgeometry_dvFromScreen rslgeometry_length
//@ rslgeometry_areaFromScreen
float rslgeometry_areaFromScreen(vec3 Px, vec3 Py, vec4 uvGrad, float du, float dv)
{
    vec3 a = rslgeometry_duFromScreen(Px, Py, uvGrad) * du;
    vec3 b = rslgeometry_dvFromScreen(Px, Py, uvGrad) * dv;
    return rslgeometry_length(cross(a, b));
}

// 0 in stages without screen derivatives (docs/abi.md).
//@ requires rslgeometry_areaFromScreen
//@ rsl_area_f_p
float rsl_area_f_p(vec3 P, float du, float dv)
{
#ifdef RSL_HAS_DERIVATIVES
    return rslgeometry_areaFromScreen(rsl_dx(P), rsl_dy(P), rsl_uvGrad, du, dv);
#else
    return 0.0;
#endif
}

// calculatenormal(P) = Du(P) ^ Dv(P), not normalized (the table's definition).
//@ requires rslgeometry_duFromScreen rslgeometry_dvFromScreen
//@ rslgeometry_normalFromScreen
vec3 rslgeometry_normalFromScreen(vec3 Px, vec3 Py, vec4 uvGrad)
{
    return cross(rslgeometry_duFromScreen(Px, Py, uvGrad), rslgeometry_dvFromScreen(Px, Py, uvGrad));
}

// vec3(0) without derivatives: the emitter substitutes N in such stages.
//@ requires rslgeometry_normalFromScreen
//@ rsl_calculatenormal_n_p
vec3 rsl_calculatenormal_n_p(vec3 P)
{
#ifdef RSL_HAS_DERIVATIVES
    return rslgeometry_normalFromScreen(rsl_dx(P), rsl_dy(P), rsl_uvGrad);
#else
    return vec3(0.0);
#endif
}

// ---- Shading geometry --------------------------------------------------------

// RISpec: sign(-I.Nref) * N. Where I.Nref is exactly 0 (I in the surface's
// plane, or a zero vector) N is returned as given rather than sign(0) * N =
// 0, which would leave the shading normal zero.
//@ rslgeometry_faceforward
vec3 rslgeometry_faceforward(vec3 N, vec3 I, vec3 Nref)
{
    return dot(I, Nref) > 0.0 ? -N : N;
}

// The two-argument forms face N against I using the geometric normal Ng,
// which the emitter appends.
//@ requires rslgeometry_faceforward
//@ rsl_faceforward_p_pv
vec3 rsl_faceforward_p_pv(vec3 N, vec3 I, vec3 Ng) { return rslgeometry_faceforward(N, I, Ng); }

//@ requires rslgeometry_faceforward
//@ rsl_faceforward_v_vv
vec3 rsl_faceforward_v_vv(vec3 N, vec3 I, vec3 Ng) { return rslgeometry_faceforward(N, I, Ng); }

//@ requires rslgeometry_faceforward
//@ rsl_faceforward_n_nv
vec3 rsl_faceforward_n_nv(vec3 N, vec3 I, vec3 Ng) { return rslgeometry_faceforward(N, I, Ng); }

// The three-argument forms face N against I using Nref.
//@ requires rslgeometry_faceforward
//@ rsl_faceforward_p_pvv
vec3 rsl_faceforward_p_pvv(vec3 N, vec3 I, vec3 Nref) { return rslgeometry_faceforward(N, I, Nref); }

//@ requires rslgeometry_faceforward
//@ rsl_faceforward_v_vvv
vec3 rsl_faceforward_v_vvv(vec3 N, vec3 I, vec3 Nref) { return rslgeometry_faceforward(N, I, Nref); }

//@ requires rslgeometry_faceforward
//@ rsl_faceforward_n_nvv
vec3 rsl_faceforward_n_nvv(vec3 N, vec3 I, vec3 Nref) { return rslgeometry_faceforward(N, I, Nref); }

// RISpec: I - 2 (I.N) N, N assumed unit.
//@ rsl_reflect_v_vn
vec3 rsl_reflect_v_vn(vec3 I, vec3 N) { return I - 2.0 * dot(I, N) * N; }

// RISpec's refract: eta is the ratio of the index of refraction on I's side
// to that of the side entered; k < 0 is total internal reflection, and the
// zero vector says there is no transmitted ray. I and N assumed unit, N
// facing I.
//@ rsl_refract_v_vnf
vec3 rsl_refract_v_vnf(vec3 I, vec3 N, float eta)
{
    float IdotN = dot(I, N);
    float k = 1.0 - eta * eta * (1.0 - IdotN * IdotN);
    return k < 0.0 ? vec3(0.0) : eta * I - (eta * IdotN + sqrt(k)) * N;
}

// The Fresnel reflectance of unpolarized light (Glassner's form: with the
// relative index n = 1/eta, u^2 - v^2 = n^2 - sin^2, u v = 0 for real n, so
// total internal reflection, n^2 < sin^2, gives Kr = 1). The cosine is taken
// from normalized I and N and its sign dropped, so an unnormalized I or a
// normal facing away from I gives the coefficients of the faceforwarded,
// unit vectors. eta = 1 is no interface: Kr = 0 at every angle, grazing too
// (the formula's 0/0 there).
//@ requires rslgeometry_normalize
//@ rslgeometry_fresnelKr
float rslgeometry_fresnelKr(vec3 I, vec3 N, float eta)
{
    float c = min(abs(dot(rslgeometry_normalize(I), rslgeometry_normalize(N))), 1.0);
    float n2 = 1.0 / (eta * eta);
    float a = (n2 - 1.0) + c * c;  // n^2 - sin^2; n2 - 1 is exact near 1, 1 - c*c is not
    float u = sqrt(max(a, 0.0));
    float v2 = max(-a, 0.0);
    float sDen = (c + u) * (c + u) + v2;
    float pDen = (n2 * c + u) * (n2 * c + u) + v2;
    float s = sDen > 0.0 ? ((c - u) * (c - u) + v2) / sDen : 0.0;
    float p = pDen > 0.0 ? ((n2 * c - u) * (n2 * c - u) + v2) / pDen : 0.0;
    return 0.5 * (s + p);
}

// Kt = 1 - Kr: what is not reflected is transmitted.
//@ requires rslgeometry_fresnelKr
//@ rsl_fresnel_x_vnfofof
void rsl_fresnel_x_vnfofof(vec3 I, vec3 N, float eta, inout float Kr, inout float Kt)
{
    Kr = rslgeometry_fresnelKr(I, N, eta);
    Kt = 1.0 - Kr;
}

// R and T are reflect(I, N) and refract(I, N, eta) of the vectors as given.
//@ requires rslgeometry_fresnelKr rsl_reflect_v_vn rsl_refract_v_vnf
//@ rsl_fresnel_x_vnfofofovov
void rsl_fresnel_x_vnfofofovov(vec3 I, vec3 N, float eta, inout float Kr, inout float Kt, inout vec3 R,
                               inout vec3 T)
{
    Kr = rslgeometry_fresnelKr(I, N, eta);
    Kt = 1.0 - Kr;
    R = rsl_reflect_v_vn(I, N);
    T = rsl_refract_v_vnf(I, N, eta);
}

// ---- Coordinate systems ------------------------------------------------------

// A homogeneous point back to 3-D: the projective spaces (screen, raster, NDC)
// have w != 1. A point at infinity (w = 0) keeps its x, y, z rather than
// becoming inf or NaN.
//@ rslgeometry_project
vec3 rslgeometry_project(vec4 h) { return h.w != 0.0 ? h.xyz / h.w : h.xyz; }

// transform(tospace, p): current -> tospace.
//@ requires rslgeometry_project
//@ rsl_transform_p_sp
vec3 rsl_transform_p_sp(int tospace, vec3 p)
{
    return rslgeometry_project(vec4(p, 1.0) * rsl_fromCurrent(tospace));
}

// fromspace -> current -> tospace, homogeneous throughout: one divide.
//@ requires rslgeometry_project
//@ rsl_transform_p_ssp
vec3 rsl_transform_p_ssp(int fromspace, int tospace, vec3 p)
{
    return rslgeometry_project(vec4(p, 1.0) * rsl_toCurrent(fromspace) * rsl_fromCurrent(tospace));
}

// The matrix stands for tospace: it takes current coordinates to the result.
//@ requires rslgeometry_project
//@ rsl_transform_p_mp
vec3 rsl_transform_p_mp(mat4 m, vec3 p) { return rslgeometry_project(vec4(p, 1.0) * m); }

//@ requires rslgeometry_project
//@ rsl_transform_p_smp
vec3 rsl_transform_p_smp(int fromspace, mat4 m, vec3 p)
{
    return rslgeometry_project(vec4(p, 1.0) * rsl_toCurrent(fromspace) * m);
}

// Vectors: the upper 3x3 part of the whole transform (as Aqsis does), no
// translation and no divide. With two spaces that is the part of the product
// of the two 4x4 matrices, which differs from the product of their parts when
// a projective space is involved.
//@ rsl_vtransform_v_sv
vec3 rsl_vtransform_v_sv(int tospace, vec3 v) { return v * mat3(rsl_fromCurrent(tospace)); }

//@ rsl_vtransform_v_ssv
vec3 rsl_vtransform_v_ssv(int fromspace, int tospace, vec3 v)
{
    return v * mat3(rsl_toCurrent(fromspace) * rsl_fromCurrent(tospace));
}

//@ rsl_vtransform_v_mv
vec3 rsl_vtransform_v_mv(mat4 m, vec3 v) { return v * mat3(m); }

//@ rsl_vtransform_v_smv
vec3 rsl_vtransform_v_smv(int fromspace, mat4 m, vec3 v) { return v * mat3(rsl_toCurrent(fromspace) * m); }

// The inverse of a 3x3 matrix by cofactors. A singular matrix gives its
// cofactor matrix (the inverse times det, up to that scale), which still
// takes normals in the right directions where any exist, rather than inf.
//@ rslgeometry_inverse3
mat3 rslgeometry_inverse3(mat3 m)
{
    vec3 c0 = cross(m[1], m[2]);
    vec3 c1 = cross(m[2], m[0]);
    vec3 c2 = cross(m[0], m[1]);
    float det = dot(m[0], c0);
    mat3 adj = transpose(mat3(c0, c1, c2));
    return det != 0.0 ? adj * (1.0 / det) : adj;
}

// Normals go through the inverse transpose: for RSL's row vectors n' = n *
// transpose(inverse(M)), which in GLSL's column form is inverse(M) * n, with
// the upper 3x3 part. For named spaces the inverse comes from the hooks
// (rsl_fromCurrent(s) inverts rsl_toCurrent(s)) and its 3x3 part is used;
// the matrix forms invert the 3x3 part of the transform. The two agree for
// affine transforms; for the projective spaces (screen, raster, NDC) they
// differ, and normals of a projective map are no single matrix's anyway.
//@ rsl_ntransform_n_sn
vec3 rsl_ntransform_n_sn(int tospace, vec3 n) { return mat3(rsl_toCurrent(tospace)) * n; }

//@ rsl_ntransform_n_ssn
vec3 rsl_ntransform_n_ssn(int fromspace, int tospace, vec3 n)
{
    return mat3(rsl_toCurrent(tospace) * rsl_fromCurrent(fromspace)) * n;
}

//@ requires rslgeometry_inverse3
//@ rsl_ntransform_n_mn
vec3 rsl_ntransform_n_mn(mat4 m, vec3 n) { return rslgeometry_inverse3(mat3(m)) * n; }

//@ requires rslgeometry_inverse3
//@ rsl_ntransform_n_smn
vec3 rsl_ntransform_n_smn(int fromspace, mat4 m, vec3 n)
{
    return rslgeometry_inverse3(mat3(rsl_toCurrent(fromspace) * m)) * n;
}

// RISpec: depth in camera (= current) space, 0 at the near clipping plane and
// 1 at the far one. Equal planes give 0 rather than a division by zero.
//@ rsl_depth_f_p
float rsl_depth_f_p(vec3 P)
{
    vec2 clip = rsl_clipping();
    float range = clip.y - clip.x;
    return range != 0.0 ? (P.z - clip.x) / range : 0.0;
}
