// RSL's shading functions in GLSL 4.50: ambient, diffuse, specular,
// specularbrdf and phong (RISpec 3.2 section 15.6, rsl-reference.md).
//
// They integrate over the lights through the stage's hooks (docs/abi.md):
// rsl_lightCount, rsl_evalLight (L points from the light to the surface),
// rsl_ambientLight and the __nondiffuse/__nonspecular flags. Items are named
// as in noise.glsl; helpers start with `rsllighting_`.

// The cone test of illuminance and illuminate: is L within `angle` of axis?
// A zero vector is inside every cone (a light at the shading point).
//@ rsllighting_inCone
bool rsllighting_inCone(vec3 L, vec3 axis, float angle)
{
    float l = length(L) * length(axis);
    if (l == 0.0 || angle >= 3.14159265) return true;
    return dot(L, axis) >= cos(angle) * l;
}

// Sum of Cl over the ambient lights (those without illuminate or solar).
//@ rsl_ambient_c
vec3 rsl_ambient_c(vec3 P) { return rsl_ambientLight(P, vec3(0.0)); }

// Sum of Cl * (L.N) over the lights within 90 degrees of N, skipping lights
// whose __nondiffuse is 1. The light loops have no `continue`: one taken by
// some invocations makes the loop counter divergent, and then llvmpipe reads
// each light's record lane by lane instead of once.
//@ rsl_diffuse_c_n
vec3 rsl_diffuse_c_n(vec3 N, vec3 P)
{
    vec3 Nn = normalize(N);
    vec3 C = vec3(0.0);
    for (int i = 0; i < rsl_lightCount(); ++i) {
        vec3 L, Cl, Ol;
        if (rsl_evalLight(i, P, Nn, L, Cl, Ol) && rsl_lightNonDiffuse(i) == 0.0) {
            float d = dot(normalize(-L), Nn);
            if (d > 0.0) C += Cl * d;
        }
    }
    return C;
}

// The per-light kernel of specular(): max(0, N.H)^(8/roughness) with
// H = normalize(L + V), the exponent renderers use (rsl-reference.md).
//@ rsl_specularbrdf_c_vnvf
vec3 rsl_specularbrdf_c_vnvf(vec3 L, vec3 N, vec3 V, float roughness)
{
    vec3 H = normalize(L + V);
    return vec3(pow(max(0.0, dot(N, H)), 8.0 / roughness));
}

// Sum of Cl * specularbrdf over the lights within 90 degrees of N, skipping
// lights whose __nonspecular is 1.
//@ requires rsl_specularbrdf_c_vnvf
//@ rsl_specular_c_nvf
vec3 rsl_specular_c_nvf(vec3 N, vec3 V, float roughness, vec3 P)
{
    vec3 Nn = normalize(N);
    vec3 C = vec3(0.0);
    for (int i = 0; i < rsl_lightCount(); ++i) {
        vec3 L, Cl, Ol;
        if (rsl_evalLight(i, P, Nn, L, Cl, Ol) && rsl_lightNonSpecular(i) == 0.0) {
            vec3 Ln = normalize(-L);
            // dot >= 0 fails behind the surface and for L = 0 (a light at P: NaN, no direction).
            if (dot(Ln, Nn) >= 0.0) C += Cl * rsl_specularbrdf_c_vnvf(Ln, Nn, V, roughness);
        }
    }
    return C;
}

// diffuse(N) and specular(N, V, roughness) of one statement in one pass over
// the lights, each light run once for both (compiler/backend/light_fusion.h).
// The sums are those of rsl_diffuse_c_n and rsl_specular_c_nvf, term for term.
//@ requires rsl_specularbrdf_c_vnvf
//@ rsllighting_diffuseSpecular
void rsllighting_diffuseSpecular(vec3 N, vec3 V, float roughness, vec3 P, out vec3 D, out vec3 S)
{
    vec3 Nn = normalize(N);
    D = vec3(0.0);
    S = vec3(0.0);
    for (int i = 0; i < rsl_lightCount(); ++i) {
        vec3 L, Cl, Ol;
        if (rsl_evalLight(i, P, Nn, L, Cl, Ol)) {
            vec3 Ln = normalize(-L);
            float d = dot(Ln, Nn);
            if (rsl_lightNonDiffuse(i) == 0.0 && d > 0.0) D += Cl * d;
            // d >= 0 fails behind the surface and for L = 0 (NaN), as in specular().
            if (rsl_lightNonSpecular(i) == 0.0 && d >= 0.0) S += Cl * rsl_specularbrdf_c_vnvf(Ln, Nn, V, roughness);
        }
    }
}

// Phong's highlight: Cl * max(0, R.L)^size with R the mirror direction of V.
//@ rsl_phong_c_nvf
vec3 rsl_phong_c_nvf(vec3 N, vec3 V, float size, vec3 P)
{
    vec3 Nn = normalize(N);
    vec3 R = reflect(-normalize(V), Nn);
    vec3 C = vec3(0.0);
    for (int i = 0; i < rsl_lightCount(); ++i) {
        vec3 L, Cl, Ol;
        if (rsl_evalLight(i, P, Nn, L, Cl, Ol) && rsl_lightNonSpecular(i) == 0.0) {
            vec3 Ln = normalize(-L);
            // dot >= 0 fails behind the surface and for L = 0 (a light at P: NaN, no direction).
            if (dot(Ln, Nn) >= 0.0) C += Cl * pow(max(0.0, dot(R, Ln)), size);
        }
    }
    return C;
}
