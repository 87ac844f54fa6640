#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <vector>

#include "runtime/render/frame_renderer.h"

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace shadetree::render {

namespace {

// Camera -> the clip space of one bucket: the frame's clip space scaled and
// moved so that the bucket's sample grid spans [-1, 1].
glm::mat4 bucketClip(const glm::mat4& cameraToClip, int frameWidth, int frameHeight, const BucketPlan& plan, const Bucket& b) {
    glm::dmat4 t(1.0);
    t[0][0] = double(frameWidth) / plan.width;
    t[3][0] = double(frameWidth - 2 * b.originX - plan.width) / plan.width;
    t[1][1] = double(frameHeight) / plan.height;
    t[3][1] = double(frameHeight - 2 * b.originY - plan.height) / plan.height;
    return glm::mat4(t * glm::dmat4(cameraToClip));
}

}  // namespace

namespace {

VkSamplerAddressMode addressMode(const std::string& wrap) {
    if (wrap == "periodic") return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    if (wrap == "clamp") return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    if (wrap == "mirror") return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;  // "black"
}

uint32_t bits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

// The Vulkan format of a texel view.
VkFormat texelFormat(const TexelViewRow& view) {
    const VkFormat f[3] = {VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32G32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT};
    const VkFormat i[3] = {VK_FORMAT_R32_SINT, VK_FORMAT_R32G32_SINT, VK_FORMAT_R32G32B32A32_SINT};
    const VkFormat u[3] = {VK_FORMAT_R32_UINT, VK_FORMAT_R32G32_UINT, VK_FORMAT_R32G32B32A32_UINT};
    const int c = view.channels == 1 ? 0 : view.channels == 2 ? 1 : 2;
    return view.kind == 'u' ? u[c] : view.kind == 'i' ? i[c] : f[c];
}

// A pass's texel views, in their rows' order, of the buffers it binds (`bindings`, by binding).
std::vector<vk::TexelView> texelViews(std::span<const TexelViewRow> rows, std::span<const vk::Buffer* const> bindings) {
    std::vector<vk::TexelView> views;
    for (const TexelViewRow& row : rows) views.push_back({bindings[size_t(row.buffer)], texelFormat(row)});
    return views;
}

void computeToCompute(VkCommandBuffer cmd) {
    vk::writesToShaders(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                        VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
}

// The resources of the geometry, lighting and screen passes' pipelines (bindings: stage_abi.h).
vk::ComputeLayout gbufferResources(int textureCount) {
    vk::ComputeLayout l(kGBufferBindingCount);
    l.uniformBuffer = true;
    l.uniformViewCount = kSceneViewCount;
    l.pushConstantSize = sizeof(GBufferPush);
    l.sampledImageCount = uint32_t(textureCount);  // set 2 only when the frame binds textures
    return l;
}

vk::ComputeLayout lightingResources(int textureCount) {
    vk::ComputeLayout l(kLightingBindingCount);
    l.uniformBuffer = true;
    l.uniformViewCount = kLightingViewCount;
    l.texelViewCount = kLightingTexelViewCount;
    l.pushConstantSize = sizeof(LightingPush);
    l.sampledImageCount = uint32_t(textureCount);
    return l;
}

vk::ComputeLayout screenResources(int textureCount) {
    vk::ComputeLayout l(kScreenBindingCount);
    l.uniformBuffer = true;
    l.uniformViewCount = kSceneViewCount;
    l.pushConstantSize = uint32_t(std::max(sizeof(VolumePush), sizeof(ImagerPush)));
    l.sampledImageCount = uint32_t(textureCount);
    return l;
}

}  // namespace

// The frame's buffers: the scene's (with their data), and a bucket's per-sample ones.
bool FrameRenderer::createBuffers() {
    if (device.properties.limits.maxUniformBufferRange < uint32_t(kUniformViewBytes))
        return fail("this device allows uniform buffers of " + std::to_string(device.properties.limits.maxUniformBufferRange) +
                    " bytes; the renderer needs " + std::to_string(kUniformViewBytes));
    const ViewedBuffers built = buffersInViews();  // the stages were written for `viewed`
    if (built != viewed)
        return fail("internal error: a scene buffer outgrew its uniform view after the stages were written");
    // A buffer of at least `bytes`, holding `dataBytes` of `data` (all of it by default) and zeros after.
    auto buffer = [&](size_t bytes, VkBufferUsageFlags usage, const void* data,
                      size_t dataBytes = SIZE_MAX) -> vk::Buffer* {
        const BufferPool::Key key{std::max<size_t>(bytes, 16), usage};
        fo.buffers.emplace_back(key, vk::Buffer{});
        vk::Buffer& b = fo.buffers.back().second;
        if (!fo.pool.take(key.first, key.second, b, error)) return nullptr;
        // Buffers without data are filled or written by the GPU before they are read.
        if (data) {
            const size_t n = std::min(bytes, dataBytes);
            std::memcpy(b.mapped, data, n);
            std::memset(static_cast<char*>(b.mapped) + n, 0, b.size - n);
        }
        return &b;
    };
    const VkBufferUsageFlags storage =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    // The buffers with uniform views (stage_abi.h) are at least as large as the views' blocks.
    const VkBufferUsageFlags viewedUsage = storage | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
    auto viewedBuffer = [&](const auto& values) {
        return buffer(std::max<size_t>(values.size() * 4, kUniformViewBytes), viewedUsage, values.data(), values.size() * 4);
    };
    const size_t gbufferBytesPerSample = size_t(gbLayout.stride()) * 4;
    buf.vertices = buffer(vertices.size() * 4, storage, vertices.data());
    buf.indices = buffer(indices.size() * 4, storage, indices.data());
    // What the depth, G-buffer and elect passes leave: the kept frame's, when it drew what this one would.
    keptKey = keepsGBuffer() ? gbufferKey() : std::string();
    relit = !keptKey.empty() && keptKey == state.kept.key;
    stats.relit = relit;
    buf.gbuffer = relit ? &state.kept.gbuffer : buffer(bucketSamples * gbufferBytesPerSample, storage, nullptr);
    buf.objects = viewedBuffer(objects);
    buf.matrices = viewedBuffer(matrices);
    if (tables.empty()) tables.push_back(-1);
    buf.tables = viewedBuffer(tables);
    buf.lights = viewedBuffer(lightRecords);
    buf.lightParams = viewedBuffer(lightParams);
    buf.color = buffer(bucketSamples * 16, storage, nullptr);
    buf.lists = relit ? &state.kept.lists : buffer(bucketSamples * 4, storage, nullptr);
    buf.peel = buffer(bucketSamples * 4, storage, nullptr);  // the depth of the last peeled layer
    buf.shaded = buffer(bucketSamples * 16, storage, nullptr);
    buf.refine = buffer(bucketSamples * 4, storage, nullptr);
    buf.surface = relit ? &state.kept.surface : buffer(bucketSamples * 8, storage, nullptr);  // per sample: its object and depth
    buf.counts = buffer(countsBytes(int(instances.size())), storage, nullptr);
    buf.refinedCells = buffer(bucketSamples * 4, storage, nullptr);
    buf.points = relit ? &state.kept.points : buffer(bucketSamples * 4, storage, nullptr);
    buf.cells = buffer(cells.size() * 4, storage, cells.data());
    buf.accum = buffer(bucketSamples * 16, storage, nullptr);
    buf.opaque = buffer(bucketSamples * 16, storage, nullptr);
    buf.nearestZ = buffer(bucketSamples * 4, storage, nullptr);
    buf.opaqueDepth = buffer(anyTransparent ? bucketSamples * 4 : 16,
                             VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, nullptr);
    const std::vector<float> weights = resolveWeights(filterTable);
    buf.weights = buffer(weights.size() * 4, storage, weights.data());
    buf.rows = buffer(size_t(plan.height) * bucketPixelColumns * 16, storage, nullptr);
    buf.rowDepths = buffer(size_t(plan.height) * bucketPixelColumns * 4, storage, nullptr);
    buf.pixels = buffer(bucketPixels * 16, storage, nullptr);  // a bucket's filtered pixels
    buf.pixelZ = buffer(bucketPixels * 4, storage, nullptr);
    for (vk::Buffer* b : {buf.vertices, buf.indices, buf.gbuffer, buf.objects, buf.matrices, buf.tables, buf.lights,
                          buf.lightParams, buf.color, buf.lists, buf.peel, buf.shaded, buf.refine,
                          buf.surface, buf.counts, buf.cells, buf.accum, buf.opaque, buf.nearestZ, buf.weights, buf.rows,
                          buf.rowDepths, buf.pixels, buf.pixelZ, buf.points, buf.refinedCells, buf.opaqueDepth})
        if (!b) return fail(error);
    for (SurfaceInstance& inst : instances) {
        vk::Buffer* u = buffer(inst.uniforms.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, inst.uniforms.data());
        if (!u) return fail(error);
        inst.ubo = *u;
    }
    for (ScreenInstance* si : screenInstances) {
        si->ubo = buffer(si->bound.uniforms.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, si->bound.uniforms.data());
        if (!si->ubo) return fail(error);
    }
    stats.buffersMade = fo.pool.madeThisFrame();
    stats.buffersKept = fo.pool.keptThisFrame();
    return true;
}

// A frame of one bucket and one layer, with colours to shade: its G-buffer can be kept for the next.
bool FrameRenderer::keepsGBuffer() const {
    return plan.buckets.size() == 1 && !anyTransparent && !depthOnly;
}

// Everything the depth, G-buffer and elect passes read: the sample grid and camera, the vertex
// records and draws, the scene's objects, spaces and tables, each surface's uniforms and stages,
// the textures. Lights (records, parameters, their stages, which objects each lights, their shadow
// maps) and the lighting stages are not in it.
std::string FrameRenderer::gbufferKey() const {
    XXH3_state_t* h = XXH3_createState();
    XXH3_128bits_reset(h);
    auto bytes = [&](const void* p, size_t n) { XXH3_128bits_update(h, p, n); };
    auto value = [&](const auto& v) { bytes(&v, sizeof v); };
    auto array = [&](const auto& v) {
        value(v.size());
        bytes(v.data(), v.size() * sizeof v[0]);
    };
    value(xres), value(yres), value(sx), value(sy), value(plan.width), value(plan.height), value(bucketSamples);
    value(plan.buckets[0].originX), value(plan.buckets[0].originY), value(proj.cameraToClip), value(gbLayout.stride());
    value(instances.size()), value(programs.size()), value(textures.size());
    array(vertices), array(indices), array(objects), array(cells), array(displacementBound);
    // The tables and matrices but those only the lighting and screen passes read (a light switched,
    // a shadow map made again), unless a shader of the G-buffer stage may look up a shadow.
    const size_t tableCount = gbufferShadows ? tables.size() : std::min(tables.size(), lightingTablesBegin);
    const size_t matrixCount = gbufferShadows ? matrices.size() : std::min(matrices.size(), lightingMatricesBegin);
    value(tableCount), bytes(tables.data(), tableCount * sizeof tables[0]);
    value(matrixCount), bytes(matrices.data(), matrixCount * sizeof matrices[0]);
    for (const Draw& d : draws) {
        const scene::Attributes* attr = frame.primitives[d.object].attributes.get();
        value(d.instance), value(d.object), value(d.firstVertex), value(d.firstIndex), value(d.triangles);
        value(attr && !attr->twoSided);  // the depth test's sidedness (the draw's push constants)
    }
    for (const SurfaceInstance& inst : instances) {
        for (auto [from, to] : programs[inst.program].gbufferUniformRanges) {  // what the G-buffer reads of them
            const size_t end = std::min<size_t>(to, inst.uniforms.size()), begin = std::min<size_t>(from, end);
            value(begin);
            bytes(inst.uniforms.data() + begin, end - begin);
        }
        value(inst.program), value(inst.shaderMatrix), value(inst.tableBase), value(inst.displacementMatrix);
        value(inst.displacementTableBase);
    }
    for (const SurfaceProgram& p : programs) {
        array(p.vertexSpirv), array(p.tessControlSpirv), array(p.tessEvaluationSpirv), array(p.depthSpirv), array(p.gbufferSpirv);
        value(p.layout.vertex.stride);
    }
    for (size_t slot = 0; slot < textureReads.size(); ++slot)  // each file as read (a changed one has a new id)
        if (gbufferTextures[slot]) value(textureReads[slot]);
    const XXH128_hash_t digest = XXH3_128bits_digest(h);
    XXH3_freeState(h);
    return std::string(reinterpret_cast<const char*>(&digest), sizeof digest);
}

// After a frame that drew its G-buffer and may keep it: its G-buffer, surfaces, shading points and
// round 0's lists go to the renderer (out of the buffer pool) for the next frame to light again.
void FrameRenderer::keepGBuffer() {
    if (keptKey.empty() || relit) return;
    RendererState::KeptGBuffer& kept = state.kept;
    for (vk::Buffer* b : {&kept.gbuffer, &kept.surface, &kept.points, &kept.lists}) vk::destroyBuffer(device, *b);
    const std::pair<vk::Buffer*, vk::Buffer*> moves[] = {
        {buf.gbuffer, &kept.gbuffer}, {buf.surface, &kept.surface}, {buf.points, &kept.points}, {buf.lists, &kept.lists}};
    for (auto [from, to] : moves) {
        *to = *from;
        *from = vk::Buffer{};  // no longer the pool's: FrameObjects hands back only buffers that are set
    }
    kept.key = keptKey;
    kept.counts = electedCounts;
}

// The depth target of a bucket, and the frame's textures as sampled images: those of the frame
// before kept where their files are the same reads (a viewer's frames upload none again), the
// rest made; the frame before's that this one does not use go.
bool FrameRenderer::createImages() {
    if (!vk::createDepthTarget(device, uint32_t(plan.width), uint32_t(plan.height), fo.depth, error)) return fail(error);
    std::map<uint64_t, vk::SampledImage> used;
    bool ok = true;
    for (size_t slot = 0; slot < textures.size() && ok; ++slot) {
        const uint64_t id = textureReads[slot];
        if (used.count(id)) continue;
        if (auto it = state.sampledImages.find(id); it != state.sampledImages.end()) {
            used.insert(state.sampledImages.extract(it));
            ++stats.texturesKept;
            continue;
        }
        ++stats.texturesMade;
        const TextureFile& t = *textures[slot];
        std::vector<vk::ImageLevel> levels;
        for (const TextureLevel& l : t.levels) levels.push_back({uint32_t(l.width), uint32_t(l.height), l.rgba.data()});
        ok = vk::createSampledImage(device, levels, addressMode(t.wrapS), addressMode(t.wrapT), used[id], error);
    }
    // The frame before has ended (frames are rendered one at a time): its images are free to go.
    for (auto& [id, image] : state.sampledImages) vk::destroySampledImage(device, image);
    state.sampledImages = std::move(used);
    if (!ok) return fail(error);
    fo.images.clear();
    for (size_t slot = 0; slot < textures.size(); ++slot) fo.images.push_back(&state.sampledImages.at(textureReads[slot]));
    return true;
}

// Pipelines: kept from earlier frames where nothing that makes them changed, the rest made on
// every core. Those of the geometry and sample passes are made now; the lighting and screen
// passes' (the largest) in the background while the first layer draws (finishPipelines).
bool FrameRenderer::createPipelines() {
    PipelineStore& store = *state.pipelines;
    store.beginFrame();
    // Which programs draw depth with their fragment test (one-sided or peeled draws).
    std::vector<char> depthTested(programs.size(), 0);
    for (const Draw& d : draws) {
        const scene::Attributes* attr = frame.primitives[d.object].attributes.get();
        const int program = instances[d.instance].program;
        if (anyTransparent || (attr && !attr->twoSided) || programs[program].gbuffer.cutoutOpacity) depthTested[program] = 1;
    }
    // The G-buffer pipelines of the buckets with a pre-pass, and of those without.
    bucketsInOnePass.clear();
    for (const Bucket& b : plan.buckets) bucketsInOnePass.push_back(drawsInOnePass(b) ? 1 : 0);
    const bool anyOnePass = std::count(bucketsInOnePass.begin(), bucketsInOnePass.end(), 1) > 0;
    const bool anyPrepass = std::count(bucketsInOnePass.begin(), bucketsInOnePass.end(), 0) > 0;
    stats.graphicsPipelines = 0;
    for (size_t k = 0; k < programs.size(); ++k) {
        SurfaceProgram& p = programs[k];
        vk::GraphicsPipelineDesc z;
        z.vertex = p.vertexSpirv;
        z.tessControl = p.tessControlSpirv;
        z.tessEvaluation = p.tessEvaluationSpirv;
        z.fragment = p.depthSpirv;
        z.layout = gbufferResources(textureCount);
        z.renderPass = fo.depth.clearPass;
        z.width = uint32_t(plan.width);
        z.height = uint32_t(plan.height);
        z.depthCompare = VK_COMPARE_OP_GREATER;  // reversed depth: 1 at the near plane
        vk::GraphicsPipelineDesc d = z;
        d.fragment = p.gbufferSpirv;
        d.renderPass = fo.depth.loadPass;
        d.depthWrite = false;
        d.depthCompare = VK_COMPARE_OP_EQUAL;  // only the visible surface writes its record
        vk::GraphicsPipelineDesc one = d;  // the same G-buffer stage, nearest so far (last drawn of equals, as EQUAL)
        one.renderPass = fo.depth.clearPass;
        one.depthWrite = true;
        one.depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL;
        p.depthPipeline = anyPrepass && depthTested[k] ? store.graphics(z) : nullptr;
        vk::GraphicsPipelineDesc plain = z;
        plain.fragment = {};
        p.depthOnlyPipeline = anyPrepass ? store.graphics(plain) : nullptr;
        p.gbufferPipeline = anyPrepass ? store.graphics(d) : nullptr;
        p.gbufferOnePassPipeline = anyOnePass ? store.graphics(one) : nullptr;
        stats.graphicsPipelines += (anyPrepass ? (depthTested[k] ? 3 : 2) : 0) + (anyOnePass ? 1 : 0);
    }
    // The sample passes (sample_passes.h); of the resolve passes only those of the frame's filter,
    // the composite only where there are layers, and in a depth-only frame only the resolve. The
    // first submission (the draws and elect) needs the graphics pipelines and elect's: they are
    // made now, the rest in the background while it runs (a frame that shades anything).
    vk::ComputeLayout sampleResources(kSampleBindingCount);
    sampleResources.pushConstantSize = sizeof(SamplePassPush);
    sampleResources.texelViewCount = kSampleTexelViewCount;
    for (SamplePass pass : kSamplePasses) {
        const bool separablePass = pass == SamplePass::ResolveRows || pass == SamplePass::ResolveColumns;
        if ((pass == SamplePass::Resolve && resolvesInRowsAndColumns()) || (separablePass && !resolvesInRowsAndColumns()))
            continue;
        if (depthOnly && pass != SamplePass::Resolve && !separablePass) continue;
        if (pass == SamplePass::Composite && !anyTransparent) continue;  // one layer: nothing to composite
        auto make = [&](bool layered, std::map<SamplePass, std::pair<const vk::ComputePipeline*, size_t>>& into) {
            samplePassSpirv.emplace_back();
            SamplePassVariant variant{layered, depthOnly, scene::writesDepth(frame)};
            variant.smooth = anySmooth;
            if (separablePass) {
                variant.across = normalisedWeights(filterTable.across);
                variant.down = normalisedWeights(filterTable.down);
            }
            if (!compileStage(samplePassGlsl(pass, variant), sl::ShaderStage::Compute,
                              std::string(samplePassName(pass)) + " pass", samplePassSpirv.back(), error, state.cache))
                return false;
            into[pass] = {store.compute(samplePassSpirv.back(), sampleResources), 0};
            return true;
        };
        if (!make(anyTransparent, samplePipelines)) return fail(error);
        const bool resolvePass = pass == SamplePass::Resolve || separablePass;
        if (anyTransparent && resolvePass && !make(false, oneLayerResolvePipelines)) return fail(error);
        if (!depthOnly && madeBeforeDraws(pass) && !store.makeRequested(error)) return fail(error);
    }
    if (depthOnly) {  // nothing is shaded: no lighting or screen pipelines
        if (!store.makeRequested(error)) return fail(error);
        stats.computePipelines = int(samplePipelines.size() + oneLayerResolvePipelines.size());
        stats.pipelinesMade = store.madeThisFrame();
        stats.pipelinesKept = store.usedThisFrame() - store.madeThisFrame();
        return true;
    }
    for (SurfaceProgram& p : programs) p.lightingPipeline = store.compute(p.lightingSpirv, lightingResources(textureCount));
    for (ScreenProgram& program : screenPrograms) program.pipeline = store.compute(program.spirv, screenResources(textureCount));
    store.makeRequestedInBackground();
    pipelinesPending = true;
    stats.computePipelines =
        int(programs.size() + screenPrograms.size() + samplePipelines.size() + oneLayerResolvePipelines.size());
    return true;
}

// Waits for the pipelines made in the background, then makes their descriptor sets.
bool FrameRenderer::finishPipelines() {
    if (!pipelinesPending) return true;
    const auto t0 = Clock::now();
    pipelinesPending = false;
    PipelineStore& store = *state.pipelines;
    const bool ok = store.finishBackground(error);
    stats.setupMs += msSince(t0);
    stats.pipelinesMade = store.madeThisFrame();
    stats.pipelinesKept = store.usedThisFrame() - store.madeThisFrame();
    return ok ? createShadingSets() : fail(error);
}

// Descriptor sets of the geometry passes (one per surface instance: its uniform block differs)
// and one for all the sample passes.
bool FrameRenderer::createDescriptorSets() {
    const std::vector<const vk::SampledImage*>& imagePtrs = fo.images;
    const vk::Buffer* sceneViews[kSceneViewCount] = {buf.objects, buf.matrices, buf.tables};  // UniformView order
    const vk::Buffer* gbufferBindings[kGBufferBindingCount] = {};  // a binding left unfilled is reported missing
    gbufferBindings[kGBufferBindVertices] = buf.vertices;
    gbufferBindings[kGBufferBindIndices] = buf.indices;
    gbufferBindings[kGBufferBindGBuffer] = buf.gbuffer;
    gbufferBindings[kGBufferBindObjects] = buf.objects;
    gbufferBindings[kGBufferBindMatrices] = buf.matrices;
    gbufferBindings[kGBufferBindTables] = buf.tables;
    gbufferBindings[kGBufferBindPeel] = buf.peel;
    gbufferBindings[kGBufferBindSurface] = buf.surface;
    gbufferSet.resize(instances.size());
    for (size_t k = 0; k < instances.size(); ++k) {
        const SurfaceProgram& p = programs[instances[k].program];
        fo.sets.emplace_back();
        // (Every geometry pipeline of a program has the same layout: the set serves all of them.)
        const vk::GraphicsPipeline& any = p.gbufferPipeline ? *p.gbufferPipeline : *p.gbufferOnePassPipeline;
        if (!vk::createStorageBufferSet(device, any, gbufferBindings, fo.sets.back(), error, &instances[k].ubo,
                                        imagePtrs, sceneViews))
            return fail(error);
        gbufferSet[k] = fo.sets.size() - 1;
    }
    return createSampleSets(true);
}

// Descriptor sets of the sample passes: those made with the graphics pipelines (`madeFirst`:
// elect's, or in a depth-only frame all), or the rest once made (createPipelines).
bool FrameRenderer::createSampleSets(bool madeFirst) {
    const vk::Buffer* sampleBindings[kSampleBindingCount];
    sampleBindings[kBindColor] = buf.color;
    sampleBindings[kBindCounts] = buf.counts;
    sampleBindings[kBindLists] = buf.lists;
    sampleBindings[kBindCells] = buf.cells;
    sampleBindings[kBindAccum] = buf.accum;
    sampleBindings[kBindOpaque] = buf.opaque;
    sampleBindings[kBindNearestZ] = buf.nearestZ;
    sampleBindings[kBindWeights] = buf.weights;
    sampleBindings[kBindPixels] = buf.pixels;
    sampleBindings[kBindPixelZ] = buf.pixelZ;
    sampleBindings[kBindShaded] = buf.shaded;
    sampleBindings[kBindRefine] = buf.refine;
    sampleBindings[kBindSurface] = buf.surface;
    sampleBindings[kBindRows] = buf.rows;
    sampleBindings[kBindRowDepths] = buf.rowDepths;
    sampleBindings[kBindPoints] = buf.points;
    sampleBindings[kBindRefinedCells] = buf.refinedCells;
    const std::vector<vk::TexelView> sampleTexels = texelViews(kSampleTexelViews, sampleBindings);
    for (auto* pipelines : {&samplePipelines, &oneLayerResolvePipelines})
        for (auto& [pass, pipeAndSet] : *pipelines) {
            if (madeBeforeDraws(pass) != madeFirst) continue;
            fo.sets.emplace_back();
            if (!vk::createStorageBufferSet(device, *pipeAndSet.first, sampleBindings, fo.sets.back(), error, nullptr, {},
                                            {}, sampleTexels))
                return fail(error);
            pipeAndSet.second = fo.sets.size() - 1;
        }
    return true;
}

// Descriptor sets of the lighting passes (one per surface instance) and the screen passes (one
// per instance), once their pipelines are made.
bool FrameRenderer::createShadingSets() {
    if (!createSampleSets(false)) return false;
    const std::vector<const vk::SampledImage*>& imagePtrs = fo.images;
    const vk::Buffer* sceneViews[kSceneViewCount] = {buf.objects, buf.matrices, buf.tables};  // UniformView order
    const vk::Buffer* lightingViews[kLightingViewCount] = {buf.objects, buf.matrices, buf.tables, buf.lights, buf.lightParams};
    const vk::Buffer* lightingBindings[kLightingBindingCount] = {};
    lightingBindings[kLightingBindGBuffer] = buf.gbuffer;
    lightingBindings[kLightingBindLists] = buf.lists;
    lightingBindings[kLightingBindColor] = buf.color;
    lightingBindings[kLightingBindObjects] = buf.objects;
    lightingBindings[kLightingBindMatrices] = buf.matrices;
    lightingBindings[kLightingBindTables] = buf.tables;
    lightingBindings[kLightingBindLights] = buf.lights;
    lightingBindings[kLightingBindLightParams] = buf.lightParams;
    const std::vector<vk::TexelView> lightingTexels = texelViews(kLightingTexelViews, lightingBindings);
    lightingSet.resize(instances.size());
    for (size_t k = 0; k < instances.size(); ++k) {
        const SurfaceProgram& p = programs[instances[k].program];
        fo.sets.emplace_back();
        if (!vk::createStorageBufferSet(device, *p.lightingPipeline, lightingBindings, fo.sets.back(), error, &instances[k].ubo,
                                        imagePtrs, lightingViews, lightingTexels))
            return fail(error);
        lightingSet[k] = fo.sets.size() - 1;
    }
    for (ScreenInstance* si : screenInstances) {
        const bool volume = screenPrograms[si->program].shader->shader->shaderType == sl::ShaderType::Volume;
        // The screen passes share a layout: a binding a pass leaves unused gets any buffer.
        const vk::Buffer* atmosphereBindings[kScreenBindingCount];
        std::fill(std::begin(atmosphereBindings), std::end(atmosphereBindings), buf.gbuffer);
        atmosphereBindings[kAtmosphereBindGBuffer] = buf.gbuffer;
        atmosphereBindings[kAtmosphereBindColor] = buf.color;
        atmosphereBindings[kAtmosphereBindSurface] = buf.surface;
        atmosphereBindings[kAtmosphereBindObjects] = buf.objects;
        atmosphereBindings[kAtmosphereBindMatrices] = buf.matrices;
        atmosphereBindings[kAtmosphereBindTables] = buf.tables;
        atmosphereBindings[kAtmosphereBindPoints] = buf.lists;
        const vk::Buffer* imagerBindings[kScreenBindingCount];
        std::fill(std::begin(imagerBindings), std::end(imagerBindings), buf.pixels);
        imagerBindings[kImagerBindPixels] = buf.pixels;
        imagerBindings[kImagerBindObjects] = buf.objects;
        imagerBindings[kImagerBindMatrices] = buf.matrices;
        imagerBindings[kImagerBindTables] = buf.tables;
        fo.sets.emplace_back();
        if (!vk::createStorageBufferSet(device, *screenPrograms[si->program].pipeline, volume ? atmosphereBindings : imagerBindings,
                                        fo.sets.back(), error, si->ubo, imagePtrs, sceneViews))
            return fail(error);
        si->set = fo.sets.size() - 1;
    }
    return true;
}

// ---- the passes

// A pipeline and its descriptor sets fo.sets[set] (set 2 only when the frame binds textures).
void FrameRenderer::bindPipeline(VkCommandBuffer cmd, VkPipelineBindPoint point, const vk::ComputePipeline& pipe, size_t set) {
    vkCmdBindPipeline(cmd, point, pipe.pipeline);
    const vk::DescriptorSet& ds = fo.sets[set];
    const VkDescriptorSet sets[3] = {ds.set, ds.uniformSet, ds.imageSet};
    const uint32_t count = pipe.sampledImageCount ? 3 : ds.uniformSet ? 2 : 1;
    vkCmdBindDescriptorSets(cmd, point, pipe.layout, 0, count, sets, 0, nullptr);
}

// The draws of one bucket's layer: its depth (depthOnly) or its G-buffer records.
void FrameRenderer::recordDraws(VkCommandBuffer cmd, bool depthOnly, int layer, bool onePass) {
    // A peeled layer's depth pass starts from the opaque layer's depths (kept after it) and draws
    // only the transparent surfaces; the opaque layer's starts cleared.
    const bool cleared = (depthOnly || onePass) && layer == 0;
    // What the pass counts: a peeled layer's samples, or the opaque layer's tessellated vertices.
    const vk::DrawCounter* counter = onePass ? (stats.tessellatedPrimitives ? &state.tessellatedVertices : nullptr)
                                     : !depthOnly ? nullptr
                                     : layer > 0 ? &state.peeledSamples
                                     : stats.tessellatedPrimitives ? &state.tessellatedVertices
                                                                   : nullptr;
    const bool counted = counter && counter->available();
    if (depthOnly && layer > 0) vk::copyBufferToDepth(cmd, *buf.opaqueDepth, fo.depth);
    if (counted) vk::resetDrawCounter(cmd, *counter);
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = cleared ? fo.depth.clearPass : fo.depth.loadPass;
    begin.framebuffer = cleared ? fo.depth.clearFramebuffer : fo.depth.loadFramebuffer;
    begin.renderArea = {{0, 0}, {uint32_t(plan.width), uint32_t(plan.height)}};
    VkClearValue clear{};
    clear.depthStencil = {0.0f, 0};
    begin.clearValueCount = 1;
    begin.pClearValues = &clear;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    if (counted) vk::beginDrawCount(cmd, *counter);
    // Transparent layers draw the transparent surfaces peeled against the layer before, over
    // the opaque surfaces' depths (so nothing behind them is peeled).
    auto drawn = [&](const Draw& d) { return (layer == 0) != d.transparent && reachesBucket(d); };
    for (size_t k = 0; k < draws.size(); ++k) {
        const Draw& d = draws[k];
        if (!drawn(d)) continue;
        const SurfaceInstance& inst = instances[d.instance];
        const SurfaceProgram& p = programs[inst.program];
        // The chunks after it that this bucket draws too, as one draw (kPatchesPerDraw).
        int triangles = d.triangles;
        while (k + 1 < draws.size() && draws[k + 1].object == d.object &&
               draws[k + 1].firstIndex == d.firstIndex + 3 * triangles && drawn(draws[k + 1]) &&
               (!p.displacementMovesP || triangles + draws[k + 1].triangles <= kPatchesPerDraw))
            triangles += draws[++k].triangles;
        const scene::Attributes* attr = frame.primitives[d.object].attributes.get();
        push.oneSided = attr && !attr->twoSided ? 1 : 0;
        push.peel = layer > 0 && d.transparent ? 1 : 0;
        const bool tested = push.oneSided || push.peel || p.gbuffer.cutoutOpacity;  // a test of the draw's own
        const vk::GraphicsPipeline& pipe = onePass      ? *p.gbufferOnePassPipeline
                                           : !depthOnly ? *p.gbufferPipeline
                                           : tested     ? *p.depthPipeline
                                                        : *p.depthOnlyPipeline;
        bindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipe, gbufferSet[d.instance]);
        push.firstVertex = d.firstVertex;
        push.firstIndex = d.firstIndex;
        push.objectId = d.object;
        push.vertexStride = p.layout.vertex.stride;
        push.shaderMatrix = inst.shaderMatrix;
        push.stringTableBase = inst.tableBase;
        push.tessellationScale = float(1.0 / (sx * std::sqrt(std::max(attr ? attr->shadingRate : 1.0, 1e-4))));
        push.displacementBound = displacementBound[d.object];
        push.displacementMatrix = inst.displacementMatrix;
        push.displacementTableBase = inst.displacementTableBase;
        vkCmdPushConstants(cmd, pipe.layout, pipe.stages, 0, sizeof push, &push);
        vkCmdDraw(cmd, uint32_t(3 * triangles), 1, 0, 0);
    }
    if (counted) vk::endDrawCount(cmd, *counter);
    vkCmdEndRenderPass(cmd);
}

void FrameRenderer::samplePass(VkCommandBuffer cmd, SamplePass pass) {
    const bool oneLayer = !bucketLayered && oneLayerResolvePipelines.count(pass);
    const auto& [pipe, set] = (oneLayer ? oneLayerResolvePipelines : samplePipelines)[pass];
    bindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, *pipe, set);
    vkCmdPushConstants(cmd, pipe->layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof sp, &sp);
    unsigned groups[3];
    samplePassGroups(pass, sp, groups);
    vkCmdDispatch(cmd, groups[0], groups[1], groups[2]);
}

