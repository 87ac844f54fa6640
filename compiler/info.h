// --info: a shader's type, name and parameters with their storage class,
// type and default, in the manner of sloinfo and aqsltell.
#pragma once

#include <string>

#include "compiler/frontend/ast.h"

namespace shadetree::sl {

std::string describeShaders(const TranslationUnit& unit);

}  // namespace shadetree::sl
