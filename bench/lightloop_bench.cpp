// Light-loop speed: how far slrender's generated lighting pass is from a
// hand-written one. The work is the `plastic` surface under N `pointlight`s
// (Cl = intensity * lightcolor / distance^2, RISpec 3.2's standard shaders):
//
//   - hand-written: one GLSL compute shader over a buffer of G-buffer-like
//     samples (P and N in camera space), all lights in one loop, read from a
//     uniform block (one read per light, not per lane, on lavapipe);
//   - slrender: a generated RIB of a plastic plane filling the frame under
//     the same lights at the same samples, `--stats`'s lighting pass time,
//     at the ShadingRate that shades every sample (its shading sharing would
//     otherwise shade a quarter of them at 2x2);
//   - the real case: refscenes' manylights.rib (64 point lights and an
//     ambient one, plastic spheres on a matte plane) against the hand-written
//     shader at the same sample and light counts.
//
// The mean colour of both is printed beside the times, as a check that they
// do the same work. Each is the median of several runs after a warm-up; the hand-written time
// is the wall time around submit + wait (as slrender times its passes), and
// the GPU timestamps' where the queue has them.
//
//   build/bin/lightloop_bench [--lights N] [--width W] [--height H] [--samples S] [--runs R] [--slrender PATH]
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "compiler/spirv.h"
#include "runtime/vk/device.h"
#include "runtime/vk/pipelines.h"
#include "runtime/vk/resources.h"

namespace fs = std::filesystem;
namespace vk = shadetree::vk;

namespace {

constexpr int kMaxLights = 512;  // 16 KiB of uniform block, which every Vulkan device allows

const char* kPlasticUnderPointLights = R"(#version 450
layout(local_size_x = 64) in;
struct PointLight { vec4 from; vec4 cl; };  // from.xyz in camera space; cl = intensity * lightcolor
// The samples, P then N (camera space, the eye at the origin; w unused), read as texels (a gather
// each on lavapipe, as the lighting pass reads its G-buffer).
layout(set = 0, binding = 1) uniform samplerBuffer samples;
layout(std140, set = 1, binding = 0) uniform Lights { PointLight lights[MAX_LIGHTS]; };
layout(std430, set = 0, binding = 0) writeonly buffer Colours { vec4 Ci[]; };
layout(push_constant) uniform Plastic {
    vec4 Cs, ambient, specularcolor;  // ambient: the sum of the ambient lights' Cl
    float Ka, Kd, Ks, roughness;
    uint count, lightCount;
} pc;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    vec3 P = texelFetch(samples, int(2 * i)).xyz;
    vec3 N = normalize(texelFetch(samples, int(2 * i + 1)).xyz);
    vec3 Nf = dot(P, N) > 0.0 ? -N : N;  // faceforward(N, I), I = P
    vec3 V = -normalize(P);
    float exponent = 8.0 / pc.roughness;
    vec3 diffuse = vec3(0.0), specular = vec3(0.0);
    for (uint k = 0; k < pc.lightCount; ++k) {
        vec3 L = lights[k].from.xyz - P;
        float d2 = dot(L, L);
        vec3 Cl = lights[k].cl.rgb / d2;
        vec3 Ln = L * inversesqrt(d2);
        float cosine = dot(Ln, Nf);
        if (cosine > 0.0) {
            diffuse += Cl * cosine;
            specular += Cl * pow(max(0.0, dot(Nf, normalize(Ln + V))), exponent);
        }
    }
    Ci[i] = vec4(pc.Cs.rgb * (pc.Ka * pc.ambient.rgb + pc.Kd * diffuse) + pc.specularcolor.rgb * pc.Ks * specular, 1.0);
}
)";

struct Vec4 {
    float x, y, z, w;
};
struct Sample {
    Vec4 P, N;
};
struct PointLight {
    Vec4 from, cl;
};
struct PlasticPush {
    Vec4 Cs{0.8f, 0.8f, 0.8f, 0}, ambient{0, 0, 0, 0}, specularcolor{1, 1, 1, 0};
    float Ka = 1, Kd = 0.7f, Ks = 0.6f, roughness = 0.05f;  // manylights' spheres
    uint32_t count = 0, lightCount = 0;
};