// One screen pass: instance `si` with its push constants over a grid of groups.
void FrameRenderer::screenPass(VkCommandBuffer cmd, const ScreenInstance& si, const void* pushData, uint32_t pushSize,
                               uint32_t groupsX, uint32_t groupsY) {
    const vk::ComputePipeline& pipe = *screenPrograms[si.program].pipeline;
    bindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipe, si.set);
    vkCmdPushConstants(cmd, pipe.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, pushSize, pushData);
    vkCmdDispatch(cmd, groupsX, groupsY, 1);
}

void FrameRenderer::addPassTime(const TimedPass& pass, double ms) {
    *pass.into += ms;
    auto& named = stats.passMs;
    auto it = std::find_if(named.begin(), named.end(), [&](const auto& p) { return p.first == pass.name; });
    if (it == named.end()) it = named.insert(named.end(), {pass.name, 0.0});
    it->second += ms;
}

// The passes in one submission, each one's GPU time (from timestamps) added to its stat. Each
// starts with a barrier over the writes before it: they run one after another. Where the device
// has no timestamps, each pass is a submission of its own, timed by the wall clock around it.
bool FrameRenderer::submitPasses(const std::vector<TimedPass>& passes) {
    constexpr VkPipelineStageFlags stages =
        VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
    const vk::GpuTimer& timer = state.gpuTimer;
    stats.gpuTimestamps = timer.available();
    auto record = [&](VkCommandBuffer cmd, const TimedPass& pass, uint32_t mark) {
        vk::writesToShaders(cmd, stages, stages);
        vk::markGpuTimer(cmd, timer, mark);
        pass.record(cmd);
    };
    if (!timer.available()) {
        for (const TimedPass& pass : passes) {
            const auto t0 = Clock::now();
            if (!vk::submitAndWait(device, [&](VkCommandBuffer cmd) { record(cmd, pass, 0); }, error)) return false;
            addPassTime(pass, msSince(t0));
        }
        return true;
    }
    const auto t0 = Clock::now();
    const uint32_t count = uint32_t(std::min<size_t>(passes.size(), kMaxPassesPerSubmission));
    const bool ok = vk::submitAndWait(device, [&](VkCommandBuffer cmd) {
        vk::resetGpuTimer(cmd, timer);
        for (uint32_t k = 0; k < count; ++k) record(cmd, passes[k], k);
        vk::markGpuTimer(cmd, timer, count);
    }, error);
    if (!ok) return false;
    const std::vector<double> at = vk::gpuTimerMarksMs(device, timer, count + 1);
    for (uint32_t k = 0; k < count; ++k) addPassTime(passes[k], at[k + 1] - at[k]);
    stats.submitMs += std::max(0.0, msSince(t0) - at[count]);
    if (count < passes.size())
        return submitPasses(std::vector<TimedPass>(passes.begin() + count, passes.end()));
    return true;
}

