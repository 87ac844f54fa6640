// The compiler's front end as one call: read, preprocess, lex, parse, check.
// The command-line tools and the renderer use this; the phases stay
// callable one by one for tests.
#pragma once

#include <memory>
#include <string>

#include "compiler/basic/diagnostics.h"
#include "compiler/basic/source.h"
#include "compiler/frontend/ast.h"
#include "compiler/frontend/preprocess.h"

namespace shadetree::sl {

struct FrontEndOptions {
    PreprocessOptions preprocess;
    DiagnosticOptions diagnostics;
};

enum class FrontEndStatus {
    Ok,          // no errors (there may be warnings)
    Errors,      // the source has errors; see diagnostics
    Unreadable,  // the file could not be read; see readError
};

struct FrontEndResult {
    FrontEndStatus status = FrontEndStatus::Ok;
    std::string readError;                   // for Unreadable
    std::unique_ptr<SourceManager> sources;  // owns the text the diagnostics point into
    std::unique_ptr<Diagnostics> diagnostics;
    std::unique_ptr<TranslationUnit> unit;   // null when the source could not be parsed at all
};

// `displayPath` names the source in diagnostics and is where #include "..." looks first.
FrontEndResult compileSource(const std::string& displayPath, std::string text,
                             const FrontEndOptions& options);
FrontEndResult compileFile(const std::string& path, const FrontEndOptions& options);

}  // namespace shadetree::sl
