// What a second run of the same scene need not redo, kept on disk: SPIR-V by
// the hash of what made it (the GLSL, the options and the tools' versions, kept
// beside it and compared before use), the Vulkan pipeline cache of the device,
// and made textures by the hash of their inputs (texture_jobs.h). The folder is $SHADETREE_CACHE_DIR, else $XDG_CACHE_HOME/shadetree,
// else ~/.cache/shadetree; SHADETREE_CACHE=0 turns the cache off. Entries
// are written under a temporary name and renamed, so a crash never leaves a
// torn entry, and an unreadable entry is simply a miss.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shadetree::render {

class DiskCache {
public:
    DiskCache();  // from the environment
    explicit DiskCache(std::string folder);
    bool enabled() const { return !folder_.empty(); }

    // The module `source` made (everything that decides the words: GLSL, options, tool versions):
    // a miss unless the entry's own source equals it and its words are those stored.
    std::optional<std::vector<uint32_t>> loadSpirv(const std::string& source) const;
    void storeSpirv(const std::string& source, const std::vector<uint32_t>& words) const;
    std::vector<char> loadBlob(const std::string& name) const;
    void storeBlob(const std::string& name, const std::vector<char>& bytes) const;

    // XXH3's 128-bit hash of `text` as 32 hex digits: an entry's file name.
    static std::string hash(const std::string& text);

private:
    std::string folder_;
};

}  // namespace shadetree::render
