#include "compiler/bindtime.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <regex>

#include "compiler/frontend/builtins.h"

namespace shadetree::sl {

// ---------------------------------------------------------------- BindValue

int bindComponentCount(BaseType b) {
    switch (b) {
        case BaseType::Float: return 1;
        case BaseType::Color:
        case BaseType::Point:
        case BaseType::Vector:
        case BaseType::Normal: return 3;
        case BaseType::Matrix: return 16;
        default: return 0;
    }
}

BindValue BindValue::ofFloat(float f) {
    BindValue v;
    v.type = Type::scalar(BaseType::Float);
    v.numbers = {f};
    return v;
}

BindValue BindValue::ofString(std::string s) {
    BindValue v;
    v.type = Type::scalar(BaseType::String);
    v.strings = {std::move(s)};
    return v;
}

BindValue BindValue::ofTriple(BaseType t, float x, float y, float z) {
    BindValue v;
    v.type = Type::scalar(t);
    v.numbers = {x, y, z};
    return v;
}

BindValue BindValue::ofMatrix(const std::array<float, 16>& m) {
    BindValue v;
    v.type = Type::scalar(BaseType::Matrix);
    v.numbers.assign(m.begin(), m.end());
    return v;
}

BindValue BindValue::identity(float d) {
    std::array<float, 16> m{};
    for (int i = 0; i < 4; ++i) m[i * 5] = d;
    return ofMatrix(m);
}

BindValue BindValue::ofArray(BaseType element, const std::vector<BindValue>& elements) {
    BindValue v;
    v.type = Type::array(element, static_cast<int>(elements.size()));
    for (const BindValue& e : elements) {
        if (e.isError()) return e;
        if (!(e.type == Type::scalar(element)))
            return makeError("array element of type " + typeName(e.type) + " in a " +
                             typeName(Type::scalar(element)) + " array");
        v.numbers.insert(v.numbers.end(), e.numbers.begin(), e.numbers.end());
        v.strings.insert(v.strings.end(), e.strings.begin(), e.strings.end());
    }
    return v;
}

BindValue BindValue::makeError(std::string message, SourceLoc loc) {
    BindValue v;
    v.error = std::move(message);
    v.errorLoc = loc;
    return v;
}

const std::string& BindValue::asString() const {
    static const std::string empty;
    return strings.empty() ? empty : strings[0];
}

BindValue BindValue::element(int i) const {
    if (!type.isArray()) return makeError("not an array");
    if (i < 0 || i >= type.arrayLength) return makeError("index " + std::to_string(i) + " out of range");
    BindValue v;
    v.type = type.element();
    if (type.base == BaseType::String) {
        v.strings = {strings[static_cast<size_t>(i)]};
    } else {
        int n = bindComponentCount(type.base);
        v.numbers.assign(numbers.begin() + i * n, numbers.begin() + (i + 1) * n);
    }
    return v;
}

namespace {

std::string number(float f) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", static_cast<double>(f));
    return buf;
}

std::string bracketed(const float* p, int n) {
    std::string s = "[";
    for (int i = 0; i < n; ++i) s += (i ? " " : "") + number(p[i]);
    return s + "]";
}

}  // namespace

std::string BindValue::toString() const {
    if (isError()) return "<error: " + error + ">";
    if (type.isArray()) {
        std::string s = "{";
        for (int i = 0; i < type.arrayLength; ++i) s += (i ? ", " : "") + element(i).toString();
        return s + "}";
    }
    if (type.base == BaseType::String) return "\"" + asString() + "\"";
    if (type.base == BaseType::Float) return number(asFloat());
    return bracketed(numbers.data(), static_cast<int>(numbers.size()));
}

// ---------------------------------------------------------------- StringTable

StringTable::StringTable(const std::vector<std::string>& initial) {
    for (const std::string& s : initial) {
        strings_.push_back(s);
        ids_.emplace(s, static_cast<int>(strings_.size() - 1));  // a duplicate keeps its first id
    }
}

int StringTable::intern(std::string_view s) {
    if (int id = find(s); id >= 0) return id;
    strings_.emplace_back(s);
    int id = static_cast<int>(strings_.size() - 1);
    ids_.emplace(strings_.back(), id);
    return id;
}

int StringTable::find(std::string_view s) const {
    auto it = ids_.find(std::string(s));
    return it == ids_.end() ? -1 : it->second;
}

// ---------------------------------------------------------------- format

namespace {

struct Spec {
    std::string flags;  // "-+ #0"
    std::string width;  // digits
    int precision = -1;
    char conv = 0;
};

std::string cformat(const Spec& sp, char conv, double x) {
    std::string f = "%" + sp.flags + sp.width;
    if (sp.precision >= 0) f += "." + std::to_string(sp.precision);
    char buf[512];
    if (conv == 'd') {
        f += "lld";
        double t = std::trunc(x);
        long long i = std::isfinite(t) ? static_cast<long long>(std::clamp(t, -9.2e18, 9.2e18)) : 0;
        std::snprintf(buf, sizeof buf, f.c_str(), i);
    } else {
        f += conv;
        std::snprintf(buf, sizeof buf, f.c_str(), x);
    }
    return buf;
}

// A value under a numeric conversion: a float alone, a triple or matrix as
// "[a b c]" with the style applied to each component.
std::string formatNumbers(const Spec& sp, char style, const BindValue& v) {
    if (v.type.base == BaseType::Float) return cformat(sp, style, v.asFloat());
    std::string s = "[";
    for (size_t i = 0; i < v.numbers.size(); ++i) s += (i ? " " : "") + cformat(sp, style, v.numbers[i]);
    return s + "]";
}

}  // namespace

