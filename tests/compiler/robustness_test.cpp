// Truncated and corrupted shaders never crash the front end, and whatever
// it reports is located in the source.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "compiler/compiler.h"

namespace fs = std::filesystem;
namespace sl = shadetree::sl;

namespace {

std::vector<fs::path> sources() {
    std::vector<fs::path> files;
    for (const fs::path& dir : {fs::path(SHADETREE_SOURCE_DIR) / "shaders",
                                fs::path(SHADETREE_SHARED_DIR) / "refscenes" / "shaders"})
        if (fs::is_directory(dir))
            for (const auto& e : fs::directory_iterator(dir))
                if (e.path().extension() == ".sl") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Every error must name a place in the source (a file known to the source
// manager and a line within it).
void expectLocatedErrors(const sl::FrontEndResult& r, const std::string& what) {
    for (const sl::Diagnostic& d : r.diagnostics->all()) {
        if (d.severity != sl::Severity::Error) continue;
        ASSERT_TRUE(d.loc.valid()) << what << ": unlocated error: " << d.message;
        ASSERT_LT(d.loc.file, r.sources->fileCount()) << what;
    }
}

TEST(Robustness, SourcesToMutateArePresent) { EXPECT_GE(sources().size(), 30u); }

TEST(Robustness, TruncatedShadersGetALocatedError) {
    for (const fs::path& file : sources()) {
        std::string text = read(file);
        size_t shaderStart = text.find('{');
        size_t lastBrace = text.rfind('}');
        // A shader made by including another with macros set (gltf_pbr_opaque.sl): its body is
        // the included file's, which is cut on its own.
        if (shaderStart == std::string::npos && text.find("#include") != std::string::npos) continue;
        ASSERT_NE(shaderStart, std::string::npos) << file;
        // Any cut between the first '{' and the last '}' leaves a block open.
        for (size_t cut = shaderStart + 1; cut < lastBrace; cut += 3) {
            sl::FrontEndResult r = sl::compileSource(file.string(), text.substr(0, cut), {});
            std::string what = file.filename().string() + " cut at " + std::to_string(cut);
            ASSERT_EQ(r.status, sl::FrontEndStatus::Errors) << what;
            expectLocatedErrors(r, what);
        }
    }
}

TEST(Robustness, CorruptedShadersNeverCrash) {
    std::mt19937 rng(20261213);  // fixed: the same corruptions every run
    for (const fs::path& file : sources()) {
        std::string text = read(file);
        for (int trial = 0; trial < 40; ++trial) {
            std::string bad = text;
            int edits = 1 + trial % 5;
            for (int k = 0; k < edits; ++k) {
                size_t at = rng() % bad.size();
                switch (rng() % 3) {
                    case 0: bad[at] = static_cast<char>(rng() % 256); break;  // any byte, NUL included
                    case 1: bad.erase(at, 1 + rng() % 8); break;
                    case 2: bad.insert(at, std::string(1 + rng() % 4, "({;\"#*/"[rng() % 7])); break;
                }
                if (bad.empty()) bad = "x";
            }
            sl::FrontEndResult r = sl::compileSource(file.string(), bad, {});
            expectLocatedErrors(r, file.filename().string() + " trial " + std::to_string(trial));
        }
    }
}

TEST(Robustness, HostileInputsEndWithAnError) {
    std::vector<std::pair<std::string, std::string>> inputs = {
        {"empty", ""},
        {"nul bytes", std::string("surface s() {\0\0\0}", 18)},
        {"deep parentheses", "surface s() { Ci = " + std::string(20000, '(') + "1" + "; }"},
        {"deep blocks", "surface s() " + std::string(20000, '{')},
        {"unterminated comment", "surface s() { /* no end"},
        {"unterminated string", "surface s(string a = \"abc) {}"},
        {"self include", "#include __FILE__\nsurface s() {}"},
        {"garbage", "\x7f\x45\x4c\x46\x02\x01\x01\x00\xff\xfe surface"},
    };
    for (const auto& [what, text] : inputs) {
        sl::FrontEndResult r = sl::compileSource("hostile.sl", text, {});
        expectLocatedErrors(r, what);
        if (what != "empty") {
            EXPECT_EQ(r.status, sl::FrontEndStatus::Errors) << what;
        }
    }
}

}  // namespace
