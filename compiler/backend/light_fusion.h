// Lighting calls of one statement that can share a single pass over the
// lights. diffuse(N) and specular(N, V, roughness) each loop over the lights
// and run every light shader; a statement that calls both with the same N
// (plastic, paintedplastic, ...) runs each light once for the two
// (glsl_prelude/lighting.glsl, rsllighting_diffuseSpecular).
#pragma once

#include <optional>

#include "compiler/frontend/ast.h"

namespace shadetree::sl {

struct FusableLighting {
    const CallExpr* diffuse = nullptr;
    const CallExpr* specular = nullptr;
};

// The diffuse and specular calls of the expression `e` (a statement's whole
// expression) when they can be evaluated together before it: one of each,
// neither under a condition (?:, &&, ||), both with the same N, and nothing in
// `e` with a side effect that moving them first could reorder (an assignment
// below the top one, a user function call, a built-in with outputs).
std::optional<FusableLighting> findFusableLighting(const Expr& e);

}  // namespace shadetree::sl
