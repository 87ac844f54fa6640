// The RIB reader's geometric primitives, with their primitive variables
// checked against the counts the primitive implies (RISpec 3.2 section 5).
#include <cstdint>
#include <sstream>

#include "runtime/rib/rib_internal.h"

namespace shadetree::rib::detail {

using namespace scene;

namespace {

// How many values each storage class needs ("constant" is always 1).
struct Counts {
    int64_t uniform = 1, varying = 1, vertex = 1, faceVarying = 1;
};

const char* className(StorageClass s) {
    switch (s) {
        case StorageClass::Constant: return "constant";
        case StorageClass::Uniform: return "uniform";
        case StorageClass::Varying: return "varying";
        case StorageClass::Vertex: return "vertex";
        case StorageClass::FaceVarying: return "facevarying";
    }
    return "?";
}

int64_t itemCount(const Reader& r, const Value& v, const std::string& request) {
    const int64_t per = v.type == ValueType::String ? int64_t(v.arraySize) : int64_t(v.components()) * v.arraySize;
    const int64_t n = v.type == ValueType::String ? int64_t(v.strings.size()) : int64_t(v.numbers.size());
    if (n % per != 0) {
        std::ostringstream s;
        s << request << ": \"" << v.name << "\" has " << n << " values, not a multiple of " << per;
        r.fail(v.origin, s.str());
    }
    return n / per;
}

void checkVariables(const Reader& r, const std::vector<Value>& vars, const Counts& c, const std::string& request) {
    for (const Value& v : vars) {
        int64_t want = 1;
        switch (v.storage) {
            case StorageClass::Constant: want = 1; break;
            case StorageClass::Uniform: want = c.uniform; break;
            case StorageClass::Varying: want = c.varying; break;
            case StorageClass::Vertex: want = c.vertex; break;
            case StorageClass::FaceVarying: want = c.faceVarying; break;
        }
        const int64_t got = itemCount(r, v, request);
        if (got != want) {
            std::ostringstream s;
            s << request << ": " << className(v.storage) << " \"" << v.name << "\" needs " << want
              << (want == 1 ? " value" : " values") << ", got " << got;
            r.fail(v.origin, s.str());
        }
    }
}

// The position variable ("P", "Pw", or "Pz" for patches) and its number of points.
int64_t positions(const Reader& r, const std::vector<Value>& vars, const Origin& o, const std::string& request,
                  bool allowPz) {
    for (const Value& v : vars)
        if (v.name == "P" || v.name == "Pw" || (allowPz && v.name == "Pz")) {
            if (v.type == ValueType::String) r.fail(v.origin, request + ": \"" + v.name + "\" must be numeric");
            return itemCount(r, v, request);
        }
    r.fail(o, request + " needs \"P\"" + (allowPz ? std::string(", \"Pw\" or \"Pz\"") : std::string(" or \"Pw\"")));
}

int64_t sumOf(const std::vector<int>& v) {
    int64_t s = 0;
    for (int x : v) s += x;
    return s;
}

}  // namespace

void Reader::addPrimitive(Primitive&& p) {
    p.objectToWorld = gs_.ctm;
    p.attributes = attrsSnapshot();
    p.uBasis = gs_.uBasis;
    p.vBasis = gs_.vBasis;
    p.origin = here_;
    auto& list = objectBeingDefined_ ? *objectBeingDefined_ : world_->primitives;
    if (list.size() >= kMaxPrimitives) fail(here_, "more than " + std::to_string(kMaxPrimitives) + " primitives");
    list.push_back(std::move(p));
}

bool Reader::geometryRequest(const Request& q) {
    const std::string& n = q.name;
    static const std::map<std::string, std::pair<PrimitiveKind, int>> quadrics = {
        {"Sphere", {PrimitiveKind::Sphere, 4}},         {"Cylinder", {PrimitiveKind::Cylinder, 4}},
        {"Cone", {PrimitiveKind::Cone, 3}},             {"Disk", {PrimitiveKind::Disk, 3}},
        {"Torus", {PrimitiveKind::Torus, 5}},           {"Paraboloid", {PrimitiveKind::Paraboloid, 4}},
        {"Hyperboloid", {PrimitiveKind::Hyperboloid, 7}},
    };
    Primitive p;
    Args a(*this, q);
    const Origin o = q.origin;
    if (auto it = quadrics.find(n); it != quadrics.end()) {
        requireWorld(n.c_str());
        p.kind = it->second.first;
        p.quadric = a.floats(it->second.second, "the quadric's parameters");
        p.variables = a.params(ParamUse::Strict);
        checkVariables(*this, p.variables, Counts{1, 4, 4, 4}, n);
    } else if (n == "Polygon") {
        requireWorld("Polygon");
        p.kind = PrimitiveKind::Polygon;
        p.variables = a.params(ParamUse::Strict);
        const int64_t nv = positions(*this, p.variables, o, n, false);
        if (nv < 3) fail(o, "Polygon needs at least 3 vertices, got " + std::to_string(nv));
        checkVariables(*this, p.variables, Counts{1, nv, nv, nv}, n);
        p.loopsPerFace = {1};
        p.verticesPerLoop = {int(nv)};
        for (int i = 0; i < int(nv); ++i) p.vertexIndices.push_back(i);
    } else if (n == "GeneralPolygon") {
        requireWorld("GeneralPolygon");
        p.kind = PrimitiveKind::GeneralPolygon;
        Origin ao = a.origin();
        p.verticesPerLoop = a.intArray("nvertices");
        p.variables = a.params(ParamUse::Strict);
        if (p.verticesPerLoop.empty()) fail(ao, "GeneralPolygon needs at least one loop");
        for (int v : p.verticesPerLoop)
            if (v < 3) fail(ao, "GeneralPolygon: every loop needs at least 3 vertices");
        const int64_t total = sumOf(p.verticesPerLoop);
        const int64_t nv = positions(*this, p.variables, o, n, false);
        if (nv != total)
            fail(o, "GeneralPolygon: the loops have " + std::to_string(total) + " vertices, \"P\" has " +
                        std::to_string(nv));
        checkVariables(*this, p.variables, Counts{1, nv, nv, nv}, n);
        p.loopsPerFace = {int(p.verticesPerLoop.size())};
        for (int i = 0; i < int(total); ++i) p.vertexIndices.push_back(i);
    } else if (n == "PointsPolygons" || n == "PointsGeneralPolygons") {
        requireWorld(n.c_str());
        const bool general = n == "PointsGeneralPolygons";
        p.kind = general ? PrimitiveKind::PointsGeneralPolygons : PrimitiveKind::PointsPolygons;
        Origin lo = a.origin();
        if (general) p.loopsPerFace = a.intArray("nloops");
        Origin vo = a.origin();
        p.verticesPerLoop = a.intArray("nvertices");
        Origin io = a.origin();
        p.vertexIndices = a.intArray("vertices");
        p.variables = a.params(ParamUse::Strict);
        if (general) {
            for (int l : p.loopsPerFace)
                if (l < 1) fail(lo, n + ": every polygon needs at least one loop");
            if (sumOf(p.loopsPerFace) != int64_t(p.verticesPerLoop.size()))
                fail(vo, n + ": nloops adds up to " + std::to_string(sumOf(p.loopsPerFace)) + " loops, nvertices lists " +
                             std::to_string(p.verticesPerLoop.size()));
        } else {
            p.loopsPerFace.assign(p.verticesPerLoop.size(), 1);
        }
        if (p.loopsPerFace.empty()) fail(lo, n + " needs at least one polygon");
        for (int v : p.verticesPerLoop)
            if (v < 3) fail(vo, n + ": every polygon needs at least 3 vertices");
        const int64_t corners = sumOf(p.verticesPerLoop);
        if (corners != int64_t(p.vertexIndices.size()))
            fail(io, n + ": nvertices adds up to " + std::to_string(corners) + ", but " +
                         std::to_string(p.vertexIndices.size()) + " vertex indices are given");
        const int64_t nv = positions(*this, p.variables, o, n, false);
        for (int i : p.vertexIndices)
            if (i < 0 || i >= nv)
                fail(io, n + ": vertex index " + std::to_string(i) + " out of range (\"P\" has " + std::to_string(nv) +
                             " points)");
        checkVariables(*this, p.variables, Counts{int64_t(p.loopsPerFace.size()), nv, nv, corners}, n);
    } else if (n == "Patch") {
        requireWorld("Patch");
        p.kind = PrimitiveKind::Patch;
        std::string type = a.string("the type");
        if (type != "bilinear" && type != "bicubic")
            fail(o, "Patch: the type must be \"bilinear\" or \"bicubic\", not \"" + type + "\"");
        p.bicubic = type == "bicubic";
        p.nu = p.nv = p.bicubic ? 4 : 2;
        p.variables = a.params(ParamUse::Strict);
        positions(*this, p.variables, o, n, true);
        checkVariables(*this, p.variables, Counts{1, 4, p.bicubic ? 16 : 4, 4}, n);
    } else if (n == "PatchMesh") {
        requireWorld("PatchMesh");
        p.kind = PrimitiveKind::PatchMesh;
        std::string type = a.string("the type");
        if (type != "bilinear" && type != "bicubic")
            fail(o, "PatchMesh: the type must be \"bilinear\" or \"bicubic\", not \"" + type + "\"");
        p.bicubic = type == "bicubic";
        Origin uo = a.origin();
        p.nu = a.integer("nu");
        std::string uwrap = a.string("uwrap");
        Origin vo = a.origin();
        p.nv = a.integer("nv");
        std::string vwrap = a.string("vwrap");
        p.variables = a.params(ParamUse::Strict);
        for (const std::string* w : {&uwrap, &vwrap})
            if (*w != "periodic" && *w != "nonperiodic")
                fail(o, "PatchMesh: wrap must be \"periodic\" or \"nonperiodic\", not \"" + *w + "\"");
        p.uPeriodic = uwrap == "periodic";
        p.vPeriodic = vwrap == "periodic";
        auto patches = [&](int count, bool periodic, int step, const Origin& at, const char* dir) -> int64_t {
            if (!p.bicubic) {
                if (count < (periodic ? 1 : 2)) fail(at, std::string("PatchMesh: too few points in ") + dir);
                return periodic ? count : count - 1;
            }
            if (periodic) {
                if (count < 1 || count % step != 0)
                    fail(at, std::string("PatchMesh: periodic n") + dir + " must be a multiple of the basis step " +
                                 std::to_string(step));
                return count / step;
            }
            if (count < 4 || (count - 4) % step != 0)
                fail(at, std::string("PatchMesh: nonperiodic n") + dir + " must be 4 + a multiple of the basis step " +
                             std::to_string(step));
            return (count - 4) / step + 1;
        };
        const int64_t nup = patches(p.nu, p.uPeriodic, gs_.uBasis.step, uo, "u");
        const int64_t nvp = patches(p.nv, p.vPeriodic, gs_.vBasis.step, vo, "v");
        const int64_t uvar = p.uPeriodic ? nup : nup + 1, vvar = p.vPeriodic ? nvp : nvp + 1;
        positions(*this, p.variables, o, n, true);
        checkVariables(*this, p.variables, Counts{nup * nvp, uvar * vvar, int64_t(p.nu) * p.nv, uvar * vvar}, n);
    } else if (n == "SubdivisionMesh") {
        requireWorld("SubdivisionMesh");
        p.kind = PrimitiveKind::SubdivisionMesh;
        p.scheme = a.string("the scheme");
        Origin vo = a.origin();
        p.verticesPerLoop = a.intArray("nvertices");
        Origin io = a.origin();
        p.vertexIndices = a.intArray("vertices");
        if (a.peek() && a.peek()->kind == Arg::Array) {
            Origin to = a.origin();
            p.tags = a.stringArray("tags");
            p.tagArgCounts = a.intArray("nargs");
            p.tagIntArgs = a.intArray("intargs");
            p.tagFloatArgs = a.numberArray("floatargs");
            if (p.tagArgCounts.size() != 2 * p.tags.size())
                fail(to, "SubdivisionMesh: nargs needs 2 numbers per tag");
            int64_t ni = 0, nf = 0;
            for (size_t i = 0; i < p.tags.size(); ++i) {
                if (p.tagArgCounts[2 * i] < 0 || p.tagArgCounts[2 * i + 1] < 0)
                    fail(to, "SubdivisionMesh: negative tag argument count");
                ni += p.tagArgCounts[2 * i];
                nf += p.tagArgCounts[2 * i + 1];
            }
            if (ni != int64_t(p.tagIntArgs.size()) || nf != int64_t(p.tagFloatArgs.size()))
                fail(to, "SubdivisionMesh: nargs does not match the tag arguments given");
        }
        p.variables = a.params(ParamUse::Strict);
        if (p.scheme != "catmull-clark" && p.scheme != "loop" && p.scheme != "bilinear")
            fail(o, "SubdivisionMesh: unknown scheme \"" + p.scheme + "\"");
        if (p.verticesPerLoop.empty()) fail(vo, "SubdivisionMesh needs at least one face");
        for (int v : p.verticesPerLoop)
            if (v < 3) fail(vo, "SubdivisionMesh: every face needs at least 3 vertices");
        const int64_t corners = sumOf(p.verticesPerLoop);
        if (corners != int64_t(p.vertexIndices.size()))
            fail(io, "SubdivisionMesh: nvertices adds up to " + std::to_string(corners) + ", but " +
                         std::to_string(p.vertexIndices.size()) + " vertex indices are given");
        const int64_t nv = positions(*this, p.variables, o, n, false);
        for (int i : p.vertexIndices)
            if (i < 0 || i >= nv) fail(io, "SubdivisionMesh: vertex index " + std::to_string(i) + " out of range");
        p.loopsPerFace.assign(p.verticesPerLoop.size(), 1);
        checkVariables(*this, p.variables, Counts{int64_t(p.verticesPerLoop.size()), nv, nv, corners}, n);
    } else if (n == "Geometry") {
        requireWorld("Geometry");
        scene::GeometryRequest g;
        g.type = a.string("the geometry type");
        g.params = a.params(ParamUse::Lenient);
        g.objectToWorld = gs_.ctm;
        g.attributes = attrsSnapshot();
        g.origin = o;
        if (objectBeingDefined_) warn(o, "Geometry \"" + g.type + "\" inside ObjectBegin is not supported: ignored");
        else world_->geometryRequests.push_back(std::move(g));
        return true;
    } else {
        return false;
    }
    addPrimitive(std::move(p));
    return true;
}

}  // namespace shadetree::rib::detail
