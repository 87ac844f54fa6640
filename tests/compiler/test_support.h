// Small helpers shared by the compiler's test programs.
#pragma once

#include <string>
#include <vector>

#include "compiler/basic/diagnostics.h"

namespace shadetree::sl::test {

// "line:col: message" for every error, in the order reported.
inline std::vector<std::string> errorLines(const Diagnostics& diags) {
    std::vector<std::string> out;
    for (const Diagnostic& d : diags.all())
        if (d.severity == Severity::Error)
            out.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) + ": " + d.message);
    return out;
}

// Every error rendered with its source line, for a failed expectation's message.
inline std::string renderedErrors(const Diagnostics& diags) {
    std::string s;
    for (const Diagnostic& d : diags.all())
        if (d.severity == Severity::Error) s += diags.render(d);
    return s;
}

}  // namespace shadetree::sl::test
