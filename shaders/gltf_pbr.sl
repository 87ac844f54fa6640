/* gltf_pbr: glTF 2.0's metallic-roughness material (glTF 2.0 specification, appendix B):
   a Lambertian diffuse and a GGX specular with height-correlated Smith visibility, mixed by
   metallic through Schlick's Fresnel. The diffuse term keeps its 1/PI, so glTF's photometric
   light units hold: a white Lambertian lit head-on by 1 lux has radiance 1/PI. Textures are
   linear (sRGB ones are decoded when their texture files are made); each *TexCoord parameter
   picks (s, t) (0) or (s1, t1) (1). alphaMode: 0 OPAQUE, 1 MASK, 2 BLEND.
   gltf_pbr_opaque.sl is this shader with Oi = 1 whatever alphaMode says: a shader whose Oi can
   be below 1 is drawn through the transparency layers, which opaque materials need not pay for.
   gltf_pbr_mask.sl is MASK's alone, Oi 1 or 0: a cutout, drawn with the opaque surfaces, its
   depth pre-pass discarding the points below alphaCutoff. */
#ifndef GLTF_PBR_NAME
#define GLTF_PBR_NAME gltf_pbr
#endif
surface GLTF_PBR_NAME(
    color baseColorFactor = 1; float baseColorAlpha = 1;
    string baseColorTexture = ""; float baseColorTexCoord = 0;
    float metallicFactor = 1; float roughnessFactor = 1;
    string metallicRoughnessTexture = ""; float metallicRoughnessTexCoord = 0;  /* G roughness, B metallic */
    string normalTexture = ""; float normalScale = 1; float normalTexCoord = 0;  /* tangent space, n*0.5+0.5 */
    string occlusionTexture = ""; float occlusionStrength = 1; float occlusionTexCoord = 0;  /* R */
    color emissiveFactor = 0; string emissiveTexture = ""; float emissiveTexCoord = 0;
    float alphaMode = 0;
    float alphaCutoff = 0.5;
    varying float s1 = 0, t1 = 0;
    varying vector gltfTangent = 0, gltfBitangent = 0;
    varying float vertexAlpha = 1;)
{
    /* Each lookup is written once, under a uniform condition, so the G-buffer stage can store it
       with its derivatives (a lookup in a function called several times would run unfiltered). */
    color base = baseColorFactor * Cs;
    float alpha = baseColorAlpha * vertexAlpha;
    if (baseColorTexture != "") {
        float ss = baseColorTexCoord == 1 ? s1 : s, tt = baseColorTexCoord == 1 ? t1 : t;
        base *= color texture(baseColorTexture, ss, tt);
        alpha *= float texture(baseColorTexture[3], ss, tt);
    }

    float metallic = metallicFactor, roughness = roughnessFactor;
    if (metallicRoughnessTexture != "") {
        float ss = metallicRoughnessTexCoord == 1 ? s1 : s, tt = metallicRoughnessTexCoord == 1 ? t1 : t;
        color mr = color texture(metallicRoughnessTexture, ss, tt);
        roughness *= comp(mr, 1);
        metallic *= comp(mr, 2);
    }
    metallic = clamp(metallic, 0, 1);
    /* a floor keeps D finite at a mirror-like highlight */
    roughness = clamp(roughness, 0.03, 1);

    float occlusion = 1;
    if (occlusionTexture != "") {
        float ss = occlusionTexCoord == 1 ? s1 : s, tt = occlusionTexCoord == 1 ? t1 : t;
        occlusion = 1 + occlusionStrength * (float texture(occlusionTexture[0], ss, tt) - 1);
    }

    color emissive = emissiveFactor;
    if (emissiveTexture != "") {
        float ss = emissiveTexCoord == 1 ? s1 : s, tt = emissiveTexCoord == 1 ? t1 : t;
        emissive *= color texture(emissiveTexture, ss, tt);
    }

    normal Nn = normalize(N);
    normal Nb = Nn;
    if (normalTexture != "") {
        float ss = normalTexCoord == 1 ? s1 : s, tt = normalTexCoord == 1 ? t1 : t;
        color tn = color texture(normalTexture, ss, tt);
        vector n = vector(2 * tn - 1) * vector(normalScale, normalScale, 1);
        /* the loader gives T and B in the renderer's handedness: no cross product here */
        if (length(gltfTangent) > 0 && length(gltfBitangent) > 0)
            Nb = normalize(normalize(gltfTangent) * xcomp(n) + normalize(gltfBitangent) * ycomp(n)
                           + Nn * zcomp(n));
    }
    /* a back face sees the flipped normal, as glTF's double-sided materials ask */
    normal Nf = faceforward(normalize(Nb), I);
    vector V = -normalize(I);

    color c_diff = mix(base, color 0, metallic);
    color f0 = mix(color 0.04, base, metallic);
    float a = roughness * roughness, a2 = a * a;
    float NdotV = clamp(Nf . V, 0, 1);

    color Cdirect = 0;
    illuminance (P, Nf, PI / 2) {
        vector Ln = normalize(L);
        vector H = normalize(Ln + V);
        float NdotL = clamp(Nf . Ln, 0, 1);
        float NdotH = clamp(Nf . H, 0, 1);
        float VdotH = clamp(V . H, 0, 1);
        color F = f0 + (1 - f0) * pow(1 - VdotH, 5);
        float d = NdotH * NdotH * (a2 - 1) + 1;
        float D = a2 / (PI * d * d);
        float vden = NdotL * sqrt(NdotV * NdotV * (1 - a2) + a2) + NdotV * sqrt(NdotL * NdotL * (1 - a2) + a2);
        float Vis = vden > 0 ? 0.5 / vden : 0;
        color f_diffuse = (1 - F) * c_diff / PI;
        color f_specular = F * D * Vis;
        Cdirect += (f_diffuse + f_specular) * Cl * NdotL;
    }

#if defined(GLTF_PBR_OPAQUE)
    Oi = 1;
#elif defined(GLTF_PBR_MASK)
    Oi = alpha >= alphaCutoff ? 1 : 0;
#else
    if (alphaMode == 1)
        Oi = alpha >= alphaCutoff ? 1 : 0;
    else if (alphaMode == 2)
        Oi = clamp(alpha, 0, 1);
    else
        Oi = 1;
#endif
    Ci = Oi * (Cdirect + ambient() * c_diff * occlusion + emissive);
}
