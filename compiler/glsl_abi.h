// The constants every generated GLSL module shares with the prelude and the
// renderer (docs/abi.md).
//
// Strings in compiled shaders are ints: indices into the shader's string
// table. The table starts with these predefined names, whose ids are the same
// in every shader, so the prelude can switch on coordinate systems, colour
// spaces and filter names; the shader's own literals follow.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace shadetree::sl {

struct PredefinedString {
    std::string_view text;
    std::string_view glslName;  // rsl_str_NAME in GLSL
};

// Fixed order: an id is the position in this list.
std::span<const PredefinedString> predefinedStrings();
// The id of a predefined string, or -1.
int predefinedStringId(std::string_view text);
// Arrays given to built-ins are passed as T[kMaxBuiltinArray] (builtins.h)
// followed by an int count: RSL_MAX_ARRAY in GLSL.

// Where every stage's std140 block of uniform parameters lives (docs/abi.md):
// the default harness's and the renderer's stages alike.
inline constexpr int kUniformBlockSet = 1;
inline constexpr int kUniformBlockBinding = 0;

// An RSL name as a GLSL identifier part: as it is, unless it is longer than
// GLSL compilers take (glslang: 1024 characters); then its first 48
// characters and a hash of the whole, so distinct names stay distinct.
std::string glslIdentifier(const std::string& rslName);

// The GLSL every module starts with after #version: "const int rsl_str_NAME =
// ID;" for each predefined string and "const int RSL_MAX_ARRAY = 64;".
std::string glslAbiPrologue();

}  // namespace shadetree::sl
