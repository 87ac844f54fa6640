// The shaders a scene names, found along the shader search path as NAME.sl,
// compiled once per process (keyed by path and content) and emitted as the
// modules the renderer's stages link (runtime/render/render_stages.h).
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "compiler/compiler.h"
#include "compiler/emit_glsl.h"

namespace shadetree::render {

// A file a compile read, when it was last written and its size then (the size too: a save that
// truncates and then writes may do both within one tick of the file system's clock).
struct FileStamp {
    std::string path;
    std::filesystem::file_time_type written;
    uintmax_t size = 0;
    bool operator==(const FileStamp&) const = default;
};

struct CompiledShader {
    std::string path;
    sl::FrontEndResult frontEnd;
    const sl::FunctionDecl* shader = nullptr;  // the file's shader (the first one named like the file, else the first)
    std::vector<std::string> warnings;         // the compiler's: "file:line:col: message", one each
};

// One compile of NAME.sl: the shader, or the error (with the compiler's diagnostics), and the
// files it read (the .sl and what it includes), to tell when to compile it again.
struct ShaderAttempt {
    std::unique_ptr<CompiledShader> shader;
    std::string error;
    std::vector<FileStamp> inputs;
};

class ShaderLibrary {
public:
    // `searchPath`: folders in order; `includeDirs` for #include.
    ShaderLibrary(std::vector<std::string> searchPath, std::vector<std::string> includeDirs);

    // Finds and compiles NAME.sl. Null with `error` set when it is missing or
    // has errors (the error holds the compiler's diagnostics).
    const CompiledShader* find(const std::string& name, std::string& error);

    const std::vector<std::string>& searchPath() const { return searchPath_; }

    // Live editing (the viewer): the shaders found so far whose files changed on disk since
    // their last compile; compileAgain() reads only the files (another thread may run it while
    // this one renders); install() puts a shader that compiled in place of the one before it
    // (kept alive: frames may still point to it) and remembers a failed attempt's files, so
    // that only a later change tries again.
    //
    // A change is listed once the files have stayed as they are for `settle` (until then
    // `saving` says there is one): an editor's save may be a truncate and then writes, and a
    // compile between them would report the errors of half a file.
    struct Changes {
        std::vector<std::string> names;
        bool saving = false;
    };
    Changes changed(std::chrono::milliseconds settle = kSaveSettle);
    static constexpr std::chrono::milliseconds kSaveSettle{60};
    ShaderAttempt compileAgain(const std::string& name) const { return compile(name); }
    void install(const std::string& name, ShaderAttempt attempt);

private:
    std::vector<std::string> searchPath_, includeDirs_;
    std::map<std::string, std::unique_ptr<CompiledShader>> byName_;
    std::map<std::string, std::vector<FileStamp>> inputs_;  // of each name's last attempt
    std::vector<std::unique_ptr<CompiledShader>> replaced_;
    struct Unsettled {  // a change seen: the files as they were, and since when they are so
        std::vector<FileStamp> stamps;
        std::chrono::steady_clock::time_point since;
    };
    std::map<std::string, Unsettled> unsettled_;

    ShaderAttempt compile(const std::string& name) const;
};

// The shader's module for one stage kind, with a prefix (light modules are "L<k>_").
sl::EmittedShader emitModule(const CompiledShader& shader, sl::EmitMode mode, const std::string& prefix = "");

}  // namespace shadetree::render
