#include "runtime/gltf/gltf_model.h"

#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "runtime/gltf/tangents.h"

namespace shadetree::gltf {

namespace fs = std::filesystem;
using scene::Matrix;
using scene::StorageClass;
using scene::Value;
using scene::ValueType;
using scene::Vec3;

Matrix gltfToRenderMan() { return glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, -1, 0), glm::dvec4(0, 0, 0, 1)); }

Matrix renderManWorldToCamera(const Matrix& gltfCameraToWorld) {
    // RenderMan world -> glTF world -> glTF camera -> RenderMan camera: the mirror at both ends.
    return gltfToRenderMan() * glm::inverse(gltfCameraToWorld) * gltfToRenderMan();
}

double renderManFov(double yfovRadians, double aspect) {
    const double shorter = aspect < 1.0 ? 2.0 * std::atan(std::tan(yfovRadians / 2.0) * aspect) : yfovRadians;
    return shorter * 180.0 / std::numbers::pi;
}

namespace {

// The extensions a model may require that we read.
const std::set<std::string> kSupportedRequired = {"KHR_lights_punctual"};

// tinygltf's image callback: the file's bytes as they are (the texture path decodes and
// filters them), not decoded pixels.
bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                    int size, void*) {
    image->image.assign(bytes, bytes + size);
    image->width = image->height = -1;
    return true;
}

Value variable(const std::string& name, ValueType type, StorageClass storage, std::vector<double> numbers, int arraySize = 1) {
    Value v;
    v.name = name;
    v.type = type;
    v.storage = storage;
    v.arraySize = arraySize;
    v.numbers = std::move(numbers);
    return v;
}

Value stringValue(const std::string& name, const std::string& s) {
    Value v;
    v.name = name;
    v.type = ValueType::String;
    v.strings = {s};
    return v;
}

class Reader {
public:
    Reader(const std::string& path, const Placement& placement, Model& out)
        : path_(path), dir_(fs::path(path).parent_path().string()), placement_(placement), out_(out) {}

    bool read(std::string& error);

private:
    const std::string path_, dir_;
    const Placement& placement_;
    Model& out_;
    tinygltf::Model m_;
    std::string error_;
    bool anyVertex_ = false;
    std::map<std::pair<int, bool>, std::string> madeTextures_;  // (texture, sRGB) -> its made file
    std::map<int, std::shared_ptr<const scene::Attributes>> materialAttributes_;
    std::vector<std::pair<Matrix, int>> cameraNodes_, lightNodes_;  // world transform (glTF), index

    bool fail(const std::string& where, const std::string& what) {
        if (error_.empty()) error_ = path_ + ": " + where + ": " + what;
        return false;
    }
    void warn(const std::string& where, const std::string& what) { out_.warnings.push_back(path_ + ": " + where + ": " + what); }

    bool load();
    bool checkContainer();
    bool checkFiles();
    bool visit(int node, const glm::dmat4& parent, int depth, std::set<int>& path);
    bool readAccessor(int index, const std::string& where, std::vector<double>& values, int& components);
    bool readIndices(const tinygltf::Primitive& p, size_t vertexCount, const std::string& where, std::vector<int>& triangles);
    bool addPrimitive(const tinygltf::Primitive& p, const glm::dmat4& world, const std::string& where);
    std::shared_ptr<const scene::Attributes> materialAttributes(int material);
    std::vector<Value> materialValues(int material, bool forShader);
    void addTangentFrame(scene::Primitive& prim, const std::vector<double>& P, const std::vector<double>& N,
                         const std::vector<double>& uv, std::vector<double> tangent, int set, const std::string& where);
    std::string texture(int index, int texCoord, bool srgb, const std::string& where);
    void addLight(int index, const glm::dmat4& world);
    void setCamera();
};

