// Writing a rendered image as a Display asks (RISpec 3.2 section 4.1.3):
// the mode's channels, Exposure, then Quantize, through OpenImageIO. The file
// is written under a temporary name and renamed, so a failure leaves no half
// file.
#pragma once

#include <string>

#include "runtime/render/renderer.h"
#include "runtime/scene/scene.h"

namespace shadetree::render {

// False, with a located message, for a display with no channel to write or
// whose file would go into a folder that is not there. `path` as for writeDisplay.
bool checkDisplay(const scene::Display& display, const std::string& path, std::string& error);

// `path` overrides display.name when not empty.
bool writeDisplay(const Image& image, const scene::Display& display, const scene::Camera& camera,
                  const std::string& path, std::string& error);

}  // namespace shadetree::render
