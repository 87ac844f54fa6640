// The checker: scopes and symbols, types and overloads (with the result
// type the context expects), uniform/varying inference, and the rules of
// each shader type. Annotates the tree in place (see ast.h).
#pragma once

#include "compiler/basic/diagnostics.h"
#include "compiler/frontend/ast.h"

namespace shadetree::sl {

void check(TranslationUnit& unit, Diagnostics& diags);

}  // namespace shadetree::sl