struct Setup {
    int lights = 64, width = 320, height = 240, samples = 2, runs = 5;
    std::string slrender = SHADETREE_SLRENDER;
    fs::path refscenes = fs::path(SHADETREE_SHARED_DIR) / "refscenes";
};

// The frame: fov 40 on the shorter side, a plane at camera z = 5 that fills
// it, the lights in a grid 1 unit in front of the plane over the visible part.
constexpr double kFov = 40, kPlaneZ = 5, kLightZ = 4;

double halfHeightAt(double z, const Setup& s) {
    const double t = std::tan(kFov * M_PI / 360.0) * z;
    return s.width >= s.height ? t : t * s.height / s.width;
}

std::vector<PointLight> makeLights(const Setup& s) {
    const double hy = halfHeightAt(kLightZ, s), hx = hy * s.width / s.height;
    const int cols = int(std::ceil(std::sqrt(double(s.lights)))), rows = (s.lights + cols - 1) / cols;
    std::vector<PointLight> lights;
    for (int k = 0; k < s.lights; ++k) {
        const int c = k % cols, r = k / cols;
        const float x = float(-hx + 2 * hx * (c + 0.5) / cols), y = float(-hy + 2 * hy * (r + 0.5) / rows);
        // Colours around the hue circle, the total power the same for any count.
        const float hue = float(k) / float(s.lights) * 6.2831853f, power = 4.0f / float(s.lights);
        lights.push_back({{x, y, float(kLightZ), 1},
                          {power * (0.5f + 0.5f * std::cos(hue)), power * (0.5f + 0.5f * std::cos(hue - 2.094f)),
                           power * (0.5f + 0.5f * std::cos(hue + 2.094f)), 0}});
    }
    return lights;
}

// One sample per sub-pixel position on the plane, as the G-buffer holds them.
std::vector<Sample> makeSamples(const Setup& s) {
    const double hy = halfHeightAt(kPlaneZ, s), hx = hy * s.width / s.height;
    const int sw = s.width * s.samples, sh = s.height * s.samples;
    std::vector<Sample> out;
    out.reserve(size_t(sw) * sh);
    for (int y = 0; y < sh; ++y)
        for (int x = 0; x < sw; ++x)
            out.push_back({{float(-hx + 2 * hx * (x + 0.5) / sw), float(hy - 2 * hy * (y + 0.5) / sh), float(kPlaneZ), 1},
                           {0, 0, -1, 0}});
    return out;
}

// The ShadingRate that shades every sample (one sample a shading cell), so
// slrender's lighting pass does the hand-written shader's work exactly.
double perSampleShadingRate(const Setup& s) { return 1.0 / (double(s.samples) * s.samples); }