bool formatRsl(std::string_view pattern, std::span<const BindValue> args, std::string* out, std::string* error) {
    std::string result;
    size_t next = 0;
    for (size_t i = 0; i < pattern.size(); ++i) {
        char c = pattern[i];
        if (c != '%') {
            result += c;
            continue;
        }
        size_t start = i++;
        if (i < pattern.size() && pattern[i] == '%') {
            result += '%';
            continue;
        }
        Spec sp;
        while (i < pattern.size() && std::string_view("-+ #0").find(pattern[i]) != std::string_view::npos)
            sp.flags += pattern[i++];
        while (i < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[i]))) sp.width += pattern[i++];
        if (i < pattern.size() && pattern[i] == '.') {
            ++i;
            sp.precision = 0;
            while (i < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[i])))
                sp.precision = std::min(sp.precision * 10 + (pattern[i++] - '0'), 100);
        }
        if (sp.width.size() > 3) sp.width = sp.width.substr(sp.width.size() - 3);  // keep buffers bounded
        if (i >= pattern.size()) {
            *error = "format pattern ends inside the conversion '" + std::string(pattern.substr(start)) + "'";
            return false;
        }
        sp.conv = pattern[i];
        std::string conversion(pattern.substr(start, i - start + 1));
        static const std::string_view kKnown = "fFeEgGdicpms";
        if (kKnown.find(sp.conv) == std::string_view::npos) {
            *error = "unknown conversion '" + conversion + "' in format pattern";
            return false;
        }
        if (next >= args.size()) {
            *error = "format pattern has more conversions than arguments (no argument for '" + conversion + "')";
            return false;
        }
        const BindValue& v = args[next++];
        if (v.isError()) {
            *error = v.error;
            return false;
        }
        if (v.type.isArray()) {
            *error = "cannot format an array (" + typeName(v.type) + ") with '" + conversion + "'";
            return false;
        }
        if (sp.conv == 's') {
            std::string text = v.type.base == BaseType::String ? v.asString()
                                                               : v.toString();
            std::string f = "%" + sp.flags + sp.width;
            if (sp.precision >= 0) f += "." + std::to_string(sp.precision);
            f += "s";
            int n = std::snprintf(nullptr, 0, f.c_str(), text.c_str());
            std::string buf(static_cast<size_t>(std::max(n, 0)) + 1, '\0');
            std::snprintf(buf.data(), buf.size(), f.c_str(), text.c_str());
            buf.resize(static_cast<size_t>(std::max(n, 0)));
            result += buf;
            continue;
        }
        if (v.type.base == BaseType::String) {
            *error = "'" + conversion + "' needs a number, not the string \"" + v.asString() + "\"";
            return false;
        }
        char style = sp.conv;
        if (style == 'i') style = 'd';
        if (style == 'c' || style == 'p' || style == 'm') style = sp.precision >= 0 ? 'f' : 'g';
        result += formatNumbers(sp, style, v);
    }
    *out = std::move(result);
    return true;
}

// ---------------------------------------------------------------- the evaluator

namespace {

using Mat = std::array<float, 16>;

Mat matOf(const BindValue& v) {
    Mat m{};
    std::copy_n(v.numbers.begin(), 16, m.begin());
    return m;
}

Mat matMul(const Mat& a, const Mat& b) {
    Mat r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            float s = 0;
            for (int k = 0; k < 4; ++k) s += a[i * 4 + k] * b[k * 4 + j];
            r[i * 4 + j] = s;
        }
    return r;
}

// Gauss-Jordan with partial pivoting; a singular matrix gives 0 (as the prelude's rslmatrix_inverse).
Mat matInverse(const Mat& m) {
    double a[4][8];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 8; ++j) a[i][j] = j < 4 ? m[i * 4 + j] : (j - 4 == i ? 1.0 : 0.0);
    for (int c = 0; c < 4; ++c) {
        int p = c;
        for (int r = c + 1; r < 4; ++r)
            if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
        if (a[p][c] == 0 || !std::isfinite(a[p][c])) return Mat{};
        std::swap(a[p], a[c]);
        double d = a[c][c];
        for (int j = 0; j < 8; ++j) a[c][j] /= d;
        for (int r = 0; r < 4; ++r)
            if (r != c) {
                double f = a[r][c];
                for (int j = 0; j < 8; ++j) a[r][j] -= f * a[c][j];
            }
    }
    Mat r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i * 4 + j] = static_cast<float>(a[i][j + 4]);
    return r;
}

BindValue withNumbers(Type t, std::vector<float> n) {
    BindValue v;
    v.type = t;
    v.numbers = std::move(n);
    return v;
}

// A value converted to `to` as RSL's assignment does; an error value when it
// cannot be.
BindValue convertTo(const BindValue& v, Type to) {
    if (v.isError() || v.type == to) return v;
    if (to.isArray() || v.type.isArray()) {
        if (to.isArray() && v.type.isArray() && v.type.base == to.base &&
            (to.arrayLength == 0 || to.arrayLength == v.type.arrayLength)) {
            BindValue r = v;
            r.type = Type::array(to.base, v.type.arrayLength);
            return r;
        }
        if (to.isArray() && v.type.isArray() && bindComponentCount(to.base) == 3 &&
            bindComponentCount(v.type.base) == 3 &&
            (to.arrayLength == 0 || to.arrayLength == v.type.arrayLength)) {
            BindValue r = v;  // point[] <-> vector[] <-> color[]: relabel, as a value given by name
            r.type = Type::array(to.base, v.type.arrayLength);
            return r;
        }
        return BindValue::makeError("cannot convert " + typeName(v.type) + " to " + typeName(to));
    }
    if (v.type.isFloat() && to.isTriple()) return BindValue::ofTriple(to.base, v.asFloat(), v.asFloat(), v.asFloat());
    if (v.type.isFloat() && to.isMatrix()) return BindValue::identity(v.asFloat());
    if (v.type.isTriple() && to.isTriple()) return withNumbers(to, v.numbers);
    return BindValue::makeError("cannot convert " + typeName(v.type) + " to " + typeName(to));
}

// Colour spaces to rgb, as glsl_prelude/color.glsl.
float sextant(float h) { return (h - std::floor(h)) * 6.0f; }

std::array<float, 3> hsvToRgb(float hh, float s, float v) {
    float h = sextant(hh);
    float i = std::min(std::floor(h), 5.0f);
    float f = h - i;
    float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    if (i == 0) return {v, t, p};
    if (i == 1) return {q, v, p};
    if (i == 2) return {p, v, t};
    if (i == 3) return {p, q, v};
    if (i == 4) return {t, p, v};
    return {v, p, q};
}

float hslValue(float m1, float m2, float h) {
    h = h >= 6 ? h - 6 : h;
    if (h < 1) return m1 + (m2 - m1) * h;
    if (h < 3) return m2;
    if (h < 4) return m1 + (m2 - m1) * (4 - h);
    return m1;
}

std::array<float, 3> hslToRgb(float hh, float s, float l) {
    float h = sextant(hh);
    float m2 = l <= 0.5f ? l * (1 + s) : l + s - l * s;
    float m1 = 2 * l - m2;
    return {hslValue(m1, m2, h + 2), hslValue(m1, m2, h), hslValue(m1, m2, h >= 2 ? h - 2 : h + 4)};
}

