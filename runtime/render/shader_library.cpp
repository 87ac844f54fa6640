#include "shader_library.h"

#include <algorithm>
#include <filesystem>

namespace shadetree::render {

namespace fs = std::filesystem;

ShaderLibrary::ShaderLibrary(std::vector<std::string> searchPath, std::vector<std::string> includeDirs)
    : searchPath_(std::move(searchPath)), includeDirs_(std::move(includeDirs)) {}

namespace {

// What the back end finds that the checker cannot (a spline past its 64 values, ...):
// the shader is emitted once in each mode; an error fails the shader as the checker's
// do, and the warnings join the checker's (each once).
bool checkEmission(CompiledShader& c, const std::string& name, std::string& error) {
    sl::Diagnostics found(*c.frontEnd.sources);
    for (sl::EmitMode mode : {sl::EmitMode::Derivatives, sl::EmitMode::NoDerivatives}) {
        sl::EmitOptions o;
        o.mode = mode;
        sl::emitShader(*c.frontEnd.unit, *c.shader, *c.frontEnd.sources, found, o);
        if (found.errorCount() > 0) break;  // the other mode would say the same
    }
    if (found.errorCount() > 0) {
        error = "shader '" + name + "' has errors:\n" + found.renderAll();
        return false;
    }
    for (const sl::Diagnostic& w : found.all()) {
        const std::string line = found.formatLoc(w.loc) + ": " + w.message;
        if (w.severity == sl::Severity::Warning && std::find(c.warnings.begin(), c.warnings.end(), line) == c.warnings.end())
            c.warnings.push_back(line);
    }
    return true;
}

}  // namespace

const CompiledShader* ShaderLibrary::find(const std::string& name, std::string& error) {
    if (auto it = byName_.find(name); it != byName_.end()) return it->second.get();
    std::string path;
    for (const std::string& dir : searchPath_) {
        fs::path candidate = fs::path(dir) / (name + ".sl");
        std::error_code ec;
        if (fs::is_regular_file(candidate, ec)) {
            path = candidate.string();
            break;
        }
    }
    if (path.empty()) {
        error = "shader '" + name + "' not found (looked for " + name + ".sl in ";
        for (size_t i = 0; i < searchPath_.size(); ++i)
            error += (i ? ", '" : "'") + (searchPath_[i].empty() ? std::string(".") : searchPath_[i]) + "'";
        error += ")";
        return nullptr;
    }
    auto c = std::make_unique<CompiledShader>();
    c->path = path;
    sl::FrontEndOptions options;
    // #include resolves from the shader's folder (the preprocessor's own rule), the search path and -I.
    options.preprocess.includeDirs = searchPath_;
    options.preprocess.includeDirs.insert(options.preprocess.includeDirs.end(), includeDirs_.begin(), includeDirs_.end());
    c->frontEnd = sl::compileFile(path, options);
    if (c->frontEnd.status != sl::FrontEndStatus::Ok) {
        error = c->frontEnd.status == sl::FrontEndStatus::Unreadable
                    ? "cannot read shader '" + path + "': " + c->frontEnd.readError
                    : "shader '" + name + "' has errors:\n" + c->frontEnd.diagnostics->renderAll();
        return nullptr;
    }
    for (const auto& s : c->frontEnd.unit->shaders)
        if (s->name == name) c->shader = s.get();
    if (!c->shader && !c->frontEnd.unit->shaders.empty()) c->shader = c->frontEnd.unit->shaders.front().get();
    if (!c->shader) {
        error = "'" + path + "' defines no shader";
        return nullptr;
    }
    const sl::Diagnostics& d = *c->frontEnd.diagnostics;
    for (const sl::Diagnostic& w : d.all())
        if (w.severity == sl::Severity::Warning) c->warnings.push_back(d.formatLoc(w.loc) + ": " + w.message);
    if (!checkEmission(*c, name, error)) return nullptr;
    const CompiledShader* raw = c.get();
    byName_[name] = std::move(c);
    return raw;
}

sl::EmittedShader emitModule(const CompiledShader& shader, sl::EmitMode mode, const std::string& prefix) {
    sl::EmitOptions o;
    o.mode = mode;
    o.prefix = prefix;
    // Its diagnostics were reported when the library found it (checkEmission).
    sl::Diagnostics scratch(*shader.frontEnd.sources);
    return sl::emitShader(*shader.frontEnd.unit, *shader.shader, *shader.frontEnd.sources, scratch, o);
}

}  // namespace shadetree::render
