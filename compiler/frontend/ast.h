// The tree the parser builds and the checker annotates. After `check()` every
// expression has its type and variability, every identifier points to its
// Symbol (and every Symbol lists its uses), every call points to a built-in
// overload or a user function, implicit conversions are explicit
// ConvertExpr nodes, and each shader knows which globals it reads and writes.
// The back end reads this tree and nothing else.
#pragma once

#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "compiler/basic/source.h"
#include "compiler/basic/types.h"

namespace shadetree::sl {

struct BuiltinOverload;
struct GlobalInfo;
struct FunctionDecl;
struct Stmt;
struct Expr;

using ExprPtr = std::unique_ptr<Expr>;
using StmtPtr = std::unique_ptr<Stmt>;

enum class ShaderType : uint8_t { Surface, Light, Displacement, Volume, Imager, Transformation };
const char* shaderTypeName(ShaderType t);

// ---------------------------------------------------------------- symbols

enum class SymbolKind : uint8_t {
    Global,          // P, N, Ci, ... (see globals.h)
    ShaderParam,     // instance parameter of a shader
    FunctionFormal,  // formal of a user function (passed by reference)
    Local,           // variable declared in a body
    Extern,          // `extern` declaration: refers to `target` in an enclosing scope
};

struct Symbol {
    std::string name;
    SourceLoc loc;  // where it is declared
    SymbolKind kind = SymbolKind::Local;
    Type type;
    Variability variability = Variability::Varying;
    bool explicitVariability = false;  // `uniform`/`varying` written in the source
    bool isOutput = false;             // `output` parameter or formal
    const GlobalInfo* global = nullptr;  // for SymbolKind::Global
    Symbol* target = nullptr;            // for SymbolKind::Extern
    FunctionDecl* owner = nullptr;       // function or shader it is declared in (null: global)
    std::vector<Expr*> uses;             // every IdentExpr that names it (filled by check())
    bool written = false;                // assigned anywhere (filled by check())
    // Declared uniform but assigned under varying control flow, which PRMan, BMRT and aqsl
    // accept: varying to the variability analysis (shader_rules.cpp), which warns. Its storage
    // and its place in the uniform block do not change.
    bool promotedToVarying = false;

    // Follows extern declarations to the symbol that holds the storage.
    Symbol* resolved() { return target ? target->resolved() : this; }
};

// ---------------------------------------------------------------- expressions

enum class ExprKind : uint8_t {
    FloatLiteral, StringLiteral, Identifier, Index, Call, Unary, Binary, Assign,
    Ternary, Tuple, ArrayInit, Cast, Convert,
};

enum class UnaryOp : uint8_t { Negate, Not };
enum class BinaryOp : uint8_t {
    Add, Sub, Mul, Div,
    Dot,    // `.` on triples
    Cross,  // `^` on triples
    Eq, Ne, Lt, Le, Gt, Ge,
    And, Or,
};
enum class AssignOp : uint8_t { Assign, Add, Sub, Mul, Div };
const char* unaryOpText(UnaryOp op);
const char* binaryOpText(BinaryOp op);
const char* assignOpText(AssignOp op);

struct Expr;
// The expression written back as RSL source (for --info and messages).
std::string exprText(const Expr& e);

struct Expr {
    explicit Expr(ExprKind k, SourceLoc l) : kind(k), loc(l) {}
    virtual ~Expr() = default;
    const ExprKind kind;
    SourceLoc loc;
    // Filled by check():
    Type type;
    Variability variability = Variability::Uniform;
    bool isConstant = false;  // a compile-time constant (literals and folds of them)
    double constantValue = 0;  // when isConstant and type is float

    template <class T> T* as() { return T::kKind == kind ? static_cast<T*>(this) : nullptr; }
    template <class T> const T* as() const {
        return T::kKind == kind ? static_cast<const T*>(this) : nullptr;
    }
};

struct FloatLiteralExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::FloatLiteral;
    FloatLiteralExpr(SourceLoc l, double v) : Expr(kKind, l), value(v) {}
    double value;
};

struct StringLiteralExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::StringLiteral;
    StringLiteralExpr(SourceLoc l, std::string v) : Expr(kKind, l), value(std::move(v)) {}
    std::string value;  // escapes already decoded
};

struct IdentifierExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Identifier;
    IdentifierExpr(SourceLoc l, std::string n) : Expr(kKind, l), name(std::move(n)) {}
    std::string name;
    Symbol* symbol = nullptr;  // filled by check(); null for constants such as PI
};

// a[i]; also the channel selector of a texture name: texture("map"[1], s, t)
struct IndexExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Index;
    IndexExpr(SourceLoc l, ExprPtr b, ExprPtr i)
        : Expr(kKind, l), base(std::move(b)), index(std::move(i)) {}
    ExprPtr base, index;
};