std::array<float, 3> dot3(const float (&m)[3][3], float x, float y, float z) {
    return {m[0][0] * x + m[0][1] * y + m[0][2] * z, m[1][0] * x + m[1][1] * y + m[1][2] * z,
            m[2][0] * x + m[2][1] * y + m[2][2] * z};
}

std::array<float, 3> xyzToRgb(float x, float y, float z) {
    static const float m[3][3] = {{3.24096994f, -1.53738318f, -0.49861076f},
                                  {-0.96924364f, 1.87596750f, 0.04155506f},
                                  {0.05563008f, -0.20397696f, 1.05697151f}};
    return dot3(m, x, y, z);
}

bool colorToRgb(const std::string& name, std::array<float, 3>& c) {
    const std::optional<ColorSpace> space = colorSpaceNamed(name);
    if (!space) return false;
    switch (*space) {
        case ColorSpace::rgb: break;
        case ColorSpace::hsv: c = hsvToRgb(c[0], c[1], c[2]); break;
        case ColorSpace::hsl: c = hslToRgb(c[0], c[1], c[2]); break;
        case ColorSpace::XYZ: c = xyzToRgb(c[0], c[1], c[2]); break;
        case ColorSpace::xyY:
            if (c[1] == 0) {
                c = {0, 0, 0};
            } else {
                float k = c[2] / c[1];
                c = xyzToRgb(c[0] * k, c[2], (1 - c[0] - c[1]) * k);
            }
            break;
        case ColorSpace::YIQ: {
            static const float m[3][3] = {{1.0f, 0.95488920f, 0.62210394f},
                                          {1.0f, -0.27135478f, -0.64751203f},
                                          {1.0f, -1.10725101f, 1.70246037f}};
            c = dot3(m, c[0], c[1], c[2]);
            break;
        }
    }
    return true;
}

float floorMod(float a, float b) {
    if (!(std::abs(b) > 0) || std::isinf(a)) return 0;
    float r = std::fmod(a, b);
    return (r != 0 && ((r < 0) != (b < 0))) ? r + b : r;
}

float rslRound(float x) {
    float t = std::trunc(x);
    return std::abs(x - t) >= 0.5f ? t + (x > 0 ? 1.0f : -1.0f) : t;
}

float rslSign(float x) { return x > 0 ? 1.0f : x < 0 ? -1.0f : 0.0f; }

float rslPow(float x, float y) {
    // As C's pow (the prelude's choice): 0^0 = 1, a negative base with a whole exponent is signed.
    return std::pow(x, y);
}

bool truthy(const BindValue& v) { return v.type.isString() ? !v.asString().empty() : v.asFloat() != 0; }

class Evaluator {
public:
    Evaluator(const ParamValues& params, const EvalOptions& options) : params_(params), options_(options) {}

    BindValue eval(const Expr& e);
    BindValue parameter(const FunctionDecl& shader, const Symbol& s, SourceLoc useLoc);

private:
    std::string where(SourceLoc loc) const {
        if (options_.sources && loc.file != kNoFile && loc.file < options_.sources->fileCount())
            return " at " + options_.sources->file(loc.file).path + ":" + std::to_string(loc.line);
        if (loc.line) return " at line " + std::to_string(loc.line);
        return "";
    }
    BindValue notEvaluable(const Expr& e, const std::string& why) const {
        return BindValue::makeError("not evaluable at bind time: " + exprText(e) + " (" + why + ")" + where(e.loc),
                                    e.loc);
    }
    BindValue failure(const Expr& e, const std::string& what) const {
        return BindValue::makeError(what + where(e.loc), e.loc);
    }
    // An error from below keeps its own message; a bare one (from a helper) gets located at e.
    BindValue located(BindValue v, const Expr& e) const {
        if (v.isError() && !v.errorLoc.valid() && v.errorLoc.line == 0) return failure(e, exprText(e) + ": " + v.error);
        return v;
    }

    BindValue identifier(const IdentifierExpr& e);
    BindValue local(const IdentifierExpr& e, const Symbol& s);
    BindValue unary(const UnaryExpr& e);
    BindValue binary(const BinaryExpr& e);
    BindValue arithmetic(BinaryOp op, const BindValue& a, const BindValue& b, Type result, const Expr& e);
    BindValue cast(const CastExpr& e);
    BindValue call(const CallExpr& e);
    BindValue userCall(const CallExpr& e);
    enum class Flow { Next, Returned, Failed };
    Flow exec(const Stmt& st, const FunctionDecl& f, BindValue& result);
    BindValue* frameValue(const Symbol& s) {
        if (frames_.empty()) return nullptr;
        auto it = frames_.back().find(&s);
        return it == frames_.back().end() ? nullptr : &it->second;
    }
    BindValue stringCall(const CallExpr& e, const BuiltinFunction& fn);
    BindValue mathCall(const CallExpr& e, const BuiltinFunction& fn, std::vector<BindValue>& args);

    const ParamValues& params_;
    const EvalOptions& options_;
    int depth_ = 0;
    std::vector<const Symbol*> evaluating_;  // defaults and locals being evaluated (cycles)
    // The formals and locals of the user functions being run, innermost last.
    std::vector<std::map<const Symbol*, BindValue>> frames_;
};

