// Pass 1 of the checker: scopes and symbols, the type of every expression,
// overloads chosen by argument types and the expected result type, implicit
// conversions made explicit, lvalues, loop depth, constant array indices,
// and the call graph (for recursion).
#include <algorithm>
#include <functional>
#include <optional>
#include <unordered_map>

#include "compiler/frontend/builtins.h"
#include "compiler/frontend/globals.h"
#include "compiler/frontend/sema_internal.h"

namespace shadetree::sl::sema {
namespace {

// Two definitions of one function: the same result and formals (types and output).
bool sameSignature(const FunctionDecl& a, const FunctionDecl& b) {
    if (a.returnType != b.returnType || a.params.size() != b.params.size()) return false;
    for (size_t i = 0; i < a.params.size(); ++i) {
        const Symbol& x = *a.params[i].symbol;
        const Symbol& y = *b.params[i].symbol;
        if (x.type != y.type || x.isOutput != y.isOutput) return false;
    }
    return true;
}

}  // namespace

bool isReceivedMessage(const Expr& name) {
    auto* literal = name.as<StringLiteralExpr>();
    return literal && literal->value.rfind("receive:", 0) == 0;
}

namespace {

// A bare (a, b, c): its type is whichever triple the context wants.
bool untypedTriple(const Expr& e) {
    auto* t = e.as<TupleExpr>();
    return t && t->elements.size() == 3 && t->type.isTriple();
}

class Scope {
public:
    explicit Scope(Scope* parent, FunctionDecl* function) : parent_(parent), function_(function) {}
    Scope* parent() const { return parent_; }
    FunctionDecl* function() const { return function_; }

    Symbol* findLocal(const std::string& name) const {
        auto it = vars_.find(name);
        return it == vars_.end() ? nullptr : it->second;
    }
    void add(Symbol* s) { vars_[s->name] = s; }
    // Returns the definition `f` repeats, if any (it is not added then).
    FunctionDecl* addFunction(FunctionDecl* f) {
        std::vector<FunctionDecl*>& list = functions_[f->name];
        for (FunctionDecl* previous : list)
            if (sameSignature(*previous, *f)) return previous;
        list.push_back(f);
        return nullptr;
    }
    const std::vector<FunctionDecl*>* findFunctions(const std::string& name) const {
        auto it = functions_.find(name);
        return it == functions_.end() ? nullptr : &it->second;
    }

private:
    Scope* parent_;
    FunctionDecl* function_;
    std::unordered_map<std::string, Symbol*> vars_;
    std::unordered_map<std::string, std::vector<FunctionDecl*>> functions_;
};

class TypeChecker {
public:
    TypeChecker(TranslationUnit& unit, Diagnostics& diags,
                FactsMap& facts)
        : unit_(unit), diags_(diags), builtins_(builtinTable()), facts_(facts) {}

    void run();

private:
    // ---- scopes
    void declare(Symbol* s);
    Symbol* lookup(const std::string& name, SourceLoc useLoc);
    Symbol* globalSymbol(const GlobalInfo* g);
    std::vector<FunctionDecl*> visibleFunctions(const std::string& name) const;

    // ---- declarations
    void checkFunction(FunctionDecl& f);
    void redefinedFunction(FunctionDecl& f, const FunctionDecl* previous);
    void checkVarDecl(VarDecl& v, bool isParam);
    void checkExtern(VarDecl& v);

    // ---- statements
    void checkStmt(Stmt& s);
    void checkBlock(BlockStmt& b, bool newScope);
    void checkCondition(ExprPtr& e, const char* what);
    // Checks an optional operand that must be of type `want` ("the axis of 'solar'").
    void checkOperand(ExprPtr& e, BaseType want, const std::string& what);
    void checkIlluminance(IlluminanceStmt& s);

    // ---- expressions
    Type checkExpr(ExprPtr& e, std::optional<Type> expected = std::nullopt);
    Type checkIdentifier(IdentifierExpr& e);
    Type checkIndex(IndexExpr& e);
    Type checkCall(ExprPtr& slot, CallExpr& e, std::optional<Type> expected);
    Type checkBuiltinCall(CallExpr& e, const BuiltinFunction& fn, std::optional<Type> expected);
    void checkOption(const CallExpr& e, size_t at, const BuiltinOptionSet& options);
    Type checkUserCall(CallExpr& e, const std::vector<FunctionDecl*>& candidates,
                       std::optional<Type> expected);
    Type checkUnary(UnaryExpr& e);
    Type checkBinary(BinaryExpr& e);
    Type binaryResult(BinaryOp op, Type a, Type b, SourceLoc loc);
    Type checkAssign(AssignExpr& e);
    Type checkTernary(TernaryExpr& e, std::optional<Type> expected);
    Type checkTuple(TupleExpr& e, std::optional<Type> expected);
    Type checkCast(CastExpr& e);
    Type checkArrayInit(ArrayInitExpr& e, std::optional<Type> expected);

    // Converts the expression in `slot` to `to` (inserting a ConvertExpr), or
    // reports `context` and returns false.
    bool coerce(ExprPtr& slot, Type to, const std::string& context);
    // An lvalue: a variable or an element of an array variable. Returns its symbol.
    Symbol* lvalueSymbol(Expr& e);
    bool requireLvalue(Expr& e, const char* what);
    void noteWrite(Expr& target, SourceLoc loc);
    void foldConstant(Expr& e);

    void recordRaytrace(SourceLoc loc, const std::string& what);
    void checkRecursion();
    void propagateCaptures();
    std::vector<FunctionDecl*> functionsInSourceOrder() const;

    TranslationUnit& unit_;
    Diagnostics& diags_;
    const BuiltinTable& builtins_;
    FactsMap& facts_;

