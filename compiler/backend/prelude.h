// The GLSL prelude: glsl_prelude/FAMILY.glsl, one file per BuiltinFamily,
// embedded into the compiler at build time (glsl_prelude/CMakeLists.txt), and
// the names by which the back end calls it.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/frontend/builtins.h"

namespace shadetree::sl {

// The whole prelude file of a family; empty for a family without one yet.
std::string_view preludeSource(BuiltinFamily family);

// The GLSL function that implements one overload:
//   rsl_NAME_R_PARAMS   (rsl_NAME_R when there are no parameters)
// R is the result's letter, PARAMS the parameters' letters in order:
//   f float  s string  c color  p point  v vector  n normal  m matrix  x void (results only)
//   o before a letter: an output parameter   a after a letter: an array (float[] -> fa)
//   y: `output any`                          last, for the rest of the arguments:
//   r more of the last type, e an `...` of any values, k "name", value pairs
// so "float noise(point)" is rsl_noise_f_p and "color noise(point, float)" rsl_noise_c_pf.
// Prelude helpers never match the pattern (they start with rsl + the family name).
std::string preludeName(const BuiltinOverload& overload);

// One item of a prelude file: the comment block that holds `//@ NAME` (and
// `//@ requires NAME...`) and the code below it, up to the next item.
struct PreludeItem {
    std::string name;
    std::vector<std::string> dependencies;  // from `//@ requires`, in the order written
    std::string_view text;                  // into preludeSource(family)
};

// The items of a family's file, in file order.
std::span<const PreludeItem> preludeItems(BuiltinFamily family);

struct PreludeRef {
    BuiltinFamily family;
    std::string name;
};

// The text of the named items and everything they require, each once, in the
// order GLSL needs: families in a fixed order (math, matrix, noise, geometry,
// color, string, texture, lighting, message, raytrace), items in file order.
// An item requires items above it in its file (`//@ requires NAME`) or items
// of an earlier family (`//@ requires matrix:NAME`). Throws
// std::invalid_argument for a name the family's file does not define.
std::string preludeFunctions(const std::vector<PreludeRef>& refs);
std::string preludeFunctions(BuiltinFamily family, const std::vector<std::string>& names);

}  // namespace shadetree::sl
