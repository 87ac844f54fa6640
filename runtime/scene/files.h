// Input files: what the RIB reader and the renderer say when a path they are
// given is not a file they can open.
#pragma once

#include <string>

namespace shadetree::scene {

// Empty when `path` is a plain file; else why it is none: "no such file",
// "it is a folder, not <what>" or "it is not a regular file" (a pipe, a
// device). Readers check this first: a folder or a pipe handed to a library
// may block or be taken for a file of absurd size.
std::string notAPlainFile(const std::string& path, const std::string& what);

}  // namespace shadetree::scene