BindValue Evaluator::eval(const Expr& e) {
    if (depth_ > 200) return failure(e, "expression too deep to evaluate at bind time: " + exprText(e));
    struct Depth {
        int& d;
        explicit Depth(int& x) : d(x) { ++d; }
        ~Depth() { --d; }
    } guard(depth_);
    switch (e.kind) {
        case ExprKind::FloatLiteral: return BindValue::ofFloat(static_cast<float>(e.as<FloatLiteralExpr>()->value));
        case ExprKind::StringLiteral: return BindValue::ofString(e.as<StringLiteralExpr>()->value);
        case ExprKind::Identifier: return identifier(*e.as<IdentifierExpr>());
        case ExprKind::Index: {
            auto& ix = *e.as<IndexExpr>();
            BindValue base = eval(*ix.base);
            if (base.isError()) return base;
            if (base.type.isString()) return base;  // the channel of a texture name: "map"[1]
            BindValue index = eval(*ix.index);
            if (index.isError()) return index;
            int i = static_cast<int>(index.asFloat());
            if (!base.type.isArray()) return failure(e, exprText(e) + ": not an array");
            if (i < 0 || i >= base.type.arrayLength)
                return failure(e, exprText(e) + ": index " + std::to_string(i) + " is out of range (the array has " +
                                      std::to_string(base.type.arrayLength) + " elements)");
            return base.element(i);
        }
        case ExprKind::Call: return call(*e.as<CallExpr>());
        case ExprKind::Unary: return unary(*e.as<UnaryExpr>());
        case ExprKind::Binary: return binary(*e.as<BinaryExpr>());
        case ExprKind::Assign: return notEvaluable(e, "an assignment");
        case ExprKind::Ternary: {
            auto& t = *e.as<TernaryExpr>();
            BindValue c = eval(*t.cond);
            if (c.isError()) return c;
            bool taken = c.type.isString() ? !c.asString().empty() : c.asFloat() != 0;
            BindValue v = eval(taken ? *t.thenExpr : *t.elseExpr);
            if (v.isError() || e.type.isError()) return v;
            return located(convertTo(v, e.type), e);
        }
        case ExprKind::Tuple: {
            auto& t = *e.as<TupleExpr>();
            std::vector<float> n;
            for (const ExprPtr& x : t.elements) {
                BindValue v = eval(*x);
                if (v.isError()) return v;
                if (!v.type.isFloat()) return failure(e, exprText(e) + ": a tuple element is not a float");
                n.push_back(v.asFloat());
            }
            Type type = e.type;
            if (type.isError() || type.isArray()) type = Type::scalar(n.size() == 16 ? BaseType::Matrix : BaseType::Point);
            if (static_cast<int>(n.size()) != bindComponentCount(type.base))
                return failure(e, exprText(e) + ": a tuple of " + std::to_string(n.size()) + " elements is not a " +
                                      typeName(type));
            return withNumbers(type, std::move(n));
        }
        case ExprKind::ArrayInit: {
            auto& a = *e.as<ArrayInitExpr>();
            std::vector<BindValue> elements;
            BaseType element = e.type.base;
            for (const ExprPtr& x : a.elements) {
                BindValue v = eval(*x);
                if (v.isError()) return v;
                v = located(convertTo(v, Type::scalar(element)), *x);
                if (v.isError()) return v;
                elements.push_back(std::move(v));
            }
            return located(BindValue::ofArray(element, elements), e);
        }
        case ExprKind::Cast: return cast(*e.as<CastExpr>());
        case ExprKind::Convert: {
            auto& c = *e.as<ConvertExpr>();
            BindValue v = eval(*c.operand);
            if (v.isError()) return v;
            return located(convertTo(v, e.type), e);
        }
    }
    return notEvaluable(e, "an unknown expression");
}

BindValue Evaluator::identifier(const IdentifierExpr& e) {
    if (!e.symbol) {
        if (e.isConstant && e.type.isFloat()) return BindValue::ofFloat(static_cast<float>(e.constantValue));
        return notEvaluable(e, "an unknown name");
    }
    const Symbol& s = *e.symbol->resolved();
    if (BindValue* v = frameValue(s)) return *v;
    switch (s.kind) {
        case SymbolKind::Global: return notEvaluable(e, "the global '" + s.name + "' is not known at bind time");
        case SymbolKind::FunctionFormal:
            return notEvaluable(e, "'" + s.name + "' is a formal of function '" +
                                       (s.owner ? s.owner->name : std::string("?")) + "'");
        case SymbolKind::ShaderParam: {
            if (s.variability == Variability::Varying)
                return notEvaluable(e, "'" + s.name + "' is a varying parameter");
            if (s.written)
                return notEvaluable(e, "the parameter '" + s.name + "' is assigned in the shader");
            if (!s.owner) return notEvaluable(e, "the parameter '" + s.name + "' has no shader");
            return parameter(*s.owner, s, e.loc);
        }
        case SymbolKind::Local: return local(e, s);
        case SymbolKind::Extern: break;
    }
    return notEvaluable(e, "'" + s.name + "' is not a parameter");
}

// Finds the declaration of `s` in a statement tree.
const VarDecl* findDecl(const Stmt* st, const Symbol* s) {
    if (!st) return nullptr;
    auto inExpr = [&](const StmtPtr& x) { return findDecl(x.get(), s); };
    switch (st->kind) {
        case StmtKind::Block:
            for (const StmtPtr& x : st->as<BlockStmt>()->body)
                if (const VarDecl* d = inExpr(x)) return d;
            return nullptr;
        case StmtKind::VarDecl:
            for (const VarDecl& v : st->as<VarDeclStmt>()->vars)
                if (v.symbol.get() == s) return &v;
            return nullptr;
        case StmtKind::If: {
            auto* x = st->as<IfStmt>();
            if (const VarDecl* d = inExpr(x->thenStmt)) return d;
            return inExpr(x->elseStmt);
        }
        case StmtKind::While: return inExpr(st->as<WhileStmt>()->body);
        case StmtKind::For: {
            auto* x = st->as<ForStmt>();
            if (const VarDecl* d = inExpr(x->init)) return d;
            return inExpr(x->body);
        }
        case StmtKind::Illuminance: return inExpr(st->as<IlluminanceStmt>()->body);
        case StmtKind::Illuminate: return inExpr(st->as<IlluminateStmt>()->body);
        case StmtKind::Solar: return inExpr(st->as<SolarStmt>()->body);
        case StmtKind::Gather: {
            auto* x = st->as<GatherStmt>();
            if (const VarDecl* d = inExpr(x->body)) return d;
            return inExpr(x->elseBody);
        }
        default: return nullptr;
    }
}

BindValue Evaluator::local(const IdentifierExpr& e, const Symbol& s) {
    // Declared varying or not, a local that is never assigned holds its
    // initializer's value, which is uniform when it evaluates here.
    if (s.written) return notEvaluable(e, "the variable '" + s.name + "' is assigned after its declaration");
    const VarDecl* decl = s.owner ? findDecl(s.owner->body.get(), &s) : nullptr;
    if (!decl) return notEvaluable(e, "the declaration of '" + s.name + "' was not found");
    if (!decl->init) return notEvaluable(e, "the variable '" + s.name + "' has no initializer");
    if (std::find(evaluating_.begin(), evaluating_.end(), &s) != evaluating_.end())
        return notEvaluable(e, "'" + s.name + "' refers to itself");
    evaluating_.push_back(&s);
    BindValue v = eval(*decl->init);
    evaluating_.pop_back();
    if (v.isError()) {
        v.error += ", through the variable '" + s.name + "'" + where(e.loc);
        return v;
    }
    return located(convertTo(v, s.type), e);
}

