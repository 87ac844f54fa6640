// The back end over every shader the project has: if the front end accepts a
// shader, every stage the back end writes must compile with glslang and pass
// spirv-val (compileBackEnd reports anything they say as an internal error).
// Also the reflection's layout facts and which stages each shader type gets.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "compiler/backend.h"
#include "test_support.h"

namespace shadetree::sl {
namespace {

namespace fs = std::filesystem;

struct Source {
    std::string path;
    std::vector<std::string> includeDirs;
    std::string label;
};

std::vector<Source> allSources() {
    std::vector<Source> out;
    auto addDir = [&](const fs::path& dir, std::vector<std::string> includes, const std::string& tag) {
        if (!fs::is_directory(dir)) {  // a missing folder (../shared not beside the tree) fails, never skipped
            out.push_back({dir.string(), includes, tag + "_folder_is_missing"});
            return;
        }
        std::vector<fs::path> files;
        for (const auto& e : fs::recursive_directory_iterator(dir))
            if (e.path().extension() == ".sl") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& f : files) {
            std::ifstream in(f);
            std::stringstream ss;
            ss << in.rdbuf();
            std::string text = ss.str();
            // Diagnostic cases that expect errors or need command-line arguments are the front end's.
            if (text.find("expect: error") != std::string::npos || text.find("// args:") != std::string::npos) continue;
            std::string label = tag + "_" + fs::relative(f, dir).string();
            for (char& c : label)
                if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
            out.push_back({f.string(), includes, label});
        }
    };
    fs::path src = SHADETREE_SOURCE_DIR;
    addDir(src / "shaders", {}, "shaders");
    addDir(fs::path(SHADETREE_SHARED_DIR) / "refscenes" / "shaders", {}, "refscenes");
    addDir(src / "tests" / "compiler" / "corpus", {(src / "tests/compiler/corpus/include").string()}, "corpus");
    addDir(src / "tests" / "compiler" / "cases", {}, "cases");
    return out;
}

std::string errorsOf(const Diagnostics& d) { return test::renderedErrors(d); }

class EveryShader : public testing::TestWithParam<Source> {};

TEST_P(EveryShader, CompilesToValidSpirv) {
    const Source& src = GetParam();
    FrontEndOptions options;
    options.preprocess.includeDirs = src.includeDirs;
    FrontEndResult fe = compileFile(src.path, options);
    ASSERT_EQ(fe.status, FrontEndStatus::Ok) << errorsOf(*fe.diagnostics);
    BackEndOptions be;
    be.spirv = true;
    BackEndResult r = compileBackEnd(fe, be);
    EXPECT_TRUE(r.ok) << errorsOf(*fe.diagnostics);
    EXPECT_EQ(fe.diagnostics->errorCount(), 0) << errorsOf(*fe.diagnostics);
    for (const ShaderOutput& s : r.shaders) {
        EXPECT_FALSE(s.stages.empty()) << s.shader->name;
        for (const StageOutput& st : s.stages) {
            EXPECT_FALSE(st.spirv.empty()) << st.fileName;
            EXPECT_TRUE(validateSpirv(st.spirv)) << st.fileName;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(All, EveryShader, testing::ValuesIn(allSources()),
                         [](const testing::TestParamInfo<Source>& i) { return i.param.label; });

// -O runs SPIRV-Tools' optimiser, whose output is validated again.
TEST(BackEnd, OptimisedStandardShadersValidate) {
    for (const auto& e : fs::directory_iterator(fs::path(SHADETREE_SOURCE_DIR) / "shaders")) {
        if (e.path().extension() != ".sl") continue;
        FrontEndResult fe = compileFile(e.path().string(), {});
        ASSERT_EQ(fe.status, FrontEndStatus::Ok) << e.path();
        BackEndOptions be;
        be.spirv = true;
        be.optimize = true;
        BackEndResult r = compileBackEnd(fe, be);
        EXPECT_TRUE(r.ok) << e.path() << errorsOf(*fe.diagnostics);
    }
}

FrontEndResult compile(const std::string& source) { return compileSource("test.sl", source, {}); }

std::vector<std::string> stageFiles(const std::string& source) {
    FrontEndResult fe = compile(source);
    EXPECT_EQ(fe.status, FrontEndStatus::Ok) << errorsOf(*fe.diagnostics);
    BackEndResult r = compileBackEnd(fe, {});
    std::vector<std::string> files;
    for (const ShaderOutput& s : r.shaders)
        for (const StageOutput& st : s.stages) files.push_back(st.fileName + ":" + st.role);
    return files;
}

TEST(BackEnd, EachShaderTypeGetsItsStages) {
    using V = std::vector<std::string>;
    EXPECT_EQ(stageFiles("surface s() { Ci = Cs; }"), (V{"s.frag.glsl:gbuffer", "s.comp.glsl:lighting"}));
    EXPECT_EQ(stageFiles("light l() { illuminate(point(0,0,0)) Cl = 1; }"), (V{"l.comp.glsl:light"}));
    EXPECT_EQ(stageFiles("displacement d() { P += N * 0.1; }"), (V{"d.tese.glsl:displace", "d.frag.glsl:bump"}));
    EXPECT_EQ(stageFiles("volume v() { Ci = Ci * 0.5; }"), (V{"v.comp.glsl:volume"}));
    EXPECT_EQ(stageFiles("imager i() { Ci = 1 - Ci; }"), (V{"i.comp.glsl:imager"}));
    EXPECT_EQ(stageFiles("transformation t() { P = P * 2; }"), (V{"t.vert.glsl:transform"}));
}

nlohmann::json reflection(const std::string& source) {
    FrontEndResult fe = compile(source);
    EXPECT_EQ(fe.status, FrontEndStatus::Ok) << errorsOf(*fe.diagnostics);
    BackEndResult r = compileBackEnd(fe, {});
    EXPECT_FALSE(r.shaders.empty());
    return r.shaders.empty() ? nlohmann::json() : reflectCompiledShader(r.shaders[0]);
}

// std140: floats pack, a vec3 starts on 16 bytes, arrays have a 16-byte stride.
TEST(BackEnd, UniformOffsetsFollowStd140) {
    nlohmann::json j = reflection(
        "surface s(float a = 1; float b = 2; color c = 1; float d = 3; float e[3] = {1, 2, 3};"
        " matrix m = 1; varying float vv = 0;) { Ci = c * a * b * d * e[1] * vv * comp(m, 0, 0); }");
    std::map<std::string, int> offsets;
    for (const auto& p : j["parameters"])
        if (p.contains("offset")) offsets[p["name"]] = p["offset"];
    EXPECT_EQ(offsets["a"], 0);
    EXPECT_EQ(offsets["b"], 4);
    EXPECT_EQ(offsets["c"], 16);
    EXPECT_EQ(offsets["d"], 28);
    EXPECT_EQ(offsets["e"], 32);
    EXPECT_EQ(offsets["m"], 80);
    EXPECT_FALSE(offsets.count("vv"));  // varying: not in the block
    EXPECT_EQ(j["uniformBlock"]["size"], 144);
}

// The Globals struct holds what the shader uses and nothing more.
TEST(BackEnd, OnlyTheGlobalsUsedAreDeclared) {
    nlohmann::json j = reflection("surface s() { Ci = Cs * s; Oi = 1; }");
    std::set<std::string> globals = j["glslGlobals"];
    EXPECT_EQ(globals, (std::set<std::string>{"Cs", "s", "Ci", "Oi"}));
}

TEST(BackEnd, DerivativeSitesAreStoredOnlyWhereTheyRunOnce) {
    nlohmann::json j = reflection(
        "surface s() { float a = texture(\"x.tex\", s, t); float b = 0;"
        " for (float i = 0; i < 3; i += 1) b += Du(s * i);"
        " Ci = a + b + diffuse(N); color c = diffuse(N); Oi = Du(comp(c, 0)); }");
    ASSERT_EQ(j["derivativeSites"].size(), 3u);
    EXPECT_TRUE(j["derivativeSites"][0]["stored"]);
    EXPECT_FALSE(j["derivativeSites"][1]["stored"]);  // in a loop
    EXPECT_FALSE(j["derivativeSites"][2]["stored"]);  // depends on the lights
    EXPECT_EQ(j["textures"], nlohmann::json::array({"\"x.tex\""}));
}

// A derivative in a loop's condition or step runs once per iteration, as one in its body does:
// not stored once per shading point. One in a for loop's init runs once, and is.
TEST(BackEnd, DerivativesInLoopHeadersRunPerIteration) {
    nlohmann::json j = reflection(
        "surface s() { float i = 0, k; while (i < Du(s) * 100) i += 1;"
        " for (k = Dv(t); k < 1; k += Du(t)) i += 1; Ci = i; }");
    ASSERT_EQ(j["derivativeSites"].size(), 3u) << j.dump(2);
    std::map<std::string, bool> stored;
    for (const auto& site : j["derivativeSites"]) stored[site["call"]] = site["stored"];
    EXPECT_FALSE(stored.at("Du(s)")) << j.dump(2);  // the while condition
    EXPECT_TRUE(stored.at("Dv(t)")) << j.dump(2);   // the for init
    EXPECT_FALSE(stored.at("Du(t)")) << j.dump(2);  // the for step
}

// The reflection's lists follow the source (docs/abi.md), not the order in
// which the host compiler happens to evaluate the emitter's operands.
TEST(BackEnd, ReflectionListsAreInSourceOrder) {
    nlohmann::json j = reflection(
        "surface s(string mode = \"\";) { Ci = texture(\"a.tex\") + texture(\"b.tex\") * Du(s);"
        " Oi = match(\"x\", mode) + match(\"y\", mode); }");
    EXPECT_EQ(j["textures"], nlohmann::json::array({"\"a.tex\"", "\"b.tex\""}));
    std::vector<std::string> strings = j["strings"];
    ASSERT_GE(strings.size(), 2u);
    EXPECT_EQ(std::vector<std::string>(strings.end() - 2, strings.end()), (std::vector<std::string>{"a.tex", "b.tex"}));
    std::vector<std::string> sites, calls;
    for (const auto& site : j["derivativeSites"]) sites.push_back(site["call"]);
    for (const auto& call : j["stringCalls"]) calls.push_back(call["call"]);
    EXPECT_EQ(sites, (std::vector<std::string>{"texture(\"a.tex\")", "texture(\"b.tex\")", "Du(s)"}));
    EXPECT_EQ(calls, (std::vector<std::string>{"match(\"x\", mode)", "match(\"y\", mode)"}));
}

// The lighting stage's GLSL of a one-shader source.
std::string lightingGlsl(const std::string& source) {
    FrontEndResult fe = compile(source);
    EXPECT_EQ(fe.status, FrontEndStatus::Ok) << errorsOf(*fe.diagnostics);
    BackEndResult r = compileBackEnd(fe, {});
    EXPECT_TRUE(r.ok);
    for (const ShaderOutput& sh : r.shaders)
        for (const StageOutput& st : sh.stages)
            if (st.stage == ShaderStage::Compute) return st.glsl;
    ADD_FAILURE() << "no lighting stage";
    return {};
}

size_t count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// diffuse and specular of one statement with the same N share one pass over
// the lights; where moving them first could change what they see, or where
// one runs only under a condition, each keeps its own.
TEST(BackEnd, DiffuseAndSpecularOfOneStatementShareOnePassOverTheLights) {
    const std::string fused = "rsllighting_diffuseSpecular(";
    std::string plastic = lightingGlsl(
        "surface s() { normal Nf = faceforward(normalize(N), I);"
        " Ci = Cs * diffuse(Nf) + specular(Nf, -normalize(I), 0.1); }");
    EXPECT_EQ(count(plastic, fused), 2u) << plastic;  // its definition and the one call
    EXPECT_EQ(count(plastic, "rsl_diffuse_c_n("), 0u) << plastic;
    EXPECT_EQ(count(plastic, "rsl_specular_c_nvf("), 0u) << plastic;
    const char* apart[] = {
        "surface s() { Ci = diffuse(N) + specular(normalize(N), -I, 0.1); }",      // another N
        "surface s() { Ci = s > 0.5 ? diffuse(N) : specular(N, -I, 0.1); }",       // conditional
        "surface s() { vector V = 0; Ci = diffuse(N) + specular(N, V = -I, 0.1); }",  // an assignment
        "surface s() { Ci = diffuse(N); Ci += specular(N, -I, 0.1); }",            // two statements
        "surface s() { Ci = diffuse(N) + specular(N, -I, 0.1) + diffuse(N); }",    // three calls
    };
    for (const char* source : apart) {
        std::string glsl = lightingGlsl(source);
        if (glsl.empty()) continue;
        EXPECT_EQ(count(glsl, fused), 0u) << source << "\n" << glsl;
        EXPECT_GE(count(glsl, "rsl_diffuse_c_n("), 2u) << source;  // definition and call
    }
}

// Whether a surface shader may make its own transparency (the renderer peels its primitives then).
TEST(BackEnd, ReflectionSaysWhetherAShaderComputesItsOpacity) {
    const std::pair<const char*, bool> cases[] = {
        {"surface s() { Ci = Cs; }", false},
        {"surface s() { Oi = Os; Ci = Cs * Oi; }", false},
        {"surface s() { Oi = 1; Ci = Cs; }", false},
        {"surface s() { Oi = Os * 0.5; Ci = Cs * Oi; }", true},
        {"surface s() { Oi = Os; Oi *= 0.5; }", true},
        {"surface s() { Oi = Os; if (s > 0.5) Oi = 0; }", true},
        {"void fade(output color o) { o *= 0.5; } surface s() { Oi = Os; fade(Oi); }", true},
        {"void fade() { Oi = 0.25; } surface s() { fade(); }", true},
    };
    for (const auto& [source, computes] : cases) {
        nlohmann::json j = reflection(source);
        ASSERT_TRUE(j.contains("computesOpacity")) << source << "\n" << j.dump(1);
        EXPECT_EQ(j["computesOpacity"].get<bool>(), computes) << source;
    }
}

// Whether its transparency is a cutout: every write to Oi is 0, Os or 1, or a choice between them
// (the renderer draws it with the opaque surfaces, its depth pass discarding the points of Oi 0).
TEST(BackEnd, ReflectionSaysWhetherAShaderIsACutout) {
    const std::pair<const char*, bool> cases[] = {
        {"surface s() { Ci = Cs; }", false},                                  // no opacity of its own
        {"surface s() { Oi = 1; Ci = Cs; }", false},
        {"surface s() { Oi = Os; if (s > 0.5) Oi = 0; }", true},
        {"surface s(float a = 1) { Oi = a >= 0.5 ? 1 : 0; Ci = Oi * Cs; }", true},  // glTF's MASK
        {"surface s(float a = 1) { Oi = a > 0.5 ? Os : (a > 0.2 ? 1 : 0); }", true},
        {"surface s(float a = 1) { Oi = a >= 0.5 ? 1 : 0; Oi *= 0.5; }", false},  // then scaled
        {"surface s(float a = 1) { Oi = a >= 0.5 ? 0.5 : 0; }", false},
        {"surface s(float a = 1) { Oi = a >= 0.5 ? 1 : 0; setcomp(Oi, 1, 0); }", false},  // a component
        {"surface s() { Oi = Os * 0.5; }", false},
        {"void cut(output color o) { o = 0; } surface s() { cut(Oi); }", false},  // through an output
    };
    for (const auto& [source, cutout] : cases) {
        nlohmann::json j = reflection(source);
        ASSERT_TRUE(j.contains("cutoutOpacity")) << source << "\n" << j.dump(1);
        EXPECT_EQ(j["cutoutOpacity"].get<bool>(), cutout) << source;
    }
}

TEST(BackEnd, StringsAreIdsAndBindTimeCallsAreListed) {
    nlohmann::json j = reflection(
        "surface s(string mode = \"a\";) { if (mode == \"b\" || match(\"x*\", mode) != 0) Ci = 1;"
        " string n = concat(mode, \".tex\"); Ci *= texture(n, s, t); }");
    std::vector<std::string> strings = j["strings"];
    EXPECT_NE(std::find(strings.begin(), strings.end(), "b"), strings.end());
    EXPECT_EQ(strings[1], "current");  // predefined ids come first
    ASSERT_EQ(j["stringCalls"].size(), 2u);
    EXPECT_EQ(j["stringCalls"][0]["function"], "match");
    EXPECT_EQ(j["stringCalls"][1]["function"], "concat");
}

TEST(BackEnd, RayTracingCompilesToTheFallbacksWithOneWarning) {
    FrontEndResult fe = compile(
        "surface s() { color c = trace(P, N); float o = occlusion(P, N, 16); gather(\"illuminance\", P, N, 0.5, 4)"
        " { c = 1; } else { c = 0.5; } Ci = c * o; }");
    ASSERT_EQ(fe.status, FrontEndStatus::Ok);
    int warnings = 0;
    for (const Diagnostic& d : fe.diagnostics->all()) warnings += d.severity == Severity::Warning;
    EXPECT_EQ(warnings, 1);
    BackEndOptions be;
    be.spirv = true;
    EXPECT_TRUE(compileBackEnd(fe, be).ok);
}

}  // namespace
}  // namespace shadetree::sl

namespace shadetree::sl {
namespace {

// A glslang error in generated code shows at the .sl line that produced it.
TEST(BackEnd, InternalErrorsPointAtTheShaderLine) {
    FrontEndResult fe = compileSource("lib/wood.sl", "surface wood()\n{\n    Ci = Cs;\n}\n", {});
    ASSERT_EQ(fe.status, FrontEndStatus::Ok);
    std::string glsl = "#version 450\n#extension GL_GOOGLE_cpp_style_line_directive : require\n"
                       "layout(local_size_x = 1) in;\nvoid main()\n{\n#line 3 \"lib/wood.sl\"\n"
                       "    float x = undefinedThing;\n}\n";
    SpirvResult r = compileGlslToSpirv(glsl, ShaderStage::Compute);
    ASSERT_FALSE(r.ok);
    reportInternalErrors(*fe.diagnostics, *fe.sources, "wood", "wood.comp.glsl", r.messages, r.log);
    ASSERT_EQ(fe.diagnostics->errorCount(), 1);
    const Diagnostic& d = fe.diagnostics->all().back();
    EXPECT_EQ(d.loc.line, 3u);
    EXPECT_EQ(fe.sources->file(d.loc.file).path, "lib/wood.sl");
    std::string text = fe.diagnostics->render(d);
    EXPECT_NE(text.find("lib/wood.sl:3"), std::string::npos) << text;
    EXPECT_NE(text.find("internal compiler error"), std::string::npos) << text;
    EXPECT_NE(text.find("Ci = Cs;"), std::string::npos) << text;  // the source line is shown
}

TEST(BackEnd, InternalErrorsInGeneratedCodeSayWhere) {
    FrontEndResult fe = compileSource("a.sl", "surface a() { Ci = 1; }", {});
    reportInternalErrors(*fe.diagnostics, *fe.sources, "a", "a.comp.glsl",
                         {{GlslSeverity::Error, "<prelude>", 12, "'x' : undeclared identifier"}}, "");
    std::string text = fe.diagnostics->renderAll();
    EXPECT_NE(text.find("<prelude> line 12"), std::string::npos) << text;
    EXPECT_NE(text.find("a bug in sl2glsl"), std::string::npos) << text;
}

// A diagnostic of the emitter's that is an error (a warning under -Werror: a printf of varying
// values, which prints nothing on the GPU) fails the compile, as the shader's error, not the
// compiler's.
TEST(BackEnd, EmitterErrorsFailTheCompile) {
    FrontEndOptions options;
    options.diagnostics.warningsAsErrors = true;
    FrontEndResult fe = compileSource("say.sl", "surface say() { printf(\"%f\\n\", s); }", options);
    ASSERT_EQ(fe.status, FrontEndStatus::Ok) << errorsOf(*fe.diagnostics);
    BackEndResult r = compileBackEnd(fe, {});
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.internalError);
    EXPECT_EQ(fe.diagnostics->errorCount(), 1) << fe.diagnostics->renderAll();
}

// More values than the prelude's arrays hold is the checker's error: a front-end check sees it.
TEST(BackEnd, ValuesBeyondThePreludesArraysAreTheCheckersError) {
    std::string values;
    for (int i = 0; i <= 64; ++i) values += ", " + std::to_string(i);
    FrontEndResult fe = compileSource("big.sl", "surface big() { Ci = spline(s" + values + "); }", {});
    EXPECT_EQ(fe.status, FrontEndStatus::Errors);
    EXPECT_NE(fe.diagnostics->renderAll().find("'spline' takes at most 64 values here"), std::string::npos)
        << fe.diagnostics->renderAll();
}

}  // namespace
}  // namespace shadetree::sl