bool Reader::load() {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keepImageBytes, nullptr);
    std::string err, warn;
    std::error_code ec;
    if (!fs::is_regular_file(path_, ec)) return fail("the file", ec ? ec.message() : "not found or not a plain file");
    std::ifstream in(path_, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    const bool binary = in.gcount() == 4 && std::string(magic, 4) == "glTF";
    if (binary ? !checkContainer() : !checkFiles()) return false;
    const bool ok = binary ? loader.LoadBinaryFromFile(&m_, &err, &warn, path_) : loader.LoadASCIIFromFile(&m_, &err, &warn, path_);
    // tinygltf's messages name the file's parts in its own words; ours say where in the JSON.
    for (std::string line; !warn.empty();) {
        const size_t nl = warn.find('\n');
        line = warn.substr(0, nl);
        warn = nl == std::string::npos ? "" : warn.substr(nl + 1);
        // An image it could not find is said by texture(), with the material that wanted it.
        if (line.empty() || line.rfind("File not found", 0) == 0 || line.rfind("Failed to load external 'uri' for image", 0) == 0) continue;
        out_.warnings.push_back(path_ + ": " + line);
    }
    if (!ok) {
        while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
        return fail(binary ? "the GLB container" : "the JSON", err.empty() ? "cannot be read" : err);
    }
    for (size_t i = 0; i < m_.extensionsRequired.size(); ++i)
        if (!kSupportedRequired.count(m_.extensionsRequired[i]))
            return fail("extensionsRequired[" + std::to_string(i) + "]",
                        "the model requires " + m_.extensionsRequired[i] + ", which is not supported");
    for (size_t i = 0; i < m_.buffers.size(); ++i)
        if (m_.buffers[i].data.empty() && !m_.buffers[i].uri.empty())
            return fail("buffers[" + std::to_string(i) + "]", "'" + m_.buffers[i].uri + "' cannot be read");
    for (size_t i = 0; i < m_.bufferViews.size(); ++i) {
        const tinygltf::BufferView& v = m_.bufferViews[i];
        const std::string where = "bufferViews[" + std::to_string(i) + "]";
        if (v.buffer < 0 || size_t(v.buffer) >= m_.buffers.size()) return fail(where, "buffer " + std::to_string(v.buffer) + " does not exist");
        const size_t size = m_.buffers[size_t(v.buffer)].data.size();
        if (v.byteOffset > size || v.byteLength > size - v.byteOffset)
            return fail(where, "bytes " + std::to_string(v.byteOffset) + " to " + std::to_string(v.byteOffset + v.byteLength) +
                                   " lie outside buffers[" + std::to_string(v.buffer) + "] (" + std::to_string(size) + " bytes)");
    }
    return true;
}

// A GLB's header and chunk lengths against the file's size, so that a cut file says so.
bool Reader::checkContainer() {
    std::ifstream in(path_, std::ios::binary | std::ios::ate);
    const uint64_t size = uint64_t(in.tellg());
    in.seekg(0);
    uint32_t header[5] = {};
    in.read(reinterpret_cast<char*>(header), sizeof header);
    if (size < 20 || !in) return fail("the GLB container", "truncated: " + std::to_string(size) + " bytes hold no header and JSON chunk");
    if (header[1] != 2) return fail("the GLB container", "version " + std::to_string(header[1]) + " (glTF 2.0 GLBs are version 2)");
    if (header[2] > size)
        return fail("the GLB container", "truncated: its header gives " + std::to_string(header[2]) + " bytes, the file has " +
                                             std::to_string(size));
    for (uint64_t at = 12; at + 8 <= header[2];) {
        uint32_t chunk[2] = {};
        in.seekg(std::streamoff(at));
        in.read(reinterpret_cast<char*>(chunk), sizeof chunk);
        if (at + 8 + chunk[0] > header[2])
            return fail("the GLB container", "truncated: the chunk at byte " + std::to_string(at) + " runs past the file's " +
                                                 std::to_string(header[2]) + " bytes");
        at += 8 + chunk[0];
    }
    return true;
}

// A .gltf's buffers are files next to it: one missing is said with its place in the JSON
// (the loader's own message names the file alone).
bool Reader::checkFiles() {
    std::ifstream in(path_);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("buffers") || !j["buffers"].is_array()) return true;  // the loader says
    for (size_t i = 0; i < j["buffers"].size(); ++i) {
        const nlohmann::json& b = j["buffers"][i];
        if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string()) continue;
        const std::string uri = b["uri"].get<std::string>();
        std::error_code ec;
        if (uri.rfind("data:", 0) != 0 && !fs::is_regular_file(fs::path(dir_) / uri, ec))
            return fail("buffers[" + std::to_string(i) + "]", "'" + uri + "' cannot be read: no such file");
    }
    return true;
}

