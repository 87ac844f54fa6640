// What the checker's two passes share (see sema.cpp).
#pragma once

#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "compiler/basic/diagnostics.h"
#include "compiler/frontend/ast.h"

namespace shadetree::sl::sema {

inline std::string quote(const std::string& s) { return "'" + s + "'"; }

// What pass 2 needs to know about each function beyond the tree.
struct GlobalAccess {
    Symbol* symbol;
    SourceLoc loc;
    bool write;
    bool inLightLoop;  // lexically inside an illuminance body
};

struct CallSite {
    CallExpr* call;
    FunctionDecl* callee;
};

struct FunctionFacts {
    std::vector<GlobalAccess> globals;
    std::vector<CallSite> calls;
    SourceLoc firstIlluminance;  // valid if the body uses illuminance
    SourceLoc firstIlluminate;   // illuminate or solar
    const char* illuminateWord = nullptr;
    bool usesIlluminate = false;  // illuminate (not solar): it reads Ps
    SourceLoc firstRaytrace;
    std::string raytraceWhat;
    // Calls of built-ins that only surface and volume shaders may make (diffuse, ...).
    std::vector<std::pair<SourceLoc, std::string>> surfaceOnlyCalls;
};

using FactsMap = std::unordered_map<const FunctionDecl*, FunctionFacts>;
// (location, message) of what was reported, so that a function shared by
// several shaders has each problem reported once.
using ReportedSet = std::set<std::pair<std::string, std::string>>;

// A "receive:..." message name of illuminance: the loop writes the value after it.
bool isReceivedMessage(const Expr& name);

// Pass 1: names, types, overloads, conversions, loops, recursion.
void checkNamesAndTypes(TranslationUnit& unit, Diagnostics& diags, FactsMap& facts);
// Pass 2, for one shader and everything it calls: globals per shader type,
// statement placement, ray tracing, uniform/varying.
void checkShaderRules(FunctionDecl& shader, Diagnostics& diags, FactsMap& facts, ReportedSet& reported);

}  // namespace shadetree::sl::sema
