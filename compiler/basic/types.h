// RSL types and the conversion rules between them.
#pragma once

#include <string>

namespace shadetree::sl {

enum class BaseType : uint8_t {
    Error,   // the type of an expression that already produced a diagnostic
    Void,
    Float,
    String,
    Color,
    Point,
    Vector,
    Normal,
    Matrix,
};

enum class Variability : uint8_t { Uniform, Varying };

struct Type {
    BaseType base = BaseType::Error;
    // -1: not an array. 0: an array of unspecified length (function formals
    // such as `float w[]`). >0: a fixed-size array.
    int arrayLength = -1;

    static Type scalar(BaseType b) { return {b, -1}; }
    static Type array(BaseType b, int n) { return {b, n}; }

    bool isArray() const { return arrayLength >= 0; }
    bool isError() const { return base == BaseType::Error; }
    bool isVoid() const { return base == BaseType::Void && !isArray(); }
    bool isFloat() const { return base == BaseType::Float && !isArray(); }
    bool isString() const { return base == BaseType::String && !isArray(); }
    bool isMatrix() const { return base == BaseType::Matrix && !isArray(); }
    // color, point, vector, normal (not arrays)
    bool isTriple() const;
    // point, vector, normal
    bool isPointLike() const;
    // float or a triple: the types arithmetic applies to
    bool isNumeric() const { return isFloat() || isTriple(); }
    Type element() const { return {base, -1}; }

    bool operator==(const Type&) const = default;
};

// How many floats a value of the type is on the GPU: 3 for a triple, 16 for
// a matrix, 1 for a float or a string (its id).
int gpuFloatCount(BaseType b);

// "float", "color", "point[4]", "float[]"
std::string typeName(Type t);
const char* baseTypeName(BaseType b);
const char* variabilityName(Variability v);

inline Variability join(Variability a, Variability b) {
    return (a == Variability::Varying || b == Variability::Varying) ? Variability::Varying
                                                                    : Variability::Uniform;
}

// How well a value of type `from` fits where `to` is wanted; lower is better.
enum class Conversion : uint8_t {
    Exact = 0,
    PointLike = 1,    // point <-> vector <-> normal
    FloatToTriple = 2,  // one float promotes to any triple, and to a matrix (f * identity)
    None = 255,
};

// RSL's implicit conversions: one float promotes to any triple (and to matrix);
// point, vector and normal convert to each other; color and point do not.
// Arrays convert only to the same element type, and a fixed length fits an
// unspecified length.
Conversion conversion(Type from, Type to);
inline bool convertible(Type from, Type to) { return conversion(from, to) != Conversion::None; }

}  // namespace shadetree::sl