std::string ribFor(const Setup& s, const std::vector<PointLight>& lights) {
    std::string rib = "# lightloop_bench: a plastic plane filling the frame under " + std::to_string(s.lights) +
                      " point lights.\n";
    char line[512];
    std::snprintf(line, sizeof line,
                  // Quantize 0: the colours as computed, above 1 too (a few lights light the plane brighter than 1).
                  "Display \"lightloop.exr\" \"exr\" \"rgba\"\nQuantize \"rgba\" 0 0 0 0\nFormat %d %d 1\nPixelSamples %d %d\nShadingRate %g\n"
                  "Projection \"perspective\" \"fov\" [%g]\nWorldBegin\n",
                  s.width, s.height, s.samples, s.samples, perSampleShadingRate(s), kFov);
    rib += line;
    for (size_t k = 0; k < lights.size(); ++k) {
        const PointLight& l = lights[k];
        // intensity 1, so that Cl = lightcolor / d^2 as in the hand-written shader.
        std::snprintf(line, sizeof line,
                      "  LightSource \"pointlight\" %zu \"intensity\" [1] \"lightcolor\" [%.9g %.9g %.9g] \"from\" [%.9g %.9g %.9g]\n",
                      k + 1, l.cl.x, l.cl.y, l.cl.z, l.from.x, l.from.y, l.from.z);
        rib += line;
    }
    const double big = 4 * halfHeightAt(kPlaneZ, s) * std::max(1.0, double(s.width) / s.height);
    std::snprintf(line, sizeof line,
                  "  Color [0.8 0.8 0.8]\n  Surface \"plastic\" \"Kd\" [0.7] \"Ks\" [0.6] \"roughness\" [0.05]\n"
                  "  Polygon \"P\" [%g %g %g  %g %g %g  %g %g %g  %g %g %g]\nWorldEnd\n",
                  -big, -big, kPlaneZ, -big, big, kPlaneZ, big, big, kPlaneZ, big, -big, kPlaneZ);
    return rib + line;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? NAN : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Timing {
    double wallMs = NAN, gpuMs = NAN;  // gpuMs: NAN where the queue has no timestamps
    std::vector<Vec4> colours;
};

// Everything the hand-written run creates, freed in reverse order whatever happens.
struct HandWritten {
    const vk::Device& device;
    vk::ComputePipeline pipeline;
    std::array<vk::Buffer, 3> buffers;
    vk::DescriptorSet set;
    VkQueryPool queries = VK_NULL_HANDLE;

    explicit HandWritten(const vk::Device& d) : device(d) {}
    ~HandWritten() {
        if (queries) vkDestroyQueryPool(device.device, queries, nullptr);
        vk::destroyDescriptorSet(device, set);
        for (vk::Buffer& b : buffers) vk::destroyBuffer(device, b);
        vk::destroyComputePipeline(device, pipeline);
    }
    HandWritten(const HandWritten&) = delete;
    HandWritten& operator=(const HandWritten&) = delete;
};

bool queueHasTimestamps(const vk::Device& device) {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device.physicalDevice, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(device.physicalDevice, &n, families.data());
    return device.queueFamily < n && families[device.queueFamily].timestampValidBits > 0;
}

std::optional<Timing> runHandWritten(const vk::Device& device, const std::vector<Sample>& samples,
                                     const std::vector<PointLight>& lights, PlasticPush push, int runs, std::string& error) {
    if (lights.size() > size_t(kMaxLights)) {
        error = "the hand-written shader takes at most " + std::to_string(kMaxLights) + " lights";
        return std::nullopt;
    }
    std::string source = kPlasticUnderPointLights;
    source.replace(source.find("MAX_LIGHTS"), 10, std::to_string(kMaxLights));
    shadetree::sl::SpirvResult spirv = shadetree::sl::compileGlslToSpirv(source, shadetree::sl::ShaderStage::Compute);
    if (!spirv.ok) {
        error = "the hand-written shader does not compile: " + spirv.log;
        return std::nullopt;
    }
    HandWritten objects(device);
    vk::ComputeLayout layout(1);  // colours; the samples are a texel view, the lights the uniform block
    layout.texelViewCount = 1;
    layout.uniformBuffer = true;
    layout.pushConstantSize = sizeof(PlasticPush);
    if (!vk::createComputePipeline(device, spirv.words, layout, objects.pipeline, error)) return std::nullopt;
    const size_t sizes[3] = {samples.size() * sizeof(Sample), kMaxLights * sizeof(PointLight), samples.size() * sizeof(Vec4)};
    const VkBufferUsageFlags usage[3] = {VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT};
    for (int b = 0; b < 3; ++b)
        if (!vk::createBuffer(device, sizes[b], usage[b], objects.buffers[b], error)) return std::nullopt;
    if (!vk::uploadBuffer(objects.buffers[0], samples.data(), sizes[0], error) ||
        (!lights.empty() && !vk::uploadBuffer(objects.buffers[1], lights.data(), lights.size() * sizeof(PointLight), error)))
        return std::nullopt;
    const vk::Buffer* bound[1] = {&objects.buffers[2]};
    const vk::TexelView sampleTexels[1] = {{&objects.buffers[0], VK_FORMAT_R32G32B32A32_SFLOAT}};
    if (!vk::createStorageBufferSet(device, objects.pipeline, bound, objects.set, error, &objects.buffers[1], {}, {},
                                    sampleTexels))
        return std::nullopt;
    if (queueHasTimestamps(device)) {
        VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        info.queryType = VK_QUERY_TYPE_TIMESTAMP;
        info.queryCount = 2;
        if (vkCreateQueryPool(device.device, &info, nullptr, &objects.queries) != VK_SUCCESS) objects.queries = VK_NULL_HANDLE;
    }
    push.count = uint32_t(samples.size());
    push.lightCount = uint32_t(lights.size());

    std::vector<double> wall, gpu;
    for (int run = 0; run <= runs; ++run) {  // run 0 warms up
        const auto start = std::chrono::steady_clock::now();
        const bool ok = vk::submitAndWait(device, [&](VkCommandBuffer cmd) {
            if (objects.queries) {
                vkCmdResetQueryPool(cmd, objects.queries, 0, 2);
                vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, objects.queries, 0);
            }
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, objects.pipeline.pipeline);
            const VkDescriptorSet sets[2] = {objects.set.set, objects.set.uniformSet};
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, objects.pipeline.layout, 0, 2, sets, 0, nullptr);
            vkCmdPushConstants(cmd, objects.pipeline.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
            vkCmdDispatch(cmd, uint32_t((samples.size() + 63) / 64), 1, 1);
            if (objects.queries) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, objects.queries, 1);
            vk::shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
        }, error);
        if (!ok) return std::nullopt;
        if (run == 0) continue;
        wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        uint64_t stamps[2];
        if (objects.queries && vkGetQueryPoolResults(device.device, objects.queries, 0, 2, sizeof stamps, stamps,
                                                     sizeof(uint64_t), VK_QUERY_RESULT_64_BIT) == VK_SUCCESS)
            gpu.push_back(double(stamps[1] - stamps[0]) * device.properties.limits.timestampPeriod * 1e-6);
    }
    Timing t;
    t.wallMs = median(wall);
    t.gpuMs = median(gpu);
    t.colours.resize(samples.size());
    if (!vk::readbackBuffer(objects.buffers[2], t.colours.data(), sizes[2], error)) return std::nullopt;
    return t;
}

