#include "compiler/info.h"

#include <cstdio>

namespace shadetree::sl {

std::string describeShaders(const TranslationUnit& unit) {
    std::string out;
    for (const auto& shader : unit.shaders) {
        out += std::string(shaderTypeName(shader->shaderType)) + " \"" + shader->name + "\"\n";
        for (const VarDecl& p : shader->params) {
            const Symbol& s = *p.symbol;
            out += "    \"" + s.name + "\" \"";
            if (s.isOutput) out += "output ";
            out += std::string("parameter ") + variabilityName(s.variability) + " " + typeName(s.type) + "\"\n";
            out += "        Default value: ";
            if (!p.init) {
                out += "(none)";
            } else if (p.init->isConstant && p.init->type.isFloat()) {
                char buf[32];
                std::snprintf(buf, sizeof buf, "%g", p.init->constantValue);
                out += buf;
            } else {
                out += exprText(*p.init);
            }
            out += "\n";
        }
    }
    return out;
}

}  // namespace shadetree::sl
