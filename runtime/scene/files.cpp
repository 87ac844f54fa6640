#include "runtime/scene/files.h"

#include <filesystem>

namespace shadetree::scene {

std::string notAPlainFile(const std::string& path, const std::string& what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) return "no such file";
    if (fs::is_directory(status)) return "it is a folder, not " + what;
    if (!fs::is_regular_file(status)) return "it is not a regular file";
    return {};
}

}  // namespace shadetree::scene
