#include "compiler/compiler.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "compiler/frontend/lexer.h"
#include "compiler/frontend/parser.h"
#include "compiler/frontend/sema.h"

namespace shadetree::sl {

FrontEndResult compileSource(const std::string& displayPath, std::string text,
                             const FrontEndOptions& options) {
    FrontEndResult result;
    result.sources = std::make_unique<SourceManager>();
    result.diagnostics = std::make_unique<Diagnostics>(*result.sources, options.diagnostics);
    Diagnostics& diags = *result.diagnostics;

    auto shared = std::make_shared<const std::string>(std::move(text));
    std::vector<PPToken> raw = preprocess(displayPath, shared, options.preprocess, *result.sources, diags);
    std::vector<Token> tokens = lex(raw, diags);
    result.unit = parse(tokens, diags);
    // Types are checked only when the syntax is right: a tree patched up after
    // a syntax error would bring a cascade of follow-on type errors.
    if (result.unit && !diags.hasErrors()) check(*result.unit, diags);
    result.status = diags.hasErrors() ? FrontEndStatus::Errors : FrontEndStatus::Ok;
    return result;
}

FrontEndResult compileFile(const std::string& path, const FrontEndOptions& options) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0 || S_ISDIR(st.st_mode)) {
        FrontEndResult r;
        r.status = FrontEndStatus::Unreadable;
        r.readError = S_ISDIR(st.st_mode) ? "is a directory" : std::strerror(errno);
        return r;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        FrontEndResult r;
        r.status = FrontEndStatus::Unreadable;
        r.readError = std::strerror(errno);
        return r;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return compileSource(path, text.str(), options);
}

}  // namespace shadetree::sl
