#include "compiler/frontend/ast.h"

#include <cstdio>

namespace shadetree::sl {

const char* shaderTypeName(ShaderType t) {
    switch (t) {
        case ShaderType::Surface: return "surface";
        case ShaderType::Light: return "light";
        case ShaderType::Displacement: return "displacement";
        case ShaderType::Volume: return "volume";
        case ShaderType::Imager: return "imager";
        case ShaderType::Transformation: return "transformation";
    }
    return "?";
}

const char* unaryOpText(UnaryOp op) { return op == UnaryOp::Negate ? "-" : "!"; }

const char* binaryOpText(BinaryOp op) {
    static const char* text[] = {"+", "-", "*", "/", ".", "^", "==", "!=",
                                 "<", "<=", ">", ">=", "&&", "||"};
    return text[static_cast<int>(op)];
}

const char* assignOpText(AssignOp op) {
    static const char* text[] = {"=", "+=", "-=", "*=", "/="};
    return text[static_cast<int>(op)];
}

namespace {

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') { out += "\\n"; continue; }
        out += c;
    }
    return out + "\"";
}

std::string list(const std::vector<ExprPtr>& xs) {
    std::string out;
    for (size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + exprText(*xs[i]);
    return out;
}

}  // namespace

std::string exprText(const Expr& e) {
    switch (e.kind) {
        case ExprKind::FloatLiteral: return number(e.as<FloatLiteralExpr>()->value);
        case ExprKind::StringLiteral: return quoted(e.as<StringLiteralExpr>()->value);
        case ExprKind::Identifier: return e.as<IdentifierExpr>()->name;
        case ExprKind::Index: {
            auto* x = e.as<IndexExpr>();
            return exprText(*x->base) + "[" + exprText(*x->index) + "]";
        }
        case ExprKind::Call: {
            auto* x = e.as<CallExpr>();
            return x->name + "(" + list(x->args) + ")";
        }
        case ExprKind::Unary: {
            auto* x = e.as<UnaryExpr>();
            return unaryOpText(x->op) + exprText(*x->operand);
        }
        case ExprKind::Binary: {
            auto* x = e.as<BinaryExpr>();
            return "(" + exprText(*x->lhs) + " " + binaryOpText(x->op) + " " + exprText(*x->rhs) + ")";
        }
        case ExprKind::Assign: {
            auto* x = e.as<AssignExpr>();
            return exprText(*x->target) + " " + assignOpText(x->op) + " " + exprText(*x->value);
        }
        case ExprKind::Ternary: {
            auto* x = e.as<TernaryExpr>();
            return "(" + exprText(*x->cond) + " ? " + exprText(*x->thenExpr) + " : " +
                   exprText(*x->elseExpr) + ")";
        }
        case ExprKind::Tuple: return "(" + list(e.as<TupleExpr>()->elements) + ")";
        case ExprKind::ArrayInit: return "{" + list(e.as<ArrayInitExpr>()->elements) + "}";
        case ExprKind::Cast: {
            auto* x = e.as<CastExpr>();
            std::string out = baseTypeName(x->target);
            if (!x->space.empty()) out += " " + quoted(x->space);
            std::string operand = exprText(*x->operand);
            if (operand.empty() || operand[0] != '(') operand = " " + operand;
            else operand = " " + operand;
            return out + operand;
        }
        case ExprKind::Convert: return exprText(*e.as<ConvertExpr>()->operand);
    }
    return "?";
}

FunctionDefStmt::FunctionDefStmt(SourceLoc l, std::unique_ptr<FunctionDecl> f)
    : Stmt(kKind, l), function(std::move(f)) {}
FunctionDefStmt::~FunctionDefStmt() = default;


void forEachChild(const Expr& e, const std::function<void(const Expr&)>& visit) {
    switch (e.kind) {
        case ExprKind::Index: visit(*e.as<IndexExpr>()->base); visit(*e.as<IndexExpr>()->index); break;
        case ExprKind::Call: for (const ExprPtr& a : e.as<CallExpr>()->args) visit(*a); break;
        case ExprKind::Unary: visit(*e.as<UnaryExpr>()->operand); break;
        case ExprKind::Binary: visit(*e.as<BinaryExpr>()->lhs); visit(*e.as<BinaryExpr>()->rhs); break;
        case ExprKind::Assign: visit(*e.as<AssignExpr>()->target); visit(*e.as<AssignExpr>()->value); break;
        case ExprKind::Ternary: {
            auto& t = *e.as<TernaryExpr>();
            visit(*t.cond);
            visit(*t.thenExpr);
            visit(*t.elseExpr);
            break;
        }
        case ExprKind::Tuple: for (const ExprPtr& x : e.as<TupleExpr>()->elements) visit(*x); break;
        case ExprKind::ArrayInit: for (const ExprPtr& x : e.as<ArrayInitExpr>()->elements) visit(*x); break;
        case ExprKind::Cast: visit(*e.as<CastExpr>()->operand); break;
        case ExprKind::Convert: visit(*e.as<ConvertExpr>()->operand); break;
        default: break;
    }
}

void forEachPart(const Stmt& s, const std::function<void(const Stmt&)>& visitStmt,
                 const std::function<void(const Expr&)>& visitExpr) {
    auto expr = [&](const ExprPtr& e) {
        if (e) visitExpr(*e);
    };
    auto stmt = [&](const StmtPtr& st) {
        if (st) visitStmt(*st);
    };
    switch (s.kind) {
        case StmtKind::Block: for (const StmtPtr& b : s.as<BlockStmt>()->body) stmt(b); break;
        case StmtKind::Expression: expr(s.as<ExprStmt>()->expr); break;
        case StmtKind::VarDecl: for (const VarDecl& v : s.as<VarDeclStmt>()->vars) expr(v.init); break;
        case StmtKind::If: {
            auto& st = *s.as<IfStmt>();
            expr(st.cond);
            stmt(st.thenStmt);
            stmt(st.elseStmt);
            break;
        }
        case StmtKind::While: expr(s.as<WhileStmt>()->cond); stmt(s.as<WhileStmt>()->body); break;
        case StmtKind::For: {
            auto& st = *s.as<ForStmt>();
            stmt(st.init);
            expr(st.cond);
            expr(st.step);
            stmt(st.body);
            break;
        }
        case StmtKind::Return: expr(s.as<ReturnStmt>()->value); break;
        case StmtKind::Illuminance: {
            auto& st = *s.as<IlluminanceStmt>();
            for (const ExprPtr& a : st.args) expr(a);
            stmt(st.body);
            break;
        }
        case StmtKind::Illuminate: {
            auto& st = *s.as<IlluminateStmt>();
            expr(st.position);
            expr(st.axis);
            expr(st.angle);
            stmt(st.body);
            break;
        }
        case StmtKind::Solar: {
            auto& st = *s.as<SolarStmt>();
            expr(st.axis);
            expr(st.angle);
            stmt(st.body);
            break;
        }
        case StmtKind::Gather: {
            auto& st = *s.as<GatherStmt>();
            for (const ExprPtr& a : st.args) expr(a);
            stmt(st.body);
            stmt(st.elseBody);
            break;
        }
        default: break;
    }
}

}  // namespace shadetree::sl