// The plastic formula on the CPU for one sample, in double: the check that the
// hand-written shader computes what it claims to.
std::array<double, 3> plasticOnCpu(const Sample& s, const std::vector<PointLight>& lights, const PlasticPush& p) {
    auto dot = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    double P[3] = {s.P.x, s.P.y, s.P.z}, N[3] = {s.N.x, s.N.y, s.N.z};
    const double nl = std::sqrt(dot(N, N)), pl = std::sqrt(dot(P, P));
    const double flip = dot(P, N) > 0 ? -1 : 1;
    double Nf[3], V[3], diffuse[3] = {0, 0, 0}, specular[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c) Nf[c] = flip * N[c] / nl, V[c] = -P[c] / pl;
    for (const PointLight& l : lights) {
        double L[3] = {l.from.x - P[0], l.from.y - P[1], l.from.z - P[2]};
        const double d2 = dot(L, L), d = std::sqrt(d2), cl[3] = {l.cl.x / d2, l.cl.y / d2, l.cl.z / d2};
        double Ln[3] = {L[0] / d, L[1] / d, L[2] / d};
        const double cosine = dot(Ln, Nf);
        if (cosine <= 0) continue;
        double H[3] = {Ln[0] + V[0], Ln[1] + V[1], Ln[2] + V[2]};
        const double hl = std::sqrt(dot(H, H));
        const double spec = std::pow(std::max(0.0, dot(Nf, H) / hl), 8.0 / p.roughness);
        for (int c = 0; c < 3; ++c) diffuse[c] += cl[c] * cosine, specular[c] += cl[c] * spec;
    }
    const double Cs[3] = {p.Cs.x, p.Cs.y, p.Cs.z}, amb[3] = {p.ambient.x, p.ambient.y, p.ambient.z},
                 sc[3] = {p.specularcolor.x, p.specularcolor.y, p.specularcolor.z};
    std::array<double, 3> out;
    for (int c = 0; c < 3; ++c) out[c] = Cs[c] * (p.Ka * amb[c] + p.Kd * diffuse[c]) + sc[c] * p.Ks * specular[c];
    return out;
}

// The largest relative difference over a spread of samples.
double largestError(const std::vector<Sample>& samples, const Timing& t, const std::vector<PointLight>& lights,
                    const PlasticPush& p) {
    double worst = 0;
    for (size_t i = 0; i < samples.size(); i += std::max<size_t>(1, samples.size() / 257)) {
        const std::array<double, 3> want = plasticOnCpu(samples[i], lights, p);
        const float got[3] = {t.colours[i].x, t.colours[i].y, t.colours[i].z};
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[c] - want[c]) / std::max(1e-3, std::abs(want[c])));
    }
    return worst;
}