BindValue Evaluator::parameter(const FunctionDecl& shader, const Symbol& s, SourceLoc useLoc) {
    if (auto it = params_.find(s.name); it != params_.end()) {
        BindValue v = convertTo(it->second, s.type);
        if (v.isError())
            return BindValue::makeError("the value given for parameter '" + s.name + "' of '" + shader.name +
                                            "': " + v.error + where(s.loc),
                                        s.loc);
        return v;
    }
    const VarDecl* decl = nullptr;
    for (const VarDecl& p : shader.params)
        if (p.symbol.get() == &s) decl = &p;
    if (!decl || !decl->init) {
        // No default: zero (RSL requires one; be lenient).
        if (s.type.base == BaseType::String) {
            if (s.type.isArray()) {
                BindValue v;
                v.type = s.type;
                v.strings.assign(static_cast<size_t>(std::max(s.type.arrayLength, 0)), "");
                return v;
            }
            return BindValue::ofString("");
        }
        int n = bindComponentCount(s.type.base) * (s.type.isArray() ? std::max(s.type.arrayLength, 0) : 1);
        if (n == 0) return BindValue::makeError("parameter '" + s.name + "' has no value" + where(useLoc), useLoc);
        return withNumbers(s.type, std::vector<float>(static_cast<size_t>(n), 0.0f));
    }
    if (std::find(evaluating_.begin(), evaluating_.end(), &s) != evaluating_.end())
        return BindValue::makeError("the default of parameter '" + s.name + "' refers to itself" + where(s.loc), s.loc);
    evaluating_.push_back(&s);
    BindValue v = eval(*decl->init);
    evaluating_.pop_back();
    if (v.isError()) return v;
    v = convertTo(v, s.type);
    if (v.isError()) return BindValue::makeError("the default of parameter '" + s.name + "': " + v.error + where(s.loc), s.loc);
    return v;
}

BindValue Evaluator::unary(const UnaryExpr& e) {
    BindValue v = eval(*e.operand);
    if (v.isError()) return v;
    if (e.op == UnaryOp::Not) {
        bool truth = v.type.isString() ? !v.asString().empty() : v.asFloat() != 0;
        return BindValue::ofFloat(truth ? 0.0f : 1.0f);
    }
    if (v.type.base == BaseType::String) return failure(e, exprText(e) + ": cannot negate a string");
    for (float& x : v.numbers) x = -x;
    return v;
}

BindValue Evaluator::binary(const BinaryExpr& e) {
    if (e.op == BinaryOp::And || e.op == BinaryOp::Or) {
        // Short-circuit, as GLSL's && and ||.
        BindValue a = eval(*e.lhs);
        if (a.isError()) return a;
        bool ta = truthy(a);
        if (e.op == BinaryOp::And && !ta) return BindValue::ofFloat(0);
        if (e.op == BinaryOp::Or && ta) return BindValue::ofFloat(1);
        BindValue b = eval(*e.rhs);
        if (b.isError()) return b;
        return BindValue::ofFloat(truthy(b) ? 1.0f : 0.0f);
    }
    BindValue a = eval(*e.lhs);
    if (a.isError()) return a;
    BindValue b = eval(*e.rhs);
    if (b.isError()) return b;
    switch (e.op) {
        case BinaryOp::Eq:
        case BinaryOp::Ne: {
            bool eq;
            if (a.type.base == BaseType::String || b.type.base == BaseType::String) eq = a.strings == b.strings;
            else if (a.numbers.size() == b.numbers.size()) eq = a.numbers == b.numbers;
            else {
                // A float against a triple the checker did not convert: compare as the triple.
                const BindValue& f = a.numbers.size() == 1 ? a : b;
                const BindValue& t = a.numbers.size() == 1 ? b : a;
                eq = std::all_of(t.numbers.begin(), t.numbers.end(), [&](float x) { return x == f.asFloat(); });
            }
            return BindValue::ofFloat((e.op == BinaryOp::Eq) == eq ? 1.0f : 0.0f);
        }
        case BinaryOp::Lt: return BindValue::ofFloat(a.asFloat() < b.asFloat() ? 1.0f : 0.0f);
        case BinaryOp::Le: return BindValue::ofFloat(a.asFloat() <= b.asFloat() ? 1.0f : 0.0f);
        case BinaryOp::Gt: return BindValue::ofFloat(a.asFloat() > b.asFloat() ? 1.0f : 0.0f);
        case BinaryOp::Ge: return BindValue::ofFloat(a.asFloat() >= b.asFloat() ? 1.0f : 0.0f);
        case BinaryOp::Dot: {
            if (a.numbers.size() != 3 || b.numbers.size() != 3) return failure(e, exprText(e) + ": '.' needs two triples");
            return BindValue::ofFloat(a.numbers[0] * b.numbers[0] + a.numbers[1] * b.numbers[1] +
                                      a.numbers[2] * b.numbers[2]);
        }
        case BinaryOp::Cross: {
            if (a.numbers.size() != 3 || b.numbers.size() != 3) return failure(e, exprText(e) + ": '^' needs two triples");
            const auto& x = a.numbers;
            const auto& y = b.numbers;
            return withNumbers(e.type.isTriple() ? e.type : Type::scalar(BaseType::Vector),
                               {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]});
        }
        default: return arithmetic(e.op, a, b, e.type, e);
    }
}

BindValue Evaluator::arithmetic(BinaryOp op, const BindValue& a, const BindValue& b, Type result, const Expr& e) {
    if (a.type.base == BaseType::String || b.type.base == BaseType::String || a.type.isArray() || b.type.isArray())
        return failure(e, exprText(e) + ": invalid operands");
    auto apply = [&](float x, float y) {
        switch (op) {
            case BinaryOp::Add: return x + y;
            case BinaryOp::Sub: return x - y;
            case BinaryOp::Mul: return x * y;
            default: return x / y;
        }
    };
    if (a.type.isMatrix() && b.type.isMatrix()) {
        if (op == BinaryOp::Mul) return BindValue::ofMatrix(matMul(matOf(a), matOf(b)));
        if (op == BinaryOp::Div) return BindValue::ofMatrix(matMul(matOf(a), matInverse(matOf(b))));
    }
    if (a.type.isFloat() && b.type.isMatrix() && op == BinaryOp::Div) {
        Mat m = matInverse(matOf(b));
        for (float& x : m) x *= a.asFloat();
        return BindValue::ofMatrix(m);
    }
    // Componentwise; a lone float (a matrix's scale factor, or one the checker left) broadcasts.
    size_t n = std::max(a.numbers.size(), b.numbers.size());
    if ((a.numbers.size() != n && a.numbers.size() != 1) || (b.numbers.size() != n && b.numbers.size() != 1))
        return failure(e, exprText(e) + ": operands of different shapes");
    std::vector<float> r(n);
    for (size_t i = 0; i < n; ++i)
        r[i] = apply(a.numbers[a.numbers.size() == 1 ? 0 : i], b.numbers[b.numbers.size() == 1 ? 0 : i]);
    Type t = result;
    if (t.isError() || bindComponentCount(t.base) != static_cast<int>(n))
        t = (a.numbers.size() == n ? a.type : b.type);
    return withNumbers(t, std::move(r));
}

