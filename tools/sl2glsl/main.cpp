// sl2glsl: the RSL compiler's command line, a thin layer over compiler/.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>
#include <set>
#include <algorithm>

#include "compiler/backend.h"
#include "compiler/compiler.h"
#include "compiler/dot.h"
#include "compiler/info.h"

namespace sl = shadetree::sl;

namespace {

constexpr int kExitErrors = 1;  // the shader has errors
constexpr int kExitUsage = 2;   // bad command line or unreadable input

std::pair<std::string, std::string> splitDefine(const std::string& d) {
    size_t eq = d.find('=');
    if (eq == std::string::npos) return {d, "1"};
    return {d.substr(0, eq), d.substr(eq + 1)};
}

// Writes `text` to `path` through a temporary file, so that a failure never
// leaves a half-written file behind.
bool writeAtomically(const std::filesystem::path& path, const std::string& text, std::string* error) {
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        errno = 0;
        std::ofstream out(tmp, std::ios::binary);
        if (!(out << text) || !out.flush()) {
            const int why = errno;  // what open or write failed with
            *error = "cannot write '" + path.string() + "'" + (why ? std::string(": ") + std::strerror(why) : std::string());
            std::error_code ignored;
            std::filesystem::remove(tmp, ignored);
            return false;
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        *error = "cannot write '" + path.string() + "': " + ec.message();
        std::filesystem::remove(tmp, ec);
        return false;
    }
    return true;
}

// SPIR-V words as the bytes of a .spv file (little-endian, as Vulkan reads them).
std::string spirvBytes(const std::vector<uint32_t>& words) {
    std::string s(words.size() * 4, '\0');
    for (size_t i = 0; i < words.size(); ++i)
        for (int b = 0; b < 4; ++b) s[i * 4 + b] = static_cast<char>((words[i] >> (8 * b)) & 0xff);
    return s;
}

// What every file of one command is compiled with.
struct Settings {
    sl::FrontEndOptions frontEnd;
    sl::BackEndOptions backEnd;
    std::filesystem::path outDir;
    bool checkOnly = false, info = false, reflect = false, dot = false;
};

// One shader source: compiled, and its files written (all or none of them). `written` holds
// the files the command's earlier sources wrote: a shader of the same name would overwrite them.
int compileOne(const std::string& input, const Settings& settings, std::set<std::filesystem::path>& written) {
    sl::FrontEndResult result;
    if (input == "-") {
        std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
        result = sl::compileSource("<stdin>", std::move(text), settings.frontEnd);
    } else {
        result = sl::compileFile(input, settings.frontEnd);
    }
    if (result.status == sl::FrontEndStatus::Unreadable) {
        std::cerr << "sl2glsl: error: cannot read '" << input << "': " << result.readError << "\n";
        return kExitUsage;
    }
    std::cerr << result.diagnostics->renderAll();
    auto errorsGenerated = [&] {
        const int n = result.diagnostics->errorCount();
        std::cerr << n << (n == 1 ? " error" : " errors") << " generated.\n";
        return kExitErrors;
    };
    if (result.status == sl::FrontEndStatus::Errors) return errorsGenerated();
    if (settings.info) std::cout << sl::describeShaders(*result.unit);
    if (settings.checkOnly || settings.info) return 0;
    const size_t shown = result.diagnostics->all().size();  // the front end's, said above
    sl::BackEndResult compiled = sl::compileBackEnd(result, settings.backEnd);
    for (size_t i = shown; i < result.diagnostics->all().size(); ++i)  // back-end warnings and internal errors
        std::cerr << result.diagnostics->render(result.diagnostics->all()[i]);
    if (!compiled.ok) return errorsGenerated();

    // Every file is made in memory first, so a failure writes nothing half-done.
    std::vector<std::pair<std::filesystem::path, std::string>> files;
    const std::filesystem::path& dir = settings.outDir;
    for (const sl::ShaderOutput& shader : compiled.shaders) {
        for (const sl::StageOutput& st : shader.stages) {
            files.emplace_back(dir / st.fileName, st.glsl);
            if (settings.backEnd.spirv) {
                std::string spv = st.fileName.substr(0, st.fileName.size() - 5) + ".spv";
                files.emplace_back(dir / spv, spirvBytes(st.spirv));
            }
        }
        if (settings.dot) files.emplace_back(dir / (shader.shader->name + ".dot"), sl::shadeTreeDot(*shader.shader));
        if (settings.reflect)
            files.emplace_back(dir / (shader.shader->name + ".json"), sl::reflectCompiledShader(shader).dump(2) + "\n");
    }
    for (const auto& [path, text] : files)
        if (written.count(path)) {
            std::cerr << "sl2glsl: error: " << input << ": its output " << path.string()
                      << " is also an earlier source's output in this command (two shaders of the same name); nothing of it is written\n";
            return kExitErrors;
        }
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    for (const auto& [path, text] : files) {
        std::string error;
        if (!writeAtomically(path, text, &error)) {
            std::cerr << "sl2glsl: error: " << error << "\n";
            return kExitUsage;
        }
        written.insert(path);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    // -O0 and -O are compiler-style flags that CLI11 would read as -O with a value.
    std::vector<std::string> args(argv, argv + argc);
    for (std::string& a : args) {
        if (a == "-O0") a = "--no-optimize";
        else if (a == "-O") a = "--optimize";
    }
    std::vector<char*> argvFixed;
    for (std::string& a : args) argvFixed.push_back(a.data());
    argc = static_cast<int>(argvFixed.size());
    argv = argvFixed.data();

    CLI::App app{"sl2glsl: compiles RenderMan Shading Language shaders for Vulkan"};
    app.set_version_flag("--version", "sl2glsl 0.1");
    std::vector<std::string> includes, defines, undefines, inputs;
    std::string outDir, warningOption;
    bool noWarnings = false, glsl = false, spirv = false, optimize = false, noOptimize = false;
    Settings settings;
    app.add_option("-I", includes, "add a folder to the #include search path")->allow_extra_args(false);
    app.add_option("-D", defines, "define a macro: name or name=value")->allow_extra_args(false);
    app.add_option("-U", undefines, "undefine a macro (also a predefined one)")->allow_extra_args(false);
    app.add_option("-o", outDir, "output folder (made if missing; default: the current folder)");
    app.add_flag("--glsl", glsl, "write NAME.STAGE.glsl for every stage (the default)");
    app.add_flag("--spirv", spirv, "also write NAME.STAGE.spv, validated by SPIRV-Tools");
    app.add_flag("--reflect", settings.reflect, "write NAME.json: parameters, globals, strings, textures, derivative sites");
    app.add_flag("--dot", settings.dot, "write NAME.dot: the shader's expression tree (its shade tree) for Graphviz");
    app.add_flag("--optimize", optimize, "-O: optimise the SPIR-V");
    app.add_flag("--no-optimize", noOptimize, "-O0: do not optimise the SPIR-V (the default)");
    app.add_flag("--check", settings.checkOnly, "run the front end only: preprocess, parse, check");
    app.add_flag("--info", settings.info, "print each shader's type, name and parameters");
    app.add_option("-W", warningOption, "-Werror: treat warnings as errors")
        ->check(CLI::IsMember({"error"}))
        ->allow_extra_args(false);
    app.add_flag("-w", noWarnings, "suppress warnings");
    app.add_option("file", inputs,
                   "the shader sources (.sl), or - for standard input; several in one command share glslang's "
                   "start-up (its built-in tables), each compiled and written on its own")
        ->required();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? 0 : kExitUsage;
    }
    if (std::count(inputs.begin(), inputs.end(), "-") > 1) {
        std::cerr << "sl2glsl: error: standard input ('-') can be read once\n";
        return kExitUsage;
    }

    settings.frontEnd.preprocess.includeDirs = includes;
    for (const std::string& d : defines) settings.frontEnd.preprocess.defines.push_back(splitDefine(d));
    settings.frontEnd.preprocess.undefines = undefines;
    settings.frontEnd.diagnostics.warningsAsErrors = warningOption == "error";
    settings.frontEnd.diagnostics.suppressWarnings = noWarnings;
    settings.backEnd.spirv = spirv;
    settings.backEnd.optimize = optimize && !noOptimize;
    settings.outDir = outDir.empty() ? std::filesystem::path(".") : std::filesystem::path(outDir);
    (void)glsl;  // GLSL is always written
    // Each source on its own: one that fails does not stop the others; the exit status is the worst.
    int status = 0;
    std::set<std::filesystem::path> written;
    for (const std::string& input : inputs) status = std::max(status, compileOne(input, settings, written));
    return status;
}
