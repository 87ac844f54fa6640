// The C preprocessor, through Boost.Wave.
//
// Wave does the preprocessing; this file feeds it the files, turns its tokens
// into PPTokens with SourceLocs, and turns its exceptions into diagnostics.
//
// Locations through macros. Wave keeps every token's original position: a
// token copied out of a macro body still says where the #define wrote it, an
// argument still says where the call site wrote it. What Wave does not say is
// which expansion a token came out of, so we write that into the token: the
// expanding_*_macro hooks register the expansion (macro, call site), and
// expanded_macro, which sees each replacement list before it is rescanned,
// stamps the expansion's id into the high bits of the column of every token
// that has no stamp yet, with a bit telling whether it was spelled in the
// macro's body. Arguments are expanded before the replacement list exists and
// rescanning comes after the stamping, so a token carries the innermost
// expansion it came from: a body token its macro's, an argument written in
// the file the macro it was passed to. A call site spelled in another macro's
// body carries that body's stamp, which chains the expansions. Body tokens map
// to the inclusion that defined the macro; other tokens to the open file of
// their name. Wave copies tokens on write, so the definitions stay clean.
//
// Errors. Wave reports them through the throw_exception hook; each becomes a
// diagnostic, and Wave goes on in place where its state allows or unwinds to
// the next line where it does not. What Wave cannot survive (an empty
// #pragma, unbounded recursion) is stopped before it gets there.
#include "compiler/frontend/preprocess.h"

#include <boost/wave.hpp>
#include <boost/wave/cpplexer/cpp_lex_iterator.hpp>
#include <boost/wave/cpplexer/cpp_lex_token.hpp>
#include <boost/thread/thread.hpp>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace shadetree::sl {
namespace {

namespace wave = boost::wave;
namespace fs = std::filesystem;

using WaveToken = wave::cpplexer::lex_token<>;
using WaveLexer = wave::cpplexer::lex_iterator<WaveToken>;
using WavePosition = WaveToken::position_type;
using WaveString = WaveToken::string_type;

// Deep enough for any real shader library, shallow enough to stop a file that
// includes itself long before the stack or the memory suffers.
constexpr size_t kMaxIncludeDepth = 200;
// Wave may report a problem again and again when it cannot make progress;
// this many errors, or this many repeats of one, end preprocessing.
constexpr int kMaxWaveErrors = 200;
constexpr int kMaxRepeats = 20;
// Wave recurses once per macro call nested in another's arguments or rescan,
// and once per parenthesis when it evaluates #if; these limits, and the stack
// of the thread Wave runs on, keep pathological input from overflowing it.
constexpr size_t kMaxMacroNesting = 512;
constexpr size_t kMaxIfParentheses = 1024;
constexpr size_t kWaveStackSize = size_t(256) << 20;
// A bound on one expansion, against macros that double at every level.
constexpr size_t kMaxExpansionTokens = 1'000'000;

// --- Stamping expansions into Wave columns --------------------------------

static_assert(sizeof(std::size_t) >= 8, "expansion stamps need a 64-bit column");
constexpr uint64_t kColumnMask = 0xffffffffu;
constexpr int kStampShift = 32;
constexpr uint64_t kStampMask = 0x7fffffffu;  // expansion id + 1; 0 = no stamp
constexpr uint64_t kBodyBit = uint64_t(1) << 63;

struct Stamp {
    uint32_t column;
    ExpansionId expansion;
    bool body;  // spelled in the body of the macro of `expansion`
};

Stamp readStamp(uint64_t column) {
    uint64_t tag = (column >> kStampShift) & kStampMask;
    return {uint32_t(column & kColumnMask), tag ? ExpansionId(tag - 1) : kNoExpansion,
            (column & kBodyBit) != 0};
}

uint32_t clampLine(std::size_t line) {
    return line > 0xffffffffu ? 0xffffffffu : uint32_t(line);
}

std::string toStd(const WaveString& s) { return std::string(s.c_str(), s.size()); }

// --- Per-run state shared by the hooks, the input policy and the driver ---

struct StopPreprocessing {};  // thrown from hooks to end the run
struct ResumeAfterError {};   // thrown from hooks where Wave must unwind to resynchronize

struct OpenFile {
    FileId id;             // changes with #line "name"
    std::string waveName;  // the name Wave gives this file's positions
    fs::path dir;          // where its quoted #includes are searched first
    size_t ifDepth;        // #if nesting when it was entered
    FileId textFile;       // the inclusion holding the text, whatever #line says
    int64_t lineDelta = 0; // real line - reported line, after #line
};

struct ActiveExpansion {
    bool real = false;  // false for __FILE__/__LINE__, which have no body
    ExpansionId id = kNoExpansion;
    std::string defFileName;  // Wave name of the file holding the #define
    std::unordered_set<uint64_t> bodyPositions;  // line << 32 | column
};

struct State {
    State(SourceManager& s, Diagnostics& d, const PreprocessOptions& o)
        : sources(s), diags(d), options(o) {}

    SourceManager& sources;
    Diagnostics& diags;
    const PreprocessOptions& options;

    FileId mainFile = kNoFile;
    std::vector<OpenFile> includeStack;
    std::unordered_map<std::string, FileId> latestFile;  // Wave name -> newest FileId
    std::unordered_map<std::string, FileId> macroFile;   // macro -> FileId of its #define
    std::unordered_map<std::string, size_t> macroParams; // function-like macro -> parameters
    std::unordered_map<ExpansionId, FileId> expansionFile;  // where its body lives
    std::vector<ActiveExpansion> expansions;  // expanding, replacement list not yet seen
    size_t macroDepth = 0;                    // expansions not yet rescanned

    SourceLoc directiveLoc;                 // the directive Wave is executing
    wave::token_id directive = wave::T_EOF;  // and which it is
    std::vector<SourceLoc> ifLocs;          // per #if depth: the #if that opened it
    std::vector<std::string> ifNames;       // "#if", "#ifdef", "#ifndef"
    struct {
        std::shared_ptr<const std::string> text;
        std::string path;
        fs::path dir;
    } include;  // the file locate_include_file found, about to be opened

    // The lines of the latest #if/#elif, and the '(' its expression holds so far.
    struct {
        FileId file = kNoFile;
        uint32_t first = 0, last = 0;
        size_t parentheses = 0;
    } ifExpression;
    SourceLoc topCall;  // the call site of the outermost expansion under way
    bool mayRepeat = false;  // after an error Wave may hand out recent tokens again
    int waveErrors = 0;
    std::string lastError;  // place and message of the last error from Wave
    int repeats = 0;        // how often it came again in a row
    std::unordered_map<FileId, std::vector<size_t>> lineStarts;  // built when first needed
    std::set<std::pair<FileId, std::string>> pragmasNoted;        // (file, pragma name) already noted

