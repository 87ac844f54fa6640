// The shader library's live-edit watch (runtime/render/shader_library.h): a shader whose file
// changed since its last compile is listed by changed() once the save has settled, also when the
// save kept the file's time (a truncate and a write within one tick of the file system's clock),
// and a failed attempt is tried again only after a later change. The settling is checked with a
// settle time far longer than the test takes and with none, so no check depends on its speed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "runtime/render/shader_library.h"

namespace shadetree::render {
namespace {

namespace fs = std::filesystem;

const char* kFlat = "surface flat(float Kd = 1) { Ci = Kd * Cs; Oi = Os; }\n";
const char* kDimmer = "surface flat(float Kd = 0.5) { Ci = 0.5 * Kd * Cs; Oi = Os; }\n";

class LiveEdits : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("shadetree_shader_library_test_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    // Writes the shader's file; with `keepTime`, the file's time is set back to what it was.
    void save(const std::string& text, bool keepTime = false) {
        const fs::path path = dir_ / "flat.sl";
        std::error_code ec;
        const fs::file_time_type before = fs::last_write_time(path, ec);
        std::ofstream(path) << text;
        if (keepTime && !ec) fs::last_write_time(path, before);
    }
    fs::path dir_;
};

TEST_F(LiveEdits, ASaveIsSeenAndCompiledAgain) {
    save(kFlat);
    ShaderLibrary library({dir_.string()}, {});
    std::string error;
    ASSERT_NE(library.find("flat", error), nullptr) << error;
    EXPECT_TRUE(library.changed(std::chrono::milliseconds(0)).names.empty());
    save(kDimmer);
    // Just written: not yet, with a settle time longer than this test runs.
    const ShaderLibrary::Changes early = library.changed(std::chrono::hours(1));
    EXPECT_TRUE(early.names.empty());
    EXPECT_TRUE(early.saving);
    ASSERT_EQ(library.changed(std::chrono::milliseconds(0)).names, std::vector<std::string>{"flat"});
    ShaderAttempt again = library.compileAgain("flat");
    ASSERT_NE(again.shader, nullptr) << again.error;
    library.install("flat", std::move(again));
    EXPECT_TRUE(library.changed(std::chrono::milliseconds(0)).names.empty());
}

TEST_F(LiveEdits, ASaveThatKeptTheFileTimeIsSeenByItsSize) {
    save(kFlat);
    ShaderLibrary library({dir_.string()}, {});
    std::string error;
    ASSERT_NE(library.find("flat", error), nullptr) << error;
    save(kDimmer, true);
    EXPECT_EQ(library.changed(std::chrono::milliseconds(0)).names, std::vector<std::string>{"flat"});
}

TEST_F(LiveEdits, AFileReadWhileItWasEmptyIsTriedAgainOnceItIsWritten) {
    save(kFlat);
    ShaderLibrary library({dir_.string()}, {});
    std::string error;
    ASSERT_NE(library.find("flat", error), nullptr) << error;
    // An editor's save seen between its truncate and its write: the attempt fails...
    save("");
    ASSERT_EQ(library.changed(std::chrono::milliseconds(0)).names, std::vector<std::string>{"flat"});
    ShaderAttempt empty = library.compileAgain("flat");
    EXPECT_EQ(empty.shader, nullptr);
    EXPECT_FALSE(empty.error.empty());
    library.install("flat", std::move(empty));
    EXPECT_TRUE(library.changed(std::chrono::milliseconds(0)).names.empty());
    // ...and the write that follows within the same tick is still a change.
    save(kDimmer, true);
    ASSERT_EQ(library.changed(std::chrono::milliseconds(0)).names, std::vector<std::string>{"flat"});
    ShaderAttempt written = library.compileAgain("flat");
    EXPECT_NE(written.shader, nullptr) << written.error;
}

}  // namespace
}  // namespace shadetree::render