bool Reader::read(std::string& error) {
    if (!load()) {
        error = error_;
        return false;
    }
    std::vector<int> roots;
    if (!m_.scenes.empty()) {
        const size_t scene = m_.defaultScene >= 0 && size_t(m_.defaultScene) < m_.scenes.size() ? size_t(m_.defaultScene) : 0;
        roots = m_.scenes[scene].nodes;
    } else {  // no scenes: every node no other names as a child
        std::set<int> children;
        for (const tinygltf::Node& n : m_.nodes) children.insert(n.children.begin(), n.children.end());
        for (int i = 0; i < int(m_.nodes.size()); ++i)
            if (!children.count(i)) roots.push_back(i);
    }
    for (int r : roots) {
        std::set<int> path;
        if (!visit(r, glm::dmat4(1.0), 0, path)) break;
    }
    if (error_.empty()) {
        for (const auto& [world, index] : lightNodes_) addLight(index, world);
        setCamera();
        if (!anyVertex_) warn("meshes", "the model's scene has no triangles to draw");
    }
    error = error_;
    return error_.empty();
}

glm::dmat4 localTransform(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());  // column-major, as glm
    glm::dmat4 m(1.0);
    if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4) m *= glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
    if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
}

// Each node under `parent` (glTF's column-vector world transform), its meshes, camera and light.
bool Reader::visit(int node, const glm::dmat4& parent, int depth, std::set<int>& path) {
    const std::string where = "nodes[" + std::to_string(node) + "]";
    if (node < 0 || size_t(node) >= m_.nodes.size()) return fail(where, "no such node");
    if (path.count(node)) return fail(where, "is its own ancestor (the hierarchy has a cycle)");
    if (depth > 1024) return fail(where, "the hierarchy is deeper than 1024 nodes");
    const tinygltf::Node& n = m_.nodes[size_t(node)];
    const glm::dmat4 world = parent * localTransform(n);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(world[c][r])) return fail(where, "its transform is not finite");
    if (n.mesh >= 0) {
        if (size_t(n.mesh) >= m_.meshes.size()) return fail(where + ".mesh", "meshes[" + std::to_string(n.mesh) + "] does not exist");
        const tinygltf::Mesh& mesh = m_.meshes[size_t(n.mesh)];
        for (size_t p = 0; p < mesh.primitives.size(); ++p)
            if (!addPrimitive(mesh.primitives[p], world, "meshes[" + std::to_string(n.mesh) + "].primitives[" + std::to_string(p) + "]"))
                return false;
    }
    if (n.camera >= 0 && size_t(n.camera) < m_.cameras.size()) cameraNodes_.emplace_back(glm::transpose(world), n.camera);
    if (auto it = n.extensions.find("KHR_lights_punctual"); it != n.extensions.end() && it->second.Has("light"))
        lightNodes_.emplace_back(glm::transpose(world), it->second.Get("light").GetNumberAsInt());
    path.insert(node);
    for (int child : n.children)
        if (!visit(child, world, depth + 1, path)) return false;
    path.erase(node);
    return true;
}

