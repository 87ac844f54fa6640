// Recursive descent over the token vector, one function per grammar rule.
//
// Locations: every node is located at its first token, except binary,
// assignment and ternary nodes, which are located at their operator, so that
// a type error points at the operator as clang's do. A call is located at the
// function name, a cast at its type name, a tuple at its '('.
//
// Recovery: a failed rule reports one error and returns null; the statement
// (or parameter, or top-level definition) around it skips to a point where
// parsing can resume: the next `;` (consumed) or a `}` that closes the
// enclosing block (not consumed). Only one error is reported per token, so
// the callers that unwind past the same bad token stay silent.
//
// Nesting depth is bounded (statements, expressions, and chains such as
// `a + b + c ...` that build deep trees) so that neither this parser nor the
// phases that walk the tree can run out of stack.
#include "compiler/frontend/parser.h"

#include <cmath>
#include <cstdint>
#include <string_view>

namespace shadetree::sl {

namespace {

constexpr int kMaxDepth = 256;
constexpr int kMaxErrors = 100;
constexpr int kMaxArrayLength = 1 << 20;

using TK = TokenKind;

bool isTypeKeyword(TK k) {
    switch (k) {
        case TK::KwFloat: case TK::KwString: case TK::KwColor: case TK::KwPoint:
        case TK::KwVector: case TK::KwNormal: case TK::KwMatrix:
            return true;
        default:
            return false;
    }
}

bool isShaderKeyword(TK k) {
    switch (k) {
        case TK::KwSurface: case TK::KwLight: case TK::KwDisplacement: case TK::KwVolume:
        case TK::KwImager: case TK::KwTransformation:
            return true;
        default:
            return false;
    }
}

bool isQualifier(TK k) {
    return k == TK::KwUniform || k == TK::KwVarying || k == TK::KwOutput || k == TK::KwExtern;
}

bool isKeyword(TK k) { return k >= TK::KwFloat && k <= TK::KwGather; }

BaseType baseTypeOf(TK k) {
    switch (k) {
        case TK::KwFloat: return BaseType::Float;
        case TK::KwString: return BaseType::String;
        case TK::KwColor: return BaseType::Color;
        case TK::KwPoint: return BaseType::Point;
        case TK::KwVector: return BaseType::Vector;
        case TK::KwNormal: return BaseType::Normal;
        case TK::KwMatrix: return BaseType::Matrix;
        case TK::KwVoid: return BaseType::Void;
        default: return BaseType::Error;
    }
}

ShaderType shaderTypeOf(TK k) {
    switch (k) {
        case TK::KwLight: return ShaderType::Light;
        case TK::KwDisplacement: return ShaderType::Displacement;
        case TK::KwVolume: return ShaderType::Volume;
        case TK::KwImager: return ShaderType::Imager;
        case TK::KwTransformation: return ShaderType::Transformation;
        default: return ShaderType::Surface;
    }
}

// Binding power of a binary operator; 0 for anything else.
int precedence(TK k) {
    switch (k) {
        case TK::OrOr: return 1;
        case TK::AndAnd: return 2;
        case TK::Eq: case TK::Ne: return 3;
        case TK::Lt: case TK::Le: case TK::Gt: case TK::Ge: return 4;
        case TK::Plus: case TK::Minus: return 5;
        case TK::Caret: return 6;
        case TK::Star: case TK::Slash: return 7;
        case TK::Dot: return 8;
        default: return 0;
    }
}

BinaryOp binaryOpOf(TK k) {
    switch (k) {
        case TK::OrOr: return BinaryOp::Or;
        case TK::AndAnd: return BinaryOp::And;
        case TK::Eq: return BinaryOp::Eq;
        case TK::Ne: return BinaryOp::Ne;
        case TK::Lt: return BinaryOp::Lt;
        case TK::Le: return BinaryOp::Le;
        case TK::Gt: return BinaryOp::Gt;
        case TK::Ge: return BinaryOp::Ge;
        case TK::Plus: return BinaryOp::Add;
        case TK::Minus: return BinaryOp::Sub;
        case TK::Caret: return BinaryOp::Cross;
        case TK::Star: return BinaryOp::Mul;
        case TK::Slash: return BinaryOp::Div;
        default: return BinaryOp::Dot;
    }
}

bool assignOpOf(TK k, AssignOp& op) {
    switch (k) {
        case TK::Assign: op = AssignOp::Assign; return true;
        case TK::PlusAssign: op = AssignOp::Add; return true;
        case TK::MinusAssign: op = AssignOp::Sub; return true;
        case TK::StarAssign: op = AssignOp::Mul; return true;
        case TK::SlashAssign: op = AssignOp::Div; return true;
        default: return false;
    }
}

// Folds an array size written with literals, + - * / and parentheses.
bool foldConstant(const Expr& e, double& out) {
    if (auto* f = e.as<FloatLiteralExpr>()) {
        out = f->value;
        return true;
    }
    if (auto* u = e.as<UnaryExpr>()) {
        if (u->op != UnaryOp::Negate || !foldConstant(*u->operand, out)) return false;
        out = -out;
        return true;
    }
    if (auto* b = e.as<BinaryExpr>()) {
        double l, r;
        if (!foldConstant(*b->lhs, l) || !foldConstant(*b->rhs, r)) return false;
        switch (b->op) {
            case BinaryOp::Add: out = l + r; return true;
            case BinaryOp::Sub: out = l - r; return true;
            case BinaryOp::Mul: out = l * r; return true;
            case BinaryOp::Div:
                if (r == 0) return false;
                out = l / r;
                return true;
            default: return false;
        }
    }
    return false;
}

struct Qualifiers {
    bool output = false;
    bool uniform = false;
    bool varying = false;
    bool isExtern = false;
};

class Parser {
public:
    Parser(const std::vector<Token>& tokens, Diagnostics& diags) : toks_(tokens), diags_(diags) {
        // Anything after the first end-of-file token is ignored.
        end_ = 0;
        while (end_ < toks_.size() && toks_[end_].kind != TK::EndOfFile) ++end_;
        if (end_ < toks_.size()) eof_.loc = toks_[end_].loc;
        else if (!toks_.empty()) eof_.loc = toks_.back().loc;
    }

