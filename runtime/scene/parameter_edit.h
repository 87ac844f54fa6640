// A change of one shader parameter in a frame, as the viewer makes them (its
// --set flag, later its panel): a light's by its RIB handle, or every instance
// of a surface, displacement or atmosphere shader by the shader's name.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/scene/scene.h"

namespace shadetree::scene {

struct ParameterEdit {
    enum class Target { Light, Surface, Displacement, Atmosphere };
    Target target = Target::Light;
    std::string which;              // the light's handle, or the shader's name
    std::optional<ValueType> type;  // given ("color Cs=1 0 0"); else the RIB's, else float or color
    std::string name;
    std::vector<double> numbers;
    std::vector<std::string> strings;  // a string parameter's value
    std::optional<bool> lightOn;       // "light 3 off": the light switched (no parameter named)
};

// Parses "light 2 intensity=0.5", "surface plastic Kd=0.3", "light key color lightcolor=1 0.9 0.8",
// "surface paintedplastic texturename=grid.tex", "light 3 off", "light 3 on". False with `error`
// saying what is wrong.
bool parseParameterEdit(const std::string& text, ParameterEdit& edit, std::string& error);

// Sets the parameter on every instance the edit names (the others keep theirs: instances are
// replaced, not changed in place, where primitives share them). Returns how many changed; 0 when
// nothing in the frame is named so.
int applyParameterEdit(Frame& frame, const ParameterEdit& edit);

// Turns the light with RIB handle `handle` off on every primitive of `frame`, or back on where
// `original` (the frame as the RIB gave it, primitives in the same order) has it on. Returns
// false when the frame has no such light.
bool switchLight(Frame& frame, const Frame& original, const std::string& handle, bool on);

}  // namespace shadetree::scene
