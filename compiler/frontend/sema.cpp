// The checker, in two passes over the tree (typecheck.cpp, shader_rules.cpp):
//  1. Names and types (TypeChecker): scopes, symbols, the type of every
//     expression, overloads chosen by argument types and the expected
//     result type, implicit conversions made explicit, lvalues, loop depth,
//     constant array indices, and the call graph (for recursion).
//  2. Shader rules and variability (ShaderAnalysis), once per shader over
//     everything it calls: which globals it reads and writes and whether its
//     type may, where illuminance/illuminate/solar may appear, and
//     uniform/varying. A function's formals take the variability of the
//     arguments of each call, so each (function, argument variability,
//     control-flow variability) combination is analysed once.
#include "compiler/frontend/sema.h"

#include "compiler/frontend/sema_internal.h"

namespace shadetree::sl {

void check(TranslationUnit& unit, Diagnostics& diags) {
    sema::FactsMap facts;
    sema::checkNamesAndTypes(unit, diags, facts);
    sema::ReportedSet reported;
    for (auto& shader : unit.shaders) sema::checkShaderRules(*shader, diags, facts, reported);
    // Each function's own (direct) use of globals, for the back end.
    for (auto& [f, ff] : facts) {
        if (!f || f->isShader) continue;
        auto* fn = const_cast<FunctionDecl*>(f);
        for (const sema::GlobalAccess& g : ff.globals)
            (g.write ? fn->globals.written : fn->globals.read).insert(g.symbol->name);
    }
}

}  // namespace shadetree::sl