    // A #pragma the compiler ignores: PRMan's lint switch, common in shader headers, silently;
    // any other with a note, once per name in each file.
    void ignorePragma(const SourceLoc& at, const std::string& name) {
        static const std::set<std::string> kKnown = {"nolint"};
        const std::string first = name.substr(0, name.find(' '));
        if (kKnown.count(first) || !pragmasNoted.emplace(at.file, name).second) return;
        diags.note(at, name.empty() ? "ignoring #pragma" : "ignoring #pragma " + name);
    }

    FileId registerFile(const std::string& name, std::shared_ptr<const std::string> text,
                        SourceLoc includedFrom) {
        FileId id = sources.addFile(name, std::move(text), includedFrom);
        latestFile[name] = id;
        return id;
    }

    // The FileId for a Wave file name: the innermost open file of that name,
    // else the newest inclusion of it, else a new text-less file (the command
    // line, Wave's built-ins).
    FileId fileFor(const char* name, size_t len) {
        for (size_t i = includeStack.size(); i-- > 0;) {
            const std::string& n = includeStack[i].waveName;
            if (n.size() == len && std::memcmp(n.data(), name, len) == 0) return includeStack[i].id;
        }
        std::string key(name, len);
        auto it = latestFile.find(key);
        if (it != latestFile.end()) return it->second;
        return registerFile(key, nullptr, {});
    }

    SourceLoc locate(const WavePosition& pos) {
        Stamp s = readStamp(pos.get_column());
        SourceLoc loc;
        loc.line = clampLine(pos.get_line());
        loc.column = s.column;
        loc.expansion = s.expansion;
        if (s.body) {
            auto it = expansionFile.find(s.expansion);
            if (it != expansionFile.end()) loc.file = it->second;
        }
        if (loc.file == kNoFile) loc.file = fileFor(pos.get_file().c_str(), pos.get_file().size());
        return loc;
    }

    // Where `loc`, a place in the file being read, is in that file's text
    // (Wave's line numbers follow #line; the text does not).
    std::optional<std::pair<std::string_view, size_t>> rawText(SourceLoc loc) {
        FileId textFile = loc.file;
        int64_t line = loc.line;
        if (!includeStack.empty() && includeStack.back().id == loc.file) {
            textFile = includeStack.back().textFile;
            line += includeStack.back().lineDelta;
        }
        if (textFile >= sources.fileCount() || !sources.file(textFile).text) return std::nullopt;
        std::string_view text = *sources.file(textFile).text;
        std::vector<size_t>& starts = lineStarts[textFile];
        if (starts.empty()) {
            starts.push_back(0);
            for (size_t i = 0; i < text.size(); ++i)
                if (text[i] == '\n') starts.push_back(i + 1);
        }
        if (line < 1 || size_t(line) > starts.size()) return std::nullopt;
        size_t offset = starts[size_t(line) - 1] + (loc.column ? loc.column - 1 : 0);
        if (offset > text.size()) return std::nullopt;
        return std::pair{text, offset};
    }

