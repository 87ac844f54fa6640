// Bind-time evaluation (docs/abi.md, "Strings are resolved at bind time").
//
// Strings are ints on the GPU, so concat, format, match and printf are not
// computed there: each call site is a StringCall (emit_glsl.h), and the
// renderer computes its value when it binds a shader instance, from the
// instance's uniform parameter values. This file is that computation: an
// evaluator for the uniform part of RSL over the checked tree (ast.h), RSL's
// format patterns, and the string table that turns the results into the ids
// the GPU code compares (`rsl_stringCall[k]`).
//
// What evaluates at bind time: literals; uniform shader parameters (the value
// given, else the parameter's default, evaluated the same way); the
// locals (declared varying or not) never assigned after their declaration
// (their initializer);
// PI; the operators (arithmetic, comparison, logical, ternary, `.` and `^`);
// casts and conversions (colour casts from every colour space; point, vector,
// normal and matrix casts only to or from "current"/"camera", the identity
// here); the math built-ins abs acos asin atan ceil clamp cos degrees exp
// floor inversesqrt log max min mix mod pow radians round sign sin smoothstep
// sqrt step tan, and comp xcomp ycomp zcomp length distance normalize; and the
// string built-ins concat, format, match and printf themselves (nested too);
// calls to user functions whose bodies are straight-line code (declarations,
// assignments to their own formals and locals, if/else, return; no output
// formals, no loops). Anything else (globals, varying parameters, locals
// assigned after their declaration, loops, other built-ins such as
// attribute() or transform(), coordinate systems only the renderer knows)
// yields an error
// value "not evaluable at bind time: <RSL text> (<why>) at file:line", never
// a crash.
//
// Arithmetic is in 32-bit floats, as on the GPU, and follows the prelude's
// definitions where RSL leaves a choice (mod is floored and mod(a, 0) is 0,
// sqrt of a negative is 0, round is half away from zero, comp of an index out
// of range is 0, the inverse of a singular matrix is 0).
//
// match(pattern, subject) is RISpec 3.2's: 1 when the POSIX regular
// expression `pattern` (regex(3), extended syntax: std::regex::extended)
// matches anywhere in `subject` (std::regex_search), 0 otherwise; an invalid
// pattern is a located error.
#pragma once

#include <array>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "compiler/basic/diagnostics.h"
#include "compiler/basic/source.h"
#include "compiler/emit_glsl.h"
#include "compiler/frontend/ast.h"

namespace shadetree::sl {

// A uniform RSL value: float, string, color/point/vector/normal, matrix, or
// an array of one of those; or an error (type.base == BaseType::Error).
struct BindValue {
    Type type = Type::scalar(BaseType::Error);
    // The numbers of a float (1), triple (3), matrix (16, row-major: RSL's
    // element (row, column) is numbers[row * 4 + column]); arrays hold their
    // elements one after the other. Empty for strings.
    std::vector<float> numbers;
    std::vector<std::string> strings;  // a string (1) or string[n] (n)
    // For an error: the message (with "at file:line" when the evaluator had
    // the sources) and where it happened.
    std::string error;
    SourceLoc errorLoc;

    static BindValue ofFloat(float f);
    static BindValue ofString(std::string s);
    static BindValue ofTriple(BaseType t, float x, float y, float z);  // t: Color, Point, Vector or Normal
    static BindValue ofMatrix(const std::array<float, 16>& rowMajor);
    static BindValue identity(float diagonal = 1);
    // An array of `element` values (each of type element; an error element
    // makes the result that error).
    static BindValue ofArray(BaseType element, const std::vector<BindValue>& elements);
    static BindValue makeError(std::string message, SourceLoc loc = {});

    bool isError() const { return type.isError(); }
    bool ok() const { return !isError(); }
    float asFloat() const { return numbers.empty() ? 0.0f : numbers[0]; }
    const std::string& asString() const;
    // Array length (type.arrayLength), or -1 for a non-array.
    int length() const { return type.arrayLength; }
    BindValue element(int i) const;

