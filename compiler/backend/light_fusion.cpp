#include "compiler/backend/light_fusion.h"

#include "compiler/frontend/builtins.h"

namespace shadetree::sl {

namespace {

struct Scan {
    const CallExpr* diffuse = nullptr;
    const CallExpr* specular = nullptr;
    int lightingCalls = 0;  // diffuse and specular calls, conditional ones included
    bool blocked = false;   // something that hoisting could reorder, or a call it cannot share
};

bool hasOutputs(const BuiltinOverload& o) {
    for (const BuiltinParam& p : o.params)
        if (p.isOutput) return true;
    return false;
}

// Walks `e`; `conditional` is true below ?: branches and the right of && and ||.
void scan(const Expr& e, bool conditional, bool top, Scan& s) {
    if (s.blocked) return;
    if (auto* a = e.as<AssignExpr>(); a && !top) {
        s.blocked = true;
        return;
    }
    if (auto* c = e.as<CallExpr>()) {
        if (c->function || !c->builtin || hasOutputs(*c->builtin)) {
            s.blocked = true;
            return;
        }
        const BuiltinFunction& fn = *c->builtin->function;
        if (fn.family == BuiltinFamily::String || fn.family == BuiltinFamily::Message || fn.has(kDerivatives)) {
            s.blocked = true;
            return;
        }
        const bool isDiffuse = fn.id == BuiltinId::diffuse, isSpecular = fn.id == BuiltinId::specular;
        if (isDiffuse || isSpecular) {
            ++s.lightingCalls;
            if (!conditional) (isDiffuse ? s.diffuse : s.specular) = c;
        }
    }
    if (auto* t = e.as<TernaryExpr>()) {
        scan(*t->cond, conditional, false, s);
        scan(*t->thenExpr, true, false, s);
        scan(*t->elseExpr, true, false, s);
        return;
    }
    if (auto* b = e.as<BinaryExpr>(); b && (b->op == BinaryOp::And || b->op == BinaryOp::Or)) {
        scan(*b->lhs, conditional, false, s);
        scan(*b->rhs, true, false, s);
        return;
    }
    forEachChild(e, [&](const Expr& child) { scan(child, conditional, false, s); });
}

}  // namespace

std::optional<FusableLighting> findFusableLighting(const Expr& e) {
    Scan s;
    scan(e, false, true, s);
    if (s.blocked || s.lightingCalls != 2 || !s.diffuse || !s.specular) return std::nullopt;
    // The lights see N (rsl_evalLight): one pass serves both only for the same normal.
    if (exprText(*s.diffuse->args[0]) != exprText(*s.specular->args[0])) return std::nullopt;
    return FusableLighting{s.diffuse, s.specular};
}

}  // namespace shadetree::sl
