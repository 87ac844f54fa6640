// Recursive-descent parser for the whole of RSL (RISpec 3.2 plus the
// extensions listed in rsl-reference.md). Builds the tree of ast.h with no
// types filled in. Recovers from errors at `;` and `}` so that one run
// reports every independent error.
#pragma once

#include <memory>
#include <vector>

#include "compiler/basic/diagnostics.h"
#include "compiler/frontend/ast.h"
#include "compiler/frontend/lexer.h"

namespace shadetree::sl {

std::unique_ptr<TranslationUnit> parse(const std::vector<Token>& tokens, Diagnostics& diags);

}  // namespace shadetree::sl