    std::unique_ptr<TranslationUnit> run() {
        auto unit = std::make_unique<TranslationUnit>();
        bool hadErrors = diags_.hasErrors();
        while (!at(TK::EndOfFile)) {
            size_t start = pos_;
            parseTopLevel(*unit);
            if (pos_ == start) advance();
        }
        // A file with nothing in it, or with functions only, compiles to
        // nothing: most likely a wrong or truncated file. Say so unless
        // something already explained it.
        if (unit->shaders.empty() && !hadErrors && errors_ == 0)
            errorHere(unit->functions.empty() ? "expected a shader or function definition"
                                              : "no shader defined in this file");
        return unit;
    }

private:
    // ------------------------------------------------------------ tokens

    const Token& peek(size_t ahead = 0) const { return tokenAt(pos_ + ahead); }
    const Token& tokenAt(size_t i) const { return i < end_ ? toks_[i] : eof_; }
    bool at(TK k) const { return peek().kind == k; }
    void advance() {
        if (pos_ < end_) ++pos_;
    }
    bool accept(TK k) {
        if (!at(k)) return false;
        advance();
        return true;
    }

    // ------------------------------------------------------------ diagnostics

    // Reports at `loc`, keyed on token `key` (npos: not tied to a token).
    // Returns null when the report is dropped (same token again, or stopped).
    Diagnostic* report(size_t key, SourceLoc loc, std::string message) {
        if (stopped_) return nullptr;
        if (key != SIZE_MAX) {
            if (key == lastErrorToken_) return nullptr;
            lastErrorToken_ = key;
        }
        if (errors_ == kMaxErrors) {
            diags_.error(loc, "too many errors, stopping");
            stopped_ = true;
            pos_ = end_;
            return nullptr;
        }
        ++errors_;
        return &diags_.error(loc, std::move(message));
    }
    Diagnostic* errorHere(std::string message) {
        return report(pos_, peek().loc, std::move(message));
    }
    Diagnostic* errorAt(SourceLoc loc, std::string message) {
        return report(SIZE_MAX, loc, std::move(message));
    }
    void addNote(Diagnostic* d, SourceLoc loc, std::string message) {
        if (d) d->notes.push_back({loc, std::move(message)});
    }
    // "expected ')'" with a note at the bracket it should have closed.
    void expectedCloser(const char* closer, size_t open) {
        Diagnostic* d = errorHere(std::string("expected '") + closer + "'");
        addNote(d, tokenAt(open).loc, std::string("to match this '") + tokenAt(open).text + "'");
    }

    // Just past the end of the previous token, where clang puts a missing
    // ';'; for a token out of a macro, just past the macro's invocation.
    // Falls back to the current token when the spelling cannot be found in
    // the source line (continued lines, invocations across lines) and at
    // the end of the file, where a truncated construct is reported.
    SourceLoc afterPrevious() const {
        if (at(TK::EndOfFile) || pos_ == 0) return peek().loc;
        const Token& prev = toks_[pos_ - 1];
        SourceLoc loc = prev.loc;
        size_t length = 0;
        if (loc.expansion == kNoExpansion) {
            bool str = prev.kind == TK::String;
            length = spelledLength(loc, str ? "\"" : prev.text, str);
        } else {
            const SourceManager& sm = diags_.sources();
            std::string macro;
            for (int hops = 0; loc.expansion != kNoExpansion && hops < 1000; ++hops) {
                const MacroExpansion& m = sm.expansion(loc.expansion);
                macro = m.macro;
                loc = m.callSite;
            }
            if (loc.expansion == kNoExpansion) length = invocationLength(loc, macro);
        }
        if (length == 0) return peek().loc;
        loc.column += static_cast<uint32_t>(length);
        return loc;
    }

    // The text at `loc` in its source line, or empty.
    std::string_view textAt(SourceLoc loc) const {
        if (!loc.valid() || loc.column == 0) return {};
        std::string_view line = diags_.sources().lineText(loc.file, loc.line);
        if (loc.column - 1 >= line.size()) return {};
        return line.substr(loc.column - 1);
    }

    // Length of the token spelled `text` at `loc` (a string literal: from
    // its opening quote to its closing one); 0 if that is not what is there.
    size_t spelledLength(SourceLoc loc, std::string_view text, bool stringLiteral) const {
        std::string_view rest = textAt(loc);
        if (rest.substr(0, text.size()) != text) return 0;
        if (!stringLiteral) return text.size();
        for (size_t i = 1; i < rest.size(); ++i) {
            if (rest[i] == '\\') ++i;
            else if (rest[i] == '"') return i + 1;
        }
        return 0;
    }

