#include "compiler/frontend/globals.h"

namespace shadetree::sl {
namespace {

constexpr unsigned S = shaderBit(ShaderType::Surface);
constexpr unsigned L = shaderBit(ShaderType::Light);
constexpr unsigned D = shaderBit(ShaderType::Displacement);
constexpr unsigned V = shaderBit(ShaderType::Volume);
constexpr unsigned I = shaderBit(ShaderType::Imager);
constexpr unsigned T = shaderBit(ShaderType::Transformation);
constexpr unsigned ALL = S | L | D | V | I | T;

constexpr auto U = Variability::Uniform;
constexpr auto Y = Variability::Varying;

// name, type, variability, readable in, writable in, light-loop only (surface, volume), and where
// reading it is an extension (aqsl accepts each of these) with what it holds there.
constexpr GlobalInfo kGlobals[] = {
    {"Cs", BaseType::Color, Y, S, 0, false},
    {"Os", BaseType::Color, Y, S, 0, false},
    {"P", BaseType::Point, Y, S | L | D | V | I | T, S | D | T, false},
    {"dPdu", BaseType::Vector, Y, S | L | D, 0, false},
    {"dPdv", BaseType::Vector, Y, S | L | D, 0, false},
    {"N", BaseType::Normal, Y, S | L | D, S | D, false},
    {"Ng", BaseType::Normal, Y, S | L | D, 0, false},
    {"u", BaseType::Float, Y, S | L | D, 0, false},
    {"v", BaseType::Float, Y, S | L | D, 0, false},
    {"du", BaseType::Float, Y, S | L | D, 0, false},
    {"dv", BaseType::Float, Y, S | L | D, 0, false},
    {"s", BaseType::Float, Y, S | L | D, 0, false, I, "of Aqsis", "the pixel's raster x plus 0.5"},
    {"t", BaseType::Float, Y, S | L | D, 0, false, I, "of Aqsis", "the pixel's raster y plus 0.5"},
    // Volume shaders read them too, inside illuminance (lit fog and smoke).
    {"L", BaseType::Vector, Y, S | L | V, L, true},
    {"Cl", BaseType::Color, Y, S | L | V, L, true},
    {"Ol", BaseType::Color, Y, S | L | V, L, true},
    {"Ps", BaseType::Point, Y, L, 0, false},
    {"E", BaseType::Point, U, S | L | D | V, 0, false},
    {"I", BaseType::Vector, Y, S | D | V, 0, false, L, "that aqsl accepts (Aqsis leaves it 0)",
     "here, the direction from the eye to the point being lit (Ps - E)"},
    {"Ns", BaseType::Normal, Y, 0, 0, false, L,
     "of Aqsis", "the normal of the point being lit (the illuminance loop's axis, else the surface's N)"},
    {"Ci", BaseType::Color, Y, S | V | I, S | V | I, false},
    {"Oi", BaseType::Color, Y, S | V | I, S | V | I, false},
    {"alpha", BaseType::Float, Y, I, I, false},
    {"ncomps", BaseType::Float, U, ALL, 0, false},
    {"time", BaseType::Float, U, ALL, 0, false},
    {"dtime", BaseType::Float, U, ALL, 0, false},
    {"dPdtime", BaseType::Vector, Y, S, 0, false},
};

}  // namespace

std::span<const GlobalInfo> globalTable() { return kGlobals; }

const GlobalInfo* findGlobal(std::string_view name) {
    for (const GlobalInfo& g : kGlobals)
        if (g.name == name) return &g;
    return nullptr;
}

}  // namespace shadetree::sl