struct CallExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Call;
    CallExpr(SourceLoc l, std::string n) : Expr(kKind, l), name(std::move(n)) {}
    std::string name;
    std::vector<ExprPtr> args;
    // Filled by check(): exactly one of these for a valid call.
    const BuiltinOverload* builtin = nullptr;
    FunctionDecl* function = nullptr;
};

struct UnaryExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Unary;
    UnaryExpr(SourceLoc l, UnaryOp o, ExprPtr e) : Expr(kKind, l), op(o), operand(std::move(e)) {}
    UnaryOp op;
    ExprPtr operand;
};

struct BinaryExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Binary;
    BinaryExpr(SourceLoc l, BinaryOp o, ExprPtr a, ExprPtr b)
        : Expr(kKind, l), op(o), lhs(std::move(a)), rhs(std::move(b)) {}
    BinaryOp op;
    ExprPtr lhs, rhs;
};

struct AssignExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Assign;
    AssignExpr(SourceLoc l, AssignOp o, ExprPtr t, ExprPtr v)
        : Expr(kKind, l), op(o), target(std::move(t)), value(std::move(v)) {}
    AssignOp op;
    ExprPtr target, value;
};

struct TernaryExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Ternary;
    TernaryExpr(SourceLoc l, ExprPtr c, ExprPtr a, ExprPtr b)
        : Expr(kKind, l), cond(std::move(c)), thenExpr(std::move(a)), elseExpr(std::move(b)) {}
    ExprPtr cond, thenExpr, elseExpr;
};

// (a, b, c) or (m00, ..., m33): a triple or matrix whose type comes from context
struct TupleExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Tuple;
    explicit TupleExpr(SourceLoc l) : Expr(kKind, l) {}
    std::vector<ExprPtr> elements;
};

// {1, 2, 3}: the initializer of an array declaration or default
struct ArrayInitExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::ArrayInit;
    explicit ArrayInitExpr(SourceLoc l) : Expr(kKind, l) {}
    std::vector<ExprPtr> elements;
};

// `color "hsv" (h, s, v)`, `point "world" (x, y, z)`, `matrix "shader" 1`,
// `float noise(P)`: a type name, an optional space, then an operand.
struct CastExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Cast;
    CastExpr(SourceLoc l, BaseType t, ExprPtr e) : Expr(kKind, l), target(t), operand(std::move(e)) {}
    BaseType target;
    std::string space;  // empty: no space named
    SourceLoc spaceLoc;
    ExprPtr operand;
};

// An implicit conversion inserted by check() (float -> triple/matrix,
// point <-> vector <-> normal). The parser never makes one.
struct ConvertExpr : Expr {
    static constexpr ExprKind kKind = ExprKind::Convert;
    ConvertExpr(SourceLoc l, ExprPtr e) : Expr(kKind, l), operand(std::move(e)) {}
    ExprPtr operand;
};

// ---------------------------------------------------------------- statements

enum class StmtKind : uint8_t {
    Block, Expression, VarDecl, If, While, For, Break, Continue, Return,
    Illuminance, Illuminate, Solar, Gather, FunctionDef, Empty,
};

struct Stmt {
    explicit Stmt(StmtKind k, SourceLoc l) : kind(k), loc(l) {}
    virtual ~Stmt() = default;
    const StmtKind kind;
    SourceLoc loc;

    template <class T> T* as() { return T::kKind == kind ? static_cast<T*>(this) : nullptr; }
    template <class T> const T* as() const {
        return T::kKind == kind ? static_cast<const T*>(this) : nullptr;
    }
};

struct BlockStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Block;
    explicit BlockStmt(SourceLoc l) : Stmt(kKind, l) {}
    std::vector<StmtPtr> body;
};

struct ExprStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Expression;
    ExprStmt(SourceLoc l, ExprPtr e) : Stmt(kKind, l), expr(std::move(e)) {}
    ExprPtr expr;
};

// One declared variable (local, parameter, formal, extern).
struct VarDecl {
    std::unique_ptr<Symbol> symbol;
    ExprPtr init;  // default value of a parameter, initializer of a local; may be null
};

// `uniform float a = 1, b[3];` (also `extern point P;`)
struct VarDeclStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::VarDecl;
    explicit VarDeclStmt(SourceLoc l) : Stmt(kKind, l) {}
    std::vector<VarDecl> vars;
};

struct IfStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::If;
    IfStmt(SourceLoc l) : Stmt(kKind, l) {}
    ExprPtr cond;
    StmtPtr thenStmt, elseStmt;  // elseStmt may be null
};

struct WhileStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::While;
    WhileStmt(SourceLoc l) : Stmt(kKind, l) {}
    ExprPtr cond;
    StmtPtr body;
};