    // Length of `NAME` or `NAME(args)` at `loc`, when it fits on the line.
    size_t invocationLength(SourceLoc loc, std::string_view macro) const {
        std::string_view rest = textAt(loc);
        if (macro.empty() || rest.substr(0, macro.size()) != macro) return 0;
        size_t i = macro.size();
        while (i < rest.size() && (rest[i] == ' ' || rest[i] == '\t')) ++i;
        if (i >= rest.size() || rest[i] != '(') return macro.size();
        int depth = 0;
        for (; i < rest.size(); ++i) {
            char c = rest[i];
            if (c == '"') {
                for (++i; i < rest.size() && rest[i] != '"'; ++i)
                    if (rest[i] == '\\') ++i;
            } else if (c == '(') {
                ++depth;
            } else if (c == ')' && --depth == 0) {
                return i + 1;
            }
        }
        return 0;
    }

    // A missing ';'. When the next token starts a new line the ';' was most
    // likely just forgotten: go on as if it were there. Otherwise the rest of
    // the statement is garbage and is skipped.
    void expectSemicolon(const char* message) {
        if (accept(TK::Semicolon)) return;
        bool newLine = pos_ > 0 && peek().loc.line != toks_[pos_ - 1].loc.line;
        report(pos_, afterPrevious(), message);
        if (!newLine || at(TK::EndOfFile)) skipStatement();
    }

    // ------------------------------------------------------------ recovery

    // Skips to the end of the current statement: past the next ';', or past a
    // block that began while skipping, or up to a '}' that closes an
    // enclosing block.
    void skipStatement() {
        int depth = 0;
        while (!at(TK::EndOfFile)) {
            TK k = peek().kind;
            if (k == TK::LBrace) {
                ++depth;
            } else if (k == TK::RBrace) {
                if (depth == 0) return;
                advance();
                if (--depth == 0) return;
                continue;
            } else if (k == TK::Semicolon && depth == 0) {
                advance();
                return;
            }
            advance();
        }
    }

    // Skips past the `close` that matches an already consumed opener, if one
    // comes before the end of the statement; returns whether it did. With
    // `throughSemicolons` (a for header) a ';' does not end the search.
    bool skipPast(TK close, bool throughSemicolons = false) {
        TK open = close == TK::RParen     ? TK::LParen
                  : close == TK::RBracket ? TK::LBracket
                                          : TK::LBrace;
        int depth = 0;
        while (!at(TK::EndOfFile)) {
            TK k = peek().kind;
            if (k == close) {
                advance();
                if (depth-- == 0) return true;
                continue;
            }
            if (k == open) {
                ++depth;
            } else if (k == TK::Semicolon && !throughSemicolons) {
                return false;
            } else if (k == TK::RBrace || (k == TK::LBrace && close != TK::RBrace)) {
                return false;
            } else if (close == TK::RBracket && k == TK::RParen) {
                return false;
            }
            advance();
        }
        return false;
    }

    bool startsDefinition(TK k) const {
        return isShaderKeyword(k) || isTypeKeyword(k) || k == TK::KwVoid || k == TK::KwUniform ||
               k == TK::KwVarying;
    }

    // After a broken top-level construct: skip past its body (or past a ';'),
    // or up to the next token that starts a definition.
    void skipTopLevel() {
        int braces = 0, parens = 0;
        bool first = true;
        while (!at(TK::EndOfFile)) {
            TK k = peek().kind;
            if (!first && braces == 0 && parens == 0 && startsDefinition(k)) return;
            first = false;
            advance();
            if (k == TK::LParen) ++parens;
            else if (k == TK::RParen && parens > 0) --parens;
            else if (k == TK::LBrace) ++braces;
            else if (k == TK::RBrace && --braces <= 0) return;
            else if (k == TK::Semicolon && braces == 0) return;
        }
    }

    // ------------------------------------------------------------ top level

    void parseTopLevel(TranslationUnit& unit) {
        const Token& t = peek();
        if (isShaderKeyword(t.kind)) {
            if (auto f = parseShader()) unit.shaders.push_back(std::move(f));
            return;
        }
        if (isTypeKeyword(t.kind) || t.kind == TK::KwVoid || t.kind == TK::KwUniform ||
            t.kind == TK::KwVarying || t.kind == TK::Identifier) {
            if (auto f = parseFunction(nullptr)) unit.functions.push_back(std::move(f));
            return;
        }
        std::string what = t.kind == TK::String ? "string \"" + t.text + "\""
                                                : "'" + t.text + "'";
        errorHere("unexpected " + what + " at top level");
        skipTopLevel();
    }

    std::unique_ptr<FunctionDecl> parseShader() {
        auto fn = std::make_unique<FunctionDecl>();
        fn->isShader = true;
        fn->shaderType = shaderTypeOf(peek().kind);
        fn->returnType = Type::scalar(BaseType::Void);
        advance();
        if (!at(TK::Identifier)) {
            errorHere("expected identifier");
            skipTopLevel();
            return nullptr;
        }
        fn->name = peek().text;
        fn->loc = peek().loc;
        advance();
        if (!parseSignatureAndBody(*fn)) return nullptr;
        return fn;
    }

    // [uniform|varying] [TYPE] NAME ( formals ) { body }, at the top level
    // (parent null) or nested in `parent`.
    std::unique_ptr<FunctionDecl> parseFunction(FunctionDecl* parent) {
        size_t start = pos_;
        auto fn = std::make_unique<FunctionDecl>();
        fn->parent = parent;
        // The variability of a return value is inferred by the checker; the
        // written one has nowhere to go in the tree.
        while (at(TK::KwUniform) || at(TK::KwVarying)) advance();
        if (isTypeKeyword(peek().kind) || at(TK::KwVoid)) {
            fn->returnType = Type::scalar(baseTypeOf(peek().kind));
            fn->explicitReturnType = true;
            advance();
        } else if (at(TK::Identifier) && peek(1).kind == TK::Identifier) {
            errorHere("unknown type name '" + peek().text + "'");
            advance();
        }
        if (!at(TK::Identifier)) {
            errorHere("expected identifier");
            skipTopLevel();
            return nullptr;
        }
        fn->name = peek().text;
        fn->loc = peek().loc;
        advance();
        if (!at(TK::LParen) && parent == nullptr) {
            report(start, tokenAt(start).loc, "expected a shader or function definition");
            skipTopLevel();
            return nullptr;
        }
        if (!parseSignatureAndBody(*fn)) return nullptr;
        return fn;
    }