double componentValue(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double v = *reinterpret_cast<const int8_t*>(p);
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
        default: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

// An accessor's elements, `components` numbers each, every bound checked.
bool Reader::readAccessor(int index, const std::string& where, std::vector<double>& values, int& components) {
    if (index < 0 || size_t(index) >= m_.accessors.size()) return fail(where, "accessors[" + std::to_string(index) + "] does not exist");
    const tinygltf::Accessor& a = m_.accessors[size_t(index)];
    const std::string at = where + " (accessors[" + std::to_string(index) + "])";
    components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    const int size = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    if (components <= 0 || size <= 0) return fail(at, "unknown type or componentType");
    if (a.sparse.isSparse) return fail(at, "sparse accessors are not supported");
    values.assign(a.count * size_t(components), 0.0);
    if (a.bufferView < 0) return true;  // all zeros
    if (size_t(a.bufferView) >= m_.bufferViews.size()) return fail(at, "bufferViews[" + std::to_string(a.bufferView) + "] does not exist");
    const tinygltf::BufferView& v = m_.bufferViews[size_t(a.bufferView)];
    const size_t element = size_t(components) * size_t(size);
    const size_t stride = v.byteStride ? v.byteStride : element;
    if (stride < element) return fail(at, "bufferViews[" + std::to_string(a.bufferView) + "]'s byteStride is smaller than an element");
    if (a.count && (a.byteOffset > v.byteLength || (a.count - 1) * stride + element > v.byteLength - a.byteOffset))
        return fail(at, std::to_string(a.count) + " elements from byte " + std::to_string(a.byteOffset) + " run past the end of bufferViews[" +
                            std::to_string(a.bufferView) + "] (" + std::to_string(v.byteLength) + " bytes)");
    const unsigned char* base = m_.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
    for (size_t i = 0; i < a.count; ++i)
        for (int c = 0; c < components; ++c) {
            const double x = componentValue(base + i * stride + size_t(c) * size_t(size), a.componentType, a.normalized);
            if (!std::isfinite(x)) return fail(where, "element " + std::to_string(i) + " is not finite");
            values[i * size_t(components) + size_t(c)] = x;
        }
    return true;
}

// The primitive's triangles as vertex indices, three a triangle, from lists, strips or fans.
bool Reader::readIndices(const tinygltf::Primitive& p, size_t vertexCount, const std::string& where, std::vector<int>& triangles) {
    std::vector<double> raw;
    int components = 1;
    if (p.indices >= 0) {
        if (!readAccessor(p.indices, where + ".indices", raw, components)) return false;
        if (components != 1) return fail(where + ".indices", "indices must be scalars");
    } else {
        raw.resize(vertexCount);
        for (size_t i = 0; i < vertexCount; ++i) raw[i] = double(i);
    }
    for (size_t i = 0; i < raw.size(); ++i)
        if (raw[i] < 0 || raw[i] >= double(vertexCount))
            return fail(where + ".indices", "element " + std::to_string(i) + " (" + std::to_string(int64_t(raw[i])) +
                                                ") is not one of the " + std::to_string(vertexCount) + " vertices");
    auto tri = [&](size_t a, size_t b, size_t c) {
        if (raw[a] == raw[b] || raw[b] == raw[c] || raw[a] == raw[c]) return;  // degenerate (strips' joins)
        for (size_t k : {a, b, c}) triangles.push_back(int(raw[k]));
    };
    if (p.mode == TINYGLTF_MODE_TRIANGLES)
        for (size_t i = 0; i + 2 < raw.size(); i += 3) tri(i, i + 1, i + 2);
    else if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP)
        for (size_t i = 0; i + 2 < raw.size(); ++i) i % 2 ? tri(i + 1, i, i + 2) : tri(i, i + 1, i + 2);
    else if (p.mode == TINYGLTF_MODE_TRIANGLE_FAN)
        for (size_t i = 1; i + 1 < raw.size(); ++i) tri(0, i, i + 1);
    return true;
}

// Where a glTF-space point of a node lands in the placed world (row-vector glTF world transform).
Vec3 placedPoint(const Matrix& gltfWorld, const Matrix& modelToWorld, const glm::dvec4& p) {
    const glm::dvec4 q = p * gltfWorld * gltfToRenderMan() * modelToWorld;
    return p.w != 0.0 ? Vec3(q) / q.w : Vec3(q);
}

