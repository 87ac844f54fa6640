// GLSL -> SPIR-V through glslang and SPIRV-Tools: every stage, messages with
// the lines glslang reports (also after #line), validation, optimisation.
#include "compiler/spirv.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

namespace shadetree::sl {
namespace {

constexpr uint32_t kSpirvMagic = 0x07230203;

struct StageCase {
    ShaderStage stage;
    const char* source;
};

const StageCase kStages[] = {
    {ShaderStage::Vertex, R"(#version 450
layout(location = 0) in vec3 position;
layout(location = 0) out vec3 color;
layout(set = 0, binding = 0) uniform Camera { mat4 viewProjection; };
void main() {
    gl_Position = viewProjection * vec4(position, 1.0);
    color = position * 0.5 + 0.5;
}
)"},
    {ShaderStage::TessControl, R"(#version 450
layout(vertices = 3) out;
void main() {
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    if (gl_InvocationID == 0) {
        gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = 4.0;
        gl_TessLevelInner[0] = 4.0;
    }
}
)"},
    {ShaderStage::TessEvaluation, R"(#version 450
layout(triangles, equal_spacing, ccw) in;
void main() {
    gl_Position = gl_TessCoord.x * gl_in[0].gl_Position + gl_TessCoord.y * gl_in[1].gl_Position +
                  gl_TessCoord.z * gl_in[2].gl_Position;
}
)"},
    {ShaderStage::Geometry, R"(#version 450
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
void main() {
    for (int i = 0; i < 3; ++i) {
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
)"},
    {ShaderStage::Fragment, R"(#version 450
layout(location = 0) in vec3 color;
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(pow(color, vec3(2.2)), 1.0); }
)"},
    {ShaderStage::Compute, R"(#version 450
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) readonly buffer In { float values[]; } src;
layout(std430, set = 0, binding = 1) writeonly buffer Out { float values[]; } dst;
void main() {
    uint i = gl_GlobalInvocationID.x;
    dst.values[i] = 2.0 * src.values[i];
}
)"},
};

std::string describe(const SpirvResult& r) {
    std::string s = r.log;
    for (const GlslMessage& m : r.messages) s += "\n  [" + m.file + ":" + std::to_string(m.line) + "] " + m.message;
    return s;
}

std::vector<GlslMessage> errorsOf(const SpirvResult& r) {
    std::vector<GlslMessage> out;
    for (const GlslMessage& m : r.messages)
        if (m.severity == GlslSeverity::Error) out.push_back(m);
    return out;
}

class SpirvStage : public ::testing::TestWithParam<StageCase> {};

TEST_P(SpirvStage, CompilesAndValidates) {
    const StageCase& c = GetParam();
    SpirvResult r = compileGlslToSpirv(c.source, c.stage);
    ASSERT_TRUE(r.ok) << describe(r);
    ASSERT_GT(r.words.size(), 5u);
    EXPECT_EQ(r.words[0], kSpirvMagic);
    EXPECT_EQ(r.words[1], 0x00010500u) << "SPIR-V 1.5 for Vulkan 1.2";
    EXPECT_TRUE(errorsOf(r).empty()) << describe(r);
    std::string log;
    EXPECT_TRUE(validateSpirv(r.words, nullptr, &log)) << log;
}

TEST_P(SpirvStage, OptimisedModuleStaysValid) {
    const StageCase& c = GetParam();
    SpirvOptions options;
    options.optimize = true;
    SpirvResult r = compileGlslToSpirv(c.source, c.stage, options);
    ASSERT_TRUE(r.ok) << describe(r);
    std::string log;
    EXPECT_TRUE(validateSpirv(r.words, nullptr, &log)) << log;
}

INSTANTIATE_TEST_SUITE_P(AllStages, SpirvStage, ::testing::ValuesIn(kStages),
                         [](const ::testing::TestParamInfo<StageCase>& info) {
                             return std::string(stageSuffix(info.param.stage));
                         });

TEST(SpirvStageSuffix, NamesEveryStage) {
    EXPECT_STREQ(stageSuffix(ShaderStage::Vertex), "vert");
    EXPECT_STREQ(stageSuffix(ShaderStage::TessControl), "tesc");
    EXPECT_STREQ(stageSuffix(ShaderStage::TessEvaluation), "tese");
    EXPECT_STREQ(stageSuffix(ShaderStage::Geometry), "geom");
    EXPECT_STREQ(stageSuffix(ShaderStage::Fragment), "frag");
    EXPECT_STREQ(stageSuffix(ShaderStage::Compute), "comp");
}

TEST(SpirvMessages, ErrorCarriesItsLine) {
    const char* src = "#version 450\n"              // 1
                      "layout(local_size_x = 1) in;\n"  // 2
                      "void main() {\n"               // 3
                      "    int i = 1.5;\n"            // 4: no implicit float -> int
                      "}\n";
    SpirvResult r = compileGlslToSpirv(src, ShaderStage::Compute);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.words.empty());
    std::vector<GlslMessage> errors = errorsOf(r);
    ASSERT_EQ(errors.size(), 1u) << describe(r);
    EXPECT_EQ(errors[0].line, 4);
    EXPECT_EQ(errors[0].file, "0");
    EXPECT_NE(errors[0].message.find("cannot convert"), std::string::npos) << errors[0].message;
    EXPECT_NE(r.log.find("ERROR: 0:4:"), std::string::npos) << r.log;
}

// glslang stops at its first error, so each case puts one error at a
// different place after the directives.
TEST(SpirvMessages, LinesFollowLineDirectives) {
    const std::string head = "#version 450\n"                                          // 1
                             "#extension GL_GOOGLE_cpp_style_line_directive : require\n"  // 2
                             "layout(local_size_x = 1) in;\n"                         // 3
                             "void main() {\n";                                       // 4
    const std::string bad = "    int bad = 1.5;\n";
    struct Case {
        std::string body;
        std::string file;
        int line;
    };
    const Case cases[] = {
        {bad, "0", 5},
        {"#line 40 \"plastic.sl\"\n    float x = 1.0;\n" + bad, "plastic.sl", 41},
        {"#line 40 \"plastic.sl\"\n    float x = 1.0;\n#line 7\n" + bad, "plastic.sl", 7},
        {"#line 40 \"plastic.sl\"\n#line 300 \"lib/noise.h\"\n\n\n" + bad, "lib/noise.h", 302},
        {"#line 1 \"my shader.sl\"\n" + bad, "my shader.sl", 1},
    };
    for (const Case& c : cases) {
        SpirvResult r = compileGlslToSpirv(head + c.body + "}\n", ShaderStage::Compute);
        EXPECT_FALSE(r.ok);
        std::vector<GlslMessage> errors = errorsOf(r);
        ASSERT_EQ(errors.size(), 1u) << describe(r);
        EXPECT_EQ(errors[0].file, c.file) << c.body;
        EXPECT_EQ(errors[0].line, c.line) << c.body;
        EXPECT_NE(errors[0].message.find("cannot convert"), std::string::npos) << errors[0].message;
    }
}

TEST(SpirvMessages, NumericLineDirectiveSetsSourceNumber) {
    const char* src = "#version 450\n"
                      "layout(local_size_x = 1) in;\n"
                      "void main() {\n"
                      "#line 100 3\n"
                      "    int i = 1.5;\n"
                      "}\n";
    SpirvResult r = compileGlslToSpirv(src, ShaderStage::Compute);
    std::vector<GlslMessage> errors = errorsOf(r);
    ASSERT_EQ(errors.size(), 1u) << describe(r);
    EXPECT_EQ(errors[0].file, "3");
    EXPECT_EQ(errors[0].line, 100);
}

// The back end must enable the extension; without it the directive itself is the error.
TEST(SpirvMessages, FileNameInLineDirectiveNeedsTheExtension) {
    const char* src = "#version 450\n"
                      "layout(local_size_x = 1) in;\n"
                      "#line 10 \"plastic.sl\"\n"
                      "void main() {}\n";
    SpirvResult r = compileGlslToSpirv(src, ShaderStage::Compute);
    EXPECT_FALSE(r.ok);
    ASSERT_FALSE(errorsOf(r).empty()) << describe(r);
    EXPECT_EQ(errorsOf(r)[0].line, 3);
}

TEST(SpirvMessages, SyntaxErrorStopsWithOneMessage) {
    const char* src = "#version 450\nlayout(local_size_x = 1) in;\nvoid main() {\n    float f = ;\n}\n";
    SpirvResult r = compileGlslToSpirv(src, ShaderStage::Compute);
    EXPECT_FALSE(r.ok);
    std::vector<GlslMessage> errors = errorsOf(r);
    ASSERT_EQ(errors.size(), 1u) << describe(r);  // the "compilation terminated" summary is dropped
    EXPECT_EQ(errors[0].line, 4);
}

TEST(SpirvMessages, WarningsDoNotFail) {
    const char* src = "#version 450\n"
                      "#extension GL_SHADETREE_no_such_thing : warn\n"
                      "layout(local_size_x = 1) in;\n"
                      "void main() {}\n";
    SpirvResult r = compileGlslToSpirv(src, ShaderStage::Compute);
    ASSERT_TRUE(r.ok) << describe(r);
    ASSERT_FALSE(r.messages.empty()) << describe(r);
    EXPECT_EQ(r.messages[0].severity, GlslSeverity::Warning);
    EXPECT_EQ(r.messages[0].line, 2);
}

TEST(SpirvMessages, MissingEntryPointIsALinkError) {
    SpirvResult r = compileGlslToSpirv("#version 450\nlayout(local_size_x = 1) in;\nvoid helper() {}\n",
                                       ShaderStage::Compute);
    EXPECT_FALSE(r.ok);
    std::vector<GlslMessage> errors = errorsOf(r);
    ASSERT_FALSE(errors.empty()) << describe(r);
    EXPECT_EQ(errors[0].line, 0);
    EXPECT_NE(errors[0].message.find("entry point"), std::string::npos) << errors[0].message;
}

TEST(SpirvMessages, WrongStageIsAnError) {
    // A compute shader compiled as a fragment shader: local_size is not allowed there.
    SpirvResult r = compileGlslToSpirv(kStages[5].source, ShaderStage::Fragment);
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(errorsOf(r).empty()) << describe(r);
}

TEST(SpirvMessages, GarbageInputIsAnErrorNotACrash) {
    const std::string inputs[] = {"", "#version", "\x01\x02\xff", "#version 450\n}}}}", std::string(1000, '(')};
    for (const std::string& src : inputs) {
        SpirvResult r = compileGlslToSpirv(src, ShaderStage::Fragment);
        EXPECT_FALSE(r.ok);
        EXPECT_FALSE(errorsOf(r).empty()) << describe(r);
    }
}

TEST(SpirvMessages, CustomEntryPoint) {
    SpirvOptions options;
    options.entryPoint = "shade";
    SpirvResult r = compileGlslToSpirv("#version 450\nlayout(local_size_x = 1) in;\nvoid shade() {}\n",
                                       ShaderStage::Compute, options);
    EXPECT_TRUE(r.ok) << describe(r);
}

TEST(SpirvParseLog, SplitsSeverityFileLineAndText) {
    std::vector<GlslMessage> m = parseGlslangLog(
        "WARNING: 0:2: '#extension' : extension not supported: GL_x\n"
        "ERROR: C:\\shaders\\a.sl:12: 'x' : undeclared identifier \n"
        "ERROR: Linking fragment stage: Missing entry point: Each stage requires one entry point\n"
        "ERROR: 3 compilation errors.  No code generated.\n"
        "\n");
    ASSERT_EQ(m.size(), 3u);
    EXPECT_EQ(m[0].severity, GlslSeverity::Warning);
    EXPECT_EQ(m[0].file, "0");
    EXPECT_EQ(m[0].line, 2);
    EXPECT_EQ(m[0].message, "'#extension' : extension not supported: GL_x");
    EXPECT_EQ(m[1].severity, GlslSeverity::Error);
    EXPECT_EQ(m[1].file, "C:\\shaders\\a.sl");
    EXPECT_EQ(m[1].line, 12);
    EXPECT_EQ(m[1].message, "'x' : undeclared identifier");
    EXPECT_EQ(m[2].file, "");
    EXPECT_EQ(m[2].line, 0);
    EXPECT_EQ(m[2].message, "Linking fragment stage: Missing entry point: Each stage requires one entry point");
}

TEST(SpirvValidate, RejectsGarbageWithAMessage) {
    std::vector<GlslMessage> messages;
    EXPECT_FALSE(validateSpirv({}, &messages));
    EXPECT_FALSE(messages.empty());

    std::vector<uint32_t> garbage = {kSpirvMagic, 0x00010500, 0, 10, 0, 0xdeadbeef, 0x12345678};
    messages.clear();
    std::string log;
    EXPECT_FALSE(validateSpirv(garbage, &messages, &log));
    ASSERT_FALSE(messages.empty());
    EXPECT_EQ(messages[0].severity, GlslSeverity::Error);
    EXPECT_FALSE(log.empty());
}

TEST(SpirvValidate, RejectsATruncatedModule) {
    SpirvResult r = compileGlslToSpirv(kStages[5].source, ShaderStage::Compute);
    ASSERT_TRUE(r.ok) << describe(r);
    for (size_t keep : {size_t(1), size_t(5), r.words.size() / 2, r.words.size() - 1}) {
        std::vector<uint32_t> cut(r.words.begin(), r.words.begin() + static_cast<std::ptrdiff_t>(keep));
        EXPECT_FALSE(validateSpirv(cut)) << keep;
    }
}

TEST(SpirvOptimize, RemovesDeadCodeAndStaysValid) {
    const char* src = R"(#version 450
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Data { float v[]; };
float unused(float x) { return sin(x) * cos(x) + exp(x); }
void main() {
    float k = 1.0;
    for (int i = 0; i < 4; ++i) k *= 2.0;
    float dead = unused(k);
    v[gl_GlobalInvocationID.x] *= k;
}
)";
    SpirvResult plain = compileGlslToSpirv(src, ShaderStage::Compute);
    ASSERT_TRUE(plain.ok) << describe(plain);
    SpirvResult optimized = optimizeSpirv(plain.words);
    ASSERT_TRUE(optimized.ok) << describe(optimized);
    EXPECT_LT(optimized.words.size(), plain.words.size());
    EXPECT_TRUE(validateSpirv(optimized.words));
}