    // ( params ) { body } of a shader or function whose name was just read.
    bool parseSignatureAndBody(FunctionDecl& fn) {
        FunctionDecl* outer = function_;
        function_ = &fn;
        bool ok = parseSignature(fn);
        if (ok) {
            if (at(TK::LBrace)) {
                fn.body = parseBlock();
            } else {
                errorHere("expected '{'");
                ok = false;
            }
        }
        function_ = outer;
        if (!ok) skipTopLevel();
        return ok;
    }

    bool parseSignature(FunctionDecl& fn) {
        if (!at(TK::LParen)) {
            errorHere("expected '('");
            return at(TK::LBrace);  // `surface s { ... }`: go on with no parameters
        }
        size_t open = pos_;
        advance();
        parseParameterList(fn.params,
                           fn.isShader ? SymbolKind::ShaderParam : SymbolKind::FunctionFormal);
        if (accept(TK::RParen)) return true;
        expectedCloser(")", open);
        return skipPast(TK::RParen, true) || at(TK::LBrace);
    }

    // ------------------------------------------------------------ declarations

    // groups `[output] [uniform|varying] TYPE name [= init], name ...`
    // separated by ';', up to the closing ')'.
    void parseParameterList(std::vector<VarDecl>& out, SymbolKind kind) {
        while (!at(TK::RParen) && !at(TK::LBrace) && !at(TK::EndOfFile)) {
            size_t start = pos_;
            if (!parseParameterGroup(out, kind)) skipParameter();
            if (accept(TK::Semicolon) || at(TK::RParen)) continue;
            if (at(TK::LBrace) || at(TK::EndOfFile)) return;
            errorHere("expected ';' or ')' in parameter list");
            // A forgotten ';' before the next group: read that group.
            if (isQualifier(peek().kind) || isTypeKeyword(peek().kind)) continue;
            skipParameter();
            accept(TK::Semicolon);
            if (pos_ == start) advance();
        }
    }

    // Up to the ';' or ')' that ends a broken parameter group.
    void skipParameter() {
        int depth = 0;
        while (!at(TK::EndOfFile)) {
            TK k = peek().kind;
            if (depth == 0 && (k == TK::Semicolon || k == TK::RParen || k == TK::LBrace)) return;
            if (k == TK::LParen || k == TK::LBrace) ++depth;
            else if ((k == TK::RParen || k == TK::RBrace) && depth > 0) --depth;
            else if (k == TK::RBrace) return;
            advance();
        }
    }

    bool parseParameterGroup(std::vector<VarDecl>& out, SymbolKind kind) {
        for (;;) {
            Qualifiers q = parseQualifiers(true);
            BaseType base;
            if (!parseTypeName(base)) return false;
            for (;;) {
                if (!parseDeclarator(base, q, kind, out)) return false;
                if (!accept(TK::Comma)) return true;
                // C style `float a, float b`: a new group after the comma.
                if (isQualifier(peek().kind) || isTypeKeyword(peek().kind) || at(TK::KwVoid)) break;
            }
        }
    }

    Qualifiers parseQualifiers(bool inParameters) {
        Qualifiers q;
        for (;;) {
            TK k = peek().kind;
            if (k == TK::KwOutput) {
                if (!inParameters) errorHere("'output' is only allowed in a parameter list");
                q.output = inParameters;
            } else if (k == TK::KwExtern) {
                if (inParameters) errorHere("'extern' is not allowed in a parameter list");
                q.isExtern = !inParameters;
            } else if (k == TK::KwUniform || k == TK::KwVarying) {
                bool uniform = k == TK::KwUniform;
                if (uniform ? q.varying : q.uniform)
                    errorHere("a variable cannot be both uniform and varying");
                else
                    (uniform ? q.uniform : q.varying) = true;
            } else {
                return q;
            }
            advance();
        }
    }

    // A type name; an unknown name followed by a variable name is reported
    // and read as float so that the declaration still declares something.
    bool parseTypeName(BaseType& base) {
        TK k = peek().kind;
        if (isTypeKeyword(k)) {
            base = baseTypeOf(k);
            advance();
            return true;
        }
        if (k == TK::KwVoid) {
            errorHere("variable has incomplete type 'void'");
            base = BaseType::Void;
            advance();
            return true;
        }
        if (k == TK::Identifier && peek(1).kind == TK::Identifier) {
            errorHere("unknown type name '" + peek().text + "'");
            base = BaseType::Float;
            advance();
            return true;
        }
        errorHere("expected type name");
        return false;
    }

