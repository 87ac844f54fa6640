#include "runtime/scene/scene.h"

#include <algorithm>

#include <cctype>

namespace shadetree::scene {

std::string Origin::prefix() const {
    if (file.empty()) return {};
    return line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
}

int Value::components() const {
    switch (type) {
        case ValueType::Float:
        case ValueType::Integer:
        case ValueType::String: return 1;
        case ValueType::Color:
        case ValueType::Point:
        case ValueType::Vector:
        case ValueType::Normal: return 3;
        case ValueType::HPoint: return 4;
        case ValueType::Matrix: return 16;
    }
    return 1;
}

const std::vector<std::string>& knownPixelFilterNames() {
    static const std::vector<std::string> names = {"box",    "triangle", "catmull-rom", "gaussian", "sinc",
                                                   "bessel", "disk",     "mitchell",    "separable-catmull-rom",
                                                   "blackman-harris", "lanczos"};
    return names;
}

bool isKnownPixelFilter(const std::string& name) {
    const std::vector<std::string>& names = knownPixelFilterNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

bool writesDepthOnly(const Display& display) {
    const std::string type = lower(display.type), mode = lower(display.mode);
    return type == "zfile" || type == "shadow" || mode == "z";
}

bool writesDepthOnly(const Frame& frame) {
    return !frame.displays.empty() &&
           std::all_of(frame.displays.begin(), frame.displays.end(), [](const Display& d) { return writesDepthOnly(d); });
}

bool writesDepth(const Frame& frame) {
    return frame.displays.empty() || std::any_of(frame.displays.begin(), frame.displays.end(), [](const Display& d) {
               return writesDepthOnly(d) || lower(d.mode).find('z') != std::string::npos;
           });
}

}  // namespace shadetree::scene
