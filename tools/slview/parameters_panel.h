// The viewer's panel content: a widget for every instance parameter of the
// frame's lights (by LightSource handle) and of its surface and displacement
// shaders (every instance of a shader at once), with the RIB's value and the
// shader's default; lights on and off; what the last frame cost.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "runtime/render/renderer.h"
#include "runtime/scene/parameter_edit.h"

namespace shadetree::view {

// What the last frame was, for the panel's first lines.
struct FrameReport {
    std::string kind;  // "drawn", "relit", "moving: draft at half size"
    double ms = 0;
    render::RenderStats stats;
    std::vector<std::string> problems;  // shaders that no longer compile: their diagnostics
    std::string channel;                // the G-buffer channel shown (empty: the colour)
};

class ParametersPanel {
public:
    // The shaders' parameters (the renderer's compiled shaders' reflection); a shader that cannot
    // be found is listed with the reason.
    void build(render::Renderer& renderer, const scene::Frame& frame, const std::string& baseDir);
    // Draws the panel (inside an ImGui frame); returns the changes the user made in it.
    struct Changes {
        std::vector<scene::ParameterEdit> edits;
        std::vector<std::pair<std::string, bool>> lightSwitches;  // handle, on
        bool home = false;  // back to the RIB's camera
        std::optional<std::string> channel;  // a G-buffer channel to show ("": the colour)
    };
    Changes draw(const FrameReport& report);

private:
    struct Parameter {
        render::ShaderParameter info;
        std::vector<float> value;  // what the widget edits (1 or 3 floats)
        std::string text;          // a string parameter's value
        std::string rib, fallback; // the RIB's value and the shader's default, as text
    };
    struct Shader {
        scene::ParameterEdit::Target target = scene::ParameterEdit::Target::Light;
        std::string which, title, problem;
        bool on = true;  // lights
        std::vector<Parameter> parameters;
    };
    std::vector<Shader> shaders_;
};

}  // namespace shadetree::view
