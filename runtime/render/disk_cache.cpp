#include "disk_cache.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace shadetree::render {

namespace fs = std::filesystem;

namespace {

std::string defaultFolder() {
    if (const char* off = std::getenv("SHADETREE_CACHE"); off && std::string(off) == "0") return {};
    if (const char* dir = std::getenv("SHADETREE_CACHE_DIR"); dir && *dir) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "shadetree").string();
    if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "shadetree").string();
    return {};
}

std::vector<char> readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeFileAtomically(const fs::path& path, const char* data, size_t size) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    fs::path tmp = path;
    tmp += ".tmp" + std::to_string(std::random_device{}());
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out.write(data, std::streamsize(size))) {
            fs::remove(tmp, ec);
            return;
        }
    }
    fs::rename(tmp, path, ec);
    if (ec) fs::remove(tmp, ec);
}

}  // namespace

DiskCache::DiskCache() : folder_(defaultFolder()) {}
DiskCache::DiskCache(std::string folder) : folder_(std::move(folder)) {}

std::string DiskCache::hash(const std::string& text) {
    const XXH128_hash_t h = XXH3_128bits(text.data(), text.size());
    char buf[33];
    std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                  static_cast<unsigned long long>(h.low64));
    return buf;
}

namespace {

// A SPIR-V entry is the module's words, then their hash (two words): an entry that is not what was
// stored (a damaged file) is a miss, so what is read needs no validation again.
uint64_t wordsHash(const uint32_t* words, size_t count) { return XXH3_64bits(words, count * 4); }

}  // namespace

std::optional<std::vector<uint32_t>> DiskCache::loadSpirv(const std::string& source) const {
    if (!enabled()) return std::nullopt;
    const fs::path base = fs::path(folder_) / "spirv" / hash(source);
    const std::vector<char> made = readFile(fs::path(base).replace_extension(".src"));
    if (made.size() != source.size() || !std::equal(made.begin(), made.end(), source.begin())) return std::nullopt;
    std::vector<char> bytes = readFile(fs::path(base).replace_extension(".spv"));
    if (bytes.size() < 28 || bytes.size() % 4) return std::nullopt;
    std::vector<uint32_t> words(bytes.size() / 4 - 2);
    std::memcpy(words.data(), bytes.data(), words.size() * 4);
    uint64_t stored = 0;
    std::memcpy(&stored, bytes.data() + words.size() * 4, sizeof stored);
    if (words[0] != 0x07230203u || stored != wordsHash(words.data(), words.size())) return std::nullopt;
    return words;
}

void DiskCache::storeSpirv(const std::string& source, const std::vector<uint32_t>& words) const {
    if (!enabled() || words.empty()) return;
    const fs::path base = fs::path(folder_) / "spirv" / hash(source);
    // The source first: an entry whose words are missing or torn is a miss either way.
    writeFileAtomically(fs::path(base).replace_extension(".src"), source.data(), source.size());
    std::vector<char> bytes(words.size() * 4 + 8);
    std::memcpy(bytes.data(), words.data(), words.size() * 4);
    const uint64_t hash = wordsHash(words.data(), words.size());
    std::memcpy(bytes.data() + words.size() * 4, &hash, sizeof hash);
    writeFileAtomically(fs::path(base).replace_extension(".spv"), bytes.data(), bytes.size());
}

std::vector<char> DiskCache::loadBlob(const std::string& name) const {
    if (!enabled()) return {};
    return readFile(fs::path(folder_) / name);
}

void DiskCache::storeBlob(const std::string& name, const std::vector<char>& bytes) const {
    if (!enabled() || bytes.empty()) return;
    writeFileAtomically(fs::path(folder_) / name, bytes.data(), bytes.size());
}

}  // namespace shadetree::render