bool Reader::addPrimitive(const tinygltf::Primitive& p, const glm::dmat4& world, const std::string& where) {
    if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP && p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        warn(where, "mode " + std::to_string(p.mode) + " (points or lines) is not drawn");
        return true;
    }
    const std::string at = where + ".attributes.";
    auto attribute = [&](const char* name, std::vector<double>& values, int& components) -> int {  // 0: absent
        auto it = p.attributes.find(name);
        if (it == p.attributes.end()) return 0;
        return readAccessor(it->second, at + name, values, components) ? 1 : -1;
    };
    std::vector<double> P, N, uv0, uv1, color, tangent;
    int pc = 0, nc = 0, c0 = 0, c1 = 0, cc = 0, tc = 0;
    const int hasP = attribute("POSITION", P, pc);
    if (hasP == 0) return fail(where + ".attributes", "no POSITION");
    if (hasP < 0) return false;
    if (pc != 3) return fail(at + "POSITION", "must be VEC3");
    const size_t n = P.size() / 3;
    const int hasN = attribute("NORMAL", N, nc), hasUV0 = attribute("TEXCOORD_0", uv0, c0), hasUV1 = attribute("TEXCOORD_1", uv1, c1),
              hasColor = attribute("COLOR_0", color, cc), hasTangent = attribute("TANGENT", tangent, tc);
    if (hasN < 0 || hasUV0 < 0 || hasUV1 < 0 || hasColor < 0 || hasTangent < 0) return false;
    const struct {
        const char* name;
        const std::vector<double>& values;
        int components;
        bool typeOk;
    } checks[] = {{"NORMAL", N, nc, nc == 3},
                  {"TEXCOORD_0", uv0, c0, c0 == 2},
                  {"TEXCOORD_1", uv1, c1, c1 == 2},
                  {"COLOR_0", color, cc, cc == 3 || cc == 4},
                  {"TANGENT", tangent, tc, tc == 4}};
    for (const auto& c : checks) {
        if (!p.attributes.count(c.name)) continue;
        if (!c.typeOk) return fail(at + c.name, "has the wrong type (" + std::to_string(c.components) + " components)");
        if (c.values.size() != n * size_t(c.components))
            return fail(at + c.name, "has " + std::to_string(c.values.size() / size_t(c.components)) + " elements for the " +
                                         std::to_string(n) + " of POSITION");
    }
    std::vector<int> triangles;
    if (!readIndices(p, n, where, triangles)) return false;
    if (triangles.empty()) return true;

    scene::Primitive prim;
    prim.kind = scene::PrimitiveKind::PointsPolygons;
    prim.verticesPerLoop.assign(triangles.size() / 3, 3);
    prim.loopsPerFace.assign(triangles.size() / 3, 1);
    prim.vertexIndices = triangles;
    prim.variables.push_back(variable("P", ValueType::Point, StorageClass::Vertex, P));
    if (hasN) prim.variables.push_back(variable("N", ValueType::Normal, StorageClass::Vertex, N));
    if (hasUV0) prim.variables.push_back(variable("st", ValueType::Float, StorageClass::Vertex, uv0, 2));
    if (hasUV1) {
        std::vector<double> s1(n), t1(n);
        for (size_t i = 0; i < n; ++i) s1[i] = uv1[2 * i], t1[i] = uv1[2 * i + 1];
        prim.variables.push_back(variable("s1", ValueType::Float, StorageClass::Vertex, s1));
        prim.variables.push_back(variable("t1", ValueType::Float, StorageClass::Vertex, t1));
    }
    if (hasColor) {
        std::vector<double> rgb(n * 3), alpha(n, 1.0);
        for (size_t i = 0; i < n; ++i) {
            for (int k = 0; k < 3; ++k) rgb[i * 3 + size_t(k)] = color[i * size_t(cc) + size_t(k)];
            if (cc == 4) alpha[i] = color[i * 4 + 3];
        }
        prim.variables.push_back(variable("Cs", ValueType::Color, StorageClass::Vertex, rgb));
        if (cc == 4) prim.variables.push_back(variable("vertexAlpha", ValueType::Float, StorageClass::Vertex, alpha));
    }
    const tinygltf::Material* material = p.material >= 0 && size_t(p.material) < m_.materials.size() ? &m_.materials[size_t(p.material)] : nullptr;
    if (material && material->normalTexture.index >= 0) {
        const int set = material->normalTexture.texCoord;
        addTangentFrame(prim, P, N, set == 1 ? uv1 : uv0, tangent, set, where);
    }
    prim.objectToWorld = glm::transpose(world) * gltfToRenderMan() * placement_.modelToWorld;
    prim.attributes = materialAttributes(p.material);
    if (!error_.empty()) return false;
    if (placement_.attributes && placement_.attributes->surface)
        for (Value& v : materialValues(p.material, false)) prim.variables.push_back(std::move(v));
    prim.origin = {path_, 0};
    for (size_t i = 0; i < n; ++i) {
        const Vec3 w = placedPoint(glm::transpose(world), placement_.modelToWorld, glm::dvec4(P[3 * i], P[3 * i + 1], P[3 * i + 2], 1.0));
        out_.boundsMin = anyVertex_ ? glm::min(out_.boundsMin, w) : w;
        out_.boundsMax = anyVertex_ ? glm::max(out_.boundsMax, w) : w;
        anyVertex_ = true;
    }
    out_.primitives.push_back(std::move(prim));
    return true;
}