    // For messages and tests: 1, "text", [1 0 0], {1, 2}.
    std::string toString() const;
};

// Floats per value of a base type: 1, 3 or 16 (0 for strings).
int bindComponentCount(BaseType b);

// The values the renderer gives a shader instance, by parameter name.
// Values convert as RSL assignments do (a float to a triple or matrix, point
// <-> vector <-> normal); a parameter left out takes its default.
using ParamValues = std::map<std::string, BindValue, std::less<>>;

struct EvalOptions {
    // For "at file:line" in error messages (without: "at line N").
    const SourceManager* sources = nullptr;
};

// Evaluates a uniform expression of the checked tree (see the top of this file).
BindValue evaluateUniform(const Expr& e, const ParamValues& params, const EvalOptions& options = {});

// The value of shader parameter `name` for an instance: the given one
// (converted to the parameter's type), else its default. An error value
// when there is no such parameter or its default is not evaluable.
BindValue evaluateParameter(const FunctionDecl& shader, std::string_view name, const ParamValues& params,
                            const EvalOptions& options = {});

// RSL's format/printf (RISpec 3.2, 15.5, as PRMan): %f %e %g (float), %d %i
// (a float shown as an integer, truncated toward zero), %s (string; other
// values as toString() would, without quotes), %c (color), %p (point, vector
// or normal) as "[x y z]", %m (matrix) as "[m00 m01 ... m33]" row by row, %%.
// Flags, width and precision as C's (%5.2f, %-8s); in %c, %p and %m they
// apply to each component, whose style is %f with a precision and %g
// without. A triple or matrix given to %f/%e/%g/%d prints the same way with
// that style. Extra arguments are ignored. Returns false and sets *error for
// too few arguments, an unknown conversion, or a string given to a numeric
// conversion (and an array anywhere).
bool formatRsl(std::string_view pattern, std::span<const BindValue> args, std::string* out, std::string* error);

// The string table of one shader instance: starts as the shader's own
// (EmittedShader::strings: predefined names, then literals) so that ids agree
// with the GPU code, and grows with parameter values and bind-time results.
class StringTable {
public:
    StringTable() = default;
    explicit StringTable(const std::vector<std::string>& initial);

    // The id of `s`, appended when absent.
    int intern(std::string_view s);
    // The id of `s`, or -1.
    int find(std::string_view s) const;
    const std::string& text(int id) const { return strings_.at(static_cast<size_t>(id)); }
    const std::vector<std::string>& strings() const { return strings_; }
    size_t size() const { return strings_.size(); }

private:
    std::vector<std::string> strings_;
    std::unordered_map<std::string, int> ids_;
};

// One problem found while resolving the string calls.
struct BindError {
    Severity severity = Severity::Error;  // printf that cannot print: a warning
    SourceLoc loc;
    std::string message;
};

struct PrintfLine {
    int index = 0;     // the StringCall's index
    std::string text;  // formatted, as printf would print it (its own newlines included)
};

struct StringCallValues {
    // rsl_stringCall[k] for every StringCall k: the result's id for concat
    // and format, 0 or 1 for match, 0 for printf. A call that cannot be
    // evaluated gets 0 (the empty string's id, or no match) and an error.
    std::vector<int> values;
    std::vector<PrintfLine> printed;  // the printf calls whose arguments evaluated, in call order
    std::vector<BindError> errors;
    bool ok() const;  // no errors of severity Error
};

// Computes every bind-time string call of `module` (an EmittedShader of
// `shader`) for one instance. `strings` must be (or start as) a table made
// from module.strings; results are interned in it.
StringCallValues resolveStringCalls(const EmittedShader& module, const FunctionDecl& shader,
                                    const ParamValues& params, StringTable& strings,
                                    const SourceManager* sources = nullptr);
// The same, reporting the errors into `diags` (located at the calls).
StringCallValues resolveStringCalls(const EmittedShader& module, const FunctionDecl& shader,
                                    const ParamValues& params, StringTable& strings, Diagnostics& diags);

}  // namespace shadetree::sl
