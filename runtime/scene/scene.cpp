#include "runtime/scene/scene.h"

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

}  // namespace shadetree::scene