// The tangent frame a normal map needs, as vertex vectors: the file's TANGENT (`tangent`, 4 a
// vertex), else one made from texture coordinate set `set`.
void Reader::addTangentFrame(scene::Primitive& prim, const std::vector<double>& P, const std::vector<double>& N,
                             const std::vector<double>& uv, std::vector<double> tangent, int set, const std::string& where) {
    if (N.empty() || uv.empty()) {
        warn(where, "its material's normal map needs NORMAL and TEXCOORD_" + std::to_string(set) + ": drawn without it");
        return;
    }
    if (tangent.empty()) {
        tangent = generateTangents(P, N, uv, prim.vertexIndices);
        warn(where, "no TANGENT: tangents made from TEXCOORD_" + std::to_string(set) +
                        " (angle-weighted per vertex, not MikkTSpace: docs/gltf.md)");
    }
    const size_t n = P.size() / 3;
    std::vector<double> T(n * 3), B(n * 3);
    for (size_t i = 0; i < n; ++i) {
        const Vec3 t(tangent[4 * i], tangent[4 * i + 1], tangent[4 * i + 2]), normal(N[3 * i], N[3 * i + 1], N[3 * i + 2]);
        // glTF's bitangent, formed here in its right-handed space: the renderer's may be mirrored.
        const Vec3 b = glm::cross(normal, t) * (tangent[4 * i + 3] < 0 ? -1.0 : 1.0);
        for (int k = 0; k < 3; ++k) T[3 * i + size_t(k)] = t[k], B[3 * i + size_t(k)] = b[k];
    }
    prim.variables.push_back(variable("gltfTangent", ValueType::Vector, StorageClass::Vertex, T));
    prim.variables.push_back(variable("gltfBitangent", ValueType::Vector, StorageClass::Vertex, B));
}

// A material's attributes: the placing RIB's, its sidedness, and an instance of gltf_pbr with its
// values (or the RIB's surface shader in its place). One per material, shared by its primitives.
std::shared_ptr<const scene::Attributes> Reader::materialAttributes(int material) {
    auto it = materialAttributes_.find(material);
    if (it != materialAttributes_.end()) return it->second;
    auto a = placement_.attributes ? std::make_shared<scene::Attributes>(*placement_.attributes) : std::make_shared<scene::Attributes>();
    const bool known = material >= 0 && size_t(material) < m_.materials.size();
    if (material >= 0 && !known) warn("materials[" + std::to_string(material) + "]", "no such material: the default material is used");
    a->twoSided = known && m_.materials[size_t(material)].doubleSided;
    // glTF's front faces wind counter-clockwise in its right-handed space; the mirror into
    // RenderMan's (gltfToRenderMan) keeps them front by RenderMan's rule for a mirrored transform.
    if (!a->surface) {
        auto shader = std::make_shared<scene::ShaderInstance>();
        shader->kind = scene::ShaderKind::Surface;
        // Only BLEND makes its own transparency, and MASK its holes (gltf_pbr.sl says why there are three).
        const std::string mode = known ? m_.materials[size_t(material)].alphaMode : "OPAQUE";
        shader->name = mode == "BLEND" ? "gltf_pbr" : mode == "MASK" ? "gltf_pbr_mask" : "gltf_pbr_opaque";
        shader->params = materialValues(known ? material : -1, true);
        shader->origin = {path_, 0};
        a->surface = shader;
    }
    return materialAttributes_[material] = a;
}

// The material's values as gltf_pbr's parameters (with its textures, made), or as constant
// primitive variables of those names (numbers only) for a RIB's own surface shader to read.
std::vector<Value> Reader::materialValues(int material, bool forShader) {
    static const tinygltf::Material kDefault = [] {
        tinygltf::Material d;  // glTF's default material: white, fully metallic and rough
        d.pbrMetallicRoughness.baseColorFactor = {1, 1, 1, 1};
        return d;
    }();
    const tinygltf::Material& mat = material >= 0 && size_t(material) < m_.materials.size() ? m_.materials[size_t(material)] : kDefault;
    const std::string where = "materials[" + std::to_string(material) + "]";
    const tinygltf::PbrMetallicRoughness& pbr = mat.pbrMetallicRoughness;
    const StorageClass storage = forShader ? StorageClass::Uniform : StorageClass::Constant;
    std::vector<Value> v;
    auto number = [&](const char* name, double x) { v.push_back(variable(name, ValueType::Float, storage, {x})); };
    auto color = [&](const char* name, const std::vector<double>& c) {
        v.push_back(variable(name, ValueType::Color, storage, {c.size() > 0 ? c[0] : 1.0, c.size() > 1 ? c[1] : 1.0, c.size() > 2 ? c[2] : 1.0}));
    };
    color("baseColorFactor", pbr.baseColorFactor);
    number("baseColorAlpha", pbr.baseColorFactor.size() > 3 ? pbr.baseColorFactor[3] : 1.0);
    number("metallicFactor", pbr.metallicFactor);
    number("roughnessFactor", pbr.roughnessFactor);
    color("emissiveFactor", mat.emissiveFactor.size() == 3 ? mat.emissiveFactor : std::vector<double>{0, 0, 0});
    number("alphaMode", mat.alphaMode == "MASK" ? 1.0 : mat.alphaMode == "BLEND" ? 2.0 : 0.0);
    number("alphaCutoff", mat.alphaCutoff);
    number("normalScale", mat.normalTexture.scale);
    number("occlusionStrength", mat.occlusionTexture.strength);
    if (!forShader) return v;
    auto map = [&](const char* name, int index, int texCoord, bool srgb, const std::string& at) {
        if (index < 0) return;
        v.push_back(stringValue(name, texture(index, texCoord, srgb, where + at)));
        number((std::string(name).substr(0, std::string(name).size() - 7) + "TexCoord").c_str(), texCoord);
    };
    map("baseColorTexture", pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, true, ".pbrMetallicRoughness.baseColorTexture");
    map("metallicRoughnessTexture", pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord, false,
        ".pbrMetallicRoughness.metallicRoughnessTexture");
    map("normalTexture", mat.normalTexture.index, mat.normalTexture.texCoord, false, ".normalTexture");
    map("occlusionTexture", mat.occlusionTexture.index, mat.occlusionTexture.texCoord, false, ".occlusionTexture");
    map("emissiveTexture", mat.emissiveTexture.index, mat.emissiveTexture.texCoord, true, ".emissiveTexture");
    return v;
}

