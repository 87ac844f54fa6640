// The back end as one call, after the front end (compiler.h): every shader
// of a checked unit becomes its stages (stages.h) in GLSL and, on request,
// SPIR-V (spirv.h). Any message glslang or SPIRV-Tools gives is an internal
// error, reported at the .sl line that produced it: if the front end
// accepted a shader, the back end must compile it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compiler/compiler.h"
#include "compiler/stages.h"

namespace shadetree::sl {

struct BackEndOptions {
    bool spirv = false;     // also compile each stage to SPIR-V and validate it
    bool optimize = false;  // -O: SPIRV-Tools' performance passes
};

struct StageOutput {
    std::string fileName;  // NAME.STAGE.glsl
    ShaderStage stage = ShaderStage::Fragment;
    std::string role;
    std::string glsl;
    std::vector<uint32_t> spirv;  // when BackEndOptions::spirv
};

struct ShaderOutput {
    const FunctionDecl* shader = nullptr;
    AssembledShader assembled;
    std::vector<StageOutput> stages;
};

struct BackEndResult {
    bool ok = true;              // false: the back end reported an error (the emitter's or an internal one)
    bool internalError = false;  // one of them is an internal error: a bug in the compiler, not in the shader
    std::vector<ShaderOutput> shaders;
};

// Runs the back end over every shader of `frontEnd` (which must have no
// errors), reporting into frontEnd.diagnostics; any error it reports there
// makes the result not ok.
BackEndResult compileBackEnd(FrontEndResult& frontEnd, const BackEndOptions& options);

// Reports glslang's or SPIRV-Tools' messages about a generated stage as
// internal errors, each at the .sl line its #line directive names (or without
// a location, with a note, when the line is in generated code).
void reportInternalErrors(Diagnostics& diags, const SourceManager& sources, const std::string& shaderName,
                          const std::string& stageFile, const std::vector<GlslMessage>& messages,
                          const std::string& log);

// The reflection of one compiled shader (docs/abi.md): type, name, parameters
// (storage, type, default, uniform-block offset), globals read and written,
// string table, textures, coordinate systems, derivative sites, bind-time
// string calls and the stages written.
nlohmann::json reflectCompiledShader(const ShaderOutput& shader);

}  // namespace shadetree::sl
