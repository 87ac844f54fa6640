// Stage assembly: emitted shader modules (emit_glsl.h) become complete GLSL
// stages — #version, the ABI prologue, the hooks, the prelude items the code
// calls, the modules, and main(). docs/abi.md says which stage runs which
// shader type; this file writes them.
#pragma once

#include <string>
#include <vector>

#include "compiler/basic/diagnostics.h"
#include "compiler/emit_glsl.h"
#include "compiler/frontend/ast.h"
#include "compiler/spirv.h"

namespace shadetree::sl {

// One float-record layout: a value of `components` floats at `offset` in a
// per-sample record of `stride` floats (the standalone harness's buffers).
struct RecordField {
    std::string name;  // a global ("P"), "site3", or "param:NAME"
    int offset = 0;
    int components = 1;
};

struct AssembledStage {
    ShaderStage stage = ShaderStage::Fragment;
    std::string role;  // "gbuffer", "lighting", "light", "displace", "bump", "volume", "imager", "transform"
    std::string glsl;
    // The standalone harness's record layouts (floats): what a stage reads per
    // sample and what it writes.
    std::vector<RecordField> inputs, outputs;
    int inputStride = 0, outputStride = 0;
};

struct AssembledShader {
    EmittedShader module;  // of the shader's main stage (for reflection: sites, params)
    std::vector<AssembledStage> stages;
};

// The hooks every stage declares before the prelude (docs/abi.md), and the
// default harness's definitions of them (texture hooks only on request: they
// need the texture prelude's options struct).
std::string stageHookPrototypes();
std::string standaloneHookDefinitions(bool withTextureHooks);

// Every stage of one shader with the default harness (docs/abi.md): globals
// and varying parameters from a per-sample record buffer, uniform parameters
// from their std140 block, one distant white light, identity spaces, 1×1
// white textures. Each stage compiles on its own, so any shader can be checked.
AssembledShader assembleStandalone(const TranslationUnit& unit, const FunctionDecl& shader,
                                   const SourceManager& sources, Diagnostics& diags);

}  // namespace shadetree::sl