// Instance k's lighting pass over `count` shading points of the lists from `first`.
void FrameRenderer::dispatchLighting(VkCommandBuffer cmd, int k, int first, int count) {
    const SurfaceInstance& inst = instances[k];
    const SurfaceProgram& p = programs[inst.program];
    bindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, *p.lightingPipeline, lightingSet[k]);
    LightingPush lp{};
    lp.listOffset = first;
    lp.count = count;
    lp.lightCount = int(frame.lights.size());
    lp.shaderMatrix = inst.shaderMatrix;
    lp.stringTableBase = inst.tableBase;
    lp.stringCount = int(inst.strings.size());
    lp.objectLightBase = objectLightBase;
    lp.ambientLightBase = ambientLightBase;
    lp.ambientLightCount = ambientLightCount;
    for (size_t m = 0; m < lightPrograms.size(); ++m) lp.lightModuleBase[m] = lightPrograms[m].tableBase;
    vkCmdPushConstants(cmd, p.lightingPipeline->layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof lp, &lp);
    vkCmdDispatch(cmd, uint32_t((count + 63) / 64), 1, 1);
}

// Every bucket: its layers (the opaque one, then the peeled transparent ones), then its
// pixels, filtered, into the image.
bool FrameRenderer::renderBuckets() {
    push.width = plan.width;
    push.height = plan.height;
    sp.width = plan.width;
    sp.height = plan.height;
    sp.materials = int(instances.size());
    sp.samplesX = sx;
    sp.samplesY = sy;
    sp.reachX = filterTable.reachX;
    sp.reachY = filterTable.reachY;
    Image& img = result.image;
    img.width = xres;
    img.height = yres;
    img.rgba.assign(size_t(xres) * yres * 4, 0.0f);
    img.z.assign(size_t(xres) * yres, std::numeric_limits<float>::infinity());
    for (const Bucket& b : plan.buckets) {
        bucket = &b;
        const glm::mat4 clip = bucketClip(proj.cameraToClip, W, H, plan, b);
        std::memcpy(push.cameraToClip, &clip[0][0], sizeof push.cameraToClip);
        // A perspective Clipping's far plane (RI_INFINITY, 1e30, by default: none); an orthographic
        // depth ends at it already.
        push.farClip = cam.perspective && cam.farClip < 1e30 ? float(cam.farClip) : 0.0f;
        // The tessellation stages' share of a displaced surface's chord error (the CPU's dice has
        // kDisplacedDiceShare), in samples.
        push.chordError = float((1.0 - geometry::kDisplacedDiceShare) * knobs.chordError * sx);
        sp.originX = b.originX;
        sp.originY = b.originY;
        sp.pixelX0 = b.pixelX0;
        sp.pixelY0 = b.pixelY0;
        sp.pixelsWide = b.pixelsWide;
        sp.pixelsHigh = b.pixelsHigh;
        bucketLayered = anyTransparent && std::any_of(draws.begin(), draws.end(),
                                                      [&](const Draw& d) { return d.transparent && reachesBucket(d); });
        stats.layeredBuckets += bucketLayered ? 1 : 0;
        bucketOnePass = bucketsInOnePass[size_t(&b - plan.buckets.data())] != 0;
        stats.onePassBuckets += bucketOnePass ? 1 : 0;
        int layers = 0;
        for (int layer = 0; layer <= (bucketLayered ? kMaxTransparentLayers : 0); ++layer) {
            bool more = true;
            if (!renderLayer(layer, layers, more)) return false;
            if (!more) break;
        }
        stats.layers = std::max(stats.layers, layers);
        if (!resolveBucket(b)) return false;
    }
    return true;
}

