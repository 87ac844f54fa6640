// The one table of RSL's built-in functions. The checker resolves calls
// against it, the back end emits calls through it, and the GLSL prelude
// (glsl_prelude/, one file per family) implements each entry.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/basic/types.h"
#include "compiler/builtin_id.h"

namespace shadetree::sl {

// The colour spaces of colour casts and ctransform (RISpec 3.2, section 15.3), by name: the one
// list the checker, bind-time evaluation and the GLSL string ids take them from.
enum class ColorSpace : uint8_t { rgb, hsv, hsl, XYZ, xyY, YIQ };
inline constexpr std::string_view kColorSpaceNames[] = {"rgb", "hsv", "hsl", "XYZ", "xyY", "YIQ"};
std::optional<ColorSpace> colorSpaceNamed(std::string_view name);

// Which prelude file implements the function.
enum class BuiltinFamily : uint8_t {
    Math, Noise, Geometry, Color, Matrix, String, Lighting, Texture, Message, Raytrace,
};
const char* builtinFamilyName(BuiltinFamily f);

enum BuiltinFlag : uint32_t {
    kNoFlags = 0,
    kDerivatives = 1u << 0,     // takes derivatives (Du, texture, area, ...): warn under varying control flow
    kLightLoopOnly = 1u << 1,   // only inside an illuminance loop (lightsource)
    kRaytrace = 1u << 2,        // needs ray tracing: a rasterizer answers with a fallback, with a warning
    kAlwaysVarying = 1u << 3,   // the result is varying whatever the arguments (random, diffuse, ...)
    kTextureName = 1u << 4,     // first argument is a texture name that may carry a [channel]
    kDeprecated = 1u << 5,      // RISpec 3.1 legacy (bump, ...)
    kSurfaceOnly = 1u << 6,     // only where lights are gathered: surface and volume shaders (diffuse, ...)
    kLightOnly = 1u << 7,       // only in light shaders (surface() message passing, ...)
    kBaking = 1u << 8,          // reads or writes a bake file or point cloud: no baking pass here, a warning
    kBindTime = 1u << 9,        // computed at bind time (bindtime.cpp) when its arguments are known there
};

// The most values a built-in takes in one array argument, or in one list of values (spline's):
// the prelude holds them as T[kMaxBuiltinArray] (glsl_abi.h). The checker says where a call
// passes more.
inline constexpr int kMaxBuiltinArray = 64;

// How arguments past the fixed ones are taken.
enum class Rest : uint8_t {
    None,       // exactly the fixed parameters
    SameType,   // more of the last fixed parameter's type: min(a, b, c, ...)
    Any,        // any values: printf, format
    Pairs,      // "name", value pairs: texture(..., "blur", 0.1, "width", 2)
};

struct BuiltinParam {
    Type type;
    bool isOutput = false;
    bool anyType = false;  // `output` of any type (surface("Kd", x), attribute(...))
};

// A "name", value option of a `params` built-in (texture's "blur", filterstep's "width"): the
// type of its value and the members of the prelude's options struct it sets. An option with no
// member is accepted and has no effect here (ray tracing's "label", "maxdist", ...).
struct BuiltinOption {
    std::string_view name;
    BaseType type;
    std::array<std::string_view, 2> members;
    bool takes(const Type& value) const {
        return type == BaseType::Float ? value.isFloat() : type == BaseType::String ? value.isString() : true;
    }
};

// The options a `params` built-in takes, and the prelude's struct they fill.
struct BuiltinOptionSet {
    struct Member {
        std::string_view name;
        std::string_view glslDefault;  // its value where no option sets it
    };
    std::string_view structName;
    std::vector<Member> members;  // the struct's members, in order
    std::vector<BuiltinOption> options;
    const BuiltinOption* find(std::string_view name) const;
};

struct BuiltinFunction;

struct BuiltinOverload {
    const BuiltinFunction* function = nullptr;
    Type result;
    std::vector<BuiltinParam> params;
    Rest rest = Rest::None;
    std::string signature;  // as written in the table after expansion, e.g. "color noise(point)"
    std::string implicitGlobals;  // globals this overload reads without being passed them ("s t")
};

struct BuiltinFunction {
    BuiltinId id = BuiltinId::Count;
    std::string name;
    BuiltinFamily family;
    uint32_t flags = 0;
    std::vector<BuiltinOverload> overloads;  // table order: the first is the default when context does not choose
    std::string implicitGlobals;  // the default of its overloads' implicitGlobals, space separated ("P N")
    const BuiltinOptionSet* options = nullptr;  // what its `params` may name (none: they name channels, or nothing)
    bool has(BuiltinFlag f) const { return (flags & f) != 0; }
};

// Named constants (PI).
struct BuiltinConstant {
    std::string_view name;
    double value;
};

class BuiltinTable {
public:
    BuiltinTable();
    const BuiltinFunction* find(std::string_view name) const;
    const BuiltinFunction& get(BuiltinId id) const { return functions_[byId_[size_t(id)]]; }
    const BuiltinConstant* findConstant(std::string_view name) const;
    std::span<const BuiltinFunction> functions() const { return functions_; }
    // Malformed or conflicting signature strings found while building the table
    // (a programming error: the table skips them, and its test asserts none).
    std::span<const std::string> errors() const { return errors_; }

private:
    std::vector<BuiltinFunction> functions_;
    std::vector<size_t> byId_;  // each id's index in functions_
    std::vector<std::string> errors_;
};

// Parses one signature of the table's mini-language (see builtins.cpp), e.g.
// "T min(T, T, T...)", into its expanded overloads (function left null). On a
// malformed string returns no overloads and sets *error.
std::vector<BuiltinOverload> parseBuiltinSignature(std::string_view signature, std::string* error);

// The immutable table, built on first use.
const BuiltinTable& builtinTable();

}  // namespace shadetree::sl