    SourceLoc locate(const char* file, std::size_t line, std::size_t column) {
        Stamp s = readStamp(column);
        SourceLoc loc;
        loc.file = file && *file ? fileFor(file, std::strlen(file)) : mainFile;
        loc.line = clampLine(line);
        loc.column = s.column;
        loc.expansion = s.expansion;
        return loc;
    }
};

// Wave error texts carry "severity: error text: detail"; the detail is what
// our own messages need.
std::string waveDetail(const char* description, const char* errorText) {
    std::string d = description ? description : "";
    size_t at = errorText ? d.find(errorText) : std::string::npos;
    if (at == std::string::npos) return d;
    d.erase(0, at + std::strlen(errorText));
    if (d.rfind(": ", 0) == 0) d.erase(0, 2);
    while (!d.empty() && (d.back() == '\n' || d.back() == ' ')) d.pop_back();
    return d;
}

std::string trim(std::string s) {
    size_t b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return {};
    size_t e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

// "#  ifdef" -> "#ifdef"
std::string directiveName(const WaveString& text) {
    std::string out;
    for (char c : toStd(text))
        if (c != ' ' && c != '\t') out += c;
    return out;
}

template <typename Container>
std::string joinTokens(const Container& tokens) {
    std::string out;
    for (const auto& t : tokens) {
        wave::token_id id = wave::token_id(t);
        if (IS_CATEGORY(id, wave::EOLTokenType) || IS_CATEGORY(id, wave::EOFTokenType)) continue;
        out += toStd(t.get_value());
    }
    return trim(out);
}

// Counts the arguments of the macro call written at `at` in `text` (Wave
// reports a wrong count without the count itself). Returns -1 when the call
// cannot be read back.
int countCallArguments(std::string_view text, size_t at, const std::string& name) {
    constexpr size_t npos = std::string_view::npos;
    if (at > text.size() || text.compare(at, name.size(), name) != 0) return -1;
    // Steps over a comment or an escaped newline at i, if there is one.
    auto skipComment = [&](size_t& i) {
        if (text.compare(i, 2, "/*") == 0) {
            size_t end = text.find("*/", i + 2);
            i = end == npos ? text.size() : end + 2;
        } else if (text.compare(i, 2, "//") == 0) {
            i = std::min(text.find('\n', i), text.size());
        } else if (text.compare(i, 2, "\\\n") == 0) {
            i += 2;
        } else {
            return false;
        }
        return true;
    };
    size_t i = at + name.size();
    while (i < text.size() && (std::isspace(static_cast<unsigned char>(text[i])) ? (++i, true) : skipComment(i))) {
    }
    if (i >= text.size() || text[i] != '(') return -1;
    int depth = 0, commas = 0;
    while (i < text.size()) {
        if (skipComment(i)) continue;
        char c = text[i++];
        if (c == '"' || c == '\'') {
            while (i < text.size() && text[i] != c && text[i] != '\n') i += text[i] == '\\' ? 2 : 1;
            ++i;
        } else if (c == '(') {
            ++depth;
        } else if (c == ')' && --depth == 0) {
            return commas + 1;
        } else if (c == ',' && depth == 1) {
            ++commas;
        }
    }
    return -1;
}

std::string plural(size_t n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// --- Hooks -----------------------------------------------------------------

class Context;

// Wave calls these as it goes; each keeps the locations and diagnostics
// straight. Every hook reports through State; none throws except to stop.
class Hooks : public wave::context_policies::default_preprocessing_hooks {
public:
    explicit Hooks(State* state) : state_(state) {}

    // Handing the text read by locate_include_file to the input policy, so
    // that Wave lexes exactly what the SourceManager shows.
    std::shared_ptr<const std::string> includeText() const {
        auto text = state_->include.text;
        return text ? text : std::make_shared<const std::string>();
    }

    template <typename ContextT, typename TokenT, typename ContainerT>
    bool expanding_object_like_macro(ContextT const&, TokenT const& macro,
                                     ContainerT const& definition, TokenT const& call) {
        beginExpansion(macro, definition, call);
        return false;
    }

    template <typename ContextT, typename TokenT, typename ContainerT, typename IteratorT>
    bool expanding_function_like_macro(ContextT const&, TokenT const& macro,
                                       std::vector<TokenT> const&, ContainerT const& definition,
                                       TokenT const& call, std::vector<ContainerT> const&,
                                       IteratorT const&, IteratorT const&) {
        beginExpansion(macro, definition, call);
        return false;
    }

    // `result` is Wave's own non-const replacement list, handed over as const.
    template <typename ContextT, typename ContainerT>
    void expanded_macro(ContextT const&, ContainerT const& result) {
        State& s = *state_;
        if (s.expansions.empty()) return;
        ActiveExpansion e = std::move(s.expansions.back());
        s.expansions.pop_back();
        if (!e.real) return;
        if (result.size() > kMaxExpansionTokens) {
            s.diags.error(s.sources.expansion(e.id).callSite, "macro expansion too large");
            throw StopPreprocessing{};
        }
        for (auto& token : const_cast<ContainerT&>(result)) {
            WavePosition pos = token.get_position();
            uint64_t column = pos.get_column();
            if (column >> kStampShift) continue;  // already from an inner expansion
            bool body = pos.get_file().size() == e.defFileName.size() &&
                        e.defFileName == pos.get_file().c_str() &&
                        e.bodyPositions.count(uint64_t(pos.get_line()) << 32 | column);
            column |= uint64_t(e.id + 1) << kStampShift;
            if (body) column |= kBodyBit;
            pos.set_column(column);
            token.set_position(pos);
        }
    }

    // Ends an expansion (see macroDepth); counts the parentheses a macro
    // called on an #if line brings into its expression (see kMaxIfParentheses).
    template <typename ContextT, typename ContainerT>
    void rescanned_macro(ContextT const&, ContainerT const& result) {
        State& s = *state_;
        if (s.macroDepth > 0) --s.macroDepth;
        const auto& e = s.ifExpression;
        if (s.macroDepth > 0 || s.topCall.file != e.file || s.topCall.line < e.first ||
            s.topCall.line > e.last)
            return;
        for (const auto& t : result)
            if (wave::token_id(t) == wave::T_LEFTPAREN) ++s.ifExpression.parentheses;
        checkIfParentheses();
    }

    template <typename ContextT, typename TokenT, typename ParametersT, typename DefinitionT>
    void defined_macro(ContextT const&, TokenT const& name, bool isFunctionLike,
                       ParametersT const& parameters, DefinitionT const&, bool) {
        State& s = *state_;
        std::string macro = toStd(name.get_value());
        s.macroFile[macro] = s.locate(name.get_position()).file;
        if (isFunctionLike)
            s.macroParams[macro] = parameters.size();
        else
            s.macroParams.erase(macro);
    }

    template <typename ContextT, typename TokenT>
    bool found_directive(ContextT const& ctx, TokenT const& directive) {
        State& s = *state_;
        s.directiveLoc = s.locate(directive.get_position());
        s.directive = wave::token_id(directive);
        size_t depth = ifDepth(ctx);
        size_t fileDepth = s.includeStack.empty() ? 0 : s.includeStack.back().ifDepth;
        switch (wave::token_id(directive)) {
        case wave::T_PP_IF:
        case wave::T_PP_IFDEF:
        case wave::T_PP_IFNDEF:
            if (s.ifLocs.size() <= depth) {
                s.ifLocs.resize(depth + 1);
                s.ifNames.resize(depth + 1);
            }
            s.ifLocs[depth] = s.directiveLoc;
            s.ifNames[depth] = directiveName(directive.get_value());
            if (wave::token_id(directive) == wave::T_PP_IF) startIfExpression();
            break;
        case wave::T_PP_PRAGMA:
            // Wave crashes on a #pragma with nothing after it.
            if (pragmaIsEmpty()) {
                s.ignorePragma(s.directiveLoc, "");
                return true;
            }
            break;
        case wave::T_PP_ELIF:
            startIfExpression();
            [[fallthrough]];
        case wave::T_PP_ELSE:
        case wave::T_PP_ENDIF:
            // A conditional must close inside the file that opened it; Wave
            // would let a header's #endif close its includer's #if.
            if (depth <= fileDepth) {
                s.diags.error(s.directiveLoc,
                              "unbalanced " + directiveName(directive.get_value()));
                return true;  // skip it
            }
            break;
        default:
            break;
        }
        return false;
    }

    template <typename ContextT, typename ContainerT>
    bool found_unknown_directive(ContextT const&, ContainerT const& line, ContainerT&) {
        State& s = *state_;
        SourceLoc loc;  // at the '#'
        std::string name;
        for (const auto& t : line) {
            wave::token_id id = wave::token_id(t);
            if (IS_CATEGORY(id, wave::WhiteSpaceTokenType)) continue;
            if (!loc.valid()) {
                loc = s.locate(t.get_position());
                if (id == wave::T_POUND) continue;
            }
            name = toStd(t.get_value());
            break;
        }
        if (name.empty() || name[0] != '#') name.insert(0, "#");
        s.diags.error(loc, "unknown preprocessor directive '" + name + "'");
        return true;  // drop the line
    }

    template <typename ContextT, typename ContainerT>
    bool found_error_directive(ContextT const&, ContainerT const& message) {
        State& s = *state_;
        std::string text = joinTokens(message);
        s.diags.error(s.directiveLoc, text.empty() ? "#error" : "#error " + text);
        return true;
    }

    template <typename ContextT, typename ContainerT>
    bool found_warning_directive(ContextT const&, ContainerT const& message) {
        State& s = *state_;
        std::string text = joinTokens(message);
        s.diags.warning(s.directiveLoc, text.empty() ? "#warning" : "#warning " + text);
        return true;
    }

    template <typename ContextT, typename ContainerT>
    void found_line_directive(ContextT const&, ContainerT const&, unsigned int line,
                              std::string const& filename) {
        State& s = *state_;
        if (line == 0 || s.includeStack.empty()) return;  // Wave rejects it next
        OpenFile& top = s.includeStack.back();
        // The line after the directive is reported as `line` from now on.
        top.lineDelta = int64_t(s.directiveLoc.line) + top.lineDelta + 1 - int64_t(line);
        std::string name = filename;
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
            name = toStd(wave::util::impl::unescape_lit(
                WaveString(name.substr(1, name.size() - 2).c_str())));
        if (name.empty()) {
            // The reported lines no longer match the text: a diagnostic should
            // show no source line rather than the wrong one.
            const SourceFile& current = s.sources.file(top.id);
            if (top.lineDelta != 0 && current.text)
                top.id = s.registerFile(current.path, nullptr, current.includedFrom);
            return;
        }
        auto known = s.latestFile.find(name);
        top.id = known != s.latestFile.end()
                     ? known->second
                     : s.registerFile(name, nullptr, s.sources.file(top.id).includedFrom);
        top.waveName = name;
    }

    // `#pragma wave ...`: Wave's own options; ignored like any other pragma.
    template <typename ContextT, typename ContainerT>
    bool interpret_pragma(ContextT const&, ContainerT&, WaveToken const& option,
                          ContainerT const&, WaveToken const& pragma) {
        State& s = *state_;
        s.ignorePragma(s.locate(pragma.get_position()), "wave " + toStd(option.get_value()));
        return true;
    }

    template <typename ContextT>
    bool locate_include_file(ContextT&, std::string& path, bool isSystem, char const*,
                             std::string& dirPath, std::string& nativeName) {
        State& s = *state_;
        if (s.includeStack.size() > kMaxIncludeDepth) {
            s.diags.error(s.directiveLoc, "#include nested too deeply (more than " +
                                              std::to_string(kMaxIncludeDepth) + " levels)");
            throw StopPreprocessing{};
        }
        std::vector<fs::path> candidates;
        fs::path wanted(path);
        if (wanted.is_absolute()) {
            candidates.push_back(wanted);
        } else {
            if (!isSystem && !s.includeStack.empty())
                candidates.push_back(s.includeStack.back().dir / wanted);
            for (const std::string& dir : s.options.includeDirs) candidates.push_back(fs::path(dir) / wanted);
        }
        for (const fs::path& c : candidates) {
            std::error_code ec;
            if (path.empty() || !fs::is_regular_file(c, ec)) continue;
            fs::path found = c.lexically_normal();
            std::ifstream in(found, std::ios::binary);
            std::ostringstream text;
            if (in) text << in.rdbuf();
            if (!in || in.bad()) {
                s.diags.error(s.directiveLoc, "cannot read include file '" + path + "'");
                return false;
            }
            std::string contents = std::move(text).str();
            // Wave wants a final newline; the shown text is the same without it.
            if (!contents.empty() && contents.back() != '\n') contents += '\n';
            s.include.text = std::make_shared<const std::string>(std::move(contents));
            s.include.path = found.string();
            s.include.dir = found.parent_path();
            nativeName = s.include.path;
            dirPath = s.include.dir.string();
            return true;
        }
        s.diags.error(s.directiveLoc, "cannot find include file '" + path + "'");
        return false;
    }

    template <typename ContextT>
    void opened_include_file(ContextT const& ctx, std::string const&, std::string const&, bool) {
        State& s = *state_;
        FileId id = s.registerFile(s.include.path, s.include.text, s.directiveLoc);
        s.includeStack.push_back({id, s.include.path, s.include.dir, ifDepth(ctx), id});
    }

    template <typename ContextT>
    void returning_from_include_file(ContextT const& ctx);

    template <typename ContextT, typename ExceptionT>
    void throw_exception(ContextT const& ctx, ExceptionT const& e);

private:
    // Notes the lines of an #if/#elif and counts the parentheses written there.
    void startIfExpression() {
        State& s = *state_;
        auto& e = s.ifExpression;
        e = {s.directiveLoc.file, s.directiveLoc.line, s.directiveLoc.line, 0};
        auto raw = s.rawText(s.directiveLoc);
        if (!raw) return;
        auto [text, start] = *raw;
        for (size_t i = start; i < text.size() && text[i] != '\n'; ++i) {
            if (text[i] == '(') ++e.parentheses;
            if (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '\n') {  // continued line
                ++i;
                ++e.last;
            }
        }
        checkIfParentheses();
    }

    // Whether the #pragma directive being read has no tokens after "pragma".
    bool pragmaIsEmpty() const {
        auto raw = state_->rawText(state_->directiveLoc);
        if (!raw) return true;  // cannot tell: skipping it is safe
        auto [text, i] = *raw;
        size_t word = text.find("pragma", i);
        if (word == std::string_view::npos) return true;
        for (i = word + 6; i < text.size() && text[i] != '\n';) {
            if (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\f' || text[i] == '\v') {
                ++i;
            } else if (text.compare(i, 2, "\\\n") == 0) {
                i += 2;
            } else if (text.compare(i, 2, "/*") == 0) {
                size_t end = text.find("*/", i + 2);
                i = end == std::string_view::npos ? text.size() : end + 2;
            } else {
                return text.compare(i, 2, "//") == 0;
            }
        }
        return true;
    }

    void checkIfParentheses() {
        State& s = *state_;
        if (s.ifExpression.parentheses <= kMaxIfParentheses) return;
        s.diags.error(s.directiveLoc, "#if expression nested too deeply (more than " +
                                          std::to_string(kMaxIfParentheses) + " parentheses)");
        throw StopPreprocessing{};
    }

    template <typename TokenT, typename ContainerT>
    void beginExpansion(TokenT const& macro, ContainerT const& definition, TokenT const& call) {
        State& s = *state_;
        if (++s.macroDepth == 1) s.topCall = s.locate(call.get_position());
        if (s.macroDepth > kMaxMacroNesting) {
            s.diags.error(s.locate(call.get_position()),
                          "macro calls nested too deeply (more than " +
                              std::to_string(kMaxMacroNesting) + " levels)");
            throw StopPreprocessing{};
        }
        ActiveExpansion e;
        const WavePosition& defPos = macro.get_position();
        if (defPos.get_file() != "<built-in>") {
            std::string name = toStd(macro.get_value());
            e.real = true;
            e.id = s.sources.addExpansion(name, s.locate(call.get_position()));
            auto file = s.macroFile.find(name);
            if (file != s.macroFile.end()) s.expansionFile[e.id] = file->second;
            e.defFileName = toStd(defPos.get_file());
            for (const auto& t : definition)
                e.bodyPositions.insert(uint64_t(t.get_position().get_line()) << 32 |
                                       t.get_position().get_column());
        }
        s.expansions.push_back(std::move(e));
    }

    template <typename ContextT>
    static size_t ifDepth(ContextT const& ctx);

    State* state_;
};

// Reads included files from the text locate_include_file already loaded.
struct IncludeInput {
    template <typename IterContext>
    class inner {
    public:
        template <typename Position>
        static void init_iterators(IterContext& iterCtx, Position const&,
                                   wave::language_support language) {
            inner& self = iterCtx;
            self.text_ = iterCtx.ctx.get_hooks().includeText();
            iterCtx.first = typename IterContext::iterator_type(
                self.text_->begin(), self.text_->end(), Position(iterCtx.filename), language);
            iterCtx.last = typename IterContext::iterator_type();
        }

    private:
        std::shared_ptr<const std::string> text_;
    };
};

using WaveContext =
    wave::context<std::string::const_iterator, WaveLexer, IncludeInput, Hooks, Context>;

// Exposes the #if nesting, which Wave keeps to itself, to the hooks.
class Context : public WaveContext {
public:
    Context(std::string::const_iterator first, std::string::const_iterator last,
            const char* name, Hooks hooks)
        : WaveContext(first, last, name, hooks) {}

    size_t ifDepth() const { return get_if_block_depth(); }
    void openFalseIf() { enter_if_block(false); }
    void closeIfBlocks(size_t depth) {
        while (get_if_block_depth() > depth && exit_if_block()) {
        }
    }
};

// --- Turning Wave's exceptions into diagnostics ------------------------------

// The message for an unterminated conditional, at the #if that opened it.
void reportUnterminatedIf(State& s, size_t depth, SourceLoc fallback) {
    bool known = depth < s.ifLocs.size() && s.ifLocs[depth].valid();
    std::string name = known && !s.ifNames[depth].empty() ? s.ifNames[depth] : "#if";
    s.diags.error(known ? s.ifLocs[depth] : fallback, "unterminated " + name + " (missing #endif)");
}

std::string macroCountMessage(State& s, const std::string& macro, SourceLoc call, bool tooFew) {
    std::string msg = "macro '" + macro + "'";
    auto params = s.macroParams.find(macro);
    if (params == s.macroParams.end()) return msg + (tooFew ? " has too few arguments" : " has too many arguments");
    msg += " expects " + plural(params->second, "argument");
    int got = -1;
    if (auto raw = call.expansion == kNoExpansion ? s.rawText(call) : std::nullopt)
        got = countCallArguments(raw->first, raw->second, macro);
    if (got >= 0 && (tooFew ? size_t(got) < params->second : size_t(got) > params->second))
        return msg + ", got " + std::to_string(got);
    return msg + (tooFew ? ", got fewer" : ", got more");
}

// The identifier written at `loc`, if the text is at hand.
std::string identifierAt(State& s, SourceLoc loc) {
    auto raw = loc.expansion == kNoExpansion ? s.rawText(loc) : std::nullopt;
    if (!raw) return {};
    auto [text, i] = *raw;
    size_t end = i;
    while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_'))
        ++end;
    return std::string(text.substr(i, end - i));
}

// Reports one of Wave's preprocessing errors; returns whether to go on.
bool report(State& s, const wave::preprocess_exception& e) {
    using PE = wave::preprocess_exception;
    int code = e.get_errorcode();
    std::string detail = waveDetail(e.description(), PE::error_text(code));
    std::string related = e.get_related_name();
    std::string name = related != "<unknown>" && !related.empty() ? related : detail;
    SourceLoc loc = s.locate(e.file_name(), e.line_no(), e.column_no());
    Severity severity = Severity::Error;
    std::string msg;
    switch (code) {
    case PE::bad_include_file:           // locate_include_file said why
    case PE::last_line_not_terminated:   // every text gets a final newline
        return true;
    case PE::missing_matching_endif:
        reportUnterminatedIf(s, 0, loc);
        return e.is_recoverable();
    case PE::unbalanced_if_endif:
        msg = "unterminated #if in included file";
        break;
    case PE::missing_matching_if:
        msg = "unbalanced " + (detail.empty() ? std::string("#endif") : detail);
        break;
    case PE::macro_redefinition:
        severity = Severity::Warning;
        msg = "macro '" + name + "' redefined";
        break;
    case PE::bad_include_statement:
        msg = "invalid #include: expected \"file\" or <file>";
        if (!detail.empty()) msg += ", found " + detail;
        break;
    case PE::ill_formed_directive: {
        std::string word = detail.substr(0, detail.find_first_of(" \t"));
        if (word == "#if" || word == "#elif")
            msg = word + " with no expression";
        else if (word == "#define" || word == "#undef" || word == "#ifdef" || word == "#ifndef")
            msg = detail == word ? "macro name missing in " + word : "invalid " + word + " directive";
        else
            msg = "invalid preprocessor directive '" + detail + "'";
        break;
    }
    case PE::ill_formed_expression:
        if (detail.rfind("operator _Pragma", 0) == 0) {
            msg = "_Pragma must be followed by (\"...\")";
            break;
        }
        if (detail.rfind("defined()", 0) == 0) {
            msg = "'defined' must be followed by a macro name";
            break;
        }
        msg = "invalid expression in #if";
        if (!detail.empty()) msg += ": " + detail;
        break;
    case PE::division_by_zero: msg = "division by zero in #if"; break;
    case PE::integer_overflow: msg = "integer overflow in #if"; break;
    case PE::ill_formed_integer_literal: msg = "invalid integer literal '" + detail + "' in #if"; break;
    case PE::ill_formed_character_literal:
    case PE::character_literal_out_of_range:
        msg = "invalid character literal in #if";
        break;
    case PE::misplaced_operator: msg = "'defined' used outside #if"; break;
    case PE::too_few_macroarguments:
    case PE::too_many_macroarguments:
        msg = name == "_Pragma" ? "_Pragma expects one string literal"
                                : macroCountMessage(s, name, loc, code == PE::too_few_macroarguments);
        break;
    case PE::empty_macroarguments: msg = "empty argument to macro '" + name + "'"; break;
    case PE::improperly_terminated_macro: {
        std::string macro = identifierAt(s, loc);
        msg = macro.empty() ? "unterminated argument list in macro call"
                            : "unterminated argument list in call of macro '" + macro + "'";
        break;
    }
    case PE::ill_formed_operator: msg = "'#' or '##' misplaced in macro " + detail; break;
    case PE::invalid_concat: msg = "'##' does not form a valid token: " + detail; break;
    case PE::bad_define_statement: msg = "invalid #define"; break;
    case PE::bad_define_statement_va_args: msg = "__VA_ARGS__ used outside a variadic macro"; break;
    case PE::duplicate_parameter_name: msg = "duplicate macro parameter '" + detail + "'"; break;
    case PE::illegal_redefinition: msg = "cannot redefine '" + name + "'"; break;
    case PE::illegal_operator_redefinition:
        msg = "cannot define '" + name + "' as a macro: it is an operator";
        break;
    case PE::bad_undefine_statement: msg = "cannot #undef '" + name + "'"; break;
    case PE::bad_macro_definition: msg = "invalid macro definition '" + detail + "'"; break;
    case PE::invalid_macroname: msg = "invalid macro name '" + detail + "'"; break;
    case PE::bad_line_statement: msg = "invalid #line directive"; break;
    case PE::bad_line_number: msg = "#line number must be between 1 and 2147483647"; break;
    case PE::bad_line_filename: msg = "#line file name must be a string literal"; break;
    case PE::include_nesting_too_deep: msg = "#include nested too deeply"; break;
    case PE::ill_formed_pragma_option:
        if (detail != "_Pragma") return true;  // `#pragma wave`: noted in the output
        msg = "_Pragma expects one string literal";
        break;
    case PE::pragma_message_directive:   // these pragmas then reach the output,
    case PE::ill_formed_pragma_message:  // where they get their note
        return true;
    default:
        msg = PE::error_text(code);
        if (!detail.empty()) msg += ": " + detail;
        break;
    }
    // Wave sometimes reports an error again without moving on: say it once,
    // and stop if it keeps coming.
    std::string key = s.diags.formatLoc(loc) + msg;
    if (key == s.lastError) {
        if (++s.repeats > kMaxRepeats) return false;
        return e.is_recoverable();
    }
    s.lastError = key;
    s.repeats = 0;
    if (severity == Severity::Warning)
        s.diags.warning(loc, msg);
    else
        s.diags.error(loc, msg);
    if (severity == Severity::Error && ++s.waveErrors > kMaxWaveErrors) {
        s.diags.error(loc, "too many preprocessor errors; stopping");
        return false;
    }
    return e.is_recoverable();
}

// Wave reports an unterminated comment where the file ends; the user wants
// to see where it starts: the first "/*" after the last "*/".
SourceLoc commentStart(State& s, SourceLoc end) {
    if (!end.valid() || end.file >= s.sources.fileCount() || !s.sources.file(end.file).text) return end;
    std::string_view text = *s.sources.file(end.file).text;
    size_t close = text.rfind("*/");
    size_t open = text.find("/*", close == std::string_view::npos ? 0 : close + 2);
    if (open == std::string_view::npos) return end;
    SourceLoc loc = end;
    loc.line = 1 + uint32_t(std::count(text.begin(), text.begin() + open, '\n'));
    size_t lineStart = text.rfind('\n', open);
    loc.column = uint32_t(open - (lineStart == std::string_view::npos ? 0 : lineStart + 1) + 1);
    return loc;
}

bool report(State& s, const wave::cpplexer::lexing_exception& e) {
    using LE = wave::cpplexer::lexing_exception;
    int code = e.get_errorcode();
    std::string detail = waveDetail(e.description(), LE::error_text(code));
    SourceLoc loc = s.locate(e.file_name(), e.line_no(), e.column_no());
    bool goOn = true;
    std::string msg;
    switch (code) {
    case LE::generic_lexing_error: {
        msg = detail;
        size_t tail = msg.find(" in input stream");
        if (tail != std::string::npos) msg.erase(tail);
        break;
    }
    case LE::generic_lexing_warning:
        // Only an unterminated comment, which runs to the end of the file; Wave
        // cannot lex on from there.
        if (detail.find("omment") != std::string::npos) {
            msg = "unterminated comment";
            loc = commentStart(s, loc);
        } else {
            msg = detail;
        }
        goOn = false;
        break;
    case LE::universal_char_invalid:
    case LE::universal_char_base_charset:
    case LE::universal_char_not_allowed:
        msg = "invalid universal character name '" + detail + "'";
        break;
    case LE::invalid_long_long_literal: msg = "invalid long long literal '" + detail + "'"; break;
    default:
        msg = detail;
        goOn = false;
        break;
    }
    s.diags.error(loc, msg);
    if (++s.waveErrors > kMaxWaveErrors) {
        s.diags.error(loc, "too many preprocessor errors; stopping");
        return false;
    }
    s.mayRepeat = goOn;
    return goOn;
}

bool report(State& s, const std::exception& e) {
    s.diags.error(SourceLoc{s.mainFile, 1, 1}, std::string("internal preprocessor error: ") + e.what());
    return false;
}

// --- Hooks that need the Context ---------------------------------------------

template <typename ContextT>
size_t Hooks::ifDepth(ContextT const& ctx) {
    return static_cast<Context const&>(ctx).ifDepth();
}

template <typename ContextT>
void Hooks::returning_from_include_file(ContextT const& ctx) {
    State& s = *state_;
    if (s.includeStack.size() <= 1) return;
    const OpenFile& file = s.includeStack.back();
    // Close what the header left open, so that the includer's conditionals
    // pair up as written (Wave would carry them over).
    if (ifDepth(ctx) > file.ifDepth) {
        reportUnterminatedIf(s, file.ifDepth, s.directiveLoc);
        const_cast<Context&>(static_cast<Context const&>(ctx)).closeIfBlocks(file.ifDepth);
    }
    s.includeStack.pop_back();
}

// Wave calls this for most errors and carries on when it returns, which
// keeps its state consistent (a failed #if still opens a block). After an
// ill-formed directive or expression it relies on the exception to unwind.
template <typename ContextT, typename ExceptionT>
void Hooks::throw_exception(ContextT const& ctx, ExceptionT const& e) {
    if (!report(*state_, e)) throw StopPreprocessing{};
    if constexpr (std::is_base_of_v<wave::preprocess_exception, ExceptionT>) {
        using PE = wave::preprocess_exception;
        int code = e.get_errorcode();
        std::string detail = waveDetail(e.description(), PE::error_text(code));
        bool unwind = code == PE::ill_formed_directive || code == PE::ill_formed_expression ||
                      (code == PE::ill_formed_pragma_option && detail == "_Pragma");
        if (!unwind) return;
        // An #if too broken to evaluate still opens a (false) block, so that
        // its #endif does not count as unbalanced.
        std::string word = detail.substr(0, detail.find_first_of(" \t"));
        bool brokenIf = code == PE::ill_formed_directive
                            ? word == "#if" || word == "#ifdef" || word == "#ifndef"
                            : code == PE::ill_formed_expression && state_->directive == wave::T_PP_IF &&
                                  detail.rfind("operator _Pragma", 0) != 0;
        if (brokenIf) const_cast<Context&>(static_cast<Context const&>(ctx)).openFalseIf();
        state_->mayRepeat = true;
        throw ResumeAfterError{};
    }
}

// --- The driver ----------------------------------------------------------------

std::optional<PPTokenKind> classify(wave::token_id id, const WaveString& text) {
    using namespace boost::wave;
    if (IS_CATEGORY(id, WhiteSpaceTokenType) || IS_CATEGORY(id, EOLTokenType) ||
        IS_CATEGORY(id, EOFTokenType))
        return std::nullopt;
    if (id == T_PP_NUMBER || IS_CATEGORY(id, IntegerLiteralTokenType) ||
        IS_CATEGORY(id, FloatingLiteralTokenType))
        return PPTokenKind::Number;
    if (IS_CATEGORY(id, InternalTokenType)) return std::nullopt;  // placemarkers
    if (IS_CATEGORY(id, IdentifierTokenType) || IS_CATEGORY(id, KeywordTokenType) ||
        IS_CATEGORY(id, BoolLiteralTokenType))
        return PPTokenKind::Identifier;
    if (IS_CATEGORY(id, StringLiteralTokenType)) return PPTokenKind::String;
    if (IS_CATEGORY(id, OperatorTokenType)) {
        // `and`, `or`, `not`, ... are operators to Wave but names in RSL.
        unsigned char c = text.empty() ? 0 : static_cast<unsigned char>(text[0]);
        return std::isalpha(c) || c == '_' ? PPTokenKind::Identifier : PPTokenKind::Punctuator;
    }
    return PPTokenKind::Unknown;  // character literals, stray characters, `#define` mid-line
}

// Turns Wave's output into PPTokens: drops whitespace, the repeats Wave
// produces after some errors, and pragmas (noting each).
class TokenSink {
public:
    TokenSink(State& s, std::vector<PPToken>& out) : s_(s), out_(out) {}

    void take(const WaveToken& token) {
        s_.ifExpression.file = kNoFile;  // any #if before this token is done
        wave::token_id id = wave::token_id(token);
        if (isRepeat(token, id)) return;
        if (pragmaLine_) {
            // Everything up to the end of the line belongs to the #pragma.
            if (IS_CATEGORY(id, wave::EOLTokenType) || IS_CATEGORY(id, wave::EOFTokenType))
                endPragmaLine();
            else if (pragmaName_.empty() && !IS_CATEGORY(id, wave::WhiteSpaceTokenType))
                pragmaName_ = toStd(token.get_value());
            return;
        }
        if (!pragmaOperator_.empty() && continuePragmaOperator(token, id)) return;
        if (id == wave::T_PP_PRAGMA) {
            // Wave's token may start at the line; the directive knows the '#'.
            SourceLoc at = s_.locate(token.get_position());
            pragmaLine_ = s_.directiveLoc.file == at.file && s_.directiveLoc.line == at.line
                              ? s_.directiveLoc : at;
            pragmaName_.clear();
            return;
        }
        if (id == wave::T_IDENTIFIER && token.get_value() == "_Pragma") {
            pragmaOperator_.push_back(token);
            return;
        }
        emit(token, id);
    }

    void finish() {
        if (pragmaLine_) endPragmaLine();
        flushPragmaOperator();
    }

private:
    // After an error Wave may deliver again a token it had already read
    // (lexer errors surface while it looks ahead). A token straight from a
    // file never legitimately comes twice, so within a few tokens after an
    // error, a repeat of a recent unstamped token is dropped.
    bool isRepeat(const WaveToken& token, wave::token_id id) {
        if (std::exchange(s_.mayRepeat, false)) repeatWindow_ = kRecent;
        bool fromFile = (token.get_position().get_column() >> kStampShift) == 0;
        if (!fromFile || IS_CATEGORY(id, wave::WhiteSpaceTokenType) || IS_CATEGORY(id, wave::EOLTokenType))
            return false;
        if (repeatWindow_ > 0) {
            --repeatWindow_;
            for (const WaveToken& r : recent_)
                if (sameToken(r, token)) return true;
        }
        if (recent_.size() == kRecent) recent_.erase(recent_.begin());
        recent_.push_back(token);
        return false;
    }

    static bool sameToken(const WaveToken& a, const WaveToken& b) {
        return wave::token_id(a) == wave::token_id(b) && a.get_value() == b.get_value() &&
               a.get_position().get_file() == b.get_position().get_file() &&
               a.get_position().get_line() == b.get_position().get_line() &&
               a.get_position().get_column() == b.get_position().get_column();
    }

    void endPragmaLine() {
        s_.ignorePragma(*pragmaLine_, trim(pragmaName_));
        pragmaLine_.reset();
    }

    // Wave hands an unknown `_Pragma("...")` on as its four tokens.
    bool continuePragmaOperator(const WaveToken& token, wave::token_id id) {
        if (IS_CATEGORY(id, wave::WhiteSpaceTokenType) || IS_CATEGORY(id, wave::EOLTokenType))
            return true;
        static const wave::token_id expected[] = {wave::T_IDENTIFIER, wave::T_LEFTPAREN,
                                                  wave::T_STRINGLIT, wave::T_RIGHTPAREN};
        if (id != expected[pragmaOperator_.size()]) {
            flushPragmaOperator();
            return false;
        }
        pragmaOperator_.push_back(token);
        if (pragmaOperator_.size() < 4) return true;
        std::string body = toStd(pragmaOperator_[2].get_value());
        body = trim(body.substr(1, body.size() - 2));
        size_t nameEnd = 0;
        while (nameEnd < body.size() &&
               (std::isalnum(static_cast<unsigned char>(body[nameEnd])) || body[nameEnd] == '_'))
            ++nameEnd;
        s_.ignorePragma(s_.locate(pragmaOperator_[0].get_position()), trim(body.substr(0, nameEnd)));
        pragmaOperator_.clear();
        return true;
    }

    void flushPragmaOperator() {
        for (const WaveToken& t : pragmaOperator_) emit(t, wave::token_id(t));
        pragmaOperator_.clear();
    }

    void emit(const WaveToken& token, wave::token_id id) {
        if (auto kind = classify(id, token.get_value()))
            out_.push_back({*kind, toStd(token.get_value()), s_.locate(token.get_position())});
    }

    static constexpr size_t kRecent = 4;
    State& s_;
    std::vector<PPToken>& out_;
    std::vector<WaveToken> recent_;
    size_t repeatWindow_ = 0;
    std::optional<SourceLoc> pragmaLine_;  // inside an unknown #pragma line
    std::string pragmaName_;
    std::vector<WaveToken> pragmaOperator_;  // the start of a `_Pragma ( "..." )`
};

// -D NAME or -D NAME(params): anything else would confuse Wave's parser.
bool validMacroSpec(const std::string& spec) {
    auto identStart = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
    auto identChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    if (spec.empty() || !identStart(spec[0])) return false;
    size_t i = 1;
    while (i < spec.size() && identChar(spec[i])) ++i;
    if (i == spec.size()) return true;
    return spec[i] == '(' && spec.back() == ')' &&
           spec.find_first_of("()", i + 1) == spec.size() - 1;
}

// Runs `f`, reporting what Wave throws; returns false when preprocessing must stop.
template <typename F>
bool guarded(State& s, F&& f) {
    try {
        f();
        return true;
    } catch (const StopPreprocessing&) {
        return false;
    } catch (const ResumeAfterError&) {
        return true;
    } catch (const wave::preprocess_exception& e) {
        s.mayRepeat = true;
        return report(s, e);
    } catch (const wave::cpplexer::lexing_exception& e) {
        return report(s, e);
    } catch (const wave::cpp_exception& e) {
        return report(s, static_cast<const std::exception&>(e));
    }
}

bool defineMacros(Context& ctx, State& s) {
    // (Pairs by reference, not structured bindings: lambdas capture those only from C++20 on in every compiler.)
    for (const auto& macro : predefinedMacros()) {
        const std::string definition = macro.first + "=" + macro.second;
        if (!guarded(s, [&] { ctx.add_macro_definition(definition, false); })) return false;
    }
    for (const auto& define : s.options.defines) {
        const std::string& spec = define.first;
        const std::string& value = define.second;
        if (!validMacroSpec(spec)) {
            s.diags.error({}, "invalid macro name '" + spec + "' in -D");
            continue;
        }
        std::string name = spec.substr(0, spec.find('('));
        // The command line overrides the predefined macros silently.
        bool ok = guarded(s, [&] {
            if (ctx.is_defined_macro(name)) ctx.remove_macro_definition(name, true);
            ctx.add_macro_definition(spec + "=" + (value.empty() ? "1" : value), false);
        });
        if (!ok) return false;
    }
    for (const std::string& name : s.options.undefines)
        if (!guarded(s, [&] { ctx.remove_macro_definition(name, true); })) return false;
    return true;
}

SourceLoc endOfText(FileId file, const std::string& text) {
    uint32_t line = 1 + uint32_t(std::count(text.begin(), text.end(), '\n'));
    size_t lastStart = text.rfind('\n');
    lastStart = lastStart == std::string::npos ? 0 : lastStart + 1;
    return SourceLoc{file, line, uint32_t(text.size() - lastStart + 1)};
}

void run(State& s, const std::string& path, const std::string& text, std::vector<PPToken>& out) {
    Context ctx(text.begin(), text.end(), path.c_str(), Hooks(&s));
    ctx.set_language(wave::language_support(wave::support_c99 |
                                            wave::support_option_emit_pragma_directives));
    ctx.set_max_include_nesting_depth(kMaxIncludeDepth + 16);
    if (!defineMacros(ctx, s)) return;

    // Built by hand rather than with ctx.begin(), which would make the main
    // file's name absolute (and __FILE__ with it).
    using Iterator = WaveContext::iterator_type;
    std::optional<Iterator> it;
    Iterator end = ctx.end();
    TokenSink sink(s, out);
    bool advance = false, finished = false;
    while (!finished) {
        bool goOn = guarded(s, [&] {
            s.expansions.clear();
            s.macroDepth = 0;
            // Like Wave's own driver: after an error, look at the current
            // token again rather than skipping it.
            bool step = std::exchange(advance, false);
            if (!it)
                it.emplace(ctx, text.begin(), text.end(), WavePosition(path.c_str()));
            else if (step)
                ++*it;
            if (*it == end) {
                finished = true;
                return;
            }
            advance = true;
            sink.take(**it);
        });
        if (!goOn || !it) break;  // a fatal error, or Wave could not even start
    }
    sink.finish();
}

}  // namespace

std::vector<PPToken> preprocess(const std::string& path, std::shared_ptr<const std::string> text,
                                const PreprocessOptions& options, SourceManager& sources,
                                Diagnostics& diags) {
    if (!text) text = std::make_shared<const std::string>();
    State s(sources, diags, options);
    s.mainFile = s.registerFile(path, text, {});
    s.includeStack.push_back({s.mainFile, path, fs::path(path).parent_path(), 0, s.mainFile});
    std::vector<PPToken> out;
    // Wave wants a final newline; the SourceManager keeps the text as given.
    std::string withNewline;
    const std::string* waveText = text.get();
    if (!text->empty() && text->back() != '\n') {
        withNewline = *text + '\n';
        waveText = &withNewline;
    }
    std::atomic<bool> started = false;
    auto work = [&] {
        started = true;
        try {
            run(s, path, *waveText, out);
        } catch (const StopPreprocessing&) {
        } catch (const std::exception& e) {
            report(s, e);
        } catch (...) {
            diags.error(SourceLoc{s.mainFile, 1, 1}, "internal preprocessor error");
        }
    };
    // On its own thread so that Wave's recursion has the stack the limits
    // above allow for, whatever stack the caller runs on; on the caller's if
    // no thread can be had.
    try {
        boost::thread::attributes attributes;
        attributes.set_stack_size(kWaveStackSize);
        boost::thread worker(attributes, work);
        worker.join();
    } catch (...) {
    }
    if (!started) work();
    out.push_back({PPTokenKind::EndOfFile, "", endOfText(s.mainFile, *text)});
    return out;
}

std::vector<std::pair<std::string, std::string>> predefinedMacros() {
    return {{"SHADETREE", "1"}, {"SHADETREE_VERSION", "100"}, {"AQSIS", "1"}};
}

}  // namespace shadetree::sl
