#include "compiler/basic/types.h"

namespace shadetree::sl {

bool Type::isTriple() const {
    if (isArray()) return false;
    return base == BaseType::Color || base == BaseType::Point || base == BaseType::Vector ||
           base == BaseType::Normal;
}

bool Type::isPointLike() const {
    if (isArray()) return false;
    return base == BaseType::Point || base == BaseType::Vector || base == BaseType::Normal;
}

const char* baseTypeName(BaseType b) {
    switch (b) {
        case BaseType::Error: return "<error>";
        case BaseType::Void: return "void";
        case BaseType::Float: return "float";
        case BaseType::String: return "string";
        case BaseType::Color: return "color";
        case BaseType::Point: return "point";
        case BaseType::Vector: return "vector";
        case BaseType::Normal: return "normal";
        case BaseType::Matrix: return "matrix";
    }
    return "<error>";
}

std::string typeName(Type t) {
    std::string s = baseTypeName(t.base);
    if (t.arrayLength == 0) s += "[]";
    else if (t.arrayLength > 0) s += "[" + std::to_string(t.arrayLength) + "]";
    return s;
}

const char* variabilityName(Variability v) {
    return v == Variability::Uniform ? "uniform" : "varying";
}

Conversion conversion(Type from, Type to) {
    if (from.isError() || to.isError()) return Conversion::Exact;  // already diagnosed
    if (from.isArray() || to.isArray()) {
        if (!from.isArray() || !to.isArray() || from.base != to.base) return Conversion::None;
        if (to.arrayLength == 0 || from.arrayLength == 0 || to.arrayLength == from.arrayLength)
            return Conversion::Exact;
        return Conversion::None;
    }
    if (from.base == to.base) return Conversion::Exact;
    if (from.isPointLike() && to.isPointLike()) return Conversion::PointLike;
    if (from.isFloat() && (to.isTriple() || to.isMatrix())) return Conversion::FloatToTriple;
    return Conversion::None;
}

int gpuFloatCount(BaseType b) {
    switch (b) {
        case BaseType::Color:
        case BaseType::Point:
        case BaseType::Vector:
        case BaseType::Normal: return 3;
        case BaseType::Matrix: return 16;
        default: return 1;
    }
}

}  // namespace shadetree::sl