    std::vector<std::unique_ptr<Scope>> scopeStack_;
    Scope* scope_ = nullptr;
    FunctionDecl* function_ = nullptr;        // innermost function being checked
    std::vector<Stmt*> loops_;                // enclosing loops of the current function
    int illuminanceDepth_ = 0;
    std::unordered_map<std::string, Symbol*> globals_;
};

void TypeChecker::declare(Symbol* s) {
    if (Symbol* previous = scope_->findLocal(s->name)) {
        // A shader body's variable named like one of its parameters: aqsl accepts it, and the
        // variable hides the parameter from there on.
        if (previous->kind == SymbolKind::ShaderParam && s->kind == SymbolKind::Local) {
            diags_.warning(s->loc, "variable " + quote(s->name) + " has the name of a parameter of shader " +
                                       quote(previous->owner ? previous->owner->name : std::string()) +
                                       "; it hides the parameter from here on (as aqsl accepts it)")
                .notes.push_back({previous->loc, "the parameter is declared here"});
            scope_->add(s);
            return;
        }
        diags_.error(s->loc, "redefinition of " + quote(s->name))
            .notes.push_back({previous->loc, "previous definition is here"});
        return;
    }
    scope_->add(s);
}

Symbol* TypeChecker::globalSymbol(const GlobalInfo* g) {
    auto it = globals_.find(std::string(g->name));
    if (it != globals_.end()) return it->second;
    auto s = std::make_unique<Symbol>();
    s->name = std::string(g->name);
    s->kind = SymbolKind::Global;
    s->type = Type::scalar(g->type);
    s->variability = g->variability;
    s->explicitVariability = true;
    s->global = g;
    Symbol* raw = s.get();
    unit_.globalSymbols.push_back(std::move(s));
    globals_[raw->name] = raw;
    return raw;
}

Symbol* TypeChecker::lookup(const std::string& name, SourceLoc) {
    for (Scope* sc = scope_; sc; sc = sc->parent()) {
        if (Symbol* s = sc->findLocal(name)) {
            // A variable of an enclosing function, used from a nested one.
            if (s->owner && function_ && s->owner != function_ && s->kind != SymbolKind::Global) {
                for (FunctionDecl* f = function_; f && f != s->owner; f = f->parent)
                    if (std::find(f->captures.begin(), f->captures.end(), s) == f->captures.end())
                        f->captures.push_back(s);
            }
            return s;
        }
    }
    if (const GlobalInfo* g = findGlobal(name)) return globalSymbol(g);
    return nullptr;
}

std::vector<FunctionDecl*> TypeChecker::visibleFunctions(const std::string& name) const {
    // The innermost scope that defines the name hides outer ones, as in C.
    for (Scope* sc = scope_; sc; sc = sc->parent())
        if (auto* list = sc->findFunctions(name)) return *list;
    return {};
}

void TypeChecker::run() {
    scopeStack_.push_back(std::make_unique<Scope>(nullptr, nullptr));
    scope_ = scopeStack_.back().get();
    // Top-level functions are visible everywhere, in any order.
    for (auto& f : unit_.functions) redefinedFunction(*f, scope_->addFunction(f.get()));
    std::unordered_map<std::string, FunctionDecl*> shaderNames;
    for (auto& s : unit_.shaders) {
        auto [it, fresh] = shaderNames.emplace(s->name, s.get());
        if (!fresh)
            diags_.error(s->loc, "redefinition of shader " + quote(s->name))
                .notes.push_back({it->second->loc, "previous definition is here"});
    }
    for (auto& f : unit_.functions) checkFunction(*f);
    for (auto& s : unit_.shaders) checkFunction(*s);
    checkRecursion();
    propagateCaptures();
}

void TypeChecker::redefinedFunction(FunctionDecl& f, const FunctionDecl* previous) {
    if (!previous) return;
    diags_.error(f.loc, "redefinition of function " + quote(f.name))
        .notes.push_back({previous->loc, "previous definition is here"});
}

void TypeChecker::checkFunction(FunctionDecl& f) {
    FunctionDecl* savedFunction = function_;
    std::vector<Stmt*> savedLoops;
    savedLoops.swap(loops_);
    int savedIlluminance = illuminanceDepth_;
    illuminanceDepth_ = 0;
    function_ = &f;
    facts_[&f];  // every function has an entry, even an empty one

    scopeStack_.push_back(std::make_unique<Scope>(scope_, &f));
    scope_ = scopeStack_.back().get();
    for (VarDecl& p : f.params) {
        if (!f.isShader && p.init) {
            diags_.error(p.init->loc, "function formal " + quote(p.symbol->name) +
                                          " cannot have a default value");
            p.init.reset();
        }
        checkVarDecl(p, true);
        if (f.isShader && !p.init)
            diags_.error(p.symbol->loc,
                         "shader parameter " + quote(p.symbol->name) + " has no default value");
        if (f.isShader && p.symbol->type.arrayLength == 0)
            diags_.error(p.symbol->loc, "shader parameter " + quote(p.symbol->name) +
                                            " must have an array length");
    }
    if (f.body) checkBlock(*f.body, false);
    scope_ = scope_->parent();

    function_ = savedFunction;
    loops_.swap(savedLoops);
    illuminanceDepth_ = savedIlluminance;
}

void TypeChecker::checkVarDecl(VarDecl& v, bool isParam) {
    Symbol& s = *v.symbol;
    if (!s.owner) s.owner = function_;
    if (s.kind == SymbolKind::Extern) {
        checkExtern(v);
        return;
    }
    if (s.type.isVoid()) {
        diags_.error(s.loc, "variable " + quote(s.name) + " declared void");
        s.type = Type::scalar(BaseType::Error);
    }
    if (s.type.arrayLength == 0 && !isParam) {
        diags_.error(s.loc, "array " + quote(s.name) + " needs a length");
        s.type.arrayLength = 1;
    }
    if (v.init) {
        // A default may use the parameters before it, so check it before
        // declaring this one (and the ones after are not declared yet).
        Type t = checkExpr(v.init, s.type);
        (void)t;
        coerce(v.init, s.type, "cannot initialize " + quote(s.name) + " of type " +
                                   typeName(s.type) + " with a value of type " + typeName(v.init->type));
        // The variable holds a value now: initialization counts as a write.
    }
    declare(&s);
}

void TypeChecker::checkExtern(VarDecl& v) {
    Symbol& s = *v.symbol;
    // An extern names a variable of an enclosing function or a global.
    Symbol* target = nullptr;
    for (Scope* sc = scope_->parent(); sc && !target; sc = sc->parent())
        target = sc->findLocal(s.name);
    if (!target)
        if (const GlobalInfo* g = findGlobal(s.name)) target = globalSymbol(g);
    if (!target) {
        diags_.error(s.loc, "extern " + quote(s.name) +
                                " does not name a variable of an enclosing function or a global");
        s.kind = SymbolKind::Local;
        declare(&s);
        return;
    }
    if (target->type != s.type && !target->type.isError() && !s.type.isError()) {
        diags_.error(s.loc, "extern " + quote(s.name) + " declared " + typeName(s.type) +
                                " but it is " + typeName(target->type))
            .notes.push_back({target->loc, "declared here"});
    }
    if (v.init) diags_.error(v.init->loc, "extern declaration " + quote(s.name) + " cannot have an initializer");
    s.target = target;
    s.variability = target->variability;
    if (target->kind != SymbolKind::Global && target->owner != function_) {
        for (FunctionDecl* f = function_; f && f != target->owner; f = f->parent)
            if (std::find(f->captures.begin(), f->captures.end(), target) == f->captures.end())
                f->captures.push_back(target);
    }
    declare(&s);
}

// ---------------------------------------------------------------- statements

void TypeChecker::checkBlock(BlockStmt& b, bool newScope) {
    if (newScope) {
        scopeStack_.push_back(std::make_unique<Scope>(scope_, function_));
        scope_ = scopeStack_.back().get();
    }
    for (StmtPtr& s : b.body) checkStmt(*s);
    if (newScope) scope_ = scope_->parent();
}

void TypeChecker::checkCondition(ExprPtr& e, const char* what) {
    Type t = checkExpr(e);
    if (!t.isFloat() && !t.isError())
        diags_.error(e->loc, std::string("the condition of ") + what + " must be a float or a relation, not " +
                                 typeName(t));
}

void TypeChecker::checkOperand(ExprPtr& e, BaseType want, const std::string& what) {
    if (!e) return;
    checkExpr(e, Type::scalar(want));
    coerce(e, Type::scalar(want), what + " must be a " + baseTypeName(want) + ", not " + typeName(e->type));
}

void TypeChecker::checkStmt(Stmt& s) {
    switch (s.kind) {
        case StmtKind::Block: checkBlock(*s.as<BlockStmt>(), true); break;
        case StmtKind::Empty: break;
        case StmtKind::Expression: checkExpr(s.as<ExprStmt>()->expr); break;
        case StmtKind::VarDecl:
            for (VarDecl& v : s.as<VarDeclStmt>()->vars) checkVarDecl(v, false);
            break;
        case StmtKind::If: {
            auto& st = *s.as<IfStmt>();
            checkCondition(st.cond, "'if'");
            checkStmt(*st.thenStmt);
            if (st.elseStmt) checkStmt(*st.elseStmt);
            break;
        }
        case StmtKind::While: {
            auto& st = *s.as<WhileStmt>();
            checkCondition(st.cond, "'while'");
            loops_.push_back(&s);
            checkStmt(*st.body);
            loops_.pop_back();
            break;
        }
        case StmtKind::For: {
            auto& st = *s.as<ForStmt>();
            // A declaration in the init belongs to the loop.
            scopeStack_.push_back(std::make_unique<Scope>(scope_, function_));
            scope_ = scopeStack_.back().get();
            if (st.init) checkStmt(*st.init);
            if (st.cond) checkCondition(st.cond, "'for'");
            if (st.step) checkExpr(st.step);
            loops_.push_back(&s);
            checkStmt(*st.body);
            loops_.pop_back();
            scope_ = scope_->parent();
            break;
        }
        case StmtKind::Break:
        case StmtKind::Continue: {
            auto& st = static_cast<LoopControlStmt&>(s);
            const char* word = s.kind == StmtKind::Break ? "break" : "continue";
            if (loops_.empty()) {
                diags_.error(s.loc, std::string("'") + word + "' outside a loop");
            } else if (st.levels > static_cast<int>(loops_.size())) {
                diags_.error(s.loc, std::string("'") + word + " " + std::to_string(st.levels) +
                                        "' is deeper than the loop nesting (" +
                                        std::to_string(loops_.size()) + ")");
            } else {
                st.targetLoop = loops_[loops_.size() - st.levels];
            }
            break;
        }
        case StmtKind::Return: {
            auto& st = *s.as<ReturnStmt>();
            st.function = function_;
            if (!function_) break;
            if (function_->isShader) {
                if (st.value) {
                    checkExpr(st.value);
                    diags_.error(st.value->loc, "a shader cannot return a value");
                }
                break;
            }
            Type want = function_->returnType;
            if (st.value) {
                checkExpr(st.value, want);
                if (want.isVoid())
                    diags_.error(st.value->loc, "void function " + quote(function_->name) +
                                                    " cannot return a value");
                else
                    coerce(st.value, want, "cannot return " + typeName(st.value->type) +
                                               " from function " + quote(function_->name) +
                                               " returning " + typeName(want));
            } else if (!want.isVoid()) {
                diags_.error(s.loc, "function " + quote(function_->name) + " must return a " +
                                        typeName(want));
            }
            break;
        }
        case StmtKind::Illuminance: checkIlluminance(*s.as<IlluminanceStmt>()); break;
        case StmtKind::Illuminate: {
            auto& st = *s.as<IlluminateStmt>();
            FunctionFacts& ff = facts_[function_];
            if (!ff.firstIlluminate.valid()) {
                ff.firstIlluminate = s.loc;
                ff.illuminateWord = "illuminate";
            }
            ff.usesIlluminate = true;
            checkOperand(st.position, BaseType::Point, "the position of 'illuminate'");
            checkOperand(st.axis, BaseType::Vector, "the axis of 'illuminate'");
            checkOperand(st.angle, BaseType::Float, "the angle of 'illuminate'");
            if (st.body) checkStmt(*st.body);
            break;
        }
        case StmtKind::Solar: {
            auto& st = *s.as<SolarStmt>();
            FunctionFacts& ff = facts_[function_];
            if (!ff.firstIlluminate.valid()) {
                ff.firstIlluminate = s.loc;
                ff.illuminateWord = "solar";
            }
            checkOperand(st.axis, BaseType::Vector, "the axis of 'solar'");
            checkOperand(st.angle, BaseType::Float, "the angle of 'solar'");
            if (st.body) checkStmt(*st.body);
            break;
        }
        case StmtKind::Gather: {
            auto& st = *s.as<GatherStmt>();
            static const BaseType shape[] = {BaseType::String, BaseType::Point, BaseType::Vector,
                                             BaseType::Float, BaseType::Float};
            for (size_t i = 0; i < st.args.size(); ++i) {
                if (i < 5) {
                    checkExpr(st.args[i], Type::scalar(shape[i]));
                    coerce(st.args[i], Type::scalar(shape[i]),
                           "argument " + std::to_string(i + 1) + " of 'gather' must be a " +
                               baseTypeName(shape[i]) + ", not " + typeName(st.args[i]->type));
                } else {
                    checkExpr(st.args[i]);
                    if ((i - 5) % 2 == 0 && !st.args[i]->type.isString() && !st.args[i]->type.isError())
                        diags_.error(st.args[i]->loc, "expected an option name (a string) in 'gather'");
                    else if ((i - 5) % 2 == 1)
                        noteWrite(*st.args[i], st.args[i]->loc);  // "surface:Ci", x: gather writes x
                }
            }
            if (st.args.size() > 5 && (st.args.size() - 5) % 2 != 0) {
                const Expr& last = *st.args.back();
                auto* name = last.as<StringLiteralExpr>();
                diags_.error(last.loc, "option " + quote(name ? name->value : exprText(last)) +
                                           " of 'gather' has no value");
            }
            recordRaytrace(s.loc, "gather");
            loops_.push_back(&s);  // `break` leaves the gather loop
            if (st.body) checkStmt(*st.body);
            loops_.pop_back();
            if (st.elseBody) checkStmt(*st.elseBody);
            break;
        }
        case StmtKind::FunctionDef: {
            auto& st = *s.as<FunctionDefStmt>();
            FunctionDecl& f = *st.function;
            if (!f.parent) f.parent = function_;
            redefinedFunction(f, scope_->addFunction(&f));
            checkFunction(f);
            break;
        }
    }
}

void TypeChecker::checkIlluminance(IlluminanceStmt& s) {
    FunctionFacts& ff = facts_[function_];
    if (!ff.firstIlluminance.valid()) ff.firstIlluminance = s.loc;
    for (ExprPtr& a : s.args) checkExpr(a);
    size_t i = 0;
    if (!s.args.empty() && s.args[0]->type.isString()) s.category = s.args[i++].get();
    size_t positional = s.args.size() - i;
    // What follows the position is an axis and angle, then "name", value pairs.
    if (positional == 0) {
        diags_.error(s.loc, "'illuminance' needs a position");
    } else {
        ExprPtr& pos = s.args[i];
        coerce(pos, Type::scalar(BaseType::Point), "the position of 'illuminance' must be a point, not " +
                                                       typeName(pos->type));
        s.position = pos.get();
        ++i;
        // A string after the position starts the messages; anything else is an axis.
        if (positional == 2 && !s.args[i]->type.isString()) {
            diags_.error(s.args[i]->loc, "'illuminance' takes an axis and an angle together");
            i = s.args.size();
        } else if (positional >= 3 && !s.args[i]->type.isString()) {
            coerce(s.args[i], Type::scalar(BaseType::Vector),
                   "the axis of 'illuminance' must be a vector, not " + typeName(s.args[i]->type));
            coerce(s.args[i + 1], Type::scalar(BaseType::Float),
                   "the angle of 'illuminance' must be a float, not " + typeName(s.args[i + 1]->type));
            s.axis = s.args[i].get();
            s.angle = s.args[i + 1].get();
            i += 2;
        }
        s.firstMessageArg = i;
        for (size_t k = i; k < s.args.size(); k += 2) {
            if (!s.args[k]->type.isString() && !s.args[k]->type.isError())
                diags_.error(s.args[k]->loc, "expected a message name (a string) in 'illuminance'");
            if (k + 1 >= s.args.size())
                diags_.error(s.args[k]->loc, "message of 'illuminance' has no value");
            else if (isReceivedMessage(*s.args[k]) &&
                     requireLvalue(*s.args[k + 1], "the value of a \"receive:\" message"))
                noteWrite(*s.args[k + 1], s.args[k + 1]->loc);  // the light loop writes it
        }
    }
    ++illuminanceDepth_;
    loops_.push_back(&s);
    if (s.body) checkStmt(*s.body);
    loops_.pop_back();
    --illuminanceDepth_;
}

// ---------------------------------------------------------------- expressions

bool TypeChecker::coerce(ExprPtr& slot, Type to, const std::string& context) {
    if (untypedTriple(*slot) && to.isTriple()) slot->type = to;  // (a, b, c) takes the type wanted
    Type from = slot->type;
    Conversion c = conversion(from, to);
    if (c == Conversion::None) {
        diags_.error(slot->loc, context);
        return false;
    }
    if (c == Conversion::Exact || from.isError() || to.isError()) return true;
    SourceLoc loc = slot->loc;
    auto conv = std::make_unique<ConvertExpr>(loc, std::move(slot));
    conv->type = to;
    conv->isConstant = conv->operand->isConstant;
    conv->constantValue = conv->operand->constantValue;
    slot = std::move(conv);
    return true;
}

Symbol* TypeChecker::lvalueSymbol(Expr& e) {
    if (auto* id = e.as<IdentifierExpr>()) return id->symbol;
    if (auto* ix = e.as<IndexExpr>()) return lvalueSymbol(*ix->base);
    return nullptr;
}

bool TypeChecker::requireLvalue(Expr& e, const char* what) {
    if (e.type.isError()) return false;
    bool isVariable = e.as<IdentifierExpr>() ||
                      (e.as<IndexExpr>() && e.as<IndexExpr>()->base->type.isArray());
    Symbol* s = lvalueSymbol(e);
    if (!isVariable || !s) {
        diags_.error(e.loc, std::string(what) + " is not a variable");
        return false;
    }
    Symbol* r = s->resolved();
    if (r->kind == SymbolKind::FunctionFormal && !r->isOutput) {
        diags_.error(e.loc, "cannot assign to formal " + quote(r->name) + ": it is not declared output")
            .notes.push_back({r->loc, "declared here"});
        return false;
    }
    return true;
}

void TypeChecker::noteWrite(Expr& target, SourceLoc loc) {
    Symbol* s = lvalueSymbol(target);
    if (!s) return;
    Symbol* r = s->resolved();
    r->written = true;
    if (r->kind == SymbolKind::Global)
        facts_[function_].globals.push_back({r, loc, true, illuminanceDepth_ > 0});
}

void TypeChecker::foldConstant(Expr& e) {
    auto constant = [](const Expr* x) { return x && x->isConstant && x->type.isFloat(); };
    if (auto* u = e.as<UnaryExpr>()) {
        if (constant(u->operand.get()) && e.type.isFloat()) {
            e.isConstant = true;
            e.constantValue = u->op == UnaryOp::Negate ? -u->operand->constantValue
                                                       : (u->operand->constantValue == 0 ? 1 : 0);
        }
    } else if (auto* b = e.as<BinaryExpr>()) {
        if (constant(b->lhs.get()) && constant(b->rhs.get()) && e.type.isFloat()) {
            double x = b->lhs->constantValue, y = b->rhs->constantValue;
            std::optional<double> r;
            switch (b->op) {
                case BinaryOp::Add: r = x + y; break;
                case BinaryOp::Sub: r = x - y; break;
                case BinaryOp::Mul: r = x * y; break;
                case BinaryOp::Div: if (y != 0) r = x / y; break;
                default: break;
            }
            if (r) {
                e.isConstant = true;
                e.constantValue = *r;
            }
        }
    }
}

Type TypeChecker::checkExpr(ExprPtr& slot, std::optional<Type> expected) {
    Expr& e = *slot;
    Type t;
    switch (e.kind) {
        case ExprKind::FloatLiteral:
            t = Type::scalar(BaseType::Float);
            e.isConstant = true;
            e.constantValue = e.as<FloatLiteralExpr>()->value;
            break;
        case ExprKind::StringLiteral: t = Type::scalar(BaseType::String); e.isConstant = true; break;
        case ExprKind::Identifier: t = checkIdentifier(*e.as<IdentifierExpr>()); break;
        case ExprKind::Index: t = checkIndex(*e.as<IndexExpr>()); break;
        case ExprKind::Call: return checkCall(slot, *e.as<CallExpr>(), expected);
        case ExprKind::Unary: t = checkUnary(*e.as<UnaryExpr>()); break;
        case ExprKind::Binary: t = checkBinary(*e.as<BinaryExpr>()); break;
        case ExprKind::Assign: t = checkAssign(*e.as<AssignExpr>()); break;
        case ExprKind::Ternary: t = checkTernary(*e.as<TernaryExpr>(), expected); break;
        case ExprKind::Tuple: t = checkTuple(*e.as<TupleExpr>(), expected); break;
        case ExprKind::ArrayInit: t = checkArrayInit(*e.as<ArrayInitExpr>(), expected); break;
        case ExprKind::Cast: t = checkCast(*e.as<CastExpr>()); break;
        case ExprKind::Convert: t = e.type; break;  // already checked
    }
    e.type = t;
    foldConstant(e);
    return t;
}

Type TypeChecker::checkIdentifier(IdentifierExpr& e) {
    Symbol* s = lookup(e.name, e.loc);
    if (!s) {
        if (const BuiltinConstant* c = builtins_.findConstant(e.name)) {
            e.isConstant = true;
            e.constantValue = c->value;
            return Type::scalar(BaseType::Float);
        }
        if (!visibleFunctions(e.name).empty() || builtins_.find(e.name))
            diags_.error(e.loc, quote(e.name) + " is a function; call it with (...)");
        else
            diags_.error(e.loc, "use of undeclared identifier " + quote(e.name));
        return Type::scalar(BaseType::Error);
    }
    e.symbol = s;
    Symbol* r = s->resolved();
    r->uses.push_back(&e);
    if (r != s) s->uses.push_back(&e);
    if (r->kind == SymbolKind::Global)
        facts_[function_].globals.push_back({r, e.loc, false, illuminanceDepth_ > 0});
    return r->type;
}

Type TypeChecker::checkIndex(IndexExpr& e) {
    Type base = checkExpr(e.base);
    Type index = checkExpr(e.index, Type::scalar(BaseType::Float));
    if (!index.isFloat() && !index.isError())
        diags_.error(e.index->loc, "array index must be a float, not " + typeName(index));
    if (base.isError()) return base;
    if (base.isString()) return base;  // texture channel: "map"[1]; checked by the call
    if (!base.isArray()) {
        diags_.error(e.loc, "subscripted value of type " + typeName(base) + " is not an array");
        return Type::scalar(BaseType::Error);
    }
    if (e.index->isConstant && index.isFloat()) {
        double i = e.index->constantValue;
        if (i < 0 || (base.arrayLength > 0 && i >= base.arrayLength)) {
            std::string name = "the array";
            if (Symbol* s = lvalueSymbol(*e.base)) name = quote(s->name);
            char buf[64];
            std::snprintf(buf, sizeof buf, "%g", i);
            diags_.error(e.index->loc, std::string("array index ") + buf + " is out of range for " + name +
                                           " (" + typeName(base) + ")");
        }
    }
    return base.element();
}

Type TypeChecker::checkCall(ExprPtr& slot, CallExpr& e, std::optional<Type> expected) {
    std::vector<FunctionDecl*> user = visibleFunctions(e.name);
    const BuiltinFunction* builtin = builtins_.find(e.name);
    if (user.empty() && !builtin) {
        for (ExprPtr& a : e.args) checkExpr(a);
        if (lookup(e.name, e.loc))
            diags_.error(e.loc, quote(e.name) + " is a variable, not a function");
        else
            diags_.error(e.loc, "call to undeclared function " + quote(e.name));
        e.type = Type::scalar(BaseType::Error);
        return e.type;
    }
    Type t = !user.empty() ? checkUserCall(e, user, expected) : checkBuiltinCall(e, *builtin, expected);
    slot->type = t;
    (void)slot;
    return t;
}

// Ranks how well an argument list fits a parameter list; nullopt if it does not.
struct Fit {
    int cost = 0;
    int resultRank = 0;
};

int resultRank(Type result, std::optional<Type> expected) {
    if (!expected) return 0;
    Conversion c = conversion(result, *expected);
    if (c == Conversion::Exact) return 0;
    if (c != Conversion::None) return 1;
    return 2;
}

// The "name", value pair of a `params` built-in at argument `at`: a name the function does not
// know, or a value of the wrong type, is ignored with a warning.
void TypeChecker::checkOption(const CallExpr& e, size_t at, const BuiltinOptionSet& options) {
    auto* name = e.args[at]->as<StringLiteralExpr>();
    if (!name) {
        diags_.warning(e.args[at]->loc, "the option name of " + quote(e.name) +
                                            " is not a literal string; the option is ignored");
        return;
    }
    const BuiltinOption* option = options.find(name->value);
    if (!option) {
        diags_.warning(name->loc, "unknown option " + quote(name->value) + " of " + quote(e.name) + " (ignored)");
        return;
    }
    if (at + 1 >= e.args.size()) return;
    if (!option->takes(e.args[at + 1]->type))
        diags_.warning(e.args[at + 1]->loc, "option \"" + name->value + "\" takes a " + typeName(Type::scalar(option->type)) +
                                                "; it is ignored");
}

Type TypeChecker::checkBuiltinCall(CallExpr& e, const BuiltinFunction& fn, std::optional<Type> expected) {
    // The arguments are typed first, with no expectation: RSL chooses the
    // overload from them and from the type the call's context wants.
    for (ExprPtr& a : e.args) checkExpr(a);
    for (ExprPtr& a : e.args)
        if (a->type.isError()) return Type::scalar(BaseType::Error);

    if (fn.has(kTextureName) && !e.args.empty()) {
        if (auto* ix = e.args[0]->as<IndexExpr>(); ix && !ix->base->type.isString()) {
            diags_.error(ix->loc, "a texture channel follows a texture name (a string)");
            return Type::scalar(BaseType::Error);
        }
    }

    const BuiltinOverload* best = nullptr;
    Fit bestFit;
    bool ambiguous = false;
    for (const BuiltinOverload& o : fn.overloads) {
        size_t fixed = o.params.size();
        size_t n = e.args.size();
        if (n < fixed) continue;
        if (o.rest == Rest::None && n != fixed) continue;
        if (o.rest == Rest::Pairs && (n - fixed) % 2 != 0) continue;
        Fit fit;
        bool ok = true;
        for (size_t i = 0; i < fixed && ok; ++i) {
            const BuiltinParam& p = o.params[i];
            Type a = e.args[i]->type;
            if (p.anyType) continue;
            if (p.isOutput) {
                ok = a == p.type || (a.isPointLike() && p.type.isPointLike());
                fit.cost += a == p.type ? 0 : 1;
                continue;
            }
            Conversion c = untypedTriple(*e.args[i]) && p.type.isTriple() ? Conversion::PointLike
                                                                           : conversion(a, p.type);
            if (c == Conversion::None) ok = false;
            else fit.cost += static_cast<int>(c);
        }
        for (size_t i = fixed; i < n && ok; ++i) {
            Type a = e.args[i]->type;
            if (o.rest == Rest::SameType) {
                Conversion c = conversion(a, o.params.back().type);
                if (c == Conversion::None) ok = false;
                else fit.cost += static_cast<int>(c);
            } else if (o.rest == Rest::Pairs && (i - fixed) % 2 == 0) {
                ok = a.isString();
            }
        }
        if (!ok) continue;
        fit.resultRank = resultRank(o.result, expected);
        if (!best || fit.cost < bestFit.cost ||
            (fit.cost == bestFit.cost && fit.resultRank < bestFit.resultRank)) {
            best = &o;
            bestFit = fit;
            ambiguous = false;
        } else if (fit.cost == bestFit.cost && fit.resultRank == bestFit.resultRank &&
                   o.result == best->result) {
            ambiguous = false;  // same result: the table's order decides
        }
    }
    (void)ambiguous;
    if (!best) {
        std::string args;
        for (size_t i = 0; i < e.args.size(); ++i)
            args += (i ? ", " : "") + typeName(e.args[i]->type);
        Diagnostic& d = diags_.error(e.loc, "no matching call to " + quote(fn.name) + " with arguments (" +
                                                args + ")");
        size_t shown = 0;
        for (const BuiltinOverload& o : fn.overloads) {
            if (++shown > 6) {
                d.notes.push_back({SourceLoc{}, std::to_string(fn.overloads.size() - 6) + " more candidates"});
                break;
            }
            d.notes.push_back({SourceLoc{}, "candidate: " + o.signature});
        }
        return Type::scalar(BaseType::Error);
    }
    e.builtin = best;
    for (size_t i = 0; i < e.args.size(); ++i) {
        if (i < best->params.size()) {
            const BuiltinParam& p = best->params[i];
            if (p.isOutput) {
                if (requireLvalue(*e.args[i], ("output argument " + std::to_string(i + 1) + " of " +
                                               quote(fn.name)).c_str()))
                    noteWrite(*e.args[i], e.args[i]->loc);
                continue;
            }
            if (!p.anyType)
                coerce(e.args[i], p.type, "cannot convert argument " + std::to_string(i + 1));
        } else if (best->rest == Rest::SameType) {
            coerce(e.args[i], best->params.back().type, "cannot convert argument " + std::to_string(i + 1));
        } else if (best->rest == Rest::Pairs && (i - best->params.size()) % 2 == 0 &&
                   fn.options) {  // texture3d/bake3d pairs name channels instead
            checkOption(e, i, *fn.options);
        }
    }
    // More values than the prelude holds (kMaxBuiltinArray): a list is an error, an array uses its
    // first ones. Said here, so that a front-end check (sl2glsl --check) says it too.
    const std::string limit = std::to_string(kMaxBuiltinArray);
    if (best->rest == Rest::SameType && fn.id == BuiltinId::spline &&
        e.args.size() > best->params.size() - 4 + size_t(kMaxBuiltinArray))
        diags_.error(e.loc, quote(fn.name) + " takes at most " + limit + " values here");
    for (size_t i = 0; i < e.args.size() && i < best->params.size(); ++i)
        if (best->params[i].type.isArray() && e.args[i]->type.arrayLength > kMaxBuiltinArray)
            diags_.warning(e.args[i]->loc, "only the first " + limit + " values of the array are used");
    if (fn.has(kRaytrace)) recordRaytrace(e.loc, fn.name);
    if (fn.has(kSurfaceOnly)) facts_[function_].surfaceOnlyCalls.push_back({e.loc, fn.name});
    if (fn.id == BuiltinId::environment && !e.args.empty())
        if (auto* name = e.args[0]->as<StringLiteralExpr>(); name && name->value == "raytrace")
            recordRaytrace(e.loc, "environment(\"raytrace\")");
    if (fn.has(kLightLoopOnly) && illuminanceDepth_ == 0 && function_ && function_->isShader)
        diags_.error(e.loc, quote(fn.name) + " is only allowed inside an illuminance loop");
    // Globals the function reads without being passed them.
    if (!best->implicitGlobals.empty()) {
        size_t start = 0;
        const std::string& g = best->implicitGlobals;
        while (start < g.size()) {
            size_t end = g.find(' ', start);
            if (end == std::string::npos) end = g.size();
            if (end > start)
                if (const GlobalInfo* info = findGlobal(std::string_view(g).substr(start, end - start)))
                    facts_[function_].globals.push_back({globalSymbol(info), e.loc, false, true});
            start = end + 1;
        }
    }
    return best->result;
}

Type TypeChecker::checkUserCall(CallExpr& e, const std::vector<FunctionDecl*>& candidates,
                                std::optional<Type> expected) {
    for (ExprPtr& a : e.args) checkExpr(a);
    for (ExprPtr& a : e.args)
        if (a->type.isError()) return Type::scalar(BaseType::Error);
    FunctionDecl* best = nullptr;
    Fit bestFit;
    for (FunctionDecl* f : candidates) {
        if (f->params.size() != e.args.size()) continue;
        Fit fit;
        bool ok = true;
        for (size_t i = 0; i < e.args.size() && ok; ++i) {
            Type want = f->params[i].symbol->type;
            Conversion c = untypedTriple(*e.args[i]) && want.isTriple() ? Conversion::PointLike
                                                                        : conversion(e.args[i]->type, want);
            if (c == Conversion::None || (f->params[i].symbol->isOutput && c == Conversion::FloatToTriple))
                ok = false;
            else
                fit.cost += static_cast<int>(c);
        }
        if (!ok) continue;
        fit.resultRank = resultRank(f->returnType, expected);
        if (!best || fit.cost < bestFit.cost ||
            (fit.cost == bestFit.cost && fit.resultRank < bestFit.resultRank)) {
            best = f;
            bestFit = fit;
        }
    }
    if (!best) {
        // A built-in of the same name is still reachable when no user overload fits.
        if (const BuiltinFunction* b = builtins_.find(e.name)) return checkBuiltinCall(e, *b, expected);
        if (candidates.size() == 1) {
            FunctionDecl* f = candidates[0];
            Diagnostic* d = nullptr;
            if (f->params.size() != e.args.size()) {
                d = &diags_.error(e.loc, std::string(e.args.size() > f->params.size() ? "too many" : "too few") +
                                             " arguments to function " + quote(f->name) + " (expected " +
                                             std::to_string(f->params.size()) + ", got " +
                                             std::to_string(e.args.size()) + ")");
            } else {
                for (size_t i = 0; i < e.args.size(); ++i) {
                    Type want = f->params[i].symbol->type;
                    if (!convertible(e.args[i]->type, want)) {
                        d = &diags_.error(e.args[i]->loc, "cannot convert argument " + std::to_string(i + 1) +
                                                              " of " + quote(f->name) + " from " +
                                                              typeName(e.args[i]->type) + " to " + typeName(want));
                        break;
                    }
                    if (f->params[i].symbol->isOutput &&
                        conversion(e.args[i]->type, want) == Conversion::FloatToTriple) {
                        d = &diags_.error(e.args[i]->loc, "output argument " + std::to_string(i + 1) + " of " +
                                                              quote(f->name) + " must be a " + typeName(want) +
                                                              ", not a " + typeName(e.args[i]->type));
                        break;
                    }
                }
                if (!d)
                    d = &diags_.error(e.loc, "an output argument of " + quote(f->name) +
                                                 " must have the formal's exact type");
            }
            d->notes.push_back({f->loc, quote(f->name) + " is defined here"});
        } else {
            Diagnostic& d = diags_.error(e.loc, "no matching call to function " + quote(e.name));
            for (FunctionDecl* f : candidates) d.notes.push_back({f->loc, "candidate defined here"});
        }
        return Type::scalar(BaseType::Error);
    }
    e.function = best;
    facts_[function_].calls.push_back({&e, best});
    if (function_ && std::find(function_->callees.begin(), function_->callees.end(), best) == function_->callees.end())
        function_->callees.push_back(best);
    for (size_t i = 0; i < e.args.size(); ++i) {
        const Symbol& formal = *best->params[i].symbol;
        if (formal.isOutput) {
            if (requireLvalue(*e.args[i], ("output argument " + std::to_string(i + 1) + " of " +
                                           quote(best->name)).c_str()))
                noteWrite(*e.args[i], e.args[i]->loc);
        } else {
            coerce(e.args[i], formal.type, "cannot convert argument " + std::to_string(i + 1));
        }
    }
    return best->returnType;
}

Type TypeChecker::checkUnary(UnaryExpr& e) {
    Type t = checkExpr(e.operand);
    if (t.isError()) return t;
    if (e.op == UnaryOp::Negate) {
        if (t.isNumeric() || t.isMatrix()) return t;
        diags_.error(e.loc, "invalid operand to unary '-' (" + typeName(t) + ")");
    } else {
        if (t.isFloat()) return t;
        diags_.error(e.loc, "invalid operand to '!' (" + typeName(t) + "); it takes a float or a relation");
    }
    return Type::scalar(BaseType::Error);
}

Type TypeChecker::binaryResult(BinaryOp op, Type a, Type b, SourceLoc loc) {
    if (a.isError() || b.isError()) return Type::scalar(BaseType::Error);
    auto invalid = [&]() {
        diags_.error(loc, std::string("invalid operands to binary '") + binaryOpText(op) + "' (" +
                              typeName(a) + " and " + typeName(b) + ")");
        return Type::scalar(BaseType::Error);
    };
    // The triple two triples (or a float and a triple) combine to.
    auto tripleOf = [&](Type x, Type y) -> std::optional<Type> {
        if (x.isFloat() && y.isTriple()) return y;
        if (y.isFloat() && x.isTriple()) return x;
        if (!x.isTriple() || !y.isTriple()) return std::nullopt;
        if (x.base == y.base) return x;
        if (x.isPointLike() && y.isPointLike())
            return Type::scalar(x.base == BaseType::Point || y.base == BaseType::Point ? BaseType::Point
                                                                                     : BaseType::Vector);
        return std::nullopt;
    };
    switch (op) {
        case BinaryOp::Add:
        case BinaryOp::Sub:
        case BinaryOp::Mul:
        case BinaryOp::Div:
            if (a.isFloat() && b.isFloat()) return a;
            if (a.isMatrix() || b.isMatrix()) {
                if ((op == BinaryOp::Mul || op == BinaryOp::Div) &&
                    ((a.isMatrix() && (b.isMatrix() || b.isFloat())) || (a.isFloat() && b.isMatrix())))
                    return Type::scalar(BaseType::Matrix);
                if ((op == BinaryOp::Add || op == BinaryOp::Sub) && a.isMatrix() && b.isMatrix())
                    return a;
                return invalid();
            }
            if (auto t = tripleOf(a, b)) {
                if (op == BinaryOp::Sub && a.base == BaseType::Point && b.base == BaseType::Point)
                    return Type::scalar(BaseType::Vector);  // point - point is a vector
                return *t;
            }
            return invalid();
        case BinaryOp::Dot:
            if (a.isTriple() && b.isTriple() && convertible(a, b)) return Type::scalar(BaseType::Float);
            return invalid();
        case BinaryOp::Cross:
            if (a.isPointLike() && b.isPointLike())
                return Type::scalar(a.base == b.base ? a.base : BaseType::Vector);
            return invalid();
        case BinaryOp::Lt:
        case BinaryOp::Le:
        case BinaryOp::Gt:
        case BinaryOp::Ge:
            if (a.isFloat() && b.isFloat()) return a;
            return invalid();
        case BinaryOp::Eq:
        case BinaryOp::Ne:
            if (a.isString() && b.isString()) return Type::scalar(BaseType::Float);
            if (a.isMatrix() && b.isMatrix()) return Type::scalar(BaseType::Float);
            if ((a.isNumeric() && b.isNumeric() && tripleOf(a, b)) || (a.isFloat() && b.isFloat()))
                return Type::scalar(BaseType::Float);
            return invalid();
        case BinaryOp::And:
        case BinaryOp::Or:
            if (a.isFloat() && b.isFloat()) return a;
            return invalid();
    }
    return invalid();
}

Type TypeChecker::checkBinary(BinaryExpr& e) {
    Type a = checkExpr(e.lhs);
    Type b = checkExpr(e.rhs);
    Type r = binaryResult(e.op, a, b, e.loc);
    if (r.isError()) return r;
    // Make the promotion explicit for the back end: both sides of triple
    // arithmetic have the triple's type (a matrix keeps its float).
    bool arithmetic = e.op == BinaryOp::Add || e.op == BinaryOp::Sub || e.op == BinaryOp::Mul ||
                      e.op == BinaryOp::Div;
    if (arithmetic && r.isTriple()) {
        Type operand = r;
        if (e.op == BinaryOp::Sub && a.base == BaseType::Point && b.base == BaseType::Point) operand = a;
        if (a.isFloat() || a.isPointLike()) coerce(e.lhs, a.isFloat() ? operand : a, "");
        if (b.isFloat()) coerce(e.rhs, operand, "");
    } else if ((e.op == BinaryOp::Eq || e.op == BinaryOp::Ne) && (a.isFloat() != b.isFloat())) {
        if (a.isFloat()) coerce(e.lhs, b, "");
        else coerce(e.rhs, a, "");
    }
    return r;
}

Type TypeChecker::checkAssign(AssignExpr& e) {
    std::vector<GlobalAccess>& accesses = facts_[function_].globals;
    size_t before = accesses.size();
    Type target = checkExpr(e.target);
    // `G = x` only writes the global G; `G += x` reads it too.
    if (e.op == AssignOp::Assign && e.target->as<IdentifierExpr>() && accesses.size() == before + 1)
        accesses.pop_back();
    Type value = checkExpr(e.value, target.isError() ? std::nullopt : std::optional<Type>(target));
    if (target.isError() || value.isError()) return Type::scalar(BaseType::Error);
    if (!requireLvalue(*e.target, "the left side of an assignment")) return Type::scalar(BaseType::Error);
    if (Symbol* s = lvalueSymbol(*e.target); s && s->resolved()->kind == SymbolKind::Global) {
        // Globals that are never writable are caught here; per shader type in pass 2.
        if (s->resolved()->global->writableIn == 0)
            diags_.error(e.target->loc, "cannot assign to " + quote(s->name) + ": it is read-only");
    }
    if (e.op != AssignOp::Assign) {
        static const BinaryOp ops[] = {BinaryOp::Add, BinaryOp::Add, BinaryOp::Sub, BinaryOp::Mul,
                                       BinaryOp::Div};
        Type r = binaryResult(ops[static_cast<int>(e.op)], target, value, e.loc);
        if (r.isError()) return r;
        if (!convertible(r, target)) {
            diags_.error(e.loc, std::string("cannot assign the ") + typeName(r) + " result of '" +
                                    assignOpText(e.op) + "' to " + typeName(target));
            return Type::scalar(BaseType::Error);
        }
        if (value.isFloat() && !target.isFloat() && !target.isMatrix()) coerce(e.value, target, "");
    } else {
        coerce(e.value, target, "cannot assign " + typeName(value) + " to " + typeName(target));
    }
    noteWrite(*e.target, e.target->loc);
    return target;
}

Type TypeChecker::checkTernary(TernaryExpr& e, std::optional<Type> expected) {
    checkCondition(e.cond, "'?:'");
    Type a = checkExpr(e.thenExpr, expected);
    Type b = checkExpr(e.elseExpr, expected);
    if (a.isError() || b.isError()) return Type::scalar(BaseType::Error);
    if (a == b) return a;
    // The branches meet at the wider type: float promotes, point-likes mix.
    Type r = conversion(a, b) != Conversion::None && !(a.isTriple() && b.isFloat()) ? b : a;
    if (untypedTriple(*e.thenExpr) && b.isTriple()) r = b;  // a bare (x, y, z) takes the other side's type
    auto fits = [&](const ExprPtr& x) { return (untypedTriple(*x) && r.isTriple()) || convertible(x->type, r); };
    if (!fits(e.thenExpr) || !fits(e.elseExpr)) {
        diags_.error(e.loc, "the branches of '?:' have incompatible types (" + typeName(a) + " and " +
                                typeName(b) + ")");
        return Type::scalar(BaseType::Error);
    }
    coerce(e.thenExpr, r, "");
    coerce(e.elseExpr, r, "");
    return r;
}

Type TypeChecker::checkTuple(TupleExpr& e, std::optional<Type> expected) {
    for (ExprPtr& x : e.elements) {
        checkExpr(x, Type::scalar(BaseType::Float));
        coerce(x, Type::scalar(BaseType::Float),
               "a component of a tuple must be a float, not " + typeName(x->type));
    }
    if (e.elements.size() == 3) {
        if (expected && expected->isTriple()) return *expected;
        return Type::scalar(BaseType::Point);
    }
    if (e.elements.size() == 16) return Type::scalar(BaseType::Matrix);
    diags_.error(e.loc, "a tuple has 3 components (a triple) or 16 (a matrix), not " +
                            std::to_string(e.elements.size()));
    return Type::scalar(BaseType::Error);
}

Type TypeChecker::checkArrayInit(ArrayInitExpr& e, std::optional<Type> expected) {
    if (!expected || !expected->isArray()) {
        for (ExprPtr& x : e.elements) checkExpr(x);
        diags_.error(e.loc, "an initializer list {...} can only initialize an array");
        return Type::scalar(BaseType::Error);
    }
    Type element = expected->element();
    for (ExprPtr& x : e.elements) {
        checkExpr(x, element);
        coerce(x, element, "cannot convert " + typeName(x->type) + " to " + typeName(element) +
                               " in an array initializer");
    }
    int n = static_cast<int>(e.elements.size());
    if (expected->arrayLength > 0 && n != expected->arrayLength) {
        diags_.error(e.loc, "array initializer has " + std::to_string(n) + " elements, the array " +
                                std::to_string(expected->arrayLength));
    }
    return Type::array(element.base, expected->arrayLength > 0 ? expected->arrayLength : n);
}

Type TypeChecker::checkCast(CastExpr& e) {
    Type target = Type::scalar(e.target);
    Type t = checkExpr(e.operand, target);
    if (!e.space.empty()) {
        if (e.target == BaseType::Color) {
            if (!colorSpaceNamed(e.space))
                diags_.error(e.spaceLoc, "unknown color space " + quote(e.space) +
                                             " (rgb, hsv, hsl, XYZ, xyY or YIQ)");
        } else if (!target.isPointLike() && !target.isMatrix()) {
            diags_.error(e.spaceLoc, std::string("a ") + baseTypeName(e.target) + " cast cannot name a space");
        }
    }
    if (t.isError()) return t;
    if (conversion(t, target) != Conversion::None) {
        coerce(e.operand, target, "");
        return target;
    }
    // An explicit cast between triples re-labels the three components.
    if (t.isTriple() && target.isTriple()) return target;
    diags_.error(e.loc, "cannot cast " + typeName(t) + " to " + typeName(target));
    return Type::scalar(BaseType::Error);
}

void TypeChecker::recordRaytrace(SourceLoc loc, const std::string& what) {
    FunctionFacts& ff = facts_[function_];
    if (function_) function_->usesRaytracing = true;
    if (!ff.firstRaytrace.valid()) {
        ff.firstRaytrace = loc;
        ff.raytraceWhat = what;
    }
}

void TypeChecker::checkRecursion() {
    // Depth-first search over the call graph; a back edge is a cycle.
    std::unordered_map<const FunctionDecl*, int> state;  // 0 new, 1 on stack, 2 done
    std::vector<std::pair<FunctionDecl*, CallExpr*>> path;
    std::function<void(FunctionDecl*)> visit = [&](FunctionDecl* f) {
        state[f] = 1;
        for (const CallSite& c : facts_[f].calls) {
            int st = state[c.callee];
            if (st == 1) {
                Diagnostic& d = diags_.error(c.call->loc, c.callee == f
                                                              ? "recursive call to " + quote(f->name) +
                                                                    " (RSL forbids recursion)"
                                                              : "call to " + quote(c.callee->name) +
                                                                    " makes a recursive cycle (RSL forbids recursion)");
                for (auto it = path.rbegin(); it != path.rend() && c.callee != f; ++it) {
                    d.notes.push_back({it->second->loc, quote(it->first->name) + " calls " +
                                                            quote(it->second->name) + " here"});
                    if (it->first == c.callee) break;
                }
            } else if (st == 0) {
                path.push_back({f, c.call});
                visit(c.callee);
                path.pop_back();
            }
        }
        state[f] = 2;
    };
    for (FunctionDecl* f : functionsInSourceOrder())
        if (state[f] == 0) visit(f);
}

std::vector<FunctionDecl*> TypeChecker::functionsInSourceOrder() const {
    std::vector<FunctionDecl*> all;
    for (auto& [f, facts] : facts_) all.push_back(const_cast<FunctionDecl*>(f));
    std::sort(all.begin(), all.end(), [](FunctionDecl* a, FunctionDecl* b) {
        if (a->loc.file != b->loc.file) return a->loc.file < b->loc.file;
        return a->loc.line != b->loc.line ? a->loc.line < b->loc.line : a->loc.column < b->loc.column;
    });
    return all;
}

// A nested function passes its callees' captures along: a variable a callee captures that is not
// the caller's own (nor of the functions between it and the variable's owner) is captured by them
// too, until nothing changes. In source order, so the generated signatures are the same every run.
void TypeChecker::propagateCaptures() {
    const std::vector<FunctionDecl*> all = functionsInSourceOrder();
    for (bool changed = true; changed;) {
        changed = false;
        for (FunctionDecl* g : all)
            for (FunctionDecl* f : g->callees)
                for (size_t k = 0; k < f->captures.size(); ++k) {
                    Symbol* c = f->captures[k];
                    FunctionDecl* owner = g;
                    while (owner && owner != c->owner) owner = owner->parent;
                    if (!owner) continue;  // not a variable g can reach (checked elsewhere)
                    for (FunctionDecl* h = g; h != c->owner; h = h->parent)
                        if (std::find(h->captures.begin(), h->captures.end(), c) == h->captures.end()) {
                            h->captures.push_back(c);
                            changed = true;
                        }
                }
    }
}

}  // namespace

void checkNamesAndTypes(TranslationUnit& unit, Diagnostics& diags, FactsMap& facts) {
    TypeChecker(unit, diags, facts).run();
}

}  // namespace shadetree::sl::sema
