#include <algorithm>
#include <cmath>
#include <limits>

#include "runtime/geometry/mesh.h"
#include "runtime/render/frame_renderer.h"
#include "compiler/parallel.h"

namespace shadetree::render {

namespace {

// The sample-grid bounds of the vertices `indices[first .. first + count)` name,
// a sample of slack around them; everywhere when one lies at or behind the eye.
// `reach`: how far (camera space) displacement may move them; the corners of
// their box grown by it are bounded instead.
SampleBounds sampleBounds(const geometry::Mesh& mesh, size_t first, size_t count, const Projection& proj, int sx, int sy,
                          double reach = 0) {
    std::vector<glm::dvec3> points;
    if (reach > 0) {
        glm::dvec3 lo(1e300), hi(-1e300);
        for (size_t k = first; k < first + count; ++k) {
            lo = glm::min(lo, glm::dvec3(mesh.P[mesh.indices[k]]));
            hi = glm::max(hi, glm::dvec3(mesh.P[mesh.indices[k]]));
        }
        lo -= reach;
        hi += reach;
        for (int c = 0; c < 8; ++c) points.emplace_back(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
    } else {
        for (size_t k = first; k < first + count; ++k) points.emplace_back(mesh.P[mesh.indices[k]]);
    }
    SampleBounds b{1e30, 1e30, -1e30, -1e30};
    for (const glm::dvec3& p : points) {
        if (p.z <= proj.nearClip * 0.5) return SampleBounds::everywhere();
        const glm::dvec4 r = glm::dvec4(p, 1.0) * proj.cameraToRaster;
        const double x = r.x / r.w * sx, y = r.y / r.w * sy;
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
    }
    b.x0 -= 1;
    b.y0 -= 1;
    b.x1 += 1;
    b.y1 += 1;
    return b;
}

}  // namespace

// One mesh's vertex records (`rec`, n of the material's stride): P, N, Ng, dPdu, dPdv, u, v, s, t,
// Cs and Os (a primitive variable, else the attribute), and the varying parameters.
void FrameRenderer::putVertexRecords(const geometry::Mesh& mesh, const SurfaceInstance& inst, const scene::Attributes* attr,
                                     float* rec) {
    const SurfaceProgram& p = programs[inst.program];
    const RecordLayout& vl = p.layout.vertex;
    const size_t n = mesh.vertexCount();
    // The value of a varying parameter that no primitive variable gives: the instance's.
    BoundParams defaults, displacementDefaults;
    for (const sl::RecordField& f : vl.fields) {
        auto put3 = [&](const std::vector<glm::vec3>& src) {
            for (size_t v = 0; v < n && v < src.size(); ++v)
                for (int k = 0; k < 3; ++k) rec[v * vl.stride + f.offset + k] = src[v][k];
        };
        auto put1 = [&](const std::vector<float>& src) {
            for (size_t v = 0; v < n && v < src.size(); ++v) rec[v * vl.stride + f.offset] = src[v];
        };
        auto variable = [&](const std::string& name) -> const geometry::MeshVariable* {
            for (const geometry::MeshVariable& mv : mesh.variables)
                if (mv.name == name) return &mv;
            return nullptr;
        };
        auto putVariable = [&](const geometry::MeshVariable& mv) {
            const int c = mv.components * mv.arraySize;
            for (size_t v = 0; v < n; ++v)
                for (int k = 0; k < c && k < f.components; ++k) rec[v * vl.stride + f.offset + k] = mv.values[v * c + k];
        };
        auto putConstant = [&](const std::vector<float>& value) {
            for (size_t v = 0; v < n; ++v)
                for (int k = 0; k < f.components && k < int(value.size()); ++k) rec[v * vl.stride + f.offset + k] = value[k];
        };
        if (f.name == "P") put3(mesh.P);
        else if (f.name == "N") put3(mesh.N);
        else if (f.name == "Ng") put3(mesh.Ng);
        else if (f.name == "dPdu") put3(mesh.dPdu);
        else if (f.name == "dPdv") put3(mesh.dPdv);
        else if (f.name == "u") put1(mesh.u);
        else if (f.name == "v") put1(mesh.v);
        else if (f.name == "s") put1(mesh.s);
        else if (f.name == "t") put1(mesh.t);
        else if (f.name == "Cs" || f.name == "Os") {
            if (const geometry::MeshVariable* mv = variable(f.name)) putVariable(*mv);
            else {
                glm::dvec3 c = attr ? (f.name == "Cs" ? attr->color : attr->opacity) : glm::dvec3(1.0);
                putConstant({float(c.x), float(c.y), float(c.z)});
            }
        } else if (f.name.rfind(kSurfaceParam, 0) == 0 || f.name.rfind(kDisplacementParam, 0) == 0) {
            // A varying parameter of the surface or its displacement (the field names its GLSL
            // member): the primitive variable of its RSL name, else the instance's value.
            const bool ofSurface = f.name.rfind(kSurfaceParam, 0) == 0;
            const sl::EmittedShader& module = ofSurface ? p.lighting : p.displacementGBuffer;
            std::string name = f.name.substr(std::string(ofSurface ? kSurfaceParam : kDisplacementParam).size());
            for (const sl::ParamMember& pm : module.params)
                if (pm.glslName == name) name = pm.rslName;
            if (const geometry::MeshVariable* mv = variable(name)) {
                putVariable(*mv);
            } else {
                BoundParams& bound = ofSurface ? defaults : displacementDefaults;
                if (bound.floats.empty()) {
                    sl::StringTable scratch(module.strings);
                    std::vector<std::string> ignored;
                    bound = bindParams(ofSurface ? *p.shader : *p.displacement, module, ofSurface ? inst.instance : inst.displacement,
                                       worldToCamera, scratch, ignored);
                }
                auto it = bound.floats.find(name);
                if (it != bound.floats.end()) putConstant(it->second);
            }
        }
    }
}

// How far (camera space) each primitive's displacement may move it: its "displacementbound"
// scaled to camera space; 0 where it has none.
void FrameRenderer::measureDisplacementBounds() {
    displacementBound.assign(frame.primitives.size(), 0.0f);
    for (size_t i = 0; i < frame.primitives.size(); ++i) {
        const scene::Primitive& prim = frame.primitives[i];
        const scene::Attributes* a = prim.attributes.get();
        if (!a || a->displacementBound.sphere <= 0) continue;
        const std::string& space = a->displacementBound.coordinateSystem;
        scene::Matrix toCamera = prim.objectToWorld * worldToCamera;
        if (space == "world") toCamera = worldToCamera;
        else if (space == "camera" || space == "current") toCamera = scene::Matrix(1.0);
        else if (space == "shader" && a->displacement) toCamera = a->displacement->shaderToWorld * worldToCamera;
        else if (auto it = frame.coordinateSystems.find(space); it != frame.coordinateSystems.end()) toCamera = it->second * worldToCamera;
        double scale = 0;
        for (int r = 0; r < 3; ++r)  // the image of each axis (p * M: rows)
            scale = std::max(scale, glm::length(glm::dvec3(toCamera[0][r], toCamera[1][r], toCamera[2][r])));
        displacementBound[i] = float(a->displacementBound.sphere * scale);
    }
}

// Whether primitive i cannot reach the image: its object-space box, grown by how far
// displacement may move it, lies wholly before the near plane, past the far one, or
// beside the image beyond the pixel filter's reach. A primitive whose box cannot be
// told, or whose displacement has no bound, is kept. What is out of sight is not diced
// (a sphere behind the eye would otherwise get the finest grid there is).
bool FrameRenderer::outOfSight(size_t i) const {
    const scene::Primitive& prim = frame.primitives[i];
    const bool moves = programs[instances[primitiveInstance[i]].program].displacementMovesP;
    if (moves && displacementBound[i] <= 0) return false;
    const std::optional<geometry::ObjectBound> box = geometry::objectBound(prim);
    if (!box) return false;
    const scene::Matrix toCamera = prim.objectToWorld * worldToCamera;
    const double reach = moves ? displacementBound[i] : 0.0;
    const double margin = 0.5 * std::max(cam.filter.width, cam.filter.height) + 2.0;  // pixels
    glm::dvec3 lo(1e300), hi(-1e300);  // camera-space box
    glm::dvec2 rlo(1e300), rhi(-1e300);  // raster box of its corners in front of the eye
    bool allInFront = true;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 o(c & 1 ? box->hi.x : box->lo.x, c & 2 ? box->hi.y : box->lo.y, c & 4 ? box->hi.z : box->lo.z);
        const glm::dvec3 p = glm::dvec3(glm::dvec4(o, 1.0) * toCamera);
        lo = glm::min(lo, p - reach);
        hi = glm::max(hi, p + reach);
    }
    if (hi.z < proj.nearClip || lo.z > proj.farClip) return true;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 p(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
        if (p.z < proj.nearClip) {
            allInFront = false;
            break;
        }
        const glm::dvec4 r = glm::dvec4(p, 1.0) * proj.cameraToRaster;
        rlo = glm::min(rlo, glm::dvec2(r) / r.w);
        rhi = glm::max(rhi, glm::dvec2(r) / r.w);
    }
    return allInFront && (rhi.x < -margin || rhi.y < -margin || rlo.x > xres + margin || rlo.y > yres + margin);
}

// Every primitive tessellated into the vertex and index buffers, its chunks of triangles as draws.
bool FrameRenderer::buildGeometry() {
    measureDisplacementBounds();
    // Tessellation is independent per primitive: on every core, then assembled in order.
    std::vector<MeshCache::Mesh> meshes(frame.primitives.size());
    const auto nothing = std::make_shared<const geometry::TessellationResult>(geometry::TessellationResult{true});
    state.meshes.beginFrame();
    // The tessellation error tolerance (kOptionTessellationError): the chord error, and the slide
    // error in the default's proportion to it.
    const geometry::Dicing defaults;
    forEachOnEveryCore(frame.primitives.size(), [&](size_t i) {
        if (outOfSight(i)) {
            meshes[i] = nothing;
            return;
        }
        const scene::Primitive& prim = frame.primitives[i];
        geometry::Dicing dicing;
        dicing.objectToCamera = prim.objectToWorld * worldToCamera;
        dicing.cameraToRaster = proj.cameraToRaster;
        dicing.shadingRate = prim.attributes ? prim.attributes->shadingRate : 1.0;
        dicing.maxChordError = knobs.chordError;
        dicing.maxSlideError = knobs.chordError * (defaults.maxSlideError / defaults.maxChordError);
        // A displaced primitive is diced by length and within half the error bounds
        // (geometry::Dicing says why); the tessellation stages cut its triangles further.
        dicing.displaced = programs[instances[primitiveInstance[i]].program].displacementMovesP;
        if (knobs.uniformDice && !dicing.displaced) {  // by length alone, into edges of sqrt(ShadingRate) pixels
            dicing.displaced = true;
            dicing.pixelsPerEdge = 1.0;
            dicing.maxChordError = dicing.maxSlideError = std::numeric_limits<double>::infinity();
        }
        meshes[i] = state.meshes.tessellate(prim, dicing, hints.preview);
    });
    stats.meshesKept = state.meshes.keptThisFrame();
    stats.meshesMoved = state.meshes.movedThisFrame();
    stats.meshesCulled = int(std::count(meshes.begin(), meshes.end(), nothing));
    stats.meshesMade = int(frame.primitives.size()) - stats.meshesKept - stats.meshesMoved - stats.meshesCulled;
    double farthestZ = 0;
    for (size_t i = 0; i < frame.primitives.size(); ++i) {
        const scene::Primitive& prim = frame.primitives[i];
        const scene::Matrix objectToCamera = prim.objectToWorld * worldToCamera;
        putMatrix(objects, objectToCamera);
        putMatrix(objects, glm::inverse(objectToCamera));
        const SurfaceProgram& program = programs[instances[primitiveInstance[i]].program];
        const geometry::TessellationResult& t = *meshes[i];
        for (const std::string& w : t.warnings) result.warnings.push_back(w);
        if (!t.ok) return fail(t.error);
        const geometry::Mesh& mesh = t.mesh;
        if (mesh.triangleCount() == 0) continue;
        // An orthographic camera's depth range (fitOrthographicDepth). Unbounded displacement may
        // move P anywhere: twice as far, then.
        const double reach = program.displacementMovesP ? std::max(double(displacementBound[i]), 0.0) : 0.0;
        if (!cam.perspective)
            for (const glm::vec3& P : mesh.P)
                farthestZ = std::max(farthestZ, (double(P.z) + reach) * (program.displacementMovesP && reach <= 0 ? 2 : 1));
        const SurfaceInstance& inst = instances[primitiveInstance[i]];
        const SurfaceProgram& p = programs[inst.program];
        const RecordLayout& vl = p.layout.vertex;
        // Records start at a multiple of the stride, so a record index addresses them.
        while (vertices.size() % vl.stride) vertices.push_back(0.0f);
        const int firstVertex = int(vertices.size() / vl.stride);
        const size_t n = mesh.vertexCount();
        vertices.resize(vertices.size() + n * vl.stride, 0.0f);
        float* rec = vertices.data() + size_t(firstVertex) * vl.stride;
        const scene::Attributes* attr = prim.attributes.get();
        putVertexRecords(mesh, inst, prim.attributes.get(), rec);
        const int firstIndex = int(indices.size());
        for (uint32_t idx : mesh.indices) indices.push_back(idx);
        // Transparent: its Opacity or Os is below 1 somewhere, or its shader makes its own Oi (but
        // for a cutout, which the depth pass makes opaque where it does not discard).
        bool transparent = (program.lighting.computesOpacity && !program.lighting.cutoutOpacity) ||
                           (attr && (attr->opacity.x < 1 || attr->opacity.y < 1 || attr->opacity.z < 1));
        for (const geometry::MeshVariable& mv : mesh.variables)
            if (mv.name == "Os")
                for (float o : mv.values) transparent = transparent || o < 1.0f;
        // Chunks of a mesh, each with its bounds, so that a bucket draws only what reaches it.
        // Displaced triangles move within their displacementbound; without one, anywhere.
        // A displaced mesh's chunks are one draw of patches each: every bucket tessellates
        // and displaces what it draws, so tight bounds save most of that work.
        const int chunk = program.displacementMovesP ? kPatchesPerChunk : kTrianglesPerChunk;
        for (int first = 0; first < int(mesh.triangleCount()); first += chunk) {
            const int count = std::min(chunk, int(mesh.triangleCount()) - first);
            const bool unbounded = program.displacementMovesP && displacementBound[i] <= 0;
            const SampleBounds bounds =
                unbounded ? SampleBounds::everywhere()
                          : sampleBounds(mesh, size_t(first) * 3, size_t(count) * 3, proj, sx, sy,
                                         program.displacementMovesP ? displacementBound[i] : 0.0);
            draws.push_back({primitiveInstance[i], int(i), firstVertex, firstIndex + 3 * first, count, transparent, bounds});
        }
        stats.triangles += mesh.triangleCount();
        if (program.displacementMovesP) {
            ++stats.tessellatedPrimitives;
            stats.tessellatedPatches += mesh.triangleCount();
        } else if (program.displacement) {
            ++stats.bumpedPrimitives;
        }
    }
    if (!cam.perspective) fitOrthographicDepth(proj, farthestZ);
    return true;
}

// The pixel filter's table, each object's shading cells, and the buckets whose per-sample buffers fit the budget.
bool FrameRenderer::planFrameBuckets() {
    anyTransparent = std::any_of(draws.begin(), draws.end(), [](const Draw& d) { return d.transparent; });
    depthOnly = scene::writesDepthOnly(frame) && !anyTransparent;
    const scene::PixelFilter& filter = cam.filter;
    filterTable = makeFilterTable(filter, sx, sy, frame.origin);
    if (!filterTable.warning.empty()) result.warnings.push_back(filterTable.warning);
    int largestCell = 1;
    sp.electCellX = sp.electCellY = kMaxShadingCell;
    anySmooth = false;
    for (size_t i = 0; i < frame.primitives.size(); ++i) {
        const scene::Primitive& prim = frame.primitives[i];
        const ShadingCell c = shadingCell(sx, sy, prim.attributes ? prim.attributes->shadingRate : 1.0);
        const bool smooth = prim.attributes && prim.attributes->smoothInterpolation;
        const bool matte = prim.attributes && prim.attributes->matte;
        cells.insert(cells.end(), {c.width, c.height, (smooth ? kCellSmooth : 0) | (matte ? kCellMatte : 0), primitiveInstance[i]});
        largestCell = std::max({largestCell, c.width, c.height});
        sp.electCellX = std::min(sp.electCellX, c.width);
        sp.electCellY = std::min(sp.electCellY, c.height);
        anySmooth = anySmooth || smooth;
    }
    const size_t gbufferBytesPerSample = size_t(gbLayout.stride()) * 4;
    // G-buffer, colour, shaded, accumulated, opaque, list, peel, refine, surface (object and depth),
    // nearest z, points, refined cells, depth.
    const size_t bytesPerSample = gbufferBytesPerSample + 4 * 16 + 9 * 4;
    const VkPhysicalDeviceLimits& limits = device.properties.limits;
    BucketPlanInput bucketInput;
    bucketInput.xres = xres;
    bucketInput.yres = yres;
    bucketInput.samplesX = sx;
    bucketInput.samplesY = sy;
    bucketInput.reachX = filterTable.reachX;
    bucketInput.reachY = filterTable.reachY;
    bucketInput.align = largestCell;
    bucketInput.guard = anySmooth ? largestCell : 0;
    bucketInput.bytesPerSample = bytesPerSample;
    bucketInput.budgetBytes = kBucketBudgetBytes;
    // The G-buffer is also read as texels of one float (vk::TexelView).
    bucketInput.maxSamples = std::min({size_t(limits.maxStorageBufferRange) / std::max<size_t>(gbufferBytesPerSample, 16),
                                       size_t(limits.maxTexelBufferElements) / std::max<size_t>(gbufferBytesPerSample / 4, 4),
                                       size_t(limits.maxComputeWorkGroupCount[0]) * 64});
    bucketInput.maxWidth = int(std::min({limits.maxFramebufferWidth, limits.maxViewportDimensions[0], limits.maxImageDimension2D}));
    // The per-sample passes dispatch a row of work groups per sample row.
    bucketInput.maxHeight = int(std::min({limits.maxFramebufferHeight, limits.maxViewportDimensions[1], limits.maxImageDimension2D,
                                          limits.maxComputeWorkGroupCount[1]}));
    if (auto it = frame.options.user.find("limits:bucketsize"); it != frame.options.user.end() && it->second.numbers.size() >= 2) {
        bucketInput.bucketWidth = int(it->second.numbers[0]);
        bucketInput.bucketHeight = int(it->second.numbers[1]);
    }
    plan = planBuckets(bucketInput);
    bucketSamples = size_t(plan.width) * plan.height;
    if (bucketSamples > bucketInput.maxSamples || plan.width > bucketInput.maxWidth || plan.height > bucketInput.maxHeight)
        return fail(frame.origin.prefix() + "a bucket of " + std::to_string(plan.width) + "x" + std::to_string(plan.height) +
                    " samples exceeds this device's limits; use a smaller Option \"limits\" \"bucketsize\"");
    stats.buckets = int(plan.buckets.size());
    stats.bucketWidth = plan.width;
    stats.bucketHeight = plan.height;
    // A bucket's output pixels at most (its samples less the margins).
    bucketPixelColumns = size_t(plan.width - 2 * plan.marginX) / sx;
    bucketPixels = bucketPixelColumns * size_t((plan.height - 2 * plan.marginY) / sy);
    return true;
}

}  // namespace shadetree::render
