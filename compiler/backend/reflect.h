// Reflection: what a checked shader declares and uses, as JSON — its
// parameters (storage, type, default) and the globals it reads and writes.
// The renderer sizes its G-buffer and binds instance parameters from it.
#pragma once

#include <nlohmann/json.hpp>

#include "compiler/frontend/ast.h"

namespace shadetree::sl {

nlohmann::json reflectShader(const FunctionDecl& shader);

}  // namespace shadetree::sl
