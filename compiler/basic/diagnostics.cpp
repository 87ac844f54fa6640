#include "compiler/basic/diagnostics.h"

#include <algorithm>

namespace shadetree::sl {

Diagnostic& Diagnostics::add(Severity s, SourceLoc loc, std::string message) {
    if (s == Severity::Warning) {
        if (options_.suppressWarnings) {
            scratch_ = {};
            return scratch_;
        }
        if (options_.warningsAsErrors) s = Severity::Error;
    }
    if (s == Severity::Error) ++errorCount_;
    if (s == Severity::Warning) ++warningCount_;
    diagnostics_.push_back({s, loc, std::move(message), {}});
    return diagnostics_.back();
}

Diagnostic& Diagnostics::error(SourceLoc loc, std::string message) {
    return add(Severity::Error, loc, std::move(message));
}
Diagnostic& Diagnostics::warning(SourceLoc loc, std::string message) {
    return add(Severity::Warning, loc, std::move(message));
}
Diagnostic& Diagnostics::note(SourceLoc loc, std::string message) {
    return add(Severity::Note, loc, std::move(message));
}

std::string Diagnostics::formatLoc(SourceLoc loc) const {
    if (loc.file == kNoFile || loc.file >= sources_.fileCount()) return "<unknown>";
    std::string out = sources_.file(loc.file).path;
    if (loc.line) {
        out += ":" + std::to_string(loc.line);
        if (loc.column) out += ":" + std::to_string(loc.column);
    }
    return out;
}

void Diagnostics::renderLocated(std::string& out, const char* label, SourceLoc loc,
                                const std::string& message, bool withSource) const {
    if (loc.file != kNoFile) {
        out += formatLoc(loc);
        out += ": ";
    }
    out += label;
    out += ": ";
    out += message;
    out += '\n';
    if (!withSource || !loc.valid() || loc.file >= sources_.fileCount()) return;
    std::string_view line = sources_.lineText(loc.file, loc.line);
    if (line.empty()) return;
    out += line;
    out += '\n';
    // The caret keeps tabs so it lines up under the source text.
    std::string caret;
    for (uint32_t i = 1; i < loc.column && i - 1 < line.size(); ++i)
        caret += line[i - 1] == '\t' ? '\t' : ' ';
    out += caret + "^\n";
}

std::string Diagnostics::render(const Diagnostic& d) const {
    static const char* labels[] = {"note", "warning", "error"};
    std::string out;
    renderLocated(out, labels[static_cast<int>(d.severity)], d.loc, d.message, true);
    // Macro expansions, innermost first, then the include chain of the
    // outermost call site (where the user's own text is).
    // Macro expansions, innermost first; then the include chain of the file
    // the text is written in and, when the outermost call site is in another
    // file, that file's chain too.
    SourceLoc where = d.loc;
    for (ExpansionId e = d.loc.expansion; e != kNoExpansion;) {
        const MacroExpansion& m = sources_.expansion(e);
        renderLocated(out, "note", m.callSite, "in expansion of macro '" + m.macro + "'", true);
        where = m.callSite;
        e = m.callSite.expansion;
    }
    std::vector<FileId> shown;
    for (FileId start : {d.loc.file, where.file}) {
        for (FileId f = start; f != kNoFile && f < sources_.fileCount();) {
            if (std::find(shown.begin(), shown.end(), f) != shown.end()) break;
            shown.push_back(f);
            SourceLoc from = sources_.file(f).includedFrom;
            if (!from.valid()) break;
            renderLocated(out, "note", from, "in file included from here", false);
            f = from.file;
        }
    }
    for (const Note& n : d.notes) renderLocated(out, "note", n.loc, n.message, n.loc.valid());
    return out;
}

std::string Diagnostics::renderAll() const {
    std::string out;
    for (const Diagnostic& d : diagnostics_) out += render(d);
    return out;
}

}  // namespace shadetree::sl
