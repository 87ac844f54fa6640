// RSL's predefined global variables: their types and which shader types may
// read or write them (RISpec 3.2, chapter 12; rsl-reference.md).
#pragma once

#include <span>
#include <string_view>

#include "compiler/frontend/ast.h"

namespace shadetree::sl {

struct GlobalInfo {
    std::string_view name;
    BaseType type;
    Variability variability;
    // Bit masks over ShaderType: bit (1 << int(ShaderType)).
    unsigned readableIn;
    unsigned writableIn;
    bool lightLoopOnly;  // L, Cl, Ol in a surface shader: only inside illuminance
    // Shader types where reading it is another renderer's extension, accepted with a warning
    // that names the renderer and says what it holds here.
    unsigned extensionIn = 0;
    std::string_view extensionOf = {};  // whose: "of Aqsis"
    std::string_view extensionValue = {};
};

inline constexpr unsigned shaderBit(ShaderType t) { return 1u << static_cast<unsigned>(t); }

std::span<const GlobalInfo> globalTable();
const GlobalInfo* findGlobal(std::string_view name);

}  // namespace shadetree::sl
