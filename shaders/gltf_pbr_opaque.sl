/* gltf_pbr_opaque: gltf_pbr for glTF's OPAQUE materials, Oi always 1 (gltf_pbr.sl says why). */
#define GLTF_PBR_NAME gltf_pbr_opaque
#define GLTF_PBR_OPAQUE
#include "gltf_pbr.sl"
