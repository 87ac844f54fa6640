#include "compiler/basic/source.h"

namespace shadetree::sl {

FileId SourceManager::addFile(std::string path, std::shared_ptr<const std::string> text,
                              SourceLoc includedFrom) {
    files_.push_back({std::move(path), std::move(text), includedFrom});
    return static_cast<FileId>(files_.size() - 1);
}

ExpansionId SourceManager::addExpansion(std::string macro, SourceLoc callSite) {
    expansions_.push_back({std::move(macro), callSite});
    return static_cast<ExpansionId>(expansions_.size() - 1);
}

std::string_view SourceManager::lineText(FileId id, uint32_t line) const {
    if (id >= files_.size() || !files_[id].text || line == 0) return {};
    std::string_view text = *files_[id].text;
    size_t pos = 0;
    for (uint32_t l = 1; l < line; ++l) {
        pos = text.find('\n', pos);
        if (pos == std::string_view::npos) return {};
        ++pos;
    }
    size_t end = text.find('\n', pos);
    std::string_view result = text.substr(pos, end == std::string_view::npos ? end : end - pos);
    if (!result.empty() && result.back() == '\r') result.remove_suffix(1);
    return result;
}

FileId SourceManager::findLatest(std::string_view path) const {
    for (size_t i = files_.size(); i-- > 0;)
        if (files_[i].path == path) return static_cast<FileId>(i);
    return kNoFile;
}

}  // namespace shadetree::sl
