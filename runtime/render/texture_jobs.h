// Texture making (RISpec 3.2 section 8): MakeTexture, MakeLatLongEnvironment,
// MakeCubeFaceEnvironment and MakeShadow, through OpenImageIO's
// ImageBufAlgo::make_texture (in its module, runtime/io/oiio_module.h, loaded
// only for a texture that must be made). The output is a tiled, mip-mapped
// TIFF with the job's wrap modes ("wrapmodes" metadata) and mip filter; it is
// written to a temporary file beside the target and renamed, so a reader
// never sees half a texture. Paths are used as given (relative ones from the
// working folder). The made file's ImageDescription holds a hash of the
// inputs' bytes and the request's options; a request whose file already holds
// its hash is not made again (read with libtiff, without OpenImageIO). A made
// file is also kept in the disk cache under its hash, so a request whose
// output was deleted or overwritten gets it back from there, again without
// OpenImageIO.
// A MakeShadow that cannot make its map is a warning, not an error: the
// frames after it render, and their shadow() lookups of a map that cannot be
// read are lit (as Aqsis goes on without the map).
#pragma once

#include <string>
#include <vector>

#include "runtime/render/disk_cache.h"
#include "runtime/scene/scene.h"

namespace shadetree::render {

struct TextureJobResult {
    bool ok = false;
    bool upToDate = false;              // the output was made from the same inputs and options before: not remade
    bool restored = false;              // ... and deleted since: copied back from the disk cache
    std::string error;                  // "file:line: message"
    std::vector<std::string> warnings;  // "file:line: message"
};

TextureJobResult runTextureJob(const scene::TextureJob& job, const DiskCache& cache);

}  // namespace shadetree::render
