// The GLSL prelude as the compiler embeds it: the naming rule, a function for
// every overload of the families that have a file, dependency picking, the
// embedded text against the file on disk, and that the functions compile:
// all together by glslangValidator, each alone with what it requires in-process.
#include "compiler/backend/prelude.h"
#include "compiler/glsl_abi.h"
#include "compiler/spirv.h"
#include "compiler/stages.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace shadetree::sl {
namespace {

namespace fs = std::filesystem;

const BuiltinOverload& overloadWithSignature(std::string_view name, std::string_view signature) {
    const BuiltinFunction* fn = builtinTable().find(name);
    if (fn)
        for (const BuiltinOverload& o : fn->overloads)
            if (o.signature == signature) return o;
    ADD_FAILURE() << "no overload " << signature;
    static const BuiltinOverload kNone;
    return kNone;
}

std::set<std::string> itemNames(BuiltinFamily family) {
    std::set<std::string> names;
    for (const PreludeItem& item : preludeItems(family)) names.insert(item.name);
    return names;
}

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

constexpr BuiltinFamily kFamilies[] = {
    BuiltinFamily::Math,   BuiltinFamily::Noise,   BuiltinFamily::Geometry, BuiltinFamily::Color,
    BuiltinFamily::Matrix, BuiltinFamily::String,  BuiltinFamily::Lighting, BuiltinFamily::Texture,
    BuiltinFamily::Message, BuiltinFamily::Raytrace,
};

TEST(PreludeName, FollowsTheRule) {
    EXPECT_EQ(preludeName(overloadWithSignature("noise", "float noise(point pt)")), "rsl_noise_f_p");
    EXPECT_EQ(preludeName(overloadWithSignature("noise", "color noise(point pt, float t)")),
              "rsl_noise_c_pf");
    EXPECT_EQ(preludeName(overloadWithSignature("random", "float random()")), "rsl_random_f");
    EXPECT_EQ(preludeName(overloadWithSignature("spline", "float spline(float value, float[] values)")),
              "rsl_spline_f_ffa");
    EXPECT_EQ(preludeName(overloadWithSignature("min", "float min(float a, float b, float...)")),
              "rsl_min_f_ffr");
    EXPECT_EQ(preludeName(overloadWithSignature("printf", "void printf(string pattern, ...)")),
              "rsl_printf_x_se");
    EXPECT_EQ(preludeName(overloadWithSignature("texture", "color texture(string name, params)")),
              "rsl_texture_c_sk");
    EXPECT_EQ(preludeName(overloadWithSignature("surface", "float surface(string name, output any value)")),
              "rsl_surface_f_sy");
    EXPECT_EQ(preludeName(overloadWithSignature(
                  "fresnel", "void fresnel(vector I, normal N, float eta, output float Kr, output float Kt)")),
              "rsl_fresnel_x_vnfofof");
    EXPECT_EQ(preludeName(overloadWithSignature("setcomp",
                                                "void setcomp(output matrix m, float row, float column, "
                                                "float value)")),
              "rsl_setcomp_x_omfff");
}

// The back end can name every overload of the table without a clash.
TEST(PreludeName, IsUniqueOverTheTable) {
    std::set<std::string> names;
    size_t overloads = 0;
    for (const BuiltinFunction& fn : builtinTable().functions())
        for (const BuiltinOverload& o : fn.overloads) {
            ++overloads;
            EXPECT_TRUE(names.insert(preludeName(o)).second) << o.signature << " -> " << preludeName(o);
        }
    EXPECT_EQ(names.size(), overloads);
}

TEST(Prelude, EveryNoiseOverloadHasItsFunction) {
    const std::set<std::string> items = itemNames(BuiltinFamily::Noise);
    std::string_view text = preludeSource(BuiltinFamily::Noise);
    int checked = 0;
    for (const BuiltinFunction& fn : builtinTable().functions()) {
        if (fn.family != BuiltinFamily::Noise) continue;
        for (const BuiltinOverload& o : fn.overloads) {
            std::string name = preludeName(o);
            EXPECT_TRUE(items.count(name)) << o.signature << ": no item " << name;
            EXPECT_NE(text.find(" " + name + "("), std::string_view::npos) << o.signature;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 3 + 3 * 16);  // random, and noise, pnoise, cellnoise in 4 results x 4 forms
}

// Names are unique and an item only requires items above it, so file order
// is an order GLSL accepts.
TEST(Prelude, ItemsAreWellFormed) {
    for (BuiltinFamily family : kFamilies) {
        std::set<std::string> seen;
        for (const PreludeItem& item : preludeItems(family)) {
            for (const std::string& dep : item.dependencies) {
                size_t colon = dep.find(':');
                if (colon == std::string::npos) {
                    EXPECT_TRUE(seen.count(dep)) << item.name << " requires " << dep << ", not above it";
                    continue;
                }
                // Another family's item: it must exist and be emitted before this one.
                std::string text;
                EXPECT_NO_THROW(text = preludeFunctions(family, {item.name})) << item.name << " requires " << dep;
                size_t depAt = text.find("//@ " + dep.substr(colon + 1) + "\n");
                size_t itemAt = text.find("//@ " + item.name + "\n");
                EXPECT_LT(depAt, itemAt) << item.name << " requires " << dep << ", which is not emitted before it";
            }
            EXPECT_TRUE(seen.insert(item.name).second) << item.name << " twice";
            EXPECT_NE(item.text.find("//@ " + item.name + "\n"), std::string_view::npos) << item.name;
            int names = 0;
            for (size_t at = item.text.find("//@ "); at != std::string_view::npos;
                 at = item.text.find("//@ ", at + 1))
                names += !item.text.substr(at).starts_with("//@ requires");
            EXPECT_EQ(names, 1) << item.name << " holds another item's name";
        }
    }
    EXPECT_GT(preludeItems(BuiltinFamily::Noise).size(), 51u);
}

TEST(Prelude, FunctionsComeWithTheirDependenciesOnceInFileOrder) {
    std::string one = preludeFunctions(BuiltinFamily::Noise, {"rsl_noise_f_f"});
    for (const char* needed : {"rslnoise_perm", "rslnoise_hash", "rslnoise_fade", "rslnoise_lerp",
                               "rslnoise_grad1", "rslnoise_signed1", "rslnoise_offset_frac",
                               "rslnoise_split", "rslnoise_lattice", "rslnoise_noise1", "rsl_noise_f_f"})
        EXPECT_NE(one.find(std::string("//@ ") + needed + "\n"), std::string::npos) << needed;
    for (const char* unneeded : {"rslnoise_grad2", "rslnoise_signed3", "rslnoise_plattice",
                                 "rslnoise_mix32", "rsl_noise_c_f", "rslnoise_triple1"})
        EXPECT_EQ(one.find(std::string("//@ ") + unneeded + "\n"), std::string::npos) << unneeded;

    std::string two = preludeFunctions(BuiltinFamily::Noise, {"rsl_pnoise_c_pp", "rsl_noise_f_p",
                                                              "rsl_noise_f_p", "rsl_cellnoise_f_f"});
    size_t last = 0;
    for (const PreludeItem& item : preludeItems(BuiltinFamily::Noise)) {
        std::string marker = "//@ " + item.name + "\n";
        size_t at = two.find(marker);
        if (at == std::string::npos) continue;
        EXPECT_EQ(two.find(marker, at + 1), std::string::npos) << item.name << " twice";
        EXPECT_GE(at, last) << item.name << " out of file order";
        last = at;
    }
    EXPECT_NE(two.find("int rslnoise_hash(int i)"), std::string::npos);
    EXPECT_NE(two.find("uint rslnoise_mix32(uint h)"), std::string::npos);
    EXPECT_EQ(two.find("The built-ins"), std::string::npos) << "a section heading came along";

    EXPECT_EQ(preludeFunctions(BuiltinFamily::Noise, {}), "");
    EXPECT_THROW(preludeFunctions(BuiltinFamily::Noise, {"rsl_noise_f_s"}), std::invalid_argument);
}

TEST(Prelude, EmbeddedTextEqualsTheFiles) {
    for (BuiltinFamily family : kFamilies) {
        fs::path path = fs::path(SHADETREE_SOURCE_DIR) / "glsl_prelude" /
                        (std::string(builtinFamilyName(family)) + ".glsl");
        if (fs::exists(path))
            EXPECT_EQ(preludeSource(family), readFile(path)) << path;
        else
            EXPECT_TRUE(preludeSource(family).empty()) << path;
    }
    EXPECT_FALSE(preludeSource(BuiltinFamily::Noise).empty());
}

// ---------------------------------------------------------------------------
// With glslangValidator: the prelude compiles as Vulkan GLSL 4.50.

bool haveValidator() {
    std::string path = SHADETREE_GLSLANG_VALIDATOR;
    return !path.empty() && fs::exists(path);
}

// Compiles a compute shader made of `body`; returns the validator's output
// on failure, empty on success.
std::string compileCompute(const std::string& label, const std::string& body) {
    fs::path dir = fs::path(testing::TempDir()) / "shadetree_prelude_test";
    fs::create_directories(dir);
    fs::path source = dir / (label + ".comp");
    fs::path log = dir / (label + ".log");
    {
        std::ofstream out(source);
        out << "#version 450\nlayout(local_size_x = 1) in;\n"
            << "layout(std430, binding = 0) buffer Results { float results[]; };\n"
            << body;
    }
    std::string command = std::string("\"") + SHADETREE_GLSLANG_VALIDATOR + "\" -V --target-env vulkan1.1 \"" +
                          source.string() + "\" -o \"" + (dir / (label + ".spv")).string() + "\" > \"" +
                          log.string() + "\" 2>&1";
    if (std::system(command.c_str()) == 0) return "";
    return readFile(log) + "\n--- in ---\n" + readFile(source);
}

std::string glslType(Type t) { return t.base == BaseType::Float ? "float" : "vec3"; }

// A main() that calls every noise-family overload with GLSL's types for RSL's
// (float -> float, color/point/vector -> vec3) and keeps every result.
std::string callEveryNoiseOverload() {
    std::string main = "void main()\n{\n    rslnoise_random_seed(uvec4(gl_GlobalInvocationID, 7u));\n"
                       "    float sum = 0.0;\n";
    for (const BuiltinFunction& fn : builtinTable().functions()) {
        if (fn.family != BuiltinFamily::Noise) continue;
        for (const BuiltinOverload& o : fn.overloads) {
            std::string call = preludeName(o) + "(";
            for (size_t i = 0; i < o.params.size(); ++i) {
                if (i) call += ", ";
                call += o.params[i].type.base == BaseType::Float ? "-2.25" : "vec3(0.5, -1.25, 300.75)";
            }
            call += ")";
            if (glslType(o.result) == "float")
                main += "    sum += " + call + ";\n";
            else
                main += "    sum += dot(" + call + ", vec3(1.0));\n";
        }
    }
    return main + "    results[0] = sum;\n}\n";
}

TEST(PreludeGlsl, EveryNoiseFunctionCompilesAndCallsWithRslTypes) {
    ASSERT_TRUE(haveValidator()) << "glslangValidator (glslang-tools) not found";
    std::string errors = compileCompute(
        "noise_all", std::string(preludeSource(BuiltinFamily::Noise)) + "\n" + callEveryNoiseOverload());
    EXPECT_EQ(errors, "");
}

// Each item alone with what it requires: a missing `//@ requires` fails here.
// In-process (compiler/spirv.h, glslang and the SPIR-V validator): ~100 items.
TEST(PreludeGlsl, EveryItemCompilesWithItsDependencies) {
    // As a stage has them: the ABI constants and the hook declarations
    // before the prelude, the default harness's hook definitions after it.
    const std::string head = "#version 450\nlayout(local_size_x = 1) in;\n"
                             "layout(std430, binding = 0) buffer Results { float results[]; };\n" +
                             glslAbiPrologue() + stageHookPrototypes();
    for (BuiltinFamily family : kFamilies)
        for (const PreludeItem& item : preludeItems(family)) {
            const bool texture = family == BuiltinFamily::Texture;
            std::vector<PreludeRef> refs = {{family, item.name}};
            if (texture) refs.push_back({family, "rsltexture_hooks"});
            std::string glsl = head + preludeFunctions(refs) + standaloneHookDefinitions(texture) +
                               "void main() { results[0] = 0.0; }\n";
            SpirvResult r = compileGlslToSpirv(glsl, ShaderStage::Compute);
            EXPECT_TRUE(r.ok) << item.name << ":\n" << r.log << "\n--- in ---\n" << glsl;
        }
}

}  // namespace
}  // namespace shadetree::sl
