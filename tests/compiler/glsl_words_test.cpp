// RSL names that are GLSL words: every GLSL 4.50 keyword, reserved word and built-in function
// name (GLSL 4.50 sections 3.6 and 8) that RSL allows as an identifier, used as a shader
// parameter, a local variable and a function name, and names GLSL reserves by their shape (gl_,
// double underscores). glslang must accept what the back end writes: a rejection is our bug.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/backend.h"
#include "test_support.h"

namespace shadetree::sl {
namespace {

// GLSL 4.50: keywords, then the words reserved for future use, then the built-in functions.
const char* const kGlslWords[] = {
    "const", "uniform", "buffer", "shared", "attribute", "varying", "coherent", "volatile", "restrict",
    "readonly", "writeonly", "atomic_uint", "layout", "centroid", "flat", "smooth", "noperspective", "patch",
    "sample", "invariant", "precise", "break", "continue", "do", "for", "while", "switch", "case", "default",
    "if", "else", "subroutine", "in", "out", "inout", "int", "void", "bool", "true", "false", "discard",
    "return", "mat2", "mat3", "mat4", "dmat2", "dmat3", "dmat4", "mat2x2", "mat2x3", "mat2x4", "dmat2x2",
    "dmat2x3", "dmat2x4", "mat3x2", "mat3x3", "mat3x4", "dmat3x2", "dmat3x3", "dmat3x4", "mat4x2", "mat4x3",
    "mat4x4", "dmat4x2", "dmat4x3", "dmat4x4", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "bvec2",
    "bvec3", "bvec4", "dvec2", "dvec3", "dvec4", "uint", "uvec2", "uvec3", "uvec4", "double", "lowp",
    "mediump", "highp", "precision", "sampler1D", "sampler2D", "sampler3D", "samplerCube", "sampler1DShadow",
    "sampler2DShadow", "samplerCubeShadow", "sampler1DArray", "sampler2DArray", "sampler1DArrayShadow",
    "sampler2DArrayShadow", "isampler1D", "isampler2D", "isampler3D", "isamplerCube", "isampler1DArray",
    "isampler2DArray", "usampler1D", "usampler2D", "usampler3D", "usamplerCube", "usampler1DArray",
    "usampler2DArray", "sampler2DRect", "sampler2DRectShadow", "isampler2DRect", "usampler2DRect",
    "samplerBuffer", "isamplerBuffer", "usamplerBuffer", "sampler2DMS", "isampler2DMS", "usampler2DMS",
    "sampler2DMSArray", "isampler2DMSArray", "usampler2DMSArray", "samplerCubeArray",
    "samplerCubeArrayShadow", "isamplerCubeArray", "usamplerCubeArray", "image1D", "iimage1D", "uimage1D",
    "image2D", "iimage2D", "uimage2D", "image3D", "iimage3D", "uimage3D", "image2DRect", "iimage2DRect",
    "uimage2DRect", "imageCube", "iimageCube", "uimageCube", "imageBuffer", "iimageBuffer", "uimageBuffer",
    "image1DArray", "iimage1DArray", "uimage1DArray", "image2DArray", "iimage2DArray", "uimage2DArray",
    "imageCubeArray", "iimageCubeArray", "uimageCubeArray", "image2DMS", "iimage2DMS", "uimage2DMS",
    "image2DMSArray", "iimage2DMSArray", "uimage2DMSArray", "struct",
    // reserved for future use
    "common", "partition", "active", "asm", "class", "union", "enum", "typedef", "template", "this",
    "resource", "goto", "inline", "noinline", "public", "static", "extern", "external", "interface", "long",
    "short", "half", "fixed", "unsigned", "superp", "input", "output", "hvec2", "hvec3", "hvec4", "fvec2",
    "fvec3", "fvec4", "sampler3DRect", "filter", "sizeof", "cast", "namespace", "using",
    // built-in functions
    "radians", "degrees", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "asinh",
    "acosh", "atanh", "pow", "exp", "log", "exp2", "log2", "sqrt", "inversesqrt", "abs", "sign", "floor",
    "trunc", "round", "roundEven", "ceil", "fract", "mod", "modf", "min", "max", "clamp", "mix", "step",
    "smoothstep", "isnan", "isinf", "floatBitsToInt", "floatBitsToUint", "intBitsToFloat", "uintBitsToFloat",
    "fma", "frexp", "ldexp", "packUnorm2x16", "packSnorm2x16", "packUnorm4x8", "packSnorm4x8",
    "unpackUnorm2x16", "unpackSnorm2x16", "unpackUnorm4x8", "unpackSnorm4x8", "packHalf2x16",
    "unpackHalf2x16", "packDouble2x32", "unpackDouble2x32", "length", "distance", "dot", "cross",
    "normalize", "faceforward", "reflect", "refract", "matrixCompMult", "outerProduct", "transpose",
    "determinant", "inverse", "lessThan", "lessThanEqual", "greaterThan", "greaterThanEqual", "equal",
    "notEqual", "any", "all", "not", "uaddCarry", "usubBorrow", "umulExtended", "imulExtended",
    "bitfieldExtract", "bitfieldInsert", "bitfieldReverse", "bitCount", "findLSB", "findMSB", "textureSize",
    "textureQueryLod", "textureQueryLevels", "textureSamples", "texture", "textureProj", "textureLod",
    "textureOffset", "texelFetch", "texelFetchOffset", "textureProjOffset", "textureLodOffset",
    "textureProjLod", "textureProjLodOffset", "textureGrad", "textureGradOffset", "textureProjGrad",
    "textureProjGradOffset", "textureGather", "textureGatherOffset", "textureGatherOffsets",
    "atomicCounterIncrement", "atomicCounterDecrement", "atomicCounter", "atomicAdd", "atomicMin",
    "atomicMax", "atomicAnd", "atomicOr", "atomicXor", "atomicExchange", "atomicCompSwap", "imageSize",
    "imageSamples", "imageLoad", "imageStore", "imageAtomicAdd", "imageAtomicMin", "imageAtomicMax",
    "imageAtomicAnd", "imageAtomicOr", "imageAtomicXor", "imageAtomicExchange", "imageAtomicCompSwap",
    "dFdx", "dFdy", "dFdxFine", "dFdyFine", "dFdxCoarse", "dFdyCoarse", "fwidth", "fwidthFine",
    "fwidthCoarse", "interpolateAtCentroid", "interpolateAtSample", "interpolateAtOffset", "noise1",
    "noise2", "noise3", "noise4", "EmitStreamVertex", "EndStreamPrimitive", "EmitVertex", "EndPrimitive",
    "barrier", "memoryBarrier", "memoryBarrierAtomicCounter", "memoryBarrierBuffer", "memoryBarrierShared",
    "memoryBarrierImage", "groupMemoryBarrier", "main",
    // reserved by their shape
    "gl_x", "gl_Position", "gl_FragCoord", "a__b", "__c",
};

// RSL's own keywords (compiler/frontend/lexer.cpp) and the RSL types: not identifiers in RSL.
const std::set<std::string> kRslReserved = {
    "float", "string", "color", "point", "vector", "normal", "matrix", "void", "uniform", "varying",
    "output", "extern", "surface", "light", "displacement", "volume", "imager", "transformation", "if",
    "else", "while", "for", "break", "continue", "return", "illuminance", "illuminate", "solar", "gather",
};

std::vector<std::string> rslUsableWords() {
    std::vector<std::string> out;
    for (const char* w : kGlslWords)
        if (!kRslReserved.count(w)) out.emplace_back(w);
    return out;
}

std::string errorsOf(const Diagnostics& d) { return test::renderedErrors(d); }

// Every word once as a parameter and as a local of one shader, and as a function of its own.
std::string shaderOfEveryWord(const std::string& shaderName) {
    const std::vector<std::string> words = rslUsableWords();
    std::ostringstream s;
    for (const std::string& w : words) s << "float " << w << "(float x) { return x * 0.5; }\n";
    s << "surface " << shaderName << "(\n";
    for (const std::string& w : words) s << "    float " << w << " = 1;\n";
    s << ")\n{\n    float sum = 0;\n";
    for (size_t i = 0; i < words.size(); ++i) {
        const std::string local = words[i];
        // A local of the same name hides the parameter; the next word's function is called on it.
        s << "    {\n        float " << local << " = " << words[(i + 1) % words.size()] << "(1);\n"
          << "        sum += " << local << ";\n    }\n";
    }
    s << "    Ci = Cs * sum;\n    Oi = Os;\n}\n";
    return s.str();
}

TEST(GlslWords, AsParametersLocalsAndFunctionsCompileToValidSpirv) {
    ASSERT_GT(rslUsableWords().size(), 300u);  // the list is the test's data: it must not shrink away
    for (const char* shaderName : {"words", "gl_words", "in"}) {
        SCOPED_TRACE(shaderName);
        FrontEndResult fe = compileSource("words.sl", shaderOfEveryWord(shaderName), {});
        ASSERT_EQ(fe.status, FrontEndStatus::Ok) << errorsOf(*fe.diagnostics);
        BackEndOptions be;
        be.spirv = true;
        BackEndResult r = compileBackEnd(fe, be);
        ASSERT_TRUE(r.ok) << errorsOf(*fe.diagnostics);
        EXPECT_EQ(fe.diagnostics->errorCount(), 0) << errorsOf(*fe.diagnostics);
        ASSERT_FALSE(r.shaders.empty());
        for (const StageOutput& st : r.shaders[0].stages) EXPECT_TRUE(validateSpirv(st.spirv)) << st.fileName;
    }
}

}  // namespace
}  // namespace shadetree::sl
