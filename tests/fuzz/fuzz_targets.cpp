#include "fuzz_targets.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "compiler/backend.h"
#include "compiler/compiler.h"
#include "runtime/geometry/mesh.h"
#include "runtime/gltf/gltf_model.h"
#include "runtime/rib/rib_reader.h"

namespace shadetree::fuzz {

namespace {

[[noreturn]] void broken(const std::string& what) {
    std::fprintf(stderr, "fuzz: %s\n", what.c_str());
    std::abort();
}

// Crashes and unlocated messages are the target, not dense meshes: under the fuzzer's
// instrumentation a mesh at the renderer's cap (a million faces) runs past its 10 s timeout, so
// pieces stop at 64 segments a side.
void tessellateAll(const std::vector<scene::Primitive>& primitives, const scene::Matrix& worldToCamera) {
    geometry::Dicing dicing;  // camera at the origin, 1 unit = 100 pixels
    dicing.cameraToRaster = scene::Matrix(100.0);
    dicing.cameraToRaster[3][3] = 1.0;
    dicing.maxSegments = 64;
    for (const scene::Primitive& prim : primitives) {
        dicing.objectToCamera = prim.objectToWorld * worldToCamera;
        geometry::TessellationResult t = geometry::tessellate(prim, dicing);
        if (!t.ok && t.error.empty()) broken("a tessellation error with no message");
    }
}

}  // namespace

void compilerInput(const uint8_t* data, size_t size) {
    sl::FrontEndResult r = sl::compileSource("fuzz.sl", std::string(reinterpret_cast<const char*>(data), size), {});
    for (const sl::Diagnostic& d : r.diagnostics->all())
        if (d.severity == sl::Severity::Error && (!d.loc.valid() || d.loc.file >= r.sources->fileCount()))
            broken("an error without a place in the source: " + d.message);
    if (r.status != sl::FrontEndStatus::Ok || !r.unit) return;
    sl::BackEndOptions options;
    options.spirv = true;
    // An error the emitter finds in the shader (more values than spline()
    // takes) is the shader's; an internal one is the compiler's bug.
    if (sl::compileBackEnd(r, options).internalError) {
        std::string messages;
        for (const sl::Diagnostic& d : r.diagnostics->all()) messages += "\n  " + d.message;
        broken("the back end has an internal error on a shader the front end accepted:" + messages);
    }
}

void ribInput(const uint8_t* data, size_t size) {
    rib::RibResult r = rib::readRibText("fuzz.rib", std::string(reinterpret_cast<const char*>(data), size), ".");
    for (const rib::RibMessage& m : r.messages)
        if (m.origin.file != "fuzz.rib" || m.origin.line < 1) broken("a message that names no place in the RIB: " + m.str());
    if (!r.ok) return;
    for (const scene::Step& step : r.scene.steps)
        if (step.frame) tessellateAll(step.frame->primitives, step.frame->camera.worldToCamera);
}

void gltfInput(const uint8_t* data, size_t size) {
    namespace fs = std::filesystem;
    static const fs::path folder = [] {
        fs::path f = fs::temp_directory_path() / ("shadetree-fuzz-gltf-" + std::to_string(::getpid()));
        fs::create_directories(f);
        return f;
    }();
    const bool binary = size >= 4 && std::string(reinterpret_cast<const char*>(data), 4) == "glTF";
    const std::string path = (folder / (binary ? "fuzz.glb" : "fuzz.gltf")).string();
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    gltf::Placement placement;
    placement.textureFolder = (folder / "textures").string();
    gltf::Model model;
    std::string error;
    const bool ok = gltf::readModel(path, placement, model, error);
    // "file: where: what": the file, then the place in it.
    auto located = [&](const std::string& m) { return m.rfind(path + ": ", 0) == 0 && m.find(": ", path.size() + 2) != std::string::npos; };
    for (const std::string& w : model.warnings)
        if (!located(w)) broken("a warning that names no place in the model: " + w);
    if (!ok) {
        if (!located(error)) broken("an error that names no place in the model: " + error);
        return;
    }
    tessellateAll(model.primitives, scene::Matrix(1.0));
}

}  // namespace shadetree::fuzz