    // name [ '[' SIZE ']' ] [= init]
    bool parseDeclarator(BaseType base, const Qualifiers& q, SymbolKind kind,
                         std::vector<VarDecl>& out) {
        if (!at(TK::Identifier)) {
            errorHere("expected identifier");
            return false;
        }
        auto sym = std::make_unique<Symbol>();
        sym->name = peek().text;
        sym->loc = peek().loc;
        sym->kind = q.isExtern ? SymbolKind::Extern : kind;
        sym->type = Type::scalar(base);
        sym->explicitVariability = q.uniform || q.varying;
        sym->variability = q.uniform   ? Variability::Uniform
                           : q.varying ? Variability::Varying
                           : kind == SymbolKind::ShaderParam ? Variability::Uniform
                                                             : Variability::Varying;
        sym->isOutput = q.output;
        sym->owner = function_;
        advance();

        bool unsized = false;
        if (at(TK::LBracket)) {
            size_t open = pos_;
            advance();
            if (accept(TK::RBracket)) {
                unsized = true;
                sym->type.arrayLength = 0;
            } else {
                SourceLoc sizeLoc = peek().loc;
                ExprPtr size = parseTernary();
                if (!size) {
                    skipPast(TK::RBracket);
                    return false;
                }
                double n = 0;
                if (!foldConstant(*size, n) || n < 1 || n != std::floor(n)) {
                    errorAt(sizeLoc, "array size must be a positive integer constant");
                    n = 1;
                } else if (n > kMaxArrayLength) {
                    errorAt(sizeLoc, "array size is too large");
                    n = 1;
                }
                sym->type.arrayLength = static_cast<int>(n);
                if (!accept(TK::RBracket)) {
                    expectedCloser("]", open);
                    if (!skipPast(TK::RBracket)) return false;
                }
            }
        }

        VarDecl var;
        if (accept(TK::Assign)) {
            SourceLoc initLoc = peek().loc;
            var.init = at(TK::LBrace) ? parseArrayInit() : parseAssignment();
            if (!var.init) return false;
            if (q.isExtern) errorAt(initLoc, "'extern' variable cannot have an initializer");
        }
        if (unsized && kind != SymbolKind::FunctionFormal && !q.isExtern) {
            // A parameter or local takes its length from its initializer.
            auto* list = var.init ? var.init->as<ArrayInitExpr>() : nullptr;
            if (list && !list->elements.empty()) {
                sym->type.arrayLength = static_cast<int>(list->elements.size());
            } else {
                errorAt(sym->loc, "definition of variable with array type needs an explicit size "
                                  "or an initializer");
                sym->type.arrayLength = 1;
            }
        }
        var.symbol = std::move(sym);
        out.push_back(std::move(var));
        return true;
    }

    // { e, e, ... } (a trailing comma is allowed, as in C)
    ExprPtr parseArrayInit() {
        size_t open = pos_;
        auto list = std::make_unique<ArrayInitExpr>(peek().loc);
        advance();
        while (!at(TK::RBrace)) {
            ExprPtr e = parseAssignment();
            if (!e) {
                skipPast(TK::RBrace);
                return nullptr;
            }
            list->elements.push_back(std::move(e));
            if (!accept(TK::Comma)) break;
        }
        if (accept(TK::RBrace)) return list;
        expectedCloser("}", open);
        skipPast(TK::RBrace);
        return nullptr;
    }

    // [extern] [uniform|varying] TYPE name ..., without the final ';'.
    std::unique_ptr<VarDeclStmt> parseVarDecl() {
        auto stmt = std::make_unique<VarDeclStmt>(peek().loc);
        Qualifiers q = parseQualifiers(false);
        BaseType base;
        if (!parseTypeName(base)) return nullptr;
        do {
            if (!parseDeclarator(base, q, SymbolKind::Local, stmt->vars)) return nullptr;
        } while (accept(TK::Comma));
        return stmt;
    }

    // ------------------------------------------------------------ statements

    std::unique_ptr<BlockStmt> parseBlock() {
        size_t open = pos_;
        auto block = std::make_unique<BlockStmt>(peek().loc);
        advance();
        while (!at(TK::RBrace) && !at(TK::EndOfFile)) {
            // `surface name` cannot be a statement: the block was left open
            // before the next shader. End it here so that the shader parses.
            if (isShaderKeyword(peek().kind) && peek(1).kind == TK::Identifier) break;
            size_t start = pos_;
            if (StmtPtr s = parseStatement()) block->body.push_back(std::move(s));
            if (pos_ == start) advance();
        }
        if (!accept(TK::RBrace)) {
            Diagnostic* d = errorHere("expected '}' at end of block");
            addNote(d, tokenAt(open).loc, "to match this '{'");
        }
        return block;
    }

    StmtPtr parseStatement() {
        if (stmtDepth_ >= kMaxDepth) {
            errorHere("statement nested too deeply");
            skipStatement();
            return nullptr;
        }
        ++stmtDepth_;
        StmtPtr s = parseStatementInner();
        --stmtDepth_;
        return s;
    }

    StmtPtr parseStatementInner() {
        const Token& t = peek();
        switch (t.kind) {
            case TK::LBrace: return parseBlock();
            case TK::Semicolon: {
                auto s = std::make_unique<EmptyStmt>(t.loc);
                advance();
                return s;
            }
            case TK::KwIf: return parseIf();
            case TK::KwWhile: return parseWhile();
            case TK::KwFor: return parseFor();
            case TK::KwBreak:
                return parseLoopControl<BreakStmt>("expected ';' after break statement");
            case TK::KwContinue:
                return parseLoopControl<ContinueStmt>("expected ';' after continue statement");
            case TK::KwReturn: return parseReturn();
            case TK::KwIlluminance: return parseIlluminance();
            case TK::KwIlluminate: return parseIlluminate();
            case TK::KwSolar: return parseSolar();
            case TK::KwGather: return parseGather();
            default: break;
        }
        if (functionDefinitionAhead()) {
            SourceLoc loc = t.loc;
            auto fn = parseFunction(function_);
            if (!fn) return nullptr;
            return std::make_unique<FunctionDefStmt>(loc, std::move(fn));
        }
        if (declarationAhead()) {
            auto decl = parseVarDecl();
            if (!decl) {
                skipStatement();
                return nullptr;
            }
            expectSemicolon("expected ';' after declaration");
            return decl;
        }
        return parseExpressionStatement();
    }

