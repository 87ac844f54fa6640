// Diagnostics in clang's form:
//   file:line:col: error: message
//     source line
//        ^
// followed by notes ("in expansion of macro", "included from here", related
// places). The library never prints or exits by itself: it collects
// diagnostics, and the caller renders them.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "compiler/basic/source.h"

namespace shadetree::sl {

enum class Severity { Note, Warning, Error };

struct Note {
    SourceLoc loc;  // may be invalid: the note is then printed without a location
    std::string message;
};

struct Diagnostic {
    Severity severity = Severity::Error;
    SourceLoc loc;
    std::string message;
    std::vector<Note> notes;
};

struct DiagnosticOptions {
    bool warningsAsErrors = false;  // -Werror
    bool suppressWarnings = false;  // -w
};

class Diagnostics {
public:
    explicit Diagnostics(const SourceManager& sources, DiagnosticOptions options = {})
        : sources_(sources), options_(options) {}

    // Returns the stored diagnostic so that notes can be attached; a
    // suppressed warning returns a scratch object that is never rendered.
    Diagnostic& error(SourceLoc loc, std::string message);
    Diagnostic& warning(SourceLoc loc, std::string message);
    // A stand-alone note (e.g. "#pragma ignored").
    Diagnostic& note(SourceLoc loc, std::string message);

    bool hasErrors() const { return errorCount_ > 0; }
    int errorCount() const { return errorCount_; }
    int warningCount() const { return warningCount_; }
    const std::deque<Diagnostic>& all() const { return diagnostics_; }

    // Renders one diagnostic with its source line, caret and notes (including
    // the macro-expansion and include chains of its location).
    std::string render(const Diagnostic& d) const;
    std::string renderAll() const;
    // "file:line:col" (or "file:line", or "<unknown>").
    std::string formatLoc(SourceLoc loc) const;

    const SourceManager& sources() const { return sources_; }

private:
    Diagnostic& add(Severity s, SourceLoc loc, std::string message);
    void renderLocated(std::string& out, const char* label, SourceLoc loc,
                       const std::string& message, bool withSource) const;

    const SourceManager& sources_;
    DiagnosticOptions options_;
    std::deque<Diagnostic> diagnostics_;  // a deque: references stay valid as diagnostics are added
    Diagnostic scratch_;
    int errorCount_ = 0;
    int warningCount_ = 0;
};

}  // namespace shadetree::sl