BindValue Evaluator::cast(const CastExpr& e) {
    BindValue v = eval(*e.operand);
    if (v.isError()) return v;
    Type target = Type::scalar(e.target);
    if (!e.space.empty()) {
        if (e.target == BaseType::Color) {
            v = located(convertTo(v, target), e);
            if (v.isError()) return v;
            std::array<float, 3> c{v.numbers[0], v.numbers[1], v.numbers[2]};
            if (!colorToRgb(e.space, c)) return notEvaluable(e, "unknown colour space \"" + e.space + "\"");
            return BindValue::ofTriple(BaseType::Color, c[0], c[1], c[2]);
        }
        if (e.space != "current" && e.space != "camera")
            return notEvaluable(e, "the coordinate system \"" + e.space + "\" is not known at bind time");
    }
    if (v.type.isTriple() && target.isTriple()) return withNumbers(target, v.numbers);
    return located(convertTo(v, target), e);
}

BindValue Evaluator::call(const CallExpr& e) {
    if (e.function) return userCall(e);
    if (!e.builtin) return notEvaluable(e, "an unresolved call");
    const BuiltinFunction& fn = *e.builtin->function;
    if (!fn.has(kBindTime)) return notEvaluable(e, "the built-in '" + fn.name + "' is not computed at bind time");
    if (fn.family == BuiltinFamily::String) return stringCall(e, fn);
    std::vector<BindValue> args;
    for (const ExprPtr& a : e.args) {
        BindValue v = eval(*a);
        if (v.isError()) return v;
        args.push_back(std::move(v));
    }
    return mathCall(e, fn, args);
}

// A user function runs when its body is straight-line code over its formals
// and locals: declarations, assignments to them, if/else and return.
BindValue Evaluator::userCall(const CallExpr& e) {
    const FunctionDecl& f = *e.function;
    if (frames_.size() >= 32) return notEvaluable(e, "user functions nested too deeply");
    if (!f.body) return notEvaluable(e, "the function '" + f.name + "' has no body");
    if (f.params.size() != e.args.size()) return notEvaluable(e, "the call's arguments do not match '" + f.name + "'");
    std::map<const Symbol*, BindValue> frame;
    for (size_t i = 0; i < f.params.size(); ++i) {
        const Symbol& formal = *f.params[i].symbol;
        if (formal.isOutput)
            return notEvaluable(e, "a call to the user function '" + f.name + "', whose formal '" + formal.name +
                                       "' is output");
        BindValue v = eval(*e.args[i]);
        if (v.isError()) return v;
        v = located(convertTo(v, formal.type), *e.args[i]);
        if (v.isError()) return v;
        frame[&formal] = std::move(v);
    }
    frames_.push_back(std::move(frame));
    BindValue result;
    Flow flow = exec(*f.body, f, result);
    frames_.pop_back();
    if (flow == Flow::Failed) {
        result.error += ", in the call " + exprText(e) + where(e.loc);
        return result;
    }
    if (flow != Flow::Returned || result.isError())
        return notEvaluable(e, "the function '" + f.name + "' returns no value");
    return located(convertTo(result, f.returnType), e);
}

Evaluator::Flow Evaluator::exec(const Stmt& st, const FunctionDecl& f, BindValue& result) {
    auto fail = [&](BindValue v) {
        result = std::move(v);
        return Flow::Failed;
    };
    auto unsupported = [&](const std::string& what) {
        return fail(BindValue::makeError("not evaluable at bind time: " + what + " in the function '" + f.name + "'" +
                                             where(st.loc),
                                         st.loc));
    };
    switch (st.kind) {
        case StmtKind::Empty: return Flow::Next;
        case StmtKind::Block:
            for (const StmtPtr& x : st.as<BlockStmt>()->body) {
                Flow fl = exec(*x, f, result);
                if (fl != Flow::Next) return fl;
            }
            return Flow::Next;
        case StmtKind::VarDecl:
            for (const VarDecl& v : st.as<VarDeclStmt>()->vars) {
                const Symbol& s = *v.symbol;
                if (s.kind == SymbolKind::Extern) continue;
                BindValue x;
                if (v.init) {
                    x = eval(*v.init);
                    if (x.isError()) return fail(x);
                    x = located(convertTo(x, s.type), *v.init);
                    if (x.isError()) return fail(x);
                } else {
                    x = BindValue::makeError("the variable '" + s.name + "' is used before it is assigned" + where(s.loc),
                                             s.loc);
                }
                frames_.back()[&s] = std::move(x);
            }
            return Flow::Next;
        case StmtKind::Expression: {
            const Expr& x = *st.as<ExprStmt>()->expr;
            if (auto* a = x.as<AssignExpr>()) {
                auto* id = a->target->as<IdentifierExpr>();
                const Symbol* target = id && id->symbol ? id->symbol->resolved() : nullptr;
                BindValue* slot = target ? frameValue(*target) : nullptr;
                if (!slot) return fail(notEvaluable(x, "it assigns what is not a local of '" + f.name + "'"));
                BindValue v = eval(*a->value);
                if (v.isError()) return fail(v);
                if (a->op != AssignOp::Assign) {
                    if (slot->isError()) return fail(*slot);
                    static const BinaryOp ops[] = {BinaryOp::Add, BinaryOp::Add, BinaryOp::Sub, BinaryOp::Mul,
                                                   BinaryOp::Div};
                    v = arithmetic(ops[static_cast<int>(a->op)], *slot, v, target->type, x);
                    if (v.isError()) return fail(v);
                }
                v = located(convertTo(v, target->type), x);
                if (v.isError()) return fail(v);
                *slot = std::move(v);
                return Flow::Next;
            }
            if (auto* c = x.as<CallExpr>(); c && c->builtin && c->builtin->function->id == BuiltinId::printf)
                return Flow::Next;  // printed by the renderer only where the shader itself calls it
            BindValue v = eval(x);
            if (v.isError()) return fail(v);
            return Flow::Next;
        }
        case StmtKind::If: {
            auto* i = st.as<IfStmt>();
            BindValue c = eval(*i->cond);
            if (c.isError()) return fail(c);
            if (truthy(c)) return exec(*i->thenStmt, f, result);
            return i->elseStmt ? exec(*i->elseStmt, f, result) : Flow::Next;
        }
        case StmtKind::Return: {
            auto* r = st.as<ReturnStmt>();
            if (!r->value) return unsupported("a return without a value");
            result = eval(*r->value);
            return result.isError() ? Flow::Failed : Flow::Returned;
        }
        case StmtKind::While:
        case StmtKind::For: return unsupported("a loop");
        case StmtKind::FunctionDef: return Flow::Next;
        default: return unsupported("a statement of this kind");
    }
}

