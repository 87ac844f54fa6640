// The disk cache's SPIR-V entries (runtime/render/disk_cache.h): what was stored reads back for the
// same source, and an entry that is not what was stored (a damaged file, or one another source
// made) is a miss, since what is read back goes to the driver without a second validation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "runtime/render/disk_cache.h"

namespace shadetree::render {
namespace {

namespace fs = std::filesystem;

class SpirvEntries : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("shadetree_disk_cache_test_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path entry(const std::string& source, const char* extension = ".spv") const {
        return dir_ / "spirv" / (DiskCache::hash(source) + extension);
    }
    std::vector<char> read(const fs::path& path) const {
        std::ifstream in(path, std::ios::binary);
        return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    void write(const fs::path& path, const std::vector<char>& bytes) const {
        std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
    }
    fs::path dir_;
    // The magic number, then words that stand for a module (the cache does not parse them).
    const std::vector<uint32_t> module_{0x07230203u, 0x00010000u, 0, 12, 0, 0x00020011u, 1};
};

TEST_F(SpirvEntries, WhatIsStoredReadsBack) {
    DiskCache cache(dir_.string());
    cache.storeSpirv("glsl 1", module_);
    std::optional<std::vector<uint32_t>> back = cache.loadSpirv("glsl 1");
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(*back, module_);
    EXPECT_FALSE(cache.loadSpirv("glsl 2").has_value());
    EXPECT_EQ(DiskCache::hash("glsl 1").size(), 32u);  // 128 bits
    EXPECT_NE(DiskCache::hash("glsl 1"), DiskCache::hash("glsl 2"));
}

// The source kept beside the words is compared before use: an entry under the right name that
// another source made (as after a hash collision) is a miss.
TEST_F(SpirvEntries, AnEntryOfAnotherSourceIsAMiss) {
    DiskCache cache(dir_.string());
    cache.storeSpirv("glsl 1", module_);
    const std::string other = "glsl 1 with other tools";
    std::ofstream(entry("glsl 1", ".src"), std::ios::binary) << other;
    EXPECT_FALSE(cache.loadSpirv("glsl 1").has_value());
    fs::remove(entry("glsl 1", ".src"));
    EXPECT_FALSE(cache.loadSpirv("glsl 1").has_value()) << "no source beside the words";
}

TEST_F(SpirvEntries, ADamagedEntryIsAMiss) {
    DiskCache cache(dir_.string());
    cache.storeSpirv("k", module_);
    const std::vector<char> stored = read(entry("k"));
    ASSERT_TRUE(cache.loadSpirv("k").has_value());
    ASSERT_EQ(stored.size(), module_.size() * 4 + 8);  // the words, then their hash
    for (size_t at : {size_t(0), size_t(9), stored.size() / 2, stored.size() - 1}) {
        std::vector<char> damaged = stored;
        damaged[at] ^= 0x10;
        write(entry("k"), damaged);
        EXPECT_FALSE(cache.loadSpirv("k").has_value()) << "byte " << at << " changed";
    }
    std::vector<char> cut(stored.begin(), stored.end() - 4);
    write(entry("k"), cut);
    EXPECT_FALSE(cache.loadSpirv("k").has_value()) << "cut short";
    // A bare module without the hash (an entry of an older format) is a miss too.
    std::vector<char> bare(stored.begin(), stored.end() - 8);
    write(entry("k"), bare);
    EXPECT_FALSE(cache.loadSpirv("k").has_value()) << "no hash";
    write(entry("k"), stored);
    EXPECT_TRUE(cache.loadSpirv("k").has_value());
}

}  // namespace
}  // namespace shadetree::render
