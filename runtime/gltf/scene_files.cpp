#include "runtime/gltf/scene_files.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "runtime/gltf/gltf_model.h"

namespace shadetree::gltf {

namespace fs = std::filesystem;

namespace {

constexpr int kLongerSide = 640;          // a model's image: its camera's aspect, this wide (or tall)
constexpr double kDefaultAspect = 4.0 / 3.0;
constexpr double kFramingFov = 40.0;      // degrees: the camera made for a model without one

void addMessage(rib::RibResult& r, rib::RibMessage::Severity severity, const scene::Origin& origin, const std::string& text) {
    rib::RibMessage m;
    m.severity = severity;
    m.origin = origin;
    m.text = text;
    r.messages.push_back(std::move(m));
}

// A camera that frames the model's bounds from its front (+Z in glTF, -Z in RenderMan's world).
ModelCamera framingCamera(const Model& model) {
    const scene::Vec3 centre = 0.5 * (model.boundsMin + model.boundsMax);
    const double radius = std::max(1e-3, 0.5 * glm::length(model.boundsMax - model.boundsMin));
    const double distance = 1.1 * radius / std::sin(kFramingFov / 2.0 * std::numbers::pi / 180.0);
    ModelCamera c;
    c.worldToCamera = glm::transpose(glm::translate(glm::dmat4(1.0), -(centre - scene::Vec3(0, 0, distance))));
    c.yfov = kFramingFov * std::numbers::pi / 180.0;
    c.nearClip = std::max(1e-4, (distance - radius) * 0.5);
    c.farClip = (distance + radius) * 2.0;
    return c;
}

// The model's camera as the frame's: the image's size from its aspect, RenderMan's fov.
void setCamera(scene::Camera& camera, const ModelCamera& c) {
    const double aspect = c.aspect.value_or(kDefaultAspect);
    camera.xResolution = aspect >= 1.0 ? kLongerSide : std::max(1, int(std::lround(kLongerSide * aspect)));
    camera.yResolution = aspect >= 1.0 ? std::max(1, int(std::lround(kLongerSide / aspect))) : kLongerSide;
    camera.worldToCamera = c.worldToCamera;
    camera.perspective = c.perspective;
    camera.nearClip = c.nearClip;
    camera.farClip = c.farClip;
    if (c.perspective) camera.fov = renderManFov(c.yfov, aspect);
    else camera.screenWindow = std::array<double, 4>{-c.xmag, c.xmag, -c.ymag, c.ymag};
}

// A distant light over the camera's left shoulder, for a model that brings none.
scene::Light defaultLight(const scene::Camera& camera) {
    const glm::dmat4 cameraToWorld = glm::inverse(camera.worldToCamera);
    auto world = [&](const glm::dvec4& p) { return scene::Vec3(p * cameraToWorld); };
    scene::Light l;
    l.handle = "default";
    l.shader.kind = scene::ShaderKind::Light;
    l.shader.name = "distantlight";
    const scene::Vec3 from = world({-1, 1, 0, 1}), to = world({0, 0, 1, 1});
    l.shader.params = {{"intensity", scene::ValueType::Float, scene::StorageClass::Uniform, 1, {3.0}, {}, {}},
                       {"from", scene::ValueType::Point, scene::StorageClass::Uniform, 1, {from.x, from.y, from.z}, {}, {}},
                       {"to", scene::ValueType::Point, scene::StorageClass::Uniform, 1, {to.x, to.y, to.z}, {}, {}}};
    return l;
}

// Unique handles in the frame (two glTF lights may share a name).
void numberLights(scene::Frame& frame) {
    std::set<std::string> taken;
    for (size_t i = 0; i < frame.lights.size(); ++i) {
        scene::Light& l = frame.lights[i];
        l.id = int(i);
        std::string handle = l.handle;
        for (int k = 2; taken.count(handle); ++k) handle = l.handle + "_" + std::to_string(k);
        l.handle = handle;
        taken.insert(handle);
    }
}

// A model's message ("file: where: what") as the RIB reader gives its own: placed at the RIB's
// request that read the model, or, for a model on its own, at the model's file.
void addModelMessage(rib::RibResult& r, rib::RibMessage::Severity severity, const scene::Origin& request,
                     const std::string& model, const std::string& text) {
    if (!request.file.empty() || text.rfind(model + ": ", 0) != 0) return addMessage(r, severity, request, text);
    addMessage(r, severity, {model, 0}, text.substr(model.size() + 2));
}

void addWarnings(rib::RibResult& r, const Model& model, const scene::Origin& request, const std::string& file) {
    for (const std::string& w : model.warnings) addModelMessage(r, rib::RibMessage::Warning, request, file, w);
}

rib::RibResult readModelScene(const std::string& path, const std::string& textureFolder) {
    rib::RibResult r;
    r.scene.sourceFile = path;
    r.scene.baseDir = fs::path(path).parent_path().string();
    Model model;
    std::string error;
    Placement placement;
    placement.textureFolder = textureFolder;
    if (!readModel(path, placement, model, error)) {
        addWarnings(r, model, {}, path);
        addModelMessage(r, rib::RibMessage::Error, {}, path, error);
        return r;
    }
    addWarnings(r, model, {}, path);
    scene::Frame frame;
    frame.number = 1;
    frame.origin = {path, 0};
    setCamera(frame.camera, model.camera ? *model.camera : framingCamera(model));
    frame.camera.quantizeRgba = {0, 0, 0, 0};  // linear floats, as glTF's photometric values are
    scene::Display display;
    display.name = fs::path(path).stem().string() + ".exr";
    display.type = "exr";
    display.mode = "rgba";
    display.origin = frame.origin;
    frame.displays.push_back(display);
    frame.lights = model.lights;
    if (frame.lights.empty()) {
        addMessage(r, rib::RibMessage::Warning, {path, 0}, "the model has no lights (KHR_lights_punctual): a default distant "
                                                           "light of 3 lux from over the camera's left shoulder lights it");
        frame.lights.push_back(defaultLight(frame.camera));
    }
    numberLights(frame);
    frame.primitives = std::move(model.primitives);
    for (scene::TextureJob& job : model.textureJobs) r.scene.steps.push_back({std::nullopt, std::move(job)});
    r.scene.steps.push_back({std::move(frame), std::nullopt});
    r.ok = true;
    return r;
}

// Each frame's Geometry requests: "gltf" ones replaced by their models' primitives (a model's
// texture jobs as steps before its frame), the others said to be unsupported.
void placeModels(rib::RibResult& r, const std::string& textureFolder) {
    std::vector<scene::Step> steps;
    for (scene::Step& step : r.scene.steps) {
        if (step.frame) {
            for (const scene::GeometryRequest& g : step.frame->geometryRequests) {
                if (g.type != "gltf") {
                    addMessage(r, rib::RibMessage::Warning, g.origin, "Geometry \"" + g.type + "\" is not supported (only \"gltf\"): ignored");
                    continue;
                }
                std::string file;
                for (const scene::Value& v : g.params)
                    if (v.name == "filename" && v.type == scene::ValueType::String && !v.strings.empty()) file = v.strings[0];
                if (file.empty()) {
                    addMessage(r, rib::RibMessage::Error, g.origin, "Geometry \"gltf\" needs \"string filename\"");
                    r.ok = false;
                    return;
                }
                if (fs::path(file).is_relative()) file = (fs::path(g.origin.file).parent_path() / file).string();
                Placement placement{g.objectToWorld, g.attributes, textureFolder};
                Model model;
                std::string error;
                const bool ok = readModel(file, placement, model, error);
                addWarnings(r, model, g.origin, file);
                if (!ok) {
                    addMessage(r, rib::RibMessage::Error, g.origin, error);
                    r.ok = false;
                    return;
                }
                if (!model.lights.empty())
                    addMessage(r, rib::RibMessage::Warning, g.origin, file + ": its " + std::to_string(model.lights.size()) +
                                                                          " lights are not used: the RIB's lights light it");
                for (scene::Primitive& p : model.primitives) step.frame->primitives.push_back(std::move(p));
                for (scene::TextureJob& job : model.textureJobs) steps.push_back({std::nullopt, std::move(job)});
            }
            step.frame->geometryRequests.clear();
        }
        steps.push_back(std::move(step));
    }
    r.scene.steps = std::move(steps);
}

}  // namespace

bool isModelFile(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".gltf" || ext == ".glb";
}

rib::RibResult readSceneFile(const std::string& path, const std::string& textureFolder) {
    if (isModelFile(path)) return readModelScene(path, textureFolder);
    rib::RibResult r = rib::readRibFile(path);
    if (r.ok) placeModels(r, textureFolder);
    return r;
}

}  // namespace shadetree::gltf