// slrender's lighting pass (ms, median of `runs` after a warm-up; summed over
// a RIB's frames) from --stats, run in `folder`.
std::optional<double> slrenderLightingMs(const Setup& s, const fs::path& folder, const std::string& rib,
                                         const fs::path& out, std::string& error) {
    const std::string cmd = "cd '" + folder.string() + "' && env -u SHADETREE_VALIDATE '" + s.slrender + "' '" + rib +
                            "' -o '" + out.string() + "' --shading-rate " + std::to_string(perSampleShadingRate(s)) + " --stats 2>&1";
    std::vector<double> times;
    for (int run = 0; run <= s.runs; ++run) {
        FILE* p = popen(cmd.c_str(), "r");
        if (!p) {
            error = "cannot run " + s.slrender;
            return std::nullopt;
        }
        std::string text;
        char buf[4096];
        while (size_t n = std::fread(buf, 1, sizeof buf, p)) text.append(buf, n);
        if (pclose(p) != 0) {
            error = "slrender " + rib + " failed: " + text.substr(0, text.find('\n'));
            return std::nullopt;
        }
        // Each frame's "times (ms):" line (the "passes (ms):" line repeats the figure).
        double total = 0;
        bool found = false;
        std::istringstream lines(text);
        for (std::string line; std::getline(lines, line);) {
            const size_t times = line.find("times (ms):");
            const size_t at = times == std::string::npos ? times : line.find("lighting ", times);
            if (at == std::string::npos) continue;
            total += std::atof(line.c_str() + at + 9);
            found = true;
        }
        if (!found) {
            error = "slrender --stats printed no lighting time";
            return std::nullopt;
        }
        if (run > 0) times.push_back(total);
    }
    return median(times);
}

// The mean of each channel of an image (oiiotool --printstats): R, G, B, A.
std::optional<std::vector<double>> channelMeans(const fs::path& image) {
    FILE* p = popen(("oiiotool '" + image.string() + "' --printstats 2>&1").c_str(), "r");
    if (!p) return std::nullopt;
    std::string text;
    char buf[4096];
    while (size_t n = std::fread(buf, 1, sizeof buf, p)) text.append(buf, n);
    if (pclose(p) != 0) return std::nullopt;
    const size_t at = text.find("Stats Avg:");
    if (at == std::string::npos) return std::nullopt;
    std::vector<double> means;
    const char* c = text.c_str() + at + 10;
    for (char* end = nullptr;; c = end) {
        const double v = std::strtod(c, &end);
        if (end == c) break;
        means.push_back(v);
    }
    if (means.size() < 4) return std::nullopt;
    return means;
}

void report(const char* what, double samples, double lights, double ms) {
    std::printf("  %-44s %9.2f ms  %8.3g sample-light evaluations/s\n", what, ms, samples * lights / (ms * 1e-3));
}

int usage() {
    std::fprintf(stderr, "usage: lightloop_bench [--lights N] [--width W] [--height H] [--samples S] [--runs R] "
                         "[--slrender PATH] [--refscenes DIR]\n");
    return 2;
}

bool parseArgs(int argc, char** argv, Setup& s) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (i + 1 >= argc) return false;
        const char* v = argv[++i];
        if (a == "--lights") s.lights = std::atoi(v);
        else if (a == "--width") s.width = std::atoi(v);
        else if (a == "--height") s.height = std::atoi(v);
        else if (a == "--samples") s.samples = std::atoi(v);
        else if (a == "--runs") s.runs = std::atoi(v);
        // Absolute: slrender runs in the RIB's folder.
        else if (a == "--slrender") s.slrender = fs::absolute(v).string();
        else if (a == "--refscenes") s.refscenes = fs::absolute(v).string();
        else return false;
    }
    return s.lights >= 1 && s.lights <= 4096 && s.width >= 1 && s.height >= 1 && s.samples >= 1 && s.samples <= 16 &&
           s.runs >= 1;
}

}  // namespace