std::string wrapOf(int mode) {
    return mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE ? "clamp" : mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? "mirror" : "periodic";
}

std::string hex(size_t h) {
    char s[17];
    std::snprintf(s, sizeof s, "%016zx", h);
    return s;
}

// textures[index]'s image made into a mipmapped texture file (once per texture and encoding),
// through a texture job; "" (with a warning) when its image cannot be had.
std::string Reader::texture(int index, int texCoord, bool srgb, const std::string& where) {
    if (auto it = madeTextures_.find({index, srgb}); it != madeTextures_.end()) return it->second;
    std::string& made = madeTextures_[{index, srgb}];
    if (texCoord != 0 && texCoord != 1) warn(where, "texCoord " + std::to_string(texCoord) + " is not read: TEXCOORD_0 is used");
    if (index >= int(m_.textures.size())) {
        warn(where, "textures[" + std::to_string(index) + "] does not exist: drawn without it");
        return made;
    }
    const tinygltf::Texture& t = m_.textures[size_t(index)];
    const std::string image = "images[" + std::to_string(t.source) + "]";
    if (t.source < 0 || size_t(t.source) >= m_.images.size()) {
        warn(where, "textures[" + std::to_string(index) + "] has no image we read: drawn without it");
        return made;
    }
    const tinygltf::Image& img = m_.images[size_t(t.source)];
    const bool external = !img.uri.empty() && img.uri.rfind("data:", 0) != 0;
    if (img.image.empty()) {
        warn(where, image + (external ? " '" + img.uri + "'" : "") + " cannot be read: drawn without this texture");
        return made;
    }
    std::string folder = placement_.textureFolder;
    if (folder.empty()) folder = (fs::temp_directory_path() / "shadetree-gltf").string();
    std::error_code ec;
    fs::create_directories(folder, ec);
    // The image as a file: the model's own, else its bytes written once under their hash.
    std::string input = external ? (fs::path(dir_) / img.uri).string() : "";
    const std::string bytes(img.image.begin(), img.image.end());
    const std::string key = hex(std::hash<std::string>{}(bytes));
    if (input.empty() || !fs::is_regular_file(input, ec)) {
        const bool png = bytes.size() > 4 && bytes.compare(1, 3, "PNG") == 0;
        input = (fs::path(folder) / (key + (png ? ".png" : ".jpg"))).string();
        if (!fs::is_regular_file(input, ec)) {
            const std::string partial = input + ".partial";
            std::ofstream f(partial, std::ios::binary);
            f.write(bytes.data(), std::streamsize(bytes.size()));
            f.close();
            fs::rename(partial, input, ec);
            if (!f || ec) {
                warn(where, image + " cannot be written to '" + input + "': drawn without this texture");
                return made;
            }
        }
    }
    scene::TextureJob job;
    job.kind = scene::TextureJob::Kind::Texture;
    job.inputs = {input};
    if (t.sampler >= 0 && size_t(t.sampler) < m_.samplers.size()) {
        job.sWrap = wrapOf(m_.samplers[size_t(t.sampler)].wrapS);
        job.tWrap = wrapOf(m_.samplers[size_t(t.sampler)].wrapT);
    } else {
        job.sWrap = job.tWrap = "periodic";  // glTF's default sampler repeats
    }
    job.fromSRGB = srgb;
    job.toRGBA = true;
    job.output = (fs::path(folder) / (key + (srgb ? "-linear-" : "-") + job.sWrap + "-" + job.tWrap + ".tex")).string();
    job.origin = {path_, 0};
    out_.textureJobs.push_back(job);
    return made = job.output;
}