TEST(SpirvOptimize, RefusesInvalidInput) {
    std::vector<uint32_t> garbage = {kSpirvMagic, 0x00010500, 0, 10, 0, 0xdeadbeef};
    SpirvResult r = optimizeSpirv(garbage);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.words.empty());
    EXPECT_FALSE(errorsOf(r).empty());
}

TEST(SpirvCompile, DebugInfoAddsLineInstructions) {
    SpirvOptions options;
    options.debugInfo = true;
    SpirvResult withDebug = compileGlslToSpirv(kStages[5].source, ShaderStage::Compute, options);
    SpirvResult without = compileGlslToSpirv(kStages[5].source, ShaderStage::Compute);
    ASSERT_TRUE(withDebug.ok) << describe(withDebug);
    ASSERT_TRUE(without.ok) << describe(without);
    EXPECT_GT(withDebug.words.size(), without.words.size());
}

TEST(SpirvCompile, ThreadsCompileAtOnce) {
    std::vector<SpirvResult> results(4);
    std::vector<std::thread> threads;
    for (size_t i = 0; i < results.size(); ++i)
        threads.emplace_back([&results, i] {
            const StageCase& c = kStages[i % std::size(kStages)];
            results[i] = compileGlslToSpirv(c.source, c.stage, {.optimize = (i % 2) == 1});
        });
    for (std::thread& t : threads) t.join();
    for (const SpirvResult& r : results) EXPECT_TRUE(r.ok) << describe(r);
}

