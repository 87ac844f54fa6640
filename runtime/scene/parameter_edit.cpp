#include "parameter_edit.h"

#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>

namespace shadetree::scene {

namespace {

std::optional<ValueType> typeNamed(const std::string& word) {
    static const std::map<std::string, ValueType> types = {
        {"float", ValueType::Float}, {"color", ValueType::Color},   {"point", ValueType::Point},
        {"vector", ValueType::Vector}, {"normal", ValueType::Normal}, {"string", ValueType::String}};
    auto it = types.find(word);
    return it == types.end() ? std::nullopt : std::optional<ValueType>(it->second);
}

// The edit's value for `instance`: its own parameter's type where it has one.
void setParameter(ShaderInstance& instance, const ParameterEdit& edit) {
    for (Value& v : instance.params)
        if (v.name == edit.name) {
            if (edit.type) v.type = *edit.type;
            v.numbers = edit.numbers;
            v.strings = edit.strings;
            return;
        }
    Value v;
    v.name = edit.name;
    v.type = edit.type ? *edit.type
             : !edit.strings.empty() ? ValueType::String
             : edit.numbers.size() == 3 ? ValueType::Color
                                        : ValueType::Float;
    v.numbers = edit.numbers;
    v.strings = edit.strings;
    instance.params.push_back(std::move(v));
}

std::shared_ptr<const ShaderInstance>* shaderOf(Attributes& a, ParameterEdit::Target target) {
    switch (target) {
        case ParameterEdit::Target::Surface: return &a.surface;
        case ParameterEdit::Target::Displacement: return &a.displacement;
        case ParameterEdit::Target::Atmosphere: return &a.atmosphere;
        case ParameterEdit::Target::Light: break;
    }
    return nullptr;
}

}  // namespace

bool parseParameterEdit(const std::string& text, ParameterEdit& edit, std::string& error) {
    std::istringstream in(text);
    std::string target, assignment;
    edit = ParameterEdit{};
    if (!(in >> target >> edit.which >> assignment)) {
        error = "'" + text + "': expected TARGET WHICH [TYPE] NAME=VALUE (e.g. \"light 2 intensity=0.5\") or light WHICH on|off";
        return false;
    }
    static const std::map<std::string, ParameterEdit::Target> targets = {
        {"light", ParameterEdit::Target::Light}, {"surface", ParameterEdit::Target::Surface},
        {"displacement", ParameterEdit::Target::Displacement}, {"atmosphere", ParameterEdit::Target::Atmosphere}};
    auto t = targets.find(target);
    if (t == targets.end()) {
        error = "'" + text + "': '" + target + "' is not light, surface, displacement or atmosphere";
        return false;
    }
    edit.target = t->second;
    if (edit.target == ParameterEdit::Target::Light && (assignment == "on" || assignment == "off")) {
        edit.lightOn = assignment == "on";
        return true;
    }
    if (assignment.find('=') == std::string::npos) {  // a type first
        edit.type = typeNamed(assignment);
        if (!edit.type) {
            error = "'" + text + "': '" + assignment + "' is not NAME=VALUE nor a type (float, color, point, vector, normal, string)";
            return false;
        }
        if (!(in >> assignment) || assignment.find('=') == std::string::npos) {
            error = "'" + text + "': expected NAME=VALUE after the type";
            return false;
        }
    }
    const size_t eq = assignment.find('=');
    edit.name = assignment.substr(0, eq);
    std::string rest = assignment.substr(eq + 1), word;
    std::vector<std::string> words;
    if (!rest.empty()) words.push_back(rest);
    while (in >> word) words.push_back(word);
    if (edit.name.empty() || words.empty()) {
        error = "'" + text + "': a parameter needs a name and a value";
        return false;
    }
    if (edit.type == ValueType::String) {
        edit.strings = {words[0]};
        return true;
    }
    for (const std::string& w : words) {
        char* end = nullptr;
        const double v = std::strtod(w.c_str(), &end);
        if (end == w.c_str() || *end) {
            if (words.size() == 1 && !edit.type) {  // one word that is not a number: a string
                edit.strings = {w};
                return true;
            }
            error = "'" + text + "': '" + w + "' is not a number";
            return false;
        }
        edit.numbers.push_back(v);
    }
    const size_t wanted = edit.type ? (*edit.type == ValueType::Float ? 1 : 3) : 0;
    if ((wanted && edit.numbers.size() != wanted) || (!wanted && edit.numbers.size() != 1 && edit.numbers.size() != 3)) {
        error = "'" + text + "': a value has 1 number (float) or 3 (color, point, vector, normal)";
        return false;
    }
    return true;
}

int applyParameterEdit(Frame& frame, const ParameterEdit& edit) {
    int changed = 0;
    if (edit.target == ParameterEdit::Target::Light) {
        for (Light& light : frame.lights)
            if (light.handle == edit.which) {
                setParameter(light.shader, edit);
                ++changed;
            }
        return changed;
    }
    // Each distinct instance once, replaced by its edited copy wherever primitives share it.
    std::map<const ShaderInstance*, std::shared_ptr<const ShaderInstance>> edited;
    std::map<const Attributes*, std::shared_ptr<const Attributes>> attributes;
    for (Primitive& prim : frame.primitives) {
        if (!prim.attributes) continue;
        std::shared_ptr<const Attributes>& copy = attributes[prim.attributes.get()];
        if (!copy) {
            auto a = std::make_shared<Attributes>(*prim.attributes);
            std::shared_ptr<const ShaderInstance>* shader = shaderOf(*a, edit.target);
            if (shader && *shader && (*shader)->name == edit.which) {
                std::shared_ptr<const ShaderInstance>& e = edited[shader->get()];
                if (!e) {
                    auto instance = std::make_shared<ShaderInstance>(**shader);
                    setParameter(*instance, edit);
                    e = std::move(instance);
                    ++changed;
                }
                *shader = e;
            }
            copy = std::move(a);
        }
        prim.attributes = copy;
    }
    return changed;
}

bool switchLight(Frame& frame, const Frame& original, const std::string& handle, bool on) {
    const Light* light = nullptr;
    for (const Light& l : frame.lights)
        if (l.handle == handle) light = &l;
    if (!light) return false;
    const size_t id = size_t(light->id);
    // Whether a primitive's attributes have the light on (lights past lightsOn take their default).
    auto isOn = [&](const Attributes& a) { return id < a.lightsOn.size() ? bool(a.lightsOn[id]) : light->onByDefault; };
    std::map<std::pair<const Attributes*, bool>, std::shared_ptr<const Attributes>> replaced;
    for (size_t i = 0; i < frame.primitives.size() && i < original.primitives.size(); ++i) {
        Primitive& prim = frame.primitives[i];
        if (!prim.attributes) continue;
        const bool wanted = on && (!original.primitives[i].attributes || isOn(*original.primitives[i].attributes));
        if (isOn(*prim.attributes) == wanted) continue;
        std::shared_ptr<const Attributes>& copy = replaced[{prim.attributes.get(), wanted}];
        if (!copy) {
            auto a = std::make_shared<Attributes>(*prim.attributes);
            if (a->lightsOn.size() <= id) {
                const size_t had = a->lightsOn.size();
                a->lightsOn.resize(frame.lights.size());
                for (size_t k = had; k < a->lightsOn.size(); ++k) a->lightsOn[k] = frame.lights[k].onByDefault;
            }
            a->lightsOn[id] = wanted;
            copy = std::move(a);
        }
        prim.attributes = copy;
    }
    return true;
}

}  // namespace shadetree::scene
