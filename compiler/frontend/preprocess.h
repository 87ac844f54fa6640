// The C preprocessor, through Boost.Wave. Produces a stream of raw tokens,
// each located where its text was written (see source.h).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "compiler/basic/diagnostics.h"
#include "compiler/basic/source.h"

namespace shadetree::sl {

enum class PPTokenKind : uint8_t {
    Identifier,   // includes C/C++ keywords: the lexer classifies RSL keywords
    Number,
    String,       // text keeps the quotes and escapes as written
    Punctuator,   // text is the operator as written: "+=", "(", ...
    Unknown,      // a character that is no token (the lexer reports it)
    EndOfFile,
};

struct PPToken {
    PPTokenKind kind;
    std::string text;
    SourceLoc loc;
};

struct PreprocessOptions {
    std::vector<std::string> includeDirs;                       // -I, searched after the including file's folder
    std::vector<std::pair<std::string, std::string>> defines;  // -D name[=value] (value "1" when absent)
    std::vector<std::string> undefines;                         // -U name
};

// Preprocesses `text`, the contents of `path` (registered in `sources` here).
// Errors (unknown directive, missing include, unbalanced #if, ...) go to
// `diags` with their locations; the tokens up to the failure are returned,
// always ending with one EndOfFile token.
std::vector<PPToken> preprocess(const std::string& path, std::shared_ptr<const std::string> text,
                                const PreprocessOptions& options, SourceManager& sources,
                                Diagnostics& diags);

// The macros predefined for every shader (SHADETREE and the harmless ones real
// shaders test for), as name/value pairs, for documentation and --info.
std::vector<std::pair<std::string, std::string>> predefinedMacros();

}  // namespace shadetree::sl