    // Whether a statement that starts here declares a variable: qualifiers,
    // or a type followed by something other than the operand of a cast.
    bool declarationAhead() const {
        TK k = peek().kind;
        if (isQualifier(k) || k == TK::KwVoid) return true;
        TK next = peek(1).kind;
        if (k == TK::Identifier) return next == TK::Identifier;  // an unknown type name
        if (!isTypeKeyword(k)) return false;
        if (next == TK::Identifier) return true;
        // `float light = 1`: a keyword where the name should be. But
        // `float surface("Kd", x)` is a cast of a call.
        return isKeyword(next) && !isTypeKeyword(next) &&
               !(isShaderKeyword(next) && peek(2).kind == TK::LParen);
    }

    // [uniform|varying] [TYPE] NAME ( ... ) {  — the `{` after the matching
    // `)` is what tells a nested definition from a call statement.
    bool functionDefinitionAhead() const {
        size_t i = pos_;
        while (tokenAt(i).kind == TK::KwUniform || tokenAt(i).kind == TK::KwVarying) ++i;
        TK k = tokenAt(i).kind;
        if (isTypeKeyword(k) || k == TK::KwVoid ||
            (k == TK::Identifier && tokenAt(i + 1).kind == TK::Identifier))
            ++i;
        if (tokenAt(i).kind != TK::Identifier || tokenAt(i + 1).kind != TK::LParen) return false;
        int depth = 0;
        for (i += 1; i < end_; ++i) {
            TK t = toks_[i].kind;
            if (t == TK::LParen) ++depth;
            else if (t == TK::RParen && --depth == 0) return tokenAt(i + 1).kind == TK::LBrace;
        }
        return false;
    }

    StmtPtr parseExpressionStatement() {
        SourceLoc loc = peek().loc;
        ExprPtr e = parseExpression();
        if (!e) {
            skipStatement();
            return nullptr;
        }
        expectSemicolon("expected ';' after expression");
        return std::make_unique<ExprStmt>(loc, std::move(e));
    }

    // '(' expression ')' after if/while; null (with the ')' skipped) on error.
    ExprPtr parseCondition() {
        size_t open = pos_;
        advance();
        ExprPtr cond = parseExpression();
        if (!cond) {
            skipPast(TK::RParen);
            return nullptr;
        }
        if (!accept(TK::RParen)) {
            expectedCloser(")", open);
            skipPast(TK::RParen);
        }
        return cond;
    }

    StmtPtr parseIf() {
        auto s = std::make_unique<IfStmt>(peek().loc);
        advance();
        if (!at(TK::LParen)) return missingParenthesis("if");
        s->cond = parseCondition();
        s->thenStmt = parseStatement();
        if (accept(TK::KwElse)) s->elseStmt = parseStatement();
        if (!s->cond || !s->thenStmt) return nullptr;
        return s;
    }

    StmtPtr parseWhile() {
        auto s = std::make_unique<WhileStmt>(peek().loc);
        advance();
        if (!at(TK::LParen)) return missingParenthesis("while");
        s->cond = parseCondition();
        s->body = parseStatement();
        if (!s->cond || !s->body) return nullptr;
        return s;
    }

    StmtPtr parseFor() {
        auto s = std::make_unique<ForStmt>(peek().loc);
        advance();
        if (!at(TK::LParen)) return missingParenthesis("for");
        size_t open = pos_;
        advance();
        bool ok = parseForHeader(*s, open);
        if (!ok) skipPast(TK::RParen, true);
        s->body = parseStatement();
        if (!ok || !s->body) return nullptr;
        return s;
    }

    bool parseForHeader(ForStmt& s, size_t open) {
        const char* semi = "expected ';' in 'for' statement specifier";
        if (!at(TK::Semicolon)) {
            if (declarationAhead()) {
                s.init = parseVarDecl();
            } else {
                SourceLoc loc = peek().loc;
                if (ExprPtr e = parseExpression())
                    s.init = std::make_unique<ExprStmt>(loc, std::move(e));
            }
            if (!s.init) return false;
        }
        if (!accept(TK::Semicolon)) {
            errorHere(semi);
            return false;
        }
        if (!at(TK::Semicolon)) {
            s.cond = parseExpression();
            if (!s.cond) return false;
        }
        if (!accept(TK::Semicolon)) {
            errorHere(semi);
            return false;
        }
        if (!at(TK::RParen)) {
            s.step = parseExpression();
            if (!s.step) return false;
        }
        if (!accept(TK::RParen)) {
            expectedCloser(")", open);
            return false;
        }
        return true;
    }

    template <class T>
    StmtPtr parseLoopControl(const char* semiMessage) {
        auto s = std::make_unique<T>(peek().loc);
        advance();
        if (at(TK::Number)) {
            double n = peek().number;
            if (n >= 1 && n == std::floor(n) && n <= kMaxDepth)
                s->levels = static_cast<int>(n);
            else
                errorHere("loop level must be a positive integer");
            advance();
        }
        expectSemicolon(semiMessage);
        return s;
    }

    StmtPtr parseReturn() {
        auto s = std::make_unique<ReturnStmt>(peek().loc);
        advance();
        if (!at(TK::Semicolon)) {
            s->value = parseExpression();
            if (!s->value) {
                skipStatement();
                return nullptr;
            }
        }
        expectSemicolon("expected ';' after return statement");
        return s;
    }

