// The built-in function table: its signature strings parse, it covers the
// checklist of rsl-reference.md, and the overloads have the shapes the checker
// and the back end rely on.
#include "compiler/frontend/builtins.h"

#include <gtest/gtest.h>

#include <regex>

#include "compiler/backend/prelude.h"
#include "compiler/glsl_abi.h"

#include <cmath>
#include <optional>
#include <set>
#include <sstream>

namespace shadetree::sl {
namespace {

const Type F = Type::scalar(BaseType::Float);
const Type Str = Type::scalar(BaseType::String);
const Type Col = Type::scalar(BaseType::Color);
const Type Pt = Type::scalar(BaseType::Point);
const Type Vec = Type::scalar(BaseType::Vector);
const Type Nrm = Type::scalar(BaseType::Normal);
const Type Mat = Type::scalar(BaseType::Matrix);
const Type Void = Type::scalar(BaseType::Void);

const BuiltinFunction& fn(std::string_view name) {
    const BuiltinFunction* f = builtinTable().find(name);
    EXPECT_NE(f, nullptr) << name;
    static const BuiltinFunction kNone{};
    return f ? *f : kNone;
}

std::vector<Type> paramTypes(const BuiltinOverload& o) {
    std::vector<Type> types;
    for (const BuiltinParam& p : o.params) types.push_back(p.type);
    return types;
}

// The overload with exactly these result and parameter types, or null.
const BuiltinOverload* overload(std::string_view name, Type result, const std::vector<Type>& params) {
    for (const BuiltinOverload& o : fn(name).overloads)
        if (o.result == result && paramTypes(o) == params) return &o;
    return nullptr;
}

// A small stand-in for the checker's overload resolution: the cost of each
// argument's conversion, summed; the cheapest overload wins, the first one on a
// tie; `expected`, when given, keeps only the overloads with that result.
std::optional<int> callCost(const BuiltinOverload& o, const std::vector<Type>& args) {
    if (args.size() < o.params.size()) return std::nullopt;
    if (o.rest == Rest::None && args.size() != o.params.size()) return std::nullopt;
    int cost = 0;
    auto add = [&](Type from, Type to) {
        Conversion c = conversion(from, to);
        if (c == Conversion::None) return false;
        cost += static_cast<int>(c);
        return true;
    };
    for (size_t i = 0; i < o.params.size(); ++i)
        if (!o.params[i].anyType && !add(args[i], o.params[i].type)) return std::nullopt;
    for (size_t i = o.params.size(); i < args.size(); ++i) {
        switch (o.rest) {
            case Rest::None: return std::nullopt;
            case Rest::SameType:
                if (!add(args[i], o.params.back().type)) return std::nullopt;
                break;
            case Rest::Any: break;
            case Rest::Pairs:
                if ((i - o.params.size()) % 2 == 0 && !args[i].isString()) return std::nullopt;
                break;
        }
    }
    if (o.rest == Rest::Pairs && (args.size() - o.params.size()) % 2 != 0) return std::nullopt;
    return cost;
}

const BuiltinOverload* resolve(std::string_view name, const std::vector<Type>& args,
                               std::optional<Type> expected = std::nullopt) {
    const BuiltinFunction* f = builtinTable().find(name);
    if (!f) return nullptr;
    const BuiltinOverload* best = nullptr;
    int bestCost = 0;
    for (const BuiltinOverload& o : f->overloads) {
        if (expected && !(o.result == *expected)) continue;
        auto cost = callCost(o, args);
        if (cost && (!best || *cost < bestCost)) {
            best = &o;
            bestCost = *cost;
        }
    }
    return best;
}

TEST(BuiltinTable, EverySignatureParses) {
    std::ostringstream all;
    for (const std::string& e : builtinTable().errors()) all << e << "\n";
    EXPECT_TRUE(builtinTable().errors().empty()) << all.str();
}

TEST(BuiltinTable, EntriesAreConsistent) {
    std::set<std::string> names;
    for (const BuiltinFunction& f : builtinTable().functions()) {
        EXPECT_TRUE(names.insert(f.name).second) << f.name << " listed twice";
        EXPECT_FALSE(f.overloads.empty()) << f.name;
        EXPECT_STRNE(builtinFamilyName(f.family), "") << f.name;
        for (const BuiltinOverload& o : f.overloads) {
            EXPECT_EQ(o.function, &f) << o.signature;
            EXPECT_FALSE(o.result.isError()) << o.signature;
            EXPECT_FALSE(o.result.isArray()) << o.signature;
            EXPECT_NE(o.signature.find(" " + f.name + "("), std::string::npos) << o.signature;
            // Placeholders are all expanded in the stored text.
            for (const char* ph : {"(T", " T ", "(C", "(V", "(S", " S "})
                EXPECT_EQ(o.signature.find(ph), std::string::npos) << o.signature;
            for (const BuiltinParam& p : o.params) {
                if (p.anyType) {
                    EXPECT_TRUE(p.isOutput) << o.signature;
                } else {
                    EXPECT_FALSE(p.type.isError() || p.type.isVoid()) << o.signature;
                }
            }
            if (o.rest == Rest::SameType) {
                EXPECT_FALSE(o.params.empty()) << o.signature;
            }
            // A signature string read back gives the same overload.
            std::string error;
            auto again = parseBuiltinSignature(o.signature, &error);
            ASSERT_EQ(again.size(), 1u) << o.signature << ": " << error;
            EXPECT_EQ(again[0].signature, o.signature);
            EXPECT_EQ(again[0].result, o.result);
            EXPECT_EQ(paramTypes(again[0]), paramTypes(o));
            EXPECT_EQ(again[0].rest, o.rest);
        }
    }
    EXPECT_GE(names.size(), 93u);
}

// Every built-in that rsl-reference.md names in its "Built-in functions" and
// "Extensions" sections (gather is a statement, PI a constant).
TEST(BuiltinTable, CoversTheChecklist) {
    const char* kChecklist[] = {
        // Math
        "radians", "degrees", "sin", "asin", "cos", "acos", "tan", "atan", "pow", "exp", "sqrt",
        "inversesqrt", "log", "mod", "abs", "sign", "min", "max", "clamp", "mix", "floor", "ceil",
        "round", "step", "smoothstep", "filterstep", "spline", "Du", "Dv", "Deriv", "random",
        "noise", "pnoise", "cellnoise",
        // Geometric
        "xcomp", "ycomp", "zcomp", "setxcomp", "setycomp", "setzcomp", "length", "normalize",
        "distance", "ptlined", "rotate", "area", "faceforward", "reflect", "refract", "fresnel",
        "transform", "vtransform", "ntransform", "depth", "calculatenormal",
        // Color and matrix
        "comp", "setcomp", "ctransform", "determinant", "translate", "scale",
        // String
        "concat", "printf", "format", "match",
        // Shading
        "ambient", "diffuse", "specular", "specularbrdf", "phong", "trace",
        // Texture
        "texture", "environment", "shadow", "textureinfo", "bump",
        // Message passing and info
        "surface", "displacement", "atmosphere", "lightsource", "incident", "opposite",
        "attribute", "option", "rendererinfo", "shadername",
        // Extensions
        "occlusion", "indirectdiffuse", "visibility", "raylevel", "isshadowray", "texture3d",
        "bake3d",
    };
    for (const char* name : kChecklist) EXPECT_NE(builtinTable().find(name), nullptr) << name;
}

TEST(BuiltinTable, FindUnknownAndConstants) {
    EXPECT_EQ(builtinTable().find("nosuchfunction"), nullptr);
    EXPECT_EQ(builtinTable().find(""), nullptr);
    EXPECT_EQ(builtinTable().find("Noise"), nullptr);  // names are case-sensitive
    EXPECT_EQ(builtinTable().find("gather"), nullptr);  // a statement
    const BuiltinConstant* pi = builtinTable().findConstant("PI");
    ASSERT_NE(pi, nullptr);
    EXPECT_DOUBLE_EQ(pi->value, std::acos(-1.0));
    EXPECT_EQ(builtinTable().findConstant("E"), nullptr);
    EXPECT_EQ(&builtinTable(), &builtinTable());
}

TEST(BuiltinTable, FamilyNames) {
    EXPECT_STREQ(builtinFamilyName(BuiltinFamily::Noise), "noise");
    EXPECT_STREQ(builtinFamilyName(BuiltinFamily::Raytrace), "raytrace");
    EXPECT_EQ(fn("noise").family, BuiltinFamily::Noise);
    EXPECT_EQ(fn("texture").family, BuiltinFamily::Texture);
    EXPECT_EQ(fn("diffuse").family, BuiltinFamily::Lighting);
    EXPECT_EQ(fn("surface").family, BuiltinFamily::Message);
    EXPECT_EQ(fn("occlusion").family, BuiltinFamily::Raytrace);
    EXPECT_EQ(fn("determinant").family, BuiltinFamily::Matrix);
    EXPECT_EQ(fn("concat").family, BuiltinFamily::String);
}

TEST(BuiltinTable, NoiseOverloads) {
    for (const char* name : {"noise", "cellnoise"}) {
        const BuiltinFunction& f = fn(name);
        EXPECT_EQ(f.overloads.size(), 16u) << name;  // 4 results x 4 argument forms
        for (Type r : {F, Col, Pt, Vec}) {
            EXPECT_NE(overload(name, r, {F}), nullptr) << name;
            EXPECT_NE(overload(name, r, {F, F}), nullptr) << name;
            EXPECT_NE(overload(name, r, {Pt}), nullptr) << name;
            EXPECT_NE(overload(name, r, {Pt, F}), nullptr) << name;
        }
        EXPECT_EQ(f.overloads.front().result, F) << name;
    }
    EXPECT_EQ(fn("noise").overloads.front().signature, "float noise(float v)");
    // The default for each argument form is float; a cast picks another.
    EXPECT_EQ(resolve("noise", {Pt})->result, F);
    EXPECT_EQ(resolve("noise", {Vec})->result, F);
    EXPECT_EQ(resolve("noise", {Pt}, Col)->signature, "color noise(point pt)");
    EXPECT_EQ(resolve("noise", {F})->params[0].type, F);  // float beats float->point
    EXPECT_EQ(resolve("noise", {Pt, F}, Vec)->signature, "vector noise(point pt, float t)");

    const BuiltinFunction& p = fn("pnoise");
    EXPECT_EQ(p.overloads.size(), 16u);
    for (Type r : {F, Col, Pt, Vec}) {
        EXPECT_NE(overload("pnoise", r, {F, F}), nullptr);
        EXPECT_NE(overload("pnoise", r, {F, F, F, F}), nullptr);
        EXPECT_NE(overload("pnoise", r, {Pt, Pt}), nullptr);
        EXPECT_NE(overload("pnoise", r, {Pt, F, Pt, F}), nullptr);
    }
    EXPECT_EQ(p.overloads.front().result, F);

    const BuiltinFunction& r = fn("random");
    ASSERT_EQ(r.overloads.size(), 3u);
    EXPECT_EQ(r.overloads[0].result, F);
    EXPECT_TRUE(r.overloads[0].params.empty());
    EXPECT_NE(overload("random", Col, {}), nullptr);
    EXPECT_NE(overload("random", Pt, {}), nullptr);
}

TEST(BuiltinTable, TextureOverloads) {
    const BuiltinFunction& t = fn("texture");
    EXPECT_EQ(t.overloads.size(), 6u);  // {s,t | 8 coordinates | none} x {float, color}
    EXPECT_EQ(t.overloads.front().result, F);
    for (const BuiltinOverload& o : t.overloads) {
        EXPECT_EQ(o.rest, Rest::Pairs) << o.signature;
        EXPECT_EQ(o.params.front().type, Str) << o.signature;
    }
    for (Type r : {F, Col}) {
        EXPECT_NE(overload("texture", r, {Str}), nullptr);
        EXPECT_NE(overload("texture", r, {Str, F, F}), nullptr);
        EXPECT_NE(overload("texture", r, {Str, F, F, F, F, F, F, F, F}), nullptr);
    }
    EXPECT_TRUE(t.has(kTextureName));
    EXPECT_TRUE(t.has(kDerivatives));
    // Only the form without coordinates reads the globals s and t.
    EXPECT_EQ(overload("texture", F, {Str})->implicitGlobals, "s t");
    EXPECT_EQ(overload("texture", Col, {Str})->implicitGlobals, "s t");
    EXPECT_EQ(overload("texture", Col, {Str, F, F})->implicitGlobals, "");
    // texture(name, s, t) and texture(name, "blur", b) are told apart by the pairs.
    EXPECT_EQ(resolve("texture", {Str, F, F})->params.size(), 3u);
    EXPECT_EQ(resolve("texture", {Str, Str, F})->params.size(), 1u);
    EXPECT_EQ(resolve("texture", {Str, F, F, Str, F, Str, F})->params.size(), 3u);
    EXPECT_EQ(resolve("texture", {Str, F, F, Str}), nullptr);  // a name without a value

    for (const char* name : {"environment", "shadow"}) {
        const BuiltinFunction& f = fn(name);
        EXPECT_EQ(f.overloads.size(), 4u) << name;
        EXPECT_EQ(f.overloads.front().result, F) << name;
        EXPECT_TRUE(f.has(kTextureName) && f.has(kDerivatives)) << name;
        for (const BuiltinOverload& o : f.overloads) EXPECT_EQ(o.rest, Rest::Pairs) << o.signature;
    }
    EXPECT_NE(overload("environment", Col, {Str, Vec, Vec, Vec, Vec}), nullptr);
    EXPECT_NE(overload("shadow", F, {Str, Pt}), nullptr);
    EXPECT_NE(overload("shadow", Col, {Str, Pt, Pt, Pt, Pt}), nullptr);

    const BuiltinOverload& info = fn("textureinfo").overloads.at(0);
    EXPECT_EQ(info.result, F);
    ASSERT_EQ(info.params.size(), 3u);
    EXPECT_TRUE(info.params[2].anyType && info.params[2].isOutput);

    const BuiltinFunction& bump = fn("bump");
    EXPECT_TRUE(bump.has(kDeprecated));
    EXPECT_TRUE(bump.has(kTextureName));
    EXPECT_EQ(bump.overloads.size(), 3u);
    EXPECT_NE(overload("texture3d", F, {Str, Pt, Nrm}), nullptr);
    EXPECT_NE(overload("bake3d", F, {Str, Str, Pt, Nrm}), nullptr);
}

TEST(BuiltinTable, FresnelOutputs) {
    const BuiltinFunction& f = fn("fresnel");
    ASSERT_EQ(f.overloads.size(), 2u);
    const BuiltinOverload& shortForm = f.overloads[0];
    const BuiltinOverload& longForm = f.overloads[1];
    EXPECT_EQ(shortForm.result, Void);
    EXPECT_EQ(paramTypes(shortForm), (std::vector<Type>{Vec, Nrm, F, F, F}));
    EXPECT_EQ(paramTypes(longForm), (std::vector<Type>{Vec, Nrm, F, F, F, Vec, Vec}));
    for (size_t i = 0; i < longForm.params.size(); ++i)
        EXPECT_EQ(longForm.params[i].isOutput, i >= 3) << i;
    EXPECT_EQ(shortForm.signature,
              "void fresnel(vector I, normal N, float eta, output float Kr, output float Kt)");
}

TEST(BuiltinTable, MinMaxTakeMoreOfTheSameType) {
    for (const char* name : {"min", "max"}) {
        const BuiltinFunction& f = fn(name);
        EXPECT_EQ(f.overloads.size(), 5u) << name;  // float and each triple
        for (const BuiltinOverload& o : f.overloads) {
            EXPECT_EQ(o.rest, Rest::SameType) << o.signature;
            ASSERT_EQ(o.params.size(), 2u) << o.signature;
            EXPECT_EQ(o.params[0].type, o.result);
            EXPECT_EQ(o.params[1].type, o.result);
        }
        EXPECT_EQ(f.overloads.front().signature, std::string("float ") + name + "(float a, float b, float...)");
    }
    EXPECT_EQ(resolve("max", {F, F, F, F})->result, F);
    EXPECT_EQ(resolve("min", {Col, F, Col})->result, Col);
    EXPECT_EQ(resolve("max", {F}), nullptr);
    EXPECT_EQ(resolve("min", {Col, Pt}), nullptr);  // color and point do not mix
    EXPECT_EQ(fn("concat").overloads.at(0).rest, Rest::SameType);
}

TEST(BuiltinTable, TransformForms) {
    struct Form {
        const char* name;
        Type t;
    };
    for (Form form : {Form{"transform", Pt}, Form{"vtransform", Vec}, Form{"ntransform", Nrm}}) {
        const BuiltinFunction& f = fn(form.name);
        EXPECT_EQ(f.overloads.size(), 4u) << form.name;
        EXPECT_NE(overload(form.name, form.t, {Str, form.t}), nullptr) << form.name;
        EXPECT_NE(overload(form.name, form.t, {Str, Str, form.t}), nullptr) << form.name;
        EXPECT_NE(overload(form.name, form.t, {Mat, form.t}), nullptr) << form.name;
        EXPECT_NE(overload(form.name, form.t, {Str, Mat, form.t}), nullptr) << form.name;
    }
    // A vector given to transform() converts to point.
    EXPECT_EQ(resolve("transform", {Str, Vec})->result, Pt);
    EXPECT_EQ(fn("ctransform").overloads.size(), 2u);
    EXPECT_NE(overload("ctransform", Col, {Str, Str, Col}), nullptr);
}

TEST(BuiltinTable, SplineForms) {
    const BuiltinFunction& s = fn("spline");
    EXPECT_EQ(s.overloads.size(), 16u);  // 4 forms x float/color/point/vector
    EXPECT_EQ(s.overloads.front().result, F);
    for (Type r : {F, Col, Pt, Vec}) {
        const BuiltinOverload* value = overload("spline", r, {F, r, r, r, r});
        ASSERT_NE(value, nullptr);
        EXPECT_EQ(value->rest, Rest::SameType);
        const BuiltinOverload* basis = overload("spline", r, {Str, F, r, r, r, r});
        ASSERT_NE(basis, nullptr);
        EXPECT_EQ(basis->rest, Rest::SameType);
        const BuiltinOverload* array = overload("spline", r, {F, Type::array(r.base, 0)});
        ASSERT_NE(array, nullptr);
        EXPECT_EQ(array->rest, Rest::None);
        EXPECT_NE(overload("spline", r, {Str, F, Type::array(r.base, 0)}), nullptr);
    }
    // aachecker.sl: six colour knots, context colour.
    EXPECT_EQ(resolve("spline", {F, Col, Col, Col, Col, Col, Col})->result, Col);
    // A fixed-size array fits the unsized formal.
    EXPECT_EQ(resolve("spline", {Str, F, Type::array(BaseType::Float, 6)})->result, F);
    EXPECT_EQ(resolve("spline", {F, F, F, F}), nullptr);  // fewer than four knots
}

TEST(BuiltinTable, RestKinds) {
    const BuiltinOverload& p = fn("printf").overloads.at(0);
    EXPECT_EQ(p.rest, Rest::Any);
    EXPECT_EQ(p.result, Void);
    EXPECT_EQ(p.signature, "void printf(string pattern, ...)");
    EXPECT_EQ(fn("format").overloads.at(0).rest, Rest::Any);
    EXPECT_EQ(fn("format").overloads.at(0).result, Str);
    EXPECT_NE(resolve("printf", {Str, F, Pt, Col, Str}), nullptr);
    for (const char* name : {"texture", "filterstep", "occlusion", "indirectdiffuse", "texture3d"})
        for (const BuiltinOverload& o : fn(name).overloads) EXPECT_EQ(o.rest, Rest::Pairs) << o.signature;
    EXPECT_EQ(resolve("filterstep", {F, F, Str, F})->params.size(), 2u);
    EXPECT_EQ(resolve("filterstep", {F, F, F})->params.size(), 3u);
}

TEST(BuiltinTable, Flags) {
    for (const char* name : {"Du", "Dv", "Deriv", "area", "calculatenormal", "texture", "environment",
                             "shadow", "filterstep", "bump"})
        EXPECT_TRUE(fn(name).has(kDerivatives)) << name;
    for (const char* name : {"noise", "sin", "transform", "depth", "diffuse"})
        EXPECT_FALSE(fn(name).has(kDerivatives)) << name;

    EXPECT_TRUE(fn("lightsource").has(kLightLoopOnly));
    EXPECT_FALSE(fn("surface").has(kLightLoopOnly));

    for (const char* name : {"occlusion", "indirectdiffuse", "visibility", "raylevel", "isshadowray", "trace"})
        EXPECT_TRUE(fn(name).has(kRaytrace)) << name;
    EXPECT_FALSE(fn("environment").has(kRaytrace));  // "raytrace" maps are the checker's call

    for (const char* name : {"random", "ambient", "diffuse", "specular", "phong", "trace", "occlusion",
                             "indirectdiffuse", "area"})
        EXPECT_TRUE(fn(name).has(kAlwaysVarying)) << name;
    for (const char* name : {"noise", "depth", "Du", "texture", "sin"})
        EXPECT_FALSE(fn(name).has(kAlwaysVarying)) << name;

    for (const char* name : {"ambient", "diffuse", "specular", "phong"})
        EXPECT_TRUE(fn(name).has(kSurfaceOnly)) << name;
    EXPECT_TRUE(fn("bump").has(kDeprecated));
    EXPECT_FALSE(fn("texture").has(kDeprecated));

    // Only texture-name functions carry kTextureName.
    for (const BuiltinFunction& f : builtinTable().functions())
        if (f.has(kTextureName)) {
            EXPECT_EQ(f.overloads.front().params.front().type, Str) << f.name;
        }
}

TEST(BuiltinTable, ImplicitGlobals) {
    EXPECT_EQ(fn("diffuse").implicitGlobals, "P");
    EXPECT_EQ(fn("ambient").implicitGlobals, "P");
    // Only the form without Nref faces N using Ng.
    for (const BuiltinOverload& o : fn("faceforward").overloads)
        EXPECT_EQ(o.implicitGlobals, o.params.size() == 2 ? "Ng" : "") << o.signature;
    EXPECT_EQ(fn("sin").implicitGlobals, "");
    EXPECT_EQ(fn("depth").implicitGlobals, "");
    EXPECT_EQ(fn("texture").implicitGlobals, "");  // only its form without coordinates reads s, t
    EXPECT_EQ(fn("Du").implicitGlobals, "u v");
    // Filter widths come from the arguments' own derivatives: a volume shader
    // may call shadow() or environment() without reading surface globals.
    EXPECT_EQ(fn("shadow").implicitGlobals, "");
    EXPECT_EQ(fn("environment").implicitGlobals, "");
    EXPECT_EQ(fn("filterstep").implicitGlobals, "");
    // Every name listed is a global that exists.
    const std::set<std::string> globals = {"Cs", "Os", "P", "dPdu", "dPdv", "N", "Ng", "u", "v", "du",
                                           "dv", "s", "t", "L", "Cl", "Ol", "Ps", "E", "I", "Ci",
                                           "Oi", "alpha", "ncomps", "time", "dtime", "dPdtime"};
    for (const BuiltinFunction& f : builtinTable().functions()) {
        std::istringstream in(f.implicitGlobals);
        for (std::string g; in >> g;) EXPECT_TRUE(globals.count(g)) << f.name << ": " << g;
    }
}

TEST(BuiltinTable, GeometryColorMatrix) {
    EXPECT_EQ(fn("setxcomp").overloads.size(), 3u);
    for (const BuiltinOverload& o : fn("setxcomp").overloads) {
        EXPECT_TRUE(o.params[0].isOutput) << o.signature;
        EXPECT_FALSE(o.params[1].isOutput) << o.signature;
        EXPECT_EQ(o.result, Void);
    }
    EXPECT_EQ(resolve("normalize", {Nrm})->result, Nrm);
    EXPECT_EQ(resolve("normalize", {Vec})->result, Vec);
    EXPECT_EQ(resolve("faceforward", {Nrm, Vec})->result, Nrm);
    EXPECT_NE(overload("faceforward", Vec, {Vec, Vec, Vec}), nullptr);
    EXPECT_EQ(resolve("comp", {Col, F})->params[0].type, Col);
    EXPECT_EQ(resolve("comp", {Mat, F, F})->result, F);
    EXPECT_EQ(resolve("setcomp", {Mat, F, F, F})->result, Void);
    EXPECT_TRUE(resolve("setcomp", {Col, F, F})->params[0].isOutput);
    EXPECT_EQ(resolve("rotate", {Pt, F, Pt, Pt})->result, Pt);
    EXPECT_EQ(resolve("rotate", {Mat, F, Vec})->result, Mat);
    EXPECT_EQ(resolve("mix", {Col, Col, F})->signature, "color mix(color x, color y, float alpha)");
    EXPECT_EQ(resolve("mix", {Col, Col, Col})->params[2].type, Col);
    EXPECT_EQ(fn("mix").overloads.size(), 9u);  // T,T,float (5) and C,C,C (4)
    EXPECT_EQ(resolve("trace", {Pt, Vec})->result, Col);  // RISpec's trace is colour
    EXPECT_EQ(resolve("shadername", {})->result, Str);
    EXPECT_EQ(resolve("shadername", {Str})->result, Str);
}

// Every call the reference scenes' shaders make resolves, with the result type
// their context needs.
TEST(BuiltinTable, ReferenceShaderCallsResolve) {
    struct Call {
        const char* name;
        std::vector<Type> args;
        std::optional<Type> expected;
        Type result;
    };
    const std::vector<Call> calls = {
        {"max", {F, F}, {}, F},                    // aachecker
        {"abs", {F}, {}, F},
        {"Du", {F}, {}, F},
        {"Dv", {F}, {}, F},
        {"floor", {F}, {}, F},
        {"smoothstep", {F, F, F}, {}, F},
        {"mix", {F, F, F}, {}, F},
        {"mod", {F, F}, {}, F},
        {"spline", {F, Col, Col, Col, Col, Col, Col}, Col, Col},
        {"mix", {Col, Col, F}, {}, Col},
        {"faceforward", {Nrm, Vec}, {}, Nrm},
        {"normalize", {Nrm}, {}, Nrm},
        {"ambient", {}, {}, Col},
        {"diffuse", {Nrm}, {}, Col},
        {"sqrt", {F}, {}, F},                      // bumpy
        {"texture", {Str, F, F}, F, F},
        {"calculatenormal", {Pt}, {}, Nrm},
        {"lightsource", {Str, F}, {}, F},          // catsurface
        {"normalize", {Vec}, {}, Vec},
        {"pow", {F, F}, {}, F},
        {"clamp", {F, F, F}, {}, F},               // depthcue
        {"depth", {Pt}, {}, F},
        {"mix", {Col, Col, F}, {}, Col},
        {"exp", {F}, {}, F},                       // fog
        {"length", {Vec}, {}, F},
        {"specular", {Nrm, Vec, F}, {}, Col},      // metal
        {"transform", {Str, Pt}, {}, Pt},          // noisy
        {"noise", {Pt}, F, F},
        {"cellnoise", {Pt}, Col, Col},
        {"pnoise", {Pt, Pt}, F, F},
        {"noise", {Pt}, Col, Col},
        {"texture", {Str, F, F}, Col, Col},        // paintedplastic
        {"sin", {F}, {}, F},                       // ridges
        {"radians", {F}, {}, F},                   // shadowspot, spotlight
        {"cos", {F}, {}, F},
        {"shadow", {Str, Pt, Str, F, Str, F, Str, F}, {}, F},
        {"reflect", {Vec, Nrm}, {}, Vec},          // shinymetal
        {"vtransform", {Str, Vec}, {}, Vec},
        {"environment", {Str, Vec}, Col, Col},
        {"xcomp", {Pt}, {}, F},                    // spaces
        {"ycomp", {Pt}, {}, F},
        {"zcomp", {Pt}, {}, F},
        {"ntransform", {Str, Nrm}, {}, Nrm},
        {"xcomp", {Nrm}, {}, F},
        {"comp", {Col, F}, {}, F},                 // userfuncs
    };
    for (const Call& c : calls) {
        const BuiltinOverload* o = resolve(c.name, c.args, c.expected);
        ASSERT_NE(o, nullptr) << c.name;
        EXPECT_EQ(o->result, c.result) << o->signature;
    }
}

TEST(SignatureParser, ExpandsPlaceholders) {
    std::string error;
    auto v = parseBuiltinSignature("float xcomp(V p)", &error);
    ASSERT_EQ(v.size(), 3u) << error;
    EXPECT_EQ(v[0].signature, "float xcomp(point p)");
    EXPECT_EQ(v[1].params[0].type, Vec);
    EXPECT_EQ(v[2].params[0].type, Nrm);

    auto t = parseBuiltinSignature("T f(T, T...)", &error);
    ASSERT_EQ(t.size(), 5u) << error;
    EXPECT_EQ(t[1].signature, "color f(color, color...)");
    EXPECT_EQ(t[1].rest, Rest::SameType);

    // Distinct placeholders multiply; the same one is one choice.
    EXPECT_EQ(parseBuiltinSignature("S f(V)", &error).size(), 12u);
    EXPECT_EQ(parseBuiltinSignature("C f(C, C, C)", &error).size(), 4u);

    auto a = parseBuiltinSignature("float f(output any x, float[] w, params)", &error);
    ASSERT_EQ(a.size(), 1u) << error;
    EXPECT_TRUE(a[0].params[0].anyType && a[0].params[0].isOutput);
    EXPECT_EQ(a[0].params[1].type, Type::array(BaseType::Float, 0));
    EXPECT_EQ(a[0].rest, Rest::Pairs);
    EXPECT_EQ(a[0].signature, "float f(output any x, float[] w, params)");

    auto n = parseBuiltinSignature("  color   g ( )  ", &error);
    ASSERT_EQ(n.size(), 1u) << error;
    EXPECT_EQ(n[0].signature, "color g()");
    EXPECT_EQ(parseBuiltinSignature("void h(string, ...)", &error).at(0).rest, Rest::Any);
}

TEST(SignatureParser, RejectsMalformedSignatures) {
    const char* kBad[] = {
        "",                              // empty
        "float",                         // no name
        "float f",                       // no parameter list
        "float f(",                      // unterminated
        "float f(float",                 // unterminated
        "float f(float,)",               // missing parameter
        "float f(float) extra",          // trailing tokens
        "flaot f(float)",                // unknown type
        "float f(flaot)",                // unknown type
        "float f(void)",                 // void parameter
        "float[] f(float)",              // array result
        "float f(float[)",               // bad array
        "float f(any)",                  // any without output
        "float f(float..., float)",      // rest not last
        "float f(..., float)",           // rest not last
        "float f(params, float)",        // rest not last
        "float f(float...)",             // SameType without a parameter
        "float f(float, color...)",      // SameType of another type
        "float f(output float, output float...)",  // output rest
        "float f(float; float)",         // RSL's ';' is not the table's separator
        "float f(float a b)",            // two names
    };
    for (const char* bad : kBad) {
        std::string error;
        EXPECT_TRUE(parseBuiltinSignature(bad, &error).empty()) << "accepted: " << bad;
        EXPECT_FALSE(error.empty()) << bad;
    }
}

// builtin_ids.def and the table list the same functions: each id leads to the entry of its name.
TEST(BuiltinTable, EveryIdNamesItsEntry) {
    const BuiltinTable& table = builtinTable();
    ASSERT_TRUE(table.errors().empty()) << table.errors()[0];
    std::set<BuiltinId> seen;
    for (const BuiltinFunction& f : table.functions()) {
        ASSERT_NE(f.id, BuiltinId::Count) << f.name;
        EXPECT_EQ(&table.get(f.id), &f) << f.name;
        seen.insert(f.id);
    }
    EXPECT_EQ(seen.size(), size_t(BuiltinId::Count));
    EXPECT_EQ(table.get(BuiltinId::shadow).name, "shadow");
    EXPECT_EQ(table.get(BuiltinId::calculatenormal).name, "calculatenormal");
}

// An options set's members are the prelude struct's fields, in order ("filter" is filterName
// there: a GLSL reserved word), and the functions that fill the struct share one set.
TEST(BuiltinTable, OptionSetsAreThePreludesStructs) {
    for (const char* name : {"texture", "environment", "shadow", "bump", "filterstep"}) {
        const BuiltinOptionSet* set = fn(name).options;
        ASSERT_NE(set, nullptr) << name;
        const std::string prelude(preludeSource(fn(name).family));
        std::smatch m;
        ASSERT_TRUE(std::regex_search(prelude, m, std::regex("struct " + std::string(set->structName) + R"(\s*\{([^}]*)\})")))
            << name;
        std::vector<std::string> fields;
        const std::string body = m[1];
        const std::regex field(R"((float|int)\s+([^;]+);)");
        for (auto it = std::sregex_iterator(body.begin(), body.end(), field); it != std::sregex_iterator(); ++it) {
            std::stringstream names((*it)[2].str());
            for (std::string f; std::getline(names, f, ',');) {
                f.erase(0, f.find_first_not_of(' '));
                fields.push_back(f == "filterName" ? "filter" : f);
            }
        }
        std::vector<std::string> members;
        for (const BuiltinOptionSet::Member& m : set->members) {
            members.emplace_back(m.name);
            EXPECT_FALSE(m.glslDefault.empty()) << name << " " << m.name;
        }
        EXPECT_EQ(fields, members) << name;
        for (const BuiltinOption& o : set->options)
            for (std::string_view member : o.members)
                if (!member.empty())
                    EXPECT_NE(std::find(members.begin(), members.end(), member), members.end()) << name << " " << o.name;
    }
    EXPECT_EQ(fn("texture").options, fn("shadow").options);
    EXPECT_EQ(fn("texture3d").options, nullptr);  // its pairs name channels
    ASSERT_NE(fn("texture").options->find("label"), nullptr);  // ray tracing's, taken and ignored
    EXPECT_TRUE(fn("texture").options->find("label")->members[0].empty());
}

// The colour spaces have their string ids in the table's order, and names lead back to them.
TEST(BuiltinTable, ColorSpacesAreOneList) {
    const int first = predefinedStringId(kColorSpaceNames[0]);
    ASSERT_GE(first, 0);
    for (size_t k = 0; k < std::size(kColorSpaceNames); ++k) {
        EXPECT_EQ(predefinedStringId(kColorSpaceNames[k]), first + int(k)) << kColorSpaceNames[k];
        ASSERT_TRUE(colorSpaceNamed(kColorSpaceNames[k]).has_value());
        EXPECT_EQ(*colorSpaceNamed(kColorSpaceNames[k]), ColorSpace(k));
    }
    EXPECT_FALSE(colorSpaceNamed("cmyk").has_value());
}

}  // namespace
}  // namespace shadetree::sl