// A layer's depth, then its G-buffer records, each sample's surface and its cell's representative
// (counted per material, for the host to lay out the lists): one submission. A peeled layer's
// depth is a submission of its own, whose count of samples drawn says whether there is more to
// peel (`more`: false, and nothing else drawn, when there is not).
bool FrameRenderer::drawLayer(int layer, bool& more) {
    const size_t countBytes = countsBytes(int(instances.size()));
    if (relit) {
        // The kept frame's surfaces and shading points, as its elect left them; no refinement yet.
        std::memcpy(buf.counts->mapped, state.kept.counts.data(), countBytes);
        std::memset(buf.refine->mapped, 0, size_t(buf.refine->size));
        return true;
    }
    std::memset(buf.counts->mapped, 0, countBytes);
    const bool onePass = layer == 0 && bucketOnePass;  // no pre-pass: the G-buffer pass tests and writes the depth
    auto depth = [&](VkCommandBuffer cmd) {
        if (layer == 0 && bucketLayered) {
            // Reversed depth lies in [0, 1]: nothing is peeled yet.
            vkCmdFillBuffer(cmd, buf.peel->buffer, 0, VK_WHOLE_SIZE, bits(2.0f));
            vkCmdFillBuffer(cmd, buf.nearestZ->buffer, 0, VK_WHOLE_SIZE, bits(std::numeric_limits<float>::infinity()));
            vkCmdFillBuffer(cmd, buf.accum->buffer, 0, VK_WHOLE_SIZE, 0);
            vkCmdFillBuffer(cmd, buf.opaque->buffer, 0, VK_WHOLE_SIZE, 0);
            vk::writesToShaders(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                                VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
        }
        recordDraws(cmd, true, layer);
        if (layer == 0 && bucketLayered) vk::copyDepthToBuffer(cmd, fo.depth, *buf.opaqueDepth);
    };
    auto gbuffer = [&](VkCommandBuffer cmd) {
        // Every sample starts as "no surface" (object -1); the records of the others are written.
        // (The refine flags need no fill: contrast sets every shading cell's before it is read.)
        refill(cmd, *buf.surface, 8, 0xFFFFFFFFu, surfaceRows);
        vk::writesToShaders(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                            VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
        recordDraws(cmd, false, layer, onePass);
    };
    auto elect = [&](VkCommandBuffer cmd) {
        stats.electSamples += size_t(sp.regionWidth) * size_t(sp.regionHeight);
        stats.electOf += size_t(plan.width) * size_t(plan.height);
        samplePass(cmd, SamplePass::Elect);
        vk::shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    };
    if (depthOnly) return submitPasses({{&stats.depthMs, "depth", depth}, {&stats.gbufferMs, "G-buffer", gbuffer}}) || fail(error);
    if (layer > 0 && state.peeledSamples.pool) {
        if (!submitPasses({{&stats.depthMs, "depth", depth}})) return fail(error);
        more = vk::drawCount(device, state.peeledSamples) > 0;
        if (!more) return true;
        return submitPasses({{&stats.gbufferMs, "G-buffer", gbuffer}, {&stats.sharingMs, "elect", elect}}) || fail(error);
    }
    if (onePass ? !submitPasses({{&stats.gbufferMs, "G-buffer", gbuffer}, {&stats.sharingMs, "elect", elect}})
                : !submitPasses({{&stats.depthMs, "depth", depth}, {&stats.gbufferMs, "G-buffer", gbuffer},
                                 {&stats.sharingMs, "elect", elect}}))
        return fail(error);
    if (!keptKey.empty()) {
        const auto* counts = static_cast<const int32_t*>(buf.counts->mapped);
        electedCounts.assign(counts, counts + countBytes / 4);
    }
    if (stats.tessellatedPrimitives && state.tessellatedVertices.available())
        stats.tessellatedVertices = std::max<int64_t>(stats.tessellatedVertices, 0) + int64_t(vk::drawCount(device, state.tessellatedVertices));
    return true;
}

bool FrameRenderer::drawsInOnePass(const Bucket& b) const {
    if (knobs.depthPrepass || depthOnly) return false;
    const double bx0 = b.originX, by0 = b.originY, bx1 = bx0 + plan.width, by1 = by0 + plan.height;
    double covered = 0;  // the bounds' areas within the bucket, samples
    for (const Draw& d : draws) {
        if (!d.bounds.overlaps(bx0, by0, bx1, by1)) continue;
        const scene::Attributes* attr = frame.primitives[d.object].attributes.get();
        if (d.transparent || (attr && !attr->twoSided) || programs[instances[d.instance].program].gbuffer.cutoutOpacity)
            return false;
        covered += std::max(0.0, std::min(d.bounds.x1, bx1) - std::max(d.bounds.x0, bx0)) *
                   std::max(0.0, std::min(d.bounds.y1, by1) - std::max(d.bounds.y0, by0));
    }
    return covered <= kOnePassOverdraw * double(plan.width) * plan.height;
}

// The samples elect and composite visit in `layer` of the bucket: the rectangle the bounds of the
// layer's draws reach (the opaque ones in the first layer, the transparent ones in a peeled one).
// No other sample has a surface there, and those passes leave a sample without one as the layer
// before left it: a bucket's background costs elect nothing.
void FrameRenderer::setSampleRegion(int layer) {
    const double bx0 = bucket->originX, by0 = bucket->originY, bx1 = bx0 + plan.width, by1 = by0 + plan.height;
    double x0 = bx1, y0 = by1, x1 = bx0, y1 = by0;
    for (const Draw& d : draws) {
        if ((layer == 0) == d.transparent || !reachesBucket(d)) continue;
        x0 = std::min(x0, d.bounds.x0);
        y0 = std::min(y0, d.bounds.y0);
        x1 = std::max(x1, d.bounds.x1);
        y1 = std::max(y1, d.bounds.y1);
    }
    // Whole samples, within the bucket.
    const int ix0 = int(std::clamp(std::floor(x0 - bx0), 0.0, double(plan.width)));
    const int iy0 = int(std::clamp(std::floor(y0 - by0), 0.0, double(plan.height)));
    const int ix1 = int(std::clamp(std::ceil(x1 - bx0) + 1, 0.0, double(plan.width)));
    const int iy1 = int(std::clamp(std::ceil(y1 - by0) + 1, 0.0, double(plan.height)));
    sp.regionX0 = ix0;
    sp.regionY0 = iy0;
    sp.regionWidth = std::max(0, ix1 - ix0);
    sp.regionHeight = std::max(0, iy1 - iy0);
}

void FrameRenderer::refill(VkCommandBuffer cmd, const vk::Buffer& b, size_t bytesPerSample, uint32_t value,
                           WrittenRows& rows) const {
    const int first = std::max(rows.first, 0), last = std::min(rows.last, plan.height);
    const VkDeviceSize rowBytes = VkDeviceSize(plan.width) * bytesPerSample;
    if (last > first) vkCmdFillBuffer(cmd, b.buffer, VkDeviceSize(first) * rowBytes, VkDeviceSize(last - first) * rowBytes, value);
    rows = {sp.regionY0, sp.regionY0 + sp.regionHeight};
}

// A layer: drawn; its shading points (the cells' representatives, then the refinement's) lit and
// their atmosphere applied; every sample's colour; composited into the layers. In a frame of one layer the bucket's
// resolve joins the last submission. `more`: false when the layer holds nothing (no more to peel).
bool FrameRenderer::renderLayer(int layer, int& layers, bool& more) {
    sp.layer = layer;
    setSampleRegion(layer);
    if (!drawLayer(layer, more)) return false;
    if (!more) return true;  // nothing more to peel
    if (depthOnly) {  // one layer, nothing shaded: the nearest depths
        ++layers;
        std::vector<TimedPass> passes;
        resolvePasses(*bucket, passes);
        return submitPasses(passes) || fail(error);
    }
    int32_t* counts = static_cast<int32_t*>(buf.counts->mapped);
    const int materialCount = int(instances.size());
    // ---- pixel lists: each material's shading points, after those of the materials before it
    // (round 0: the cells' representatives; round 1: the refinement's, after them).
    int total = 0;
    std::vector<std::pair<int, int>> listRange(instances.size());
    auto lists = [&](int round) {
        int* c = counts + 3 * materialCount * round;
        for (int k = 0; k < materialCount; ++k) {
            listRange[k] = {total, c[k]};
            c[2 * materialCount + k] = total;
            total += c[k];
        }
    };
    lists(0);
    if (layer > 0 && total == 0) {
        more = false;  // nothing more to peel
        return true;
    }
    ++layers;
    // A round of shading points: scattered into the lists, then each material's lighting dispatch.
    // Round 0's points are the first cellPoints of the points buffer, round 1's the rest.
    auto scatter = [&](int round, int first, int count) {
        return [this, round, first, count](VkCommandBuffer cmd) {
            sp.round = round;
            sp.pointBase = first;
            sp.listCount = count;
            samplePass(cmd, SamplePass::Scatter);
        };
    };
    const std::vector<std::pair<int, int>> ranges0 = listRange;
    auto light = [&](const std::vector<std::pair<int, int>>& ranges) {
        return [this, &ranges, materialCount](VkCommandBuffer cmd) {
            for (int k = 0; k < materialCount; ++k)
                if (ranges[k].second) dispatchLighting(cmd, k, ranges[k].first, ranges[k].second);
        };
    };
    const int cellPoints = total;
    auto contrast = [&, cellPoints](VkCommandBuffer cmd) {
        sp.listCount = cellPoints;
        samplePass(cmd, SamplePass::Contrast);
    };
    auto refine = [&, cellPoints](VkCommandBuffer cmd) {
        sp.listCount = cellPoints;
        samplePass(cmd, SamplePass::Refine);
        vk::shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    };
    if (!finishPipelines()) return false;
    // A relit frame's round 0 lists are the kept frame's, as its scatter left them (the points and
    // their materials are the kept frame's; their order in a list does not change what is lit).
    std::vector<TimedPass> round0;
    if (!relit) round0.push_back({&stats.sharingMs, "scatter", scatter(0, 0, cellPoints)});
    round0.push_back({&stats.lightingMs, "lighting", light(ranges0)});
    round0.push_back({&stats.sharingMs, "contrast", contrast});
    round0.push_back({&stats.sharingMs, "refine", refine});
    if (!submitPasses(round0)) return fail(error);
    lists(1);
    const int refinedCells = counts[refinedCellsCursor(materialCount)];
    stats.refinedPoints += size_t(total - cellPoints);
    stats.shadingPoints += size_t(total);

    // ---- the refinement's points, each object's atmosphere at the points, every sample's colour, then into the layers
    std::vector<TimedPass> passes;
    if (total > cellPoints) {
        passes.push_back({&stats.sharingMs, "scatter", scatter(1, cellPoints, total - cellPoints)});
        passes.push_back({&stats.lightingMs, "lighting", light(listRange)});
    }
    // Each object's atmosphere at its shading points (both rounds' lists), after the contrast chose
    // the refinement from the surfaces' own colours, so the same points are shaded with or without one.
    if (!atmospheres.empty())
        passes.push_back({&stats.atmosphereMs, "atmosphere", [&, total](VkCommandBuffer cmd) {
                              for (size_t k = 0; k < atmospheres.size(); ++k) {
                                  const ScreenInstance& si = atmospheres[k];
                                  VolumePush vp{total, objectAtmosphereBase, int(k), si.bound.tableBase,
                                                si.bound.shaderMatrix};
                                  screenPass(cmd, si, &vp, sizeof vp, uint32_t((vp.count + 63) / 64), 1);
                                  computeToCompute(cmd);
                              }
                          }});
    passes.push_back({&stats.sharingMs, "spread", [&](VkCommandBuffer cmd) {
                          // Spread writes the samples of surfaces; those with none stay 0 for the
                          // resolve (the composite reads no sample without a surface).
                          if (!bucketLayered) {
                              refill(cmd, *buf.shaded, 16, 0, shadedRows);
                              vk::writesToShaders(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
                          } else {  // written where the layer has surfaces, and not filled
                              shadedRows.first = std::min(shadedRows.first, sp.regionY0);
                              shadedRows.last = std::max(shadedRows.last, sp.regionY0 + sp.regionHeight);
                          }
                          sp.listCount = cellPoints;
                          samplePass(cmd, SamplePass::Spread);
                          if (refinedCells == 0) return;
                          sp.listCount = refinedCells;
                          samplePass(cmd, SamplePass::SpreadRefined);
                      }});
    if (bucketLayered)
        passes.push_back({&stats.resolveMs, "composite", [&](VkCommandBuffer cmd) { samplePass(cmd, SamplePass::Composite); }});
    else
        resolvePasses(*bucket, passes);
    if (!submitPasses(passes)) return fail(error);
    return true;
}

// The pixel filter over the bucket's samples, then the frame's imager over its pixels.
void FrameRenderer::resolvePasses(const Bucket& b, std::vector<TimedPass>& passes) {
    if (resolvesInRowsAndColumns()) {
        passes.push_back({&stats.resolveMs, "resolve rows",
                          [&](VkCommandBuffer cmd) { samplePass(cmd, SamplePass::ResolveRows); }});
        passes.push_back({&stats.resolveMs, "resolve columns", [&](VkCommandBuffer cmd) {
                              samplePass(cmd, SamplePass::ResolveColumns);
                              vk::shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
                          }});
    } else {
        passes.push_back({&stats.resolveMs, "resolve", [&](VkCommandBuffer cmd) {
                              samplePass(cmd, SamplePass::Resolve);
                              vk::shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
                          }});
    }
    if (imager && !depthOnly)
        passes.push_back({&stats.imagerMs, "imager", [&](VkCommandBuffer cmd) {
                              ImagerPush ip{b.pixelsWide, b.pixelsHigh, imager->bound.tableBase,
                                                imager->bound.shaderMatrix, b.pixelX0, b.pixelY0};
                              screenPass(cmd, *imager, &ip, sizeof ip, uint32_t((b.pixelsWide + 7) / 8),
                                         uint32_t((b.pixelsHigh + 7) / 8));
                              vk::shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
                          }});
}

// The bucket's filtered pixels into the image (resolved first when the frame has layers to composite).
bool FrameRenderer::resolveBucket(const Bucket& b) {
    if (bucketLayered) {
        std::vector<TimedPass> passes;
        resolvePasses(b, passes);
        if (!submitPasses(passes)) return fail(error);
    }
    const auto t0 = Clock::now();
    const float* pixels = static_cast<const float*>(buf.pixels->mapped);
    const float* pixelZ = static_cast<const float*>(buf.pixelZ->mapped);
    for (int y = 0; y < b.pixelsHigh; ++y) {
        const size_t to = size_t(b.pixelY0 + y) * xres + b.pixelX0, from = size_t(y) * b.pixelsWide;
        std::memcpy(&result.image.rgba[to * 4], pixels + from * 4, size_t(b.pixelsWide) * 16);
        std::memcpy(&result.image.z[to], pixelZ + from, size_t(b.pixelsWide) * 4);
    }
    stats.resolveMs += msSince(t0);
    return true;
}

}  // namespace shadetree::render