BindValue Evaluator::mathCall(const CallExpr& e, const BuiltinFunction& fn, std::vector<BindValue>& args) {
    const std::string& name = fn.name;
    auto bad = [&]() { return failure(e, exprText(e) + ": unexpected arguments"); };
    auto unaryFloat = [&](auto f) -> BindValue {
        if (args.size() != 1 || !args[0].type.isFloat()) return bad();
        return BindValue::ofFloat(static_cast<float>(f(args[0].asFloat())));
    };
    // Componentwise over floats and triples: T f(T, T...)
    auto componentwise = [&](auto f) -> BindValue {
        if (args.empty()) return bad();
        size_t n = 1;
        Type t = Type::scalar(BaseType::Float);
        for (const BindValue& a : args) {
            if (a.type.base == BaseType::String || a.type.isArray()) return bad();
            if (a.numbers.size() > n) {
                n = a.numbers.size();
                t = a.type;
            }
        }
        std::vector<float> r(n);
        for (size_t i = 0; i < n; ++i) {
            std::vector<float> xs;
            for (const BindValue& a : args) xs.push_back(a.numbers[a.numbers.size() == 1 ? 0 : i]);
            r[i] = f(xs);
        }
        if (e.type.isTriple() || e.type.isFloat()) t = e.type;
        return withNumbers(t, std::move(r));
    };
    if (fn.id == BuiltinId::abs) return unaryFloat([](float x) { return std::abs(x); });
    if (fn.id == BuiltinId::floor) return unaryFloat([](float x) { return std::floor(x); });
    if (fn.id == BuiltinId::ceil) return unaryFloat([](float x) { return std::ceil(x); });
    if (fn.id == BuiltinId::round) return unaryFloat(rslRound);
    if (fn.id == BuiltinId::sign) return unaryFloat(rslSign);
    if (fn.id == BuiltinId::sqrt) return unaryFloat([](float x) { return std::sqrt(std::max(x, 0.0f)); });
    if (fn.id == BuiltinId::inversesqrt) return unaryFloat([](float x) { return 1.0f / std::sqrt(x); });
    if (fn.id == BuiltinId::sin) return unaryFloat([](float x) { return std::sin(x); });
    if (fn.id == BuiltinId::cos) return unaryFloat([](float x) { return std::cos(x); });
    if (fn.id == BuiltinId::tan) return unaryFloat([](float x) { return std::tan(x); });
    if (fn.id == BuiltinId::asin) return unaryFloat([](float x) { return std::asin(std::clamp(x, -1.0f, 1.0f)); });
    if (fn.id == BuiltinId::acos) return unaryFloat([](float x) { return std::acos(std::clamp(x, -1.0f, 1.0f)); });
    if (fn.id == BuiltinId::exp) return unaryFloat([](float x) { return std::exp(x); });
    if (fn.id == BuiltinId::radians) return unaryFloat([](float x) { return x * 0.017453292519943295f; });
    if (fn.id == BuiltinId::degrees) return unaryFloat([](float x) { return x * 57.29577951308232f; });
    if (fn.id == BuiltinId::atan) {
        if (args.size() == 2) return BindValue::ofFloat(std::atan2(args[0].asFloat(), args[1].asFloat()));
        return unaryFloat([](float x) { return std::atan(x); });
    }
    if (fn.id == BuiltinId::log) {
        if (args.size() == 2) return BindValue::ofFloat(std::log(args[0].asFloat()) / std::log(args[1].asFloat()));
        return unaryFloat([](float x) { return std::log(x); });
    }
    if (fn.id == BuiltinId::pow) {
        if (args.size() != 2) return bad();
        return BindValue::ofFloat(rslPow(args[0].asFloat(), args[1].asFloat()));
    }
    if (fn.id == BuiltinId::mod) {
        if (args.size() != 2) return bad();
        return BindValue::ofFloat(floorMod(args[0].asFloat(), args[1].asFloat()));
    }
    if (fn.id == BuiltinId::step) {
        if (args.size() != 2) return bad();
        return BindValue::ofFloat(args[1].asFloat() < args[0].asFloat() ? 0.0f : 1.0f);
    }
    if (fn.id == BuiltinId::smoothstep) {
        if (args.size() != 3) return bad();
        float a = args[0].asFloat(), b = args[1].asFloat(), x = args[2].asFloat();
        if (x < a) return BindValue::ofFloat(0);
        if (x >= b) return BindValue::ofFloat(1);
        float t = (x - a) / (b - a);
        return BindValue::ofFloat(t * t * (3 - 2 * t));
    }
    if (fn.id == BuiltinId::min) return componentwise([](const std::vector<float>& xs) { return *std::min_element(xs.begin(), xs.end()); });
    if (fn.id == BuiltinId::max) return componentwise([](const std::vector<float>& xs) { return *std::max_element(xs.begin(), xs.end()); });
    if (fn.id == BuiltinId::clamp) {
        if (args.size() != 3) return bad();
        return componentwise([](const std::vector<float>& xs) { return std::min(std::max(xs[0], xs[1]), xs[2]); });
    }
    if (fn.id == BuiltinId::mix) {
        if (args.size() != 3) return bad();
        return componentwise([](const std::vector<float>& xs) { return xs[0] * (1 - xs[2]) + xs[1] * xs[2]; });
    }
    if (fn.id == BuiltinId::comp) {
        if (args.size() == 2 && args[0].numbers.size() == 3) {
            int i = static_cast<int>(args[1].asFloat());
            return BindValue::ofFloat(i >= 0 && i < 3 ? args[0].numbers[static_cast<size_t>(i)] : 0.0f);
        }
        if (args.size() == 3 && args[0].type.isMatrix()) {
            int r = static_cast<int>(args[1].asFloat()), c = static_cast<int>(args[2].asFloat());
            return BindValue::ofFloat(r >= 0 && r < 4 && c >= 0 && c < 4 ? args[0].numbers[static_cast<size_t>(r * 4 + c)]
                                                                         : 0.0f);
        }
        return bad();
    }
    if (fn.id == BuiltinId::xcomp || fn.id == BuiltinId::ycomp || fn.id == BuiltinId::zcomp) {
        if (args.size() != 1 || args[0].numbers.size() != 3) return bad();
        return BindValue::ofFloat(args[0].numbers[static_cast<size_t>(name[0] - 'x')]);
    }
    if (fn.id == BuiltinId::length || fn.id == BuiltinId::normalize || fn.id == BuiltinId::distance) {
        if (args.empty() || args[0].numbers.size() != 3) return bad();
        std::vector<float> v = args[0].numbers;
        if (fn.id == BuiltinId::distance) {
            if (args.size() != 2 || args[1].numbers.size() != 3) return bad();
            for (int i = 0; i < 3; ++i) v[i] -= args[1].numbers[i];
        }
        float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (name != "normalize") return BindValue::ofFloat(len);
        for (float& x : v) x = len > 0 ? x / len : 0.0f;
        return withNumbers(args[0].type, std::move(v));
    }
    return bad();
}

