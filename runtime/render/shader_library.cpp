#include "shader_library.h"

#include <filesystem>

namespace shadetree::render {

namespace fs = std::filesystem;

ShaderLibrary::ShaderLibrary(std::vector<std::string> searchPath, std::vector<std::string> includeDirs)
    : searchPath_(std::move(searchPath)), includeDirs_(std::move(includeDirs)) {}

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
    const CompiledShader* raw = c.get();
    byName_[name] = std::move(c);
    return raw;
}

sl::EmittedShader emitModule(const CompiledShader& shader, sl::EmitMode mode, const std::string& prefix) {
    sl::EmitOptions o;
    o.mode = mode;
    o.prefix = prefix;
    // Warnings were reported when the shader was checked; the emitter's go to a scratch list.
    sl::Diagnostics scratch(*shader.frontEnd.sources);
    return sl::emitShader(*shader.frontEnd.unit, *shader.shader, *shader.frontEnd.sources, scratch, o);
}

}  // namespace shadetree::render
