// Every input the fuzzers found (tests/fuzz/regressions/<target>/) and every
// seed they start from (the project's shaders and scenes) goes through the
// fuzz targets' bodies again; any crash, sanitizer report or broken
// property aborts the test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz_targets.h"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> filesIn(const std::vector<fs::path>& dirs, const std::string& extension) {
    std::vector<fs::path> files;
    for (const fs::path& dir : dirs)
        if (fs::is_directory(dir))
            for (const auto& e : fs::recursive_directory_iterator(dir))
                if (e.is_regular_file() && e.path().filename() != "README.md" &&
                    (extension.empty() || e.path().extension() == extension))
                    files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<uint8_t> bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const fs::path kSource = SHADETREE_SOURCE_DIR;
const fs::path kShared = SHADETREE_SHARED_DIR;

}  // namespace

TEST(FuzzRegressions, CompilerInputs) {
    std::vector<fs::path> files = filesIn({kSource / "tests/fuzz/regressions/compiler"}, "");
    std::vector<fs::path> seeds = filesIn({kSource / "shaders", kShared / "refscenes/shaders"}, ".sl");
    files.insert(files.end(), seeds.begin(), seeds.end());
    ASSERT_GE(seeds.size(), 30u);
    for (const fs::path& f : files) {
        SCOPED_TRACE(f.string());
        std::vector<uint8_t> bytes = bytesOf(f);
        shadetree::fuzz::compilerInput(bytes.data(), bytes.size());
    }
}

TEST(FuzzRegressions, RibInputs) {
    std::vector<fs::path> files = filesIn({kSource / "tests/fuzz/regressions/rib"}, "");
    std::vector<fs::path> seeds = filesIn({kSource / "assets", kSource / "tests/render/data", kShared / "refscenes/scenes"}, ".rib");
    files.insert(files.end(), seeds.begin(), seeds.end());
    ASSERT_GE(seeds.size(), 13u);
    for (const fs::path& f : files) {
        SCOPED_TRACE(f.string());
        std::vector<uint8_t> bytes = bytesOf(f);
        shadetree::fuzz::ribInput(bytes.data(), bytes.size());
    }
}

// The models in assets/ and each cut short and with bytes changed, as the fuzzer starts from them.
TEST(FuzzRegressions, GltfInputs) {
    std::vector<fs::path> files = filesIn({kSource / "tests/fuzz/regressions/gltf"}, "");
    std::vector<fs::path> seeds = filesIn({kSource / "assets"}, ".glb");
    ASSERT_GE(seeds.size(), 1u);
    for (const fs::path& f : files) {
        SCOPED_TRACE(f.string());
        std::vector<uint8_t> bytes = bytesOf(f);
        shadetree::fuzz::gltfInput(bytes.data(), bytes.size());
    }
    for (const fs::path& f : seeds) {
        SCOPED_TRACE(f.string());
        const std::vector<uint8_t> bytes = bytesOf(f);
        shadetree::fuzz::gltfInput(bytes.data(), bytes.size());
        for (size_t cut = 0; cut < bytes.size(); cut += 97) shadetree::fuzz::gltfInput(bytes.data(), cut);
        for (size_t at = 0; at < bytes.size(); at += 61) {
            std::vector<uint8_t> changed = bytes;
            changed[at] ^= 0x5a;
            shadetree::fuzz::gltfInput(changed.data(), changed.size());
        }
    }
}

// More values than spline() takes fails the compile (the checker's error, once the back end's),
// and is no bug of the compiler's.
TEST(FuzzRegressions, ASplineLongerThanThePreludeHoldsIsNotABrokenProperty) {
    std::string source = "surface big() { Ci = spline(s";
    for (int i = 0; i <= 64; ++i) source += ", " + std::to_string(i);
    source += "); }\n";
    shadetree::fuzz::compilerInput(reinterpret_cast<const uint8_t*>(source.data()), source.size());
}