struct ForStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::For;
    ForStmt(SourceLoc l) : Stmt(kKind, l) {}
    StmtPtr init;  // an ExprStmt or VarDeclStmt; may be null
    ExprPtr cond;  // may be null (loops forever)
    ExprPtr step;  // may be null
    StmtPtr body;
};

// break [n] / continue [n]
struct LoopControlStmt : Stmt {
    LoopControlStmt(StmtKind k, SourceLoc l) : Stmt(k, l) {}
    int levels = 1;
    Stmt* targetLoop = nullptr;  // filled by check(): the loop it leaves or continues
};
struct BreakStmt : LoopControlStmt {
    static constexpr StmtKind kKind = StmtKind::Break;
    explicit BreakStmt(SourceLoc l) : LoopControlStmt(kKind, l) {}
};
struct ContinueStmt : LoopControlStmt {
    static constexpr StmtKind kKind = StmtKind::Continue;
    explicit ContinueStmt(SourceLoc l) : LoopControlStmt(kKind, l) {}
};

struct ReturnStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Return;
    ReturnStmt(SourceLoc l) : Stmt(kKind, l) {}
    ExprPtr value;  // may be null
    FunctionDecl* function = nullptr;  // filled by check()
};

// illuminance ([category,] P [, axis, angle] [, "message", value ...]) stmt
// The parser keeps the arguments as written; check() tells them apart by
// type (a leading string is the category) and points the fields into `args`.
struct IlluminanceStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Illuminance;
    IlluminanceStmt(SourceLoc l) : Stmt(kKind, l) {}
    std::vector<ExprPtr> args;
    StmtPtr body;
    // Filled by check():
    Expr* category = nullptr;  // may stay null
    Expr* position = nullptr;
    Expr* axis = nullptr;      // axis and angle: both null or both set
    Expr* angle = nullptr;
    size_t firstMessageArg = 0;  // args[firstMessageArg..] are PRMan's "name", value pairs
};

// illuminate (P [, axis, angle]) stmt
struct IlluminateStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Illuminate;
    IlluminateStmt(SourceLoc l) : Stmt(kKind, l) {}
    ExprPtr position;
    ExprPtr axis, angle;
    StmtPtr body;
};

// solar ([axis, angle]) stmt
struct SolarStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Solar;
    SolarStmt(SourceLoc l) : Stmt(kKind, l) {}
    ExprPtr axis, angle;
    StmtPtr body;
};

// gather (category, P, dir, angle, samples [, "name", value ...]) stmt [else stmt]
struct GatherStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Gather;
    GatherStmt(SourceLoc l) : Stmt(kKind, l) {}
    std::vector<ExprPtr> args;
    StmtPtr body;
    StmtPtr elseBody;  // may be null
};

// A function defined inside a shader or another function.
struct FunctionDefStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::FunctionDef;
    FunctionDefStmt(SourceLoc l, std::unique_ptr<FunctionDecl> f);
    ~FunctionDefStmt() override;
    std::unique_ptr<FunctionDecl> function;
};

struct EmptyStmt : Stmt {
    static constexpr StmtKind kKind = StmtKind::Empty;
    explicit EmptyStmt(SourceLoc l) : Stmt(kKind, l) {}
};

// ---------------------------------------------------------------- functions and shaders

// What one shader (with every function it calls) does with the globals.
struct GlobalUsage {
    std::set<std::string> read;
    std::set<std::string> written;
};

struct FunctionDecl {
    std::string name;
    SourceLoc loc;
    bool isShader = false;
    ShaderType shaderType = ShaderType::Surface;  // when isShader
    Type returnType = Type::scalar(BaseType::Float);  // RSL's default return type
    bool explicitReturnType = false;
    std::vector<VarDecl> params;  // shader parameters or function formals
    std::unique_ptr<BlockStmt> body;
    FunctionDecl* parent = nullptr;  // enclosing function of a nested function (set by parser)

    // Filled by check():
    std::vector<FunctionDecl*> callees;  // user functions called directly
    GlobalUsage globals;                 // for a shader: including every callee
    std::vector<Symbol*> captures;       // enclosing variables a nested function uses
    bool usesRaytracing = false;
};

// The direct children of a node, in source order: an expression's operands,
// and a statement's sub-statements and own expressions (a nested function
// definition is not entered).
void forEachChild(const Expr& e, const std::function<void(const Expr&)>& visit);
void forEachPart(const Stmt& s, const std::function<void(const Stmt&)>& visitStmt,
                 const std::function<void(const Expr&)>& visitExpr);

struct TranslationUnit {
    std::vector<std::unique_ptr<FunctionDecl>> functions;  // top-level functions
    std::vector<std::unique_ptr<FunctionDecl>> shaders;
    std::vector<std::unique_ptr<Symbol>> globalSymbols;   // made by check() for globals used
};

}  // namespace shadetree::sl