    // '(' [args] ')' of a call or a light statement; false (with the ')'
    // skipped where possible) on error.
    bool parseArguments(std::vector<ExprPtr>& args) {
        size_t open = pos_;
        advance();
        if (accept(TK::RParen)) return true;
        for (;;) {
            ExprPtr e = parseAssignment();
            if (!e) {
                skipPast(TK::RParen);
                return false;
            }
            args.push_back(std::move(e));
            if (accept(TK::Comma)) continue;
            if (accept(TK::RParen)) return true;
            expectedCloser(")", open);
            skipPast(TK::RParen);
            return false;
        }
    }

    // A statement keyword without its '(': the statement is skipped.
    StmtPtr missingParenthesis(const char* keyword) {
        errorHere(std::string("expected '(' after '") + keyword + "'");
        skipStatement();
        return nullptr;
    }

    StmtPtr parseIlluminance() {
        auto s = std::make_unique<IlluminanceStmt>(peek().loc);
        advance();
        if (!at(TK::LParen)) return missingParenthesis("illuminance");
        bool ok = parseArguments(s->args);
        if (ok && s->args.empty()) {
            errorAt(s->loc, "illuminance takes at least 1 argument");
            ok = false;
        }
        s->body = parseStatement();
        if (!ok || !s->body) return nullptr;
        return s;
    }

    StmtPtr parseIlluminate() {
        auto s = std::make_unique<IlluminateStmt>(peek().loc);
        advance();
        std::vector<ExprPtr> args;
        if (!at(TK::LParen)) return missingParenthesis("illuminate");
        bool ok = parseArguments(args);
        if (ok && args.size() != 1 && args.size() != 3) {
            errorAt(s->loc, "illuminate takes 1 or 3 arguments");
            ok = false;
        }
        if (ok) {
            s->position = std::move(args[0]);
            if (args.size() == 3) {
                s->axis = std::move(args[1]);
                s->angle = std::move(args[2]);
            }
        }
        s->body = parseStatement();
        if (!ok || !s->body) return nullptr;
        return s;
    }

    StmtPtr parseSolar() {
        auto s = std::make_unique<SolarStmt>(peek().loc);
        advance();
        std::vector<ExprPtr> args;
        if (!at(TK::LParen)) return missingParenthesis("solar");
        bool ok = parseArguments(args);
        if (ok && args.size() != 0 && args.size() != 2) {
            errorAt(s->loc, "solar takes 0 or 2 arguments");
            ok = false;
        }
        if (ok && args.size() == 2) {
            s->axis = std::move(args[0]);
            s->angle = std::move(args[1]);
        }
        s->body = parseStatement();
        if (!ok || !s->body) return nullptr;
        return s;
    }

    StmtPtr parseGather() {
        auto s = std::make_unique<GatherStmt>(peek().loc);
        advance();
        if (!at(TK::LParen)) return missingParenthesis("gather");
        bool ok = parseArguments(s->args);
        if (ok && s->args.size() < 5) {
            errorAt(s->loc, "gather takes at least 5 arguments");
            ok = false;
        }
        s->body = parseStatement();
        if (accept(TK::KwElse)) s->elseBody = parseStatement();
        if (!ok || !s->body) return nullptr;
        return s;
    }

    // ------------------------------------------------------------ expressions

    // Counts one level of expression nesting (one more level of the tree);
    // the too-deep report is made once, at the token where the limit was
    // reached, and the callers unwinding past that token stay silent.
    struct DepthGuard {
        explicit DepthGuard(Parser& p) : parser(p), ok(++p.exprDepth_ <= kMaxDepth) {
            if (!ok) p.errorHere("expression nested too deeply");
        }
        ~DepthGuard() { --parser.exprDepth_; }
        DepthGuard(const DepthGuard&) = delete;
        DepthGuard& operator=(const DepthGuard&) = delete;
        Parser& parser;
        bool ok;
    };

    ExprPtr parseExpression() { return parseAssignment(); }

    // Right-associative; any left side is accepted (the checker wants lvalues).
    ExprPtr parseAssignment() {
        ExprPtr target = parseTernary();
        if (!target) return nullptr;
        AssignOp op;
        if (!assignOpOf(peek().kind, op)) return target;
        DepthGuard guard(*this);
        if (!guard.ok) return nullptr;
        SourceLoc loc = peek().loc;
        advance();
        ExprPtr value = parseAssignment();
        if (!value) return nullptr;
        return std::make_unique<AssignExpr>(loc, op, std::move(target), std::move(value));
    }

    ExprPtr parseTernary() {
        ExprPtr cond = parseBinary(1);
        if (!cond || !at(TK::Question)) return cond;
        DepthGuard guard(*this);
        if (!guard.ok) return nullptr;
        size_t question = pos_;
        SourceLoc loc = peek().loc;
        advance();
        ExprPtr a = parseAssignment();
        if (!a) return nullptr;
        if (!accept(TK::Colon)) {
            Diagnostic* d = errorHere("expected ':'");
            addNote(d, tokenAt(question).loc, "to match this '?'");
            return nullptr;
        }
        ExprPtr b = parseTernary();
        if (!b) return nullptr;
        return std::make_unique<TernaryExpr>(loc, std::move(cond), std::move(a), std::move(b));
    }

