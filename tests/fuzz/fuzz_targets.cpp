#include "fuzz_targets.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "compiler/backend.h"
#include "compiler/compiler.h"
#include "runtime/geometry/mesh.h"
#include "runtime/rib/rib_reader.h"

namespace shadetree::fuzz {

namespace {

[[noreturn]] void broken(const std::string& what) {
    std::fprintf(stderr, "fuzz: %s\n", what.c_str());
    std::abort();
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
    geometry::Dicing dicing;  // camera at the origin, 1 unit = 100 pixels
    dicing.cameraToRaster = scene::Matrix(100.0);
    dicing.cameraToRaster[3][3] = 1.0;
    // Crashes and unlocated messages are the target, not dense meshes: under the
    // fuzzer's instrumentation a mesh at the renderer's cap (a million faces) runs
    // past its 10 s timeout, so pieces stop at 64 segments a side.
    dicing.maxSegments = 64;
    for (const scene::Step& step : r.scene.steps) {
        if (!step.frame) continue;
        for (const scene::Primitive& prim : step.frame->primitives) {
            dicing.objectToCamera = prim.objectToWorld * step.frame->camera.worldToCamera;
            geometry::TessellationResult t = geometry::tessellate(prim, dicing);
            if (!t.ok && t.error.empty()) broken("a tessellation error with no message");
        }
    }
}

}  // namespace shadetree::fuzz
