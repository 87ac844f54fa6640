// Source files and locations. Every token and tree node carries a SourceLoc
// that points where its text was written: through #include (each inclusion is
// its own FileId, remembering where it was included from) and through macro
// expansion (each expansion is recorded with its call site).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace shadetree::sl {

using FileId = uint32_t;
using ExpansionId = uint32_t;
inline constexpr FileId kNoFile = 0xffffffffu;
inline constexpr ExpansionId kNoExpansion = 0xffffffffu;

struct SourceLoc {
    FileId file = kNoFile;
    uint32_t line = 0;    // 1-based; 0 = unknown
    uint32_t column = 0;  // 1-based; 0 = unknown
    ExpansionId expansion = kNoExpansion;  // innermost macro expansion this token came from

    bool valid() const { return file != kNoFile && line != 0; }
};

// One inclusion of one file (a header included twice has two FileIds).
struct SourceFile {
    std::string path;                   // as it should be printed
    std::shared_ptr<const std::string> text;  // may be null when unreadable/virtual
    SourceLoc includedFrom;             // invalid for the main file
};

// One macro expansion: which macro, and where it was invoked.
struct MacroExpansion {
    std::string macro;
    SourceLoc callSite;  // its own expansion field chains to an outer expansion
};

class SourceManager {
public:
    FileId addFile(std::string path, std::shared_ptr<const std::string> text,
                   SourceLoc includedFrom = {});
    ExpansionId addExpansion(std::string macro, SourceLoc callSite);

    const SourceFile& file(FileId id) const { return files_.at(id); }
    const MacroExpansion& expansion(ExpansionId id) const { return expansions_.at(id); }
    size_t fileCount() const { return files_.size(); }

    // The text of line `line` (1-based) of a file, without its newline; empty if unknown.
    std::string_view lineText(FileId file, uint32_t line) const;

    // Finds the FileId most recently added for `path` (used to map the
    // preprocessor's positions, which name files by path, back to inclusions).
    FileId findLatest(std::string_view path) const;

private:
    std::vector<SourceFile> files_;
    std::vector<MacroExpansion> expansions_;
};

}  // namespace shadetree::sl
