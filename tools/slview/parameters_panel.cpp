#include "parameters_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace shadetree::view {

namespace {

std::string numbersText(const std::vector<double>& numbers) {
    std::string s;
    char one[32];
    for (double v : numbers) {
        std::snprintf(one, sizeof one, "%s%g", s.empty() ? "" : " ", v);
        s += one;
    }
    return s;
}

// A parameter the panel can edit: uniform, not an output, one float, colour, point, vector,
// normal or string.
bool editable(const render::ShaderParameter& p) {
    return p.isUniform && !p.isOutput && p.arrayLength < 0 && p.type != scene::ValueType::Matrix &&
           p.type != scene::ValueType::HPoint;
}

int floatsOf(scene::ValueType t) { return t == scene::ValueType::Float ? 1 : 3; }

}  // namespace

void ParametersPanel::build(render::Renderer& renderer, const scene::Frame& frame, const std::string& baseDir) {
    shaders_.clear();
    auto add = [&](scene::ParameterEdit::Target target, const std::string& which, const std::string& title,
                   const scene::ShaderInstance& instance) {
        Shader s;
        s.target = target;
        s.which = which;
        s.title = title;
        std::vector<render::ShaderParameter> params;
        std::string error;
        if (!renderer.shaderParameters(frame, baseDir, instance.name, params, error)) s.problem = error;
        for (const render::ShaderParameter& info : params) {
            if (!editable(info)) continue;
            Parameter p;
            p.info = info;
            p.fallback = !info.hasDefault ? "(computed)" : info.type == scene::ValueType::String
                                                               ? (info.defaultStrings.empty() ? "" : info.defaultStrings[0])
                                                               : numbersText(info.defaultNumbers);
            p.rib = "(not given)";
            std::vector<double> numbers = info.defaultNumbers;
            std::vector<std::string> strings = info.defaultStrings;
            for (const scene::Value& v : instance.params)
                if (v.name == info.name) {
                    numbers = v.numbers;
                    strings = v.strings;
                    p.rib = v.type == scene::ValueType::String ? (v.strings.empty() ? "" : v.strings[0]) : numbersText(v.numbers);
                }
            p.value.assign(size_t(floatsOf(info.type)), 0.0f);
            for (size_t k = 0; k < p.value.size() && k < numbers.size(); ++k) p.value[k] = float(numbers[k]);
            if (!strings.empty()) p.text = strings[0];
            s.parameters.push_back(std::move(p));
        }
        shaders_.push_back(std::move(s));
    };
    for (const scene::Light& light : frame.lights)
        add(scene::ParameterEdit::Target::Light, light.handle, "light " + light.handle + " (" + light.shader.name + ")", light.shader);
    // Each surface and displacement shader once, with its first instance's values.
    std::set<std::pair<int, std::string>> seen;
    for (const scene::Primitive& prim : frame.primitives) {
        if (!prim.attributes) continue;
        const std::pair<scene::ParameterEdit::Target, const scene::ShaderInstance*> kinds[] = {
            {scene::ParameterEdit::Target::Surface, prim.attributes->surface.get()},
            {scene::ParameterEdit::Target::Displacement, prim.attributes->displacement.get()}};
        for (auto [target, instance] : kinds)
            if (instance && seen.insert({int(target), instance->name}).second)
                add(target, instance->name,
                    std::string(target == scene::ParameterEdit::Target::Surface ? "surface " : "displacement ") + instance->name,
                    *instance);
    }
}

ParametersPanel::Changes ParametersPanel::draw(const FrameReport& report) {
    Changes changes;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, 420), ImGuiCond_FirstUseEver);
    ImGui::Begin("slview");
    ImGui::Text("%s in %.1f ms, %dx%d samples", report.kind.c_str(), report.ms, report.stats.samplesX, report.stats.samplesY);
    ImGui::Text("depth %.1f  G-buffer %.1f  lighting %.1f  resolve %.1f ms", report.stats.depthMs, report.stats.gbufferMs,
                report.stats.lightingMs, report.stats.resolveMs);
    for (const std::string& problem : report.problems)  // a shader edited into errors: the last good one runs
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", problem.c_str());
    if (ImGui::Button("RIB camera (H)")) changes.home = true;
    // The G-buffer's channels one by one (rendered as output variables: each shading point's value).
    if (ImGui::BeginCombo("show", report.channel.empty() ? "colour" : report.channel.c_str())) {
        if (ImGui::Selectable("colour", report.channel.empty())) changes.channel = "";
        for (const std::string& f : report.stats.gbufferFields)
            if (f != "object" && f.find(' ') == std::string::npos && ImGui::Selectable(f.c_str(), f == report.channel))
                changes.channel = f;
        ImGui::EndCombo();
    }
    for (Shader& s : shaders_) {
        ImGui::PushID(s.title.c_str());
        if (ImGui::CollapsingHeader(s.title.c_str(), s.target == scene::ParameterEdit::Target::Light ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
            if (!s.problem.empty()) ImGui::TextWrapped("%s", s.problem.c_str());
            if (s.target == scene::ParameterEdit::Target::Light && ImGui::Checkbox("on", &s.on))
                changes.lightSwitches.emplace_back(s.which, s.on);
            for (Parameter& p : s.parameters) {
                bool changed = false;
                const char* name = p.info.name.c_str();
                switch (p.info.type) {
                    case scene::ValueType::String: changed = ImGui::InputText(name, &p.text, ImGuiInputTextFlags_EnterReturnsTrue); break;
                    case scene::ValueType::Color: changed = ImGui::ColorEdit3(name, p.value.data(), ImGuiColorEditFlags_Float); break;
                    case scene::ValueType::Float:
                        changed = ImGui::DragFloat(name, p.value.data(), std::max(0.001f, std::abs(p.value[0]) * 0.01f));
                        break;
                    default: changed = ImGui::DragFloat3(name, p.value.data(), 0.01f); break;
                }
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("RIB: %s\ndefault: %s", p.rib.c_str(), p.fallback.c_str());
                if (!changed) continue;
                scene::ParameterEdit e;
                e.target = s.target;
                e.which = s.which;
                e.type = p.info.type;
                e.name = p.info.name;
                if (p.info.type == scene::ValueType::String) e.strings = {p.text};
                else e.numbers.assign(p.value.begin(), p.value.end());
                changes.edits.push_back(std::move(e));
            }
        }
        ImGui::PopID();
    }
    ImGui::End();
    return changes;
}

}  // namespace shadetree::view
