// A built-in function's id, one per entry of the table (frontend/builtin_ids.def): the
// passes that treat a function apart, and the renderer's stages, switch on it, not on
// its name.
#pragma once

#include <cstdint>

namespace shadetree::sl {

enum class BuiltinId : uint16_t {
#define SL_BUILTIN(name) name,
#include "compiler/frontend/builtin_ids.def"
#undef SL_BUILTIN
    Count
};

}  // namespace shadetree::sl
