// PNG through libpng: the "png" display (one to four channels: grey, grey
// and alpha, RGB, RGBA; 8 or 16 bits). Colour is written unassociated:
// divided by alpha, as PNG means it.
#pragma once

#include <string>

#include "runtime/io/image_file.h"

namespace shadetree::io {

bool writePng(const std::string& path, const ImageToWrite& image, std::string& error);

}  // namespace shadetree::io