// A fragment stage over a uniform block at set 1, binding 0 of four members (the last a struct),
// reading what `body` reads of it.
std::vector<uint32_t> blockReader(const std::string& body, bool optimize) {
    const std::string glsl = "#version 450\n"
                             "struct Nested { float x; vec4 y; };\n"
                             "layout(std140, set = 1, binding = 0) uniform Block { float a; vec3 b; vec4 c; Nested n; } u;\n"
                             "layout(location = 0) out vec4 color;\n"
                             "void main() { color = " + body + "; }\n";
    SpirvResult r = compileGlslToSpirv(glsl, ShaderStage::Fragment, {.optimize = optimize});
    EXPECT_TRUE(r.ok) << describe(r);
    return r.words;
}

TEST(SpirvUniformBlockUse, TheMembersReadAreThoseTheCodeReads) {
    for (bool optimize : {false, true}) {
        const UniformBlockUse b = uniformBlockUse(blockReader("vec4(u.b, 1.0)", optimize), 1, 0);
        EXPECT_EQ(b.memberOffsets, (std::vector<uint32_t>{0, 16, 32, 48}));
        EXPECT_EQ(b.memberRead, (std::vector<bool>{false, true, false, false}));
        EXPECT_FALSE(b.all);
        // A member of the nested struct reads the struct's member of the block.
        EXPECT_EQ(uniformBlockUse(blockReader("u.n.y * u.a", optimize), 1, 0).memberRead,
                  (std::vector<bool>{true, false, false, true}));
    }
    // Another set or binding: nothing of it is read.
    const UniformBlockUse other = uniformBlockUse(blockReader("u.c", true), 1, 1);
    EXPECT_TRUE(other.memberRead.empty());
    EXPECT_FALSE(other.all);
    // Not SPIR-V: everything may be read.
    EXPECT_TRUE(uniformBlockUse(std::vector<uint32_t>{1, 2, 3}, 1, 0).all);
}

TEST(SpirvUniformBlockUse, AnArrayMemberReadAtARunTimeIndexIsRead) {
    const std::string glsl = "#version 450\n"
                             "layout(std140, set = 1, binding = 0) uniform Block { vec4 v[4]; float w; } u;\n"
                             "layout(location = 0) flat in int k;\n"
                             "layout(location = 0) out vec4 color;\n"
                             "void main() { color = u.v[k]; }\n";
    SpirvResult r = compileGlslToSpirv(glsl, ShaderStage::Fragment);
    ASSERT_TRUE(r.ok) << describe(r);
    const UniformBlockUse use = uniformBlockUse(r.words, 1, 0);
    // The chain names member 0 of the block with a constant, then the element at run time.
    EXPECT_EQ(use.memberRead, (std::vector<bool>{true, false}));
}

}  // namespace
}  // namespace shadetree::sl
