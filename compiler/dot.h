// --dot: a checked shader's expression tree, Cook's shade tree, as a Graphviz
// digraph, in the manner of the dot back end of Aqsis's aqsl. Render it with
// `dot -Tpng shader.dot -o shader.png`.
//
// Every expression is one node (operators, calls, literals, variables, casts,
// implicit conversions) with an edge from each operand to its consumer, so the
// shader's result sits at the top and its inputs at the bottom. Statements
// that hold expressions (declarations, if/while/for, illuminance, ...) are
// record nodes whose fields are the ports their parts flow into; each
// function, the shader included, is a cluster whose record node collects its
// parameters' defaults and its body. Nested functions are clusters inside
// their parent's, the top-level functions the shader calls follow it, and a
// dashed edge runs from each function to the calls of it.
//
// Node names are a counter in visiting order: `e<n>` an expression, `s<n>` a
// statement, `f<n>` a function, so the same tree always gives the same bytes.
#pragma once

#include <string>
#include <string_view>

#include "compiler/frontend/ast.h"

namespace shadetree::sl {

std::string shadeTreeDot(const FunctionDecl& shader);

// `text` as a quoted DOT string that displays as `text`: quotes and
// backslashes escaped, a newline a centered line break; with `record`, also
// the characters a record label gives meaning to ({ } | < >).
std::string dotQuote(std::string_view text, bool record = false);

}  // namespace shadetree::sl
