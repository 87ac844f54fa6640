// The shaders a scene names, found along the shader search path as NAME.sl,
// compiled once per process (keyed by path and content) and emitted as the
// modules the renderer's stages link (runtime/render/render_stages.h).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "compiler/compiler.h"
#include "compiler/emit_glsl.h"

namespace shadetree::render {

struct CompiledShader {
    std::string path;
    sl::FrontEndResult frontEnd;
    const sl::FunctionDecl* shader = nullptr;  // the file's shader (the first one named like the file, else the first)
    std::vector<std::string> warnings;         // the compiler's: "file:line:col: message", one each
};

class ShaderLibrary {
public:
    // `searchPath`: folders in order; `includeDirs` for #include.
    ShaderLibrary(std::vector<std::string> searchPath, std::vector<std::string> includeDirs);

    // Finds and compiles NAME.sl. Null with `error` set when it is missing or
    // has errors (the error holds the compiler's diagnostics).
    const CompiledShader* find(const std::string& name, std::string& error);

    const std::vector<std::string>& searchPath() const { return searchPath_; }

private:
    std::vector<std::string> searchPath_, includeDirs_;
    std::map<std::string, std::unique_ptr<CompiledShader>> byName_;
};

// The shader's module for one stage kind, with a prefix (light modules are "L<k>_").
sl::EmittedShader emitModule(const CompiledShader& shader, sl::EmitMode mode, const std::string& prefix = "");

}  // namespace shadetree::render
