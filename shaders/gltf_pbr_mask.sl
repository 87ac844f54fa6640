/* gltf_pbr_mask: gltf_pbr for glTF's MASK materials, Oi 1 where alpha reaches alphaCutoff and 0
   elsewhere (gltf_pbr.sl says why). */
#define GLTF_PBR_NAME gltf_pbr_mask
#define GLTF_PBR_MASK
#include "gltf_pbr.sl"
