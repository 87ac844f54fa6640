#include "compiler/backend/reflect.h"

namespace shadetree::sl {

nlohmann::json reflectShader(const FunctionDecl& shader) {
    nlohmann::json params = nlohmann::json::array();
    for (const VarDecl& p : shader.params) {
        const Symbol& s = *p.symbol;
        nlohmann::json j = {
            {"name", s.name},
            {"type", baseTypeName(s.type.base)},
            {"storage", variabilityName(s.variability)},
            {"output", s.isOutput},
        };
        if (s.type.isArray()) j["arrayLength"] = s.type.arrayLength;
        if (p.init) {
            j["default"] = exprText(*p.init);
            if (p.init->isConstant && p.init->type.isFloat()) j["defaultValue"] = p.init->constantValue;
        }
        params.push_back(std::move(j));
    }
    return {
        {"name", shader.name},
        {"type", shaderTypeName(shader.shaderType)},
        {"parameters", std::move(params)},
        {"globals", {{"read", shader.globals.read}, {"written", shader.globals.written}}},
        {"usesRaytracing", shader.usesRaytracing},
    };
}

}  // namespace shadetree::sl