void Reader::addLight(int index, const Matrix& world) {
    const std::string where = "extensions.KHR_lights_punctual.lights[" + std::to_string(index) + "]";
    if (index < 0 || size_t(index) >= m_.lights.size()) {
        warn(where, "no such light: not added");
        return;
    }
    const tinygltf::Light& l = m_.lights[size_t(index)];
    scene::Light light;
    light.handle = l.name.empty() ? "lights[" + std::to_string(index) + "]" : l.name;
    std::replace(light.handle.begin(), light.handle.end(), ' ', '_');
    scene::ShaderInstance& s = light.shader;
    s.kind = scene::ShaderKind::Light;
    s.origin = {path_, 0};
    const Vec3 from = placedPoint(world, placement_.modelToWorld, glm::dvec4(0, 0, 0, 1));
    const Vec3 axis = glm::normalize(placedPoint(world, placement_.modelToWorld, glm::dvec4(0, 0, -1, 0)));  // the node's -Z
    auto number = [&](const char* name, double x) { s.params.push_back(variable(name, ValueType::Float, StorageClass::Uniform, {x})); };
    auto point = [&](const char* name, const Vec3& p) {
        s.params.push_back(variable(name, ValueType::Point, StorageClass::Uniform, {p.x, p.y, p.z}));
    };
    // Photometric intensities as they are (candela, lux): gltf_pbr's BRDF has glTF's 1/pi.
    number("intensity", l.intensity);
    s.params.push_back(variable("lightcolor", ValueType::Color, StorageClass::Uniform,
                                l.color.size() == 3 ? l.color : std::vector<double>{1, 1, 1}));
    if (l.type == "directional") {
        s.name = "distantlight";
        point("from", Vec3(0.0));
        point("to", axis);
    } else if (l.type == "spot") {
        s.name = "spotlight";
        point("from", from);
        point("to", from + axis);
        number("coneangle", l.spot.outerConeAngle);
        number("conedeltaangle", std::max(0.0, l.spot.outerConeAngle - l.spot.innerConeAngle));
        number("beamdistribution", 0.0);
    } else {
        if (l.type != "point") warn(where, "type '" + l.type + "' is not point, spot or directional: lit as a point light");
        s.name = "pointlight";
        point("from", from);
    }
    if (l.range > 0)
        warn(where, "range " + std::to_string(l.range) + " is not applied: the light falls off with the square of distance beyond it");
    out_.lights.push_back(std::move(light));
}

void Reader::setCamera() {
    if (cameraNodes_.empty()) return;
    const auto& [world, index] = cameraNodes_.front();
    const tinygltf::Camera& c = m_.cameras[size_t(index)];
    ModelCamera cam;
    cam.worldToCamera = glm::inverse(placement_.modelToWorld) * renderManWorldToCamera(world);
    cam.perspective = c.type != "orthographic";
    if (cam.perspective) {
        cam.yfov = c.perspective.yfov > 0 ? c.perspective.yfov : 0.7;
        if (c.perspective.aspectRatio > 0) cam.aspect = c.perspective.aspectRatio;
        if (c.perspective.znear > 0) cam.nearClip = c.perspective.znear;
        if (c.perspective.zfar > 0) cam.farClip = c.perspective.zfar;
    } else {
        cam.xmag = std::abs(c.orthographic.xmag) > 0 ? std::abs(c.orthographic.xmag) : 1.0;
        cam.ymag = std::abs(c.orthographic.ymag) > 0 ? std::abs(c.orthographic.ymag) : 1.0;
        cam.aspect = cam.xmag / cam.ymag;
        cam.nearClip = std::max(1e-6, c.orthographic.znear);
        if (c.orthographic.zfar > 0) cam.farClip = c.orthographic.zfar;
    }
    if (cameraNodes_.size() > 1) warn("cameras", "the first camera (cameras[" + std::to_string(index) + "]) is used");
    out_.camera = cam;
}

}  // namespace

bool readModel(const std::string& path, const Placement& placement, Model& out, std::string& error) {
    out = Model{};
    Reader reader(path, placement, out);
    return reader.read(error);
}

}  // namespace shadetree::gltf