BindValue Evaluator::stringCall(const CallExpr& e, const BuiltinFunction& fn) {
    const std::string& name = fn.name;
    std::vector<BindValue> args;
    for (const ExprPtr& a : e.args) {
        BindValue v = eval(*a);
        if (v.isError()) return v;
        args.push_back(std::move(v));
    }
    if (fn.id == BuiltinId::concat) {
        std::string s;
        for (const BindValue& a : args) {
            if (!a.type.isString()) return failure(e, exprText(e) + ": concat of a " + typeName(a.type));
            s += a.asString();
        }
        return BindValue::ofString(std::move(s));
    }
    if (fn.id == BuiltinId::format || fn.id == BuiltinId::printf) {
        if (args.empty() || !args[0].type.isString())
            return failure(e, exprText(e) + ": the first argument is not a pattern string");
        std::string out, error;
        if (!formatRsl(args[0].asString(), std::span<const BindValue>(args).subspan(1), &out, &error))
            return failure(e, name + "(\"" + args[0].asString() + "\", ...): " + error);
        return BindValue::ofString(std::move(out));
    }
    if (fn.id == BuiltinId::match) {
        if (args.size() != 2 || !args[0].type.isString() || !args[1].type.isString())
            return failure(e, exprText(e) + ": match takes two strings");
        try {
            std::regex re(args[0].asString(), std::regex::extended);
            return BindValue::ofFloat(std::regex_search(args[1].asString(), re) ? 1.0f : 0.0f);
        } catch (const std::regex_error& x) {
            return failure(e, "match: invalid regular expression \"" + args[0].asString() + "\": " + x.what());
        }
    }
    return notEvaluable(e, "the string function '" + name + "'");
}

}  // namespace

BindValue evaluateUniform(const Expr& e, const ParamValues& params, const EvalOptions& options) {
    try {
        Evaluator ev(params, options);
        return ev.eval(e);
    } catch (const std::exception& x) {
        return BindValue::makeError(std::string("internal error evaluating ") + exprText(e) + ": " + x.what(), e.loc);
    }
}

BindValue evaluateParameter(const FunctionDecl& shader, std::string_view name, const ParamValues& params,
                            const EvalOptions& options) {
    for (const VarDecl& p : shader.params)
        if (p.symbol && p.symbol->name == name) {
            Evaluator ev(params, options);
            return ev.parameter(shader, *p.symbol, p.symbol->loc);
        }
    return BindValue::makeError("shader '" + shader.name + "' has no parameter '" + std::string(name) + "'");
}

// ---------------------------------------------------------------- string calls

bool StringCallValues::ok() const {
    return std::none_of(errors.begin(), errors.end(), [](const BindError& e) { return e.severity == Severity::Error; });
}

StringCallValues resolveStringCalls(const EmittedShader& module, const FunctionDecl& shader, const ParamValues& params,
                                    StringTable& strings, const SourceManager* sources) {
    (void)shader;  // the calls' symbols lead to their shader; kept for the interface's symmetry
    StringCallValues r;
    r.values.assign(module.stringCalls.size(), 0);
    EvalOptions options;
    options.sources = sources;
    for (const StringCall& sc : module.stringCalls) {
        size_t k = static_cast<size_t>(sc.index);
        if (k >= r.values.size()) continue;
        if (!sc.call) {
            r.errors.push_back({Severity::Error, sc.loc, "the string call " + sc.text + " has no expression"});
            continue;
        }
        BindValue v = evaluateUniform(*sc.call, params, options);
        const BuiltinId id = sc.call->builtin ? sc.call->builtin->function->id : BuiltinId::Count;
        if (v.isError()) {
            if (id == BuiltinId::printf)
                r.errors.push_back({Severity::Warning, sc.call->loc, "printf prints nothing: " + v.error});
            else
                r.errors.push_back({Severity::Error, v.errorLoc.valid() ? v.errorLoc : sc.call->loc, v.error});
            continue;
        }
        if (id == BuiltinId::match) r.values[k] = v.asFloat() != 0 ? 1 : 0;
        else if (id == BuiltinId::printf) r.printed.push_back({sc.index, v.asString()});
        else r.values[k] = strings.intern(v.asString());
    }
    return r;
}

StringCallValues resolveStringCalls(const EmittedShader& module, const FunctionDecl& shader, const ParamValues& params,
                                    StringTable& strings, Diagnostics& diags) {
    StringCallValues r = resolveStringCalls(module, shader, params, strings, &diags.sources());
    for (const BindError& e : r.errors) {
        if (e.severity == Severity::Warning) diags.warning(e.loc, e.message);
        else diags.error(e.loc, e.message);
    }
    return r;
}

}  // namespace shadetree::sl