int main(int argc, char** argv) {
    Setup s;
    if (!parseArgs(argc, argv, s)) return usage();
    vk::Device device;
    std::string error;
    if (!vk::createDevice({}, device, error)) {
        std::fprintf(stderr, "lightloop_bench: %s\n", error.c_str());
        return 1;
    }
    int status = 0;
    auto fail = [&](const std::string& what) {
        std::fprintf(stderr, "lightloop_bench: %s\n", what.c_str());
        status = 1;
    };
    const std::vector<PointLight> lights = makeLights(s);
    const std::vector<Sample> samples = makeSamples(s);
    const double count = double(samples.size());
    std::printf("device: %s; %zu samples (%dx%d at %dx%d), median of %d runs\n", device.properties.deviceName,
                samples.size(), s.width, s.height, s.samples, s.samples, s.runs);

    const PlasticPush plane;
    std::optional<Timing> hand = runHandWritten(device, samples, lights, plane, s.runs, error);
    if (!hand) fail(error);
    const fs::path tmp = fs::temp_directory_path() / ("lightloop_bench_" + std::to_string(getpid()));
    fs::create_directories(tmp);
    std::ofstream(tmp / "lightloop.rib") << ribFor(s, lights);
    std::optional<double> generated = slrenderLightingMs(s, tmp, "lightloop.rib", tmp / "lightloop.exr", error);
    if (!generated) fail(error);
    std::printf("\nplastic plane under %d point lights:\n", s.lights);
    if (hand) {
        std::printf("  (hand-written result against the formula on the CPU: largest relative error %.2g)\n",
                    largestError(samples, *hand, lights, plane));
        // The same work: slrender's image of the plane has the hand-written samples' mean colour (the
        // pixel filter moves a little of it across the frame's edge).
        double mean[3] = {0, 0, 0};
        for (const Vec4& c : hand->colours) mean[0] += c.x, mean[1] += c.y, mean[2] += c.z;
        std::printf("  mean colour: hand-written %.4f %.4f %.4f", mean[0] / count, mean[1] / count, mean[2] / count);
        if (const auto image = channelMeans(tmp / "lightloop.exr"))
            std::printf(", slrender's image %.4f %.4f %.4f", (*image)[0], (*image)[1], (*image)[2]);
        std::printf("\n");
        report("hand-written, wall (submit + wait)", count, s.lights, hand->wallMs);
        if (!std::isnan(hand->gpuMs)) report("hand-written, GPU timestamps", count, s.lights, hand->gpuMs);
    }
    if (generated) report("slrender lighting pass (--stats)", count, s.lights, *generated);
    if (hand && generated) std::printf("  slrender / hand-written: %.2fx the time\n", *generated / hand->wallMs);

    // manylights.rib at its own Format and PixelSamples: 320x240 at 2x2, 64 point lights and an ambient one.
    const fs::path manylights = s.refscenes / "scenes" / "manylights.rib";
    if (fs::exists(manylights)) {
        Setup m = s;
        m.width = 320, m.height = 240, m.samples = 2, m.lights = 64;
        const std::vector<PointLight> mlights = makeLights(m);
        std::vector<Sample> msamples = makeSamples(m);
        std::optional<double> mreal = slrenderLightingMs(m, s.refscenes, "scenes/manylights.rib", tmp / "manylights.exr", error);
        if (!mreal) fail(error);
        // The plane does not reach the top of the frame: light as many samples as it covers.
        const auto means = mreal ? channelMeans(tmp / "manylights.exr") : std::nullopt;
        const std::optional<double> coverage = means ? std::optional<double>((*means)[3]) : std::nullopt;
        if (coverage) msamples.resize(size_t(std::lround(std::clamp(*coverage, 0.0, 1.0) * double(msamples.size()))));
        PlasticPush withAmbient;
        withAmbient.ambient = {0.03f, 0.03f, 0.03f, 0};
        std::optional<Timing> mhand = runHandWritten(device, msamples, mlights, withAmbient, s.runs, error);
        if (!mhand) fail(error);
        std::printf("\nmanylights.rib (320x240 at 2x2, 64 point lights + 1 ambient; %zu samples lit, %s):\n",
                    msamples.size(), coverage ? "the image's mean alpha of them" : "all of them: no coverage measured");
        if (mhand) report("hand-written plastic, wall (submit + wait)", double(msamples.size()), 65, mhand->wallMs);
        if (mreal) report("slrender lighting pass (--stats)", double(msamples.size()), 65, *mreal);
        if (mhand && mreal) std::printf("  slrender / hand-written: %.2fx the time\n", *mreal / mhand->wallMs);
    } else {
        std::printf("\n(no %s: the manylights case is left out)\n", manylights.c_str());
    }
    std::error_code ec;
    fs::remove_all(tmp, ec);
    vk::destroyDevice(device);
    return status;
}
