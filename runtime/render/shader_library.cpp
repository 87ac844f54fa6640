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

// When each file was last written and its size (a file that is gone: the earliest time, so it differs).
std::vector<FileStamp> stampsOf(const std::vector<std::string>& paths) {
    std::vector<FileStamp> stamps;
    for (const std::string& p : paths) {
        std::error_code ec;
        const fs::file_time_type t = fs::last_write_time(p, ec);
        const uintmax_t size = ec ? 0 : fs::file_size(p, ec);
        stamps.push_back({p, ec ? fs::file_time_type::min() : t, ec ? 0 : size});
    }
    return stamps;
}

}  // namespace

ShaderAttempt ShaderLibrary::compile(const std::string& name) const {
    ShaderAttempt a;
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
        a.error = "shader '" + name + "' not found (looked for " + name + ".sl in ";
        for (size_t i = 0; i < searchPath_.size(); ++i)
            a.error += (i ? ", '" : "'") + (searchPath_[i].empty() ? std::string(".") : searchPath_[i]) + "'";
        a.error += ")";
        return a;
    }
    auto c = std::make_unique<CompiledShader>();
    c->path = path;
    // The shader's own stamp is taken before it is read: a save that lands while it is read
    // then differs from the stamp and is compiled again (one taken after would hide it).
    const FileStamp before = stampsOf({path}).front();
    sl::FrontEndOptions options;
    // #include resolves from the shader's folder (the preprocessor's own rule), the search path and -I.
    options.preprocess.includeDirs = searchPath_;
    options.preprocess.includeDirs.insert(options.preprocess.includeDirs.end(), includeDirs_.begin(), includeDirs_.end());
    c->frontEnd = sl::compileFile(path, options);
    std::vector<std::string> read{path};
    if (c->frontEnd.sources)
        for (size_t f = 0; f < c->frontEnd.sources->fileCount(); ++f) {
            const std::string& p = c->frontEnd.sources->file(sl::FileId(f)).path;
            if (std::find(read.begin(), read.end(), p) == read.end() && fs::is_regular_file(p)) read.push_back(p);
        }
    a.inputs = stampsOf(read);
    a.inputs.front() = before;
    if (c->frontEnd.status != sl::FrontEndStatus::Ok) {
        a.error = c->frontEnd.status == sl::FrontEndStatus::Unreadable
                      ? "cannot read shader '" + path + "': " + c->frontEnd.readError
                      : "shader '" + name + "' has errors:\n" + c->frontEnd.diagnostics->renderAll();
        return a;
    }
    for (const auto& s : c->frontEnd.unit->shaders)
        if (s->name == name) c->shader = s.get();
    if (!c->shader && !c->frontEnd.unit->shaders.empty()) c->shader = c->frontEnd.unit->shaders.front().get();
    if (!c->shader) {
        a.error = "'" + path + "' defines no shader";
        return a;
    }
    const sl::Diagnostics& d = *c->frontEnd.diagnostics;
    for (const sl::Diagnostic& w : d.all())
        if (w.severity == sl::Severity::Warning) c->warnings.push_back(d.formatLoc(w.loc) + ": " + w.message);
    if (!checkEmission(*c, name, a.error)) return a;
    a.shader = std::move(c);
    return a;
}

const CompiledShader* ShaderLibrary::find(const std::string& name, std::string& error) {
    if (auto it = byName_.find(name); it != byName_.end()) return it->second.get();
    ShaderAttempt a = compile(name);
    inputs_[name] = a.inputs;
    if (!a.shader) {
        error = a.error;
        return nullptr;
    }
    const CompiledShader* raw = a.shader.get();
    byName_[name] = std::move(a.shader);
    return raw;
}

ShaderLibrary::Changes ShaderLibrary::changed(std::chrono::milliseconds settle) {
    Changes changes;
    const auto now = std::chrono::steady_clock::now();
    for (const auto& [name, shader] : byName_) {
        auto it = inputs_.find(name);
        if (it == inputs_.end()) continue;
        std::vector<FileStamp> stamps;
        {
            std::vector<std::string> paths;
            for (const FileStamp& f : it->second) paths.push_back(f.path);
            stamps = stampsOf(paths);
        }
        if (stamps == it->second) {
            unsettled_.erase(name);
            continue;
        }
        // Not the file's time against the clock: a truncate need not move the time.
        Unsettled& u = unsettled_[name];
        if (u.stamps != stamps) u = {stamps, now};
        if (now - u.since >= settle) changes.names.push_back(name);
        else changes.saving = true;
    }
    return changes;
}

void ShaderLibrary::install(const std::string& name, ShaderAttempt attempt) {
    inputs_[name] = attempt.inputs;
    unsettled_.erase(name);
    if (!attempt.shader) return;
    std::unique_ptr<CompiledShader>& slot = byName_[name];
    if (slot) replaced_.push_back(std::move(slot));
    slot = std::move(attempt.shader);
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