    // Precedence climbing over the left-associative binary operators. Each
    // operator of a chain deepens the tree, so it counts towards the limit.
    ExprPtr parseBinary(int minPrecedence) {
        ExprPtr lhs = parseUnary();
        int chain = 0;
        while (lhs) {
            int prec = precedence(peek().kind);
            if (prec == 0 || prec < minPrecedence) break;
            BinaryOp op = binaryOpOf(peek().kind);
            SourceLoc loc = peek().loc;
            ++chain;
            if (++exprDepth_ > kMaxDepth) {
                errorHere("expression nested too deeply");
                lhs = nullptr;
                break;
            }
            advance();
            ExprPtr rhs = parseBinary(prec + 1);
            if (!rhs) {
                lhs = nullptr;
                break;
            }
            lhs = std::make_unique<BinaryExpr>(loc, op, std::move(lhs), std::move(rhs));
        }
        exprDepth_ -= chain;
        return lhs;
    }

    ExprPtr parseUnary() {
        DepthGuard guard(*this);
        if (!guard.ok) return nullptr;
        const Token& t = peek();
        SourceLoc loc = t.loc;
        if (t.kind == TK::Minus || t.kind == TK::Not) {
            UnaryOp op = t.kind == TK::Minus ? UnaryOp::Negate : UnaryOp::Not;
            advance();
            ExprPtr operand = parseUnary();
            if (!operand) return nullptr;
            return std::make_unique<UnaryExpr>(loc, op, std::move(operand));
        }
        if (t.kind == TK::Plus) {  // C's unary plus: harmless, and some shaders write it
            advance();
            return parseUnary();
        }
        if (isTypeKeyword(t.kind)) return parseCast();
        return parsePostfix();
    }

    // TYPE ["space"] unary: the cast applies to the one operand that follows.
    ExprPtr parseCast() {
        SourceLoc loc = peek().loc;
        BaseType target = baseTypeOf(peek().kind);
        advance();
        std::string space;
        SourceLoc spaceLoc;
        if (at(TK::String) && target != BaseType::Float && target != BaseType::String) {
            space = peek().text;
            spaceLoc = peek().loc;
            advance();
        }
        ExprPtr operand = parseUnary();
        if (!operand) return nullptr;
        auto cast = std::make_unique<CastExpr>(loc, target, std::move(operand));
        cast->space = std::move(space);
        cast->spaceLoc = spaceLoc;
        return cast;
    }

    ExprPtr parsePostfix() {
        SourceLoc loc = peek().loc;
        ExprPtr e = parsePrimary();
        int chain = 0;
        while (e && at(TK::LBracket)) {
            size_t open = pos_;
            ++chain;
            if (++exprDepth_ > kMaxDepth) {
                errorHere("expression nested too deeply");
                e = nullptr;
                break;
            }
            advance();
            ExprPtr index = parseExpression();
            if (!index) {
                skipPast(TK::RBracket);
                e = nullptr;
                break;
            }
            if (!accept(TK::RBracket)) {
                expectedCloser("]", open);
                skipPast(TK::RBracket);
                e = nullptr;
                break;
            }
            e = std::make_unique<IndexExpr>(loc, std::move(e), std::move(index));
        }
        exprDepth_ -= chain;
        return e;
    }

    ExprPtr parsePrimary() {
        const Token& t = peek();
        switch (t.kind) {
            case TK::Number: {
                auto e = std::make_unique<FloatLiteralExpr>(t.loc, t.number);
                advance();
                return e;
            }
            case TK::String: {
                auto e = std::make_unique<StringLiteralExpr>(t.loc, t.text);
                advance();
                return e;
            }
            case TK::Identifier: {
                if (peek(1).kind == TK::LParen) return parseCall();
                auto e = std::make_unique<IdentifierExpr>(t.loc, t.text);
                advance();
                return e;
            }
            case TK::LParen: return parseParenthesized();
            default:
                // surface("Kd", Kd) and displacement(...) are message-passing
                // functions that share their names with shader types.
                if (isShaderKeyword(t.kind) && peek(1).kind == TK::LParen) return parseCall();
                errorHere("expected expression");
                return nullptr;
        }
    }

    ExprPtr parseCall() {
        auto call = std::make_unique<CallExpr>(peek().loc, peek().text);
        advance();
        if (!parseArguments(call->args)) return nullptr;
        return call;
    }

    // ( e ) or a tuple ( e1, e2, ... )
    ExprPtr parseParenthesized() {
        size_t open = pos_;
        SourceLoc loc = peek().loc;
        advance();
        ExprPtr first = parseExpression();
        if (!first) {
            skipPast(TK::RParen);
            return nullptr;
        }
        if (accept(TK::RParen)) return first;
        if (!at(TK::Comma)) {
            expectedCloser(")", open);
            skipPast(TK::RParen);
            return nullptr;
        }
        auto tuple = std::make_unique<TupleExpr>(loc);
        tuple->elements.push_back(std::move(first));
        while (accept(TK::Comma)) {
            ExprPtr e = parseExpression();
            if (!e) {
                skipPast(TK::RParen);
                return nullptr;
            }
            tuple->elements.push_back(std::move(e));
        }
        if (!accept(TK::RParen)) {
            expectedCloser(")", open);
            skipPast(TK::RParen);
            return nullptr;
        }
        return tuple;
    }

    const std::vector<Token>& toks_;
    Diagnostics& diags_;
    Token eof_;           // returned past the end, so a missing EOF token is harmless
    size_t end_ = 0;      // index of the first end-of-file token
    size_t pos_ = 0;
    size_t lastErrorToken_ = SIZE_MAX;
    int errors_ = 0;
    bool stopped_ = false;
    int exprDepth_ = 0;
    int stmtDepth_ = 0;
    FunctionDecl* function_ = nullptr;  // the shader or function being parsed
};

}  // namespace

std::unique_ptr<TranslationUnit> parse(const std::vector<Token>& tokens, Diagnostics& diags) {
    return Parser(tokens, diags).run();
}

}  // namespace shadetree::sl
