// Two tests per shader in tests/compiler/cases/: its diagnostics must be
// exactly those its comments expect, and its output must pass its checks.
//
//   // expect: error 12:5: use of undeclared identifier 'foo'
//   // expect: warning inc/lib.h:3:9: 'Du' takes derivatives, ...
//   // expect-text: note: in expansion of macro 'F'      (a line of the rendered output)
//   // args: -I inc -DFOO=2 -Werror
//
// A case with no `expect:` line must compile with no diagnostic at all.
// Locations without a file name refer to the case file itself; the file
// name of an include is relative to the case's folder. These are the front
// end's diagnostics (sl2glsl --check); the back end's are not compared.
//
// What a case produces is checked in the manner of LLVM's FileCheck, over
// the GLSL of every stage (sl2glsl's NAME.STAGE.glsl files, in the order it
// writes them: NAME.frag.glsl, the G-buffer stage, first for a surface) or
// over the shade tree (sl2glsl --dot):
//
//   // check-glsl: float v_f = rsl_noise_f_p(     found after the previous check's match
//   // check-glsl-next: return v_f;               found on the line after the previous match
//   // check-glsl-dag: ...                        a run of -dag checks matches in any order
//   // check-glsl-not: rsl_noise_c_p(             not found between its neighbours' matches
//   // check-dot: [label="normal -> point"        the same kinds, over the --dot graph
//
// A pattern is literal text, except that {{regex}} is an ECMAScript regex
// (`{{$}}`: the end of a line), [[NAME:regex]] is one whose match NAME names,
// and [[NAME]] is the text NAME matched earlier in the same output (the
// regexes use (?:...), not groups). A run of spaces matches any run of
// spaces and tabs. Each stage holds the prelude functions its module calls,
// so a pattern names the shader's own code (`v_f = rsl_noise_f_p(`), not a
// bare prelude function. Statements are separated by #line directives, so
// -next suits declarations and braces more than statements. Derivative-site
// numbers and the _N suffixes of overloaded functions follow the order in
// which the emitter meets the calls, which differs between host compilers:
// match them with {{[0-9]+}} or [[NAME:...]]. A case with checks must
// compile, and the back end must report no error.
//
// Every case must state what it proves: a case with no `expect:` line fails
// unless it has a check.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "compiler/backend.h"
#include "compiler/compiler.h"
#include "compiler/dot.h"

namespace fs = std::filesystem;
namespace sl = shadetree::sl;

namespace {

const fs::path kCases = fs::path(SHADETREE_TEST_DATA) / "cases";

std::vector<std::string> caseFiles() {
    std::vector<std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(kCases)) {
        if (entry.path().extension() != ".sl") continue;
        // Headers used by cases live in folders named inc/.
        if (entry.path().parent_path().filename() == "inc") continue;
        files.push_back(fs::relative(entry.path(), kCases).string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

enum class CheckKind { Plain, Next, Dag, Not };

struct Check {
    CheckKind kind = CheckKind::Plain;
    std::string pattern;
    int line = 0;  // of the case file, for the failure message
};

struct Expectations {
    std::vector<std::string> diagnostics;  // "error path:line:col: message"
    std::vector<std::string> texts;
    std::vector<std::string> args;
    std::vector<Check> glslChecks, dotChecks;
};

Expectations readExpectations(const fs::path& file) {
    Expectations e;
    std::ifstream in(file);
    std::string line;
    std::regex expect(R"(//\s*expect:\s*(error|warning|note)\s+(?:([^\s:]+):)?(\d+):(\d+):\s*(.*\S)\s*$)");
    std::regex text(R"(//\s*expect-text:\s*(.*\S)\s*$)");
    std::regex args(R"(//\s*args:\s*(.*\S)\s*$)");
    std::regex check(R"(//\s*check-(glsl|dot)(-next|-dag|-not)?:\s*(.*\S)\s*$)");
    std::smatch m;
    for (int number = 1; std::getline(in, line); ++number) {
        if (std::regex_search(line, m, expect)) {
            std::string path = m[2].matched ? (file.parent_path() / m[2].str()).lexically_normal().string()
                                            : file.string();
            e.diagnostics.push_back(m[1].str() + " " + path + ":" + m[3].str() + ":" + m[4].str() + ": " +
                                    m[5].str());
        } else if (std::regex_search(line, m, text)) {
            e.texts.push_back(m[1].str());
        } else if (std::regex_search(line, m, args)) {
            std::istringstream words(m[1].str());
            for (std::string w; words >> w;) e.args.push_back(w);
        } else if (std::regex_search(line, m, check)) {
            static const std::map<std::string, CheckKind> kinds = {
                {"", CheckKind::Plain}, {"-next", CheckKind::Next}, {"-dag", CheckKind::Dag}, {"-not", CheckKind::Not}};
            CheckKind kind = kinds.at(m[2].str());
            (m[1] == "glsl" ? e.glslChecks : e.dotChecks).push_back({kind, m[3].str(), number});
        }
    }
    return e;
}

// The front end's options from a case's `args:` words, which are sl2glsl's
// flags; a word it does not know goes to `unknown`.
sl::FrontEndOptions frontEndOptions(const fs::path& file, const std::vector<std::string>& args,
                                    std::string* unknown) {
    sl::FrontEndOptions options;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&](size_t prefix) {
            return a.size() > prefix ? a.substr(prefix) : (i + 1 < args.size() ? args[++i] : "");
        };
        if (a.rfind("-I", 0) == 0) options.preprocess.includeDirs.push_back((file.parent_path() / value(2)).string());
        else if (a.rfind("-D", 0) == 0) {
            std::string d = value(2);
            size_t eq = d.find('=');
            options.preprocess.defines.push_back(eq == std::string::npos ? std::pair{d, std::string("1")}
                                                                         : std::pair{d.substr(0, eq), d.substr(eq + 1)});
        } else if (a.rfind("-U", 0) == 0) options.preprocess.undefines.push_back(value(2));
        else if (a == "-Werror") options.diagnostics.warningsAsErrors = true;
        else if (a == "-w") options.diagnostics.suppressWarnings = true;
        else if (unknown->empty()) *unknown = a;
    }
    return options;
}

// ---------------------------------------------------------------- checks

std::string literalRegex(const std::string& text) {
    static const std::string special = R"(\^$.|?*+()[]{})";
    std::string re;
    for (char c : text) {
        if (special.find(c) != std::string::npos) re += '\\';
        re += c;
    }
    return re;
}

// [[NAME:regex]] as a group that defines NAME (its name appended to
// `groups`), or [[NAME]] as the text NAME matched.
std::string variableRegex(const std::string& inside, const std::map<std::string, std::string>& vars,
                          std::vector<std::string>* groups) {
    size_t colon = inside.find(':');
    if (colon != std::string::npos) {
        groups->push_back(inside.substr(0, colon));
        return "(" + inside.substr(colon + 1) + ")";
    }
    auto it = vars.find(inside);
    if (it == vars.end()) throw std::invalid_argument("[[" + inside + "]] is used before it is defined");
    return literalRegex(it->second);
}

// A check's pattern as an ECMAScript regex.
std::string patternRegex(const std::string& pattern, const std::map<std::string, std::string>& vars,
                         std::vector<std::string>* groups) {
    std::string re;
    size_t i = 0;
    // The text from i + 2 to `close`; i moves past `close`.
    auto enclosed = [&](const char* close) {
        size_t end = pattern.find(close, i + 2);
        if (end == std::string::npos) throw std::invalid_argument("'" + pattern.substr(i, 2) + "' is not closed");
        std::string inside = pattern.substr(i + 2, end - i - 2);
        i = end + 2;
        return inside;
    };
    while (i < pattern.size()) {
        if (pattern.compare(i, 2, "{{") == 0) {
            re += "(?:" + enclosed("}}") + ")";
        } else if (pattern.compare(i, 2, "[[") == 0) {
            re += variableRegex(enclosed("]]"), vars, groups);
        } else if (pattern[i] == ' ' || pattern[i] == '\t') {
            i = std::min(pattern.find_first_not_of(" \t", i), pattern.size());
            re += "[ \\t]+";
        } else {
            re += literalRegex(pattern.substr(i++, 1));
        }
    }
    return re;
}

// FileCheck over one output: each check's match starts where the previous
// one's ended; the [[NAME:...]] a match defines serve the checks after it.
class CheckRunner {
public:
    CheckRunner(const std::string& output, std::string label) : output_(output), label_(std::move(label)) {}

    // Why the first failing check failed, or "" when all pass.
    std::string run(const std::vector<Check>& checks) {
        size_t from = 0;
        std::vector<const Check*> nots;  // the next match bounds where they must not match
        for (size_t i = 0; i < checks.size(); ++i) {
            if (checks[i].kind == CheckKind::Not) {
                nots.push_back(&checks[i]);
                continue;
            }
            // One check, or a run of -dag checks that all search from `from`.
            size_t last = i;
            while (checks[i].kind == CheckKind::Dag && last + 1 < checks.size() &&
                   checks[last + 1].kind == CheckKind::Dag)
                ++last;
            size_t firstBegin = output_.size(), lastEnd = from;
            for (size_t k = i; k <= last; ++k) {
                std::pair<size_t, size_t> match;
                if (std::string why = matchAfter(checks[k], from, &match); !why.empty()) return why;
                firstBegin = std::min(firstBegin, match.first);
                lastEnd = std::max(lastEnd, match.second);
            }
            if (std::string why = checkNots(nots, from, firstBegin); !why.empty()) return why;
            nots.clear();
            from = lastEnd;
            i = last;
        }
        return checkNots(nots, from, output_.size());
    }

private:
    // Where `check` first matches in [from, to): begin and end offsets.
    std::optional<std::pair<size_t, size_t>> find(const Check& check, size_t from, size_t to) {
        std::vector<std::string> groups;
        std::regex re(patternRegex(check.pattern, vars_, &groups), std::regex::ECMAScript | std::regex::multiline);
        std::smatch m;
        if (!std::regex_search(output_.begin() + from, output_.begin() + to, m, re)) return std::nullopt;
        for (size_t g = 0; g < groups.size(); ++g) vars_[groups[g]] = m[g + 1].str();
        return std::pair{from + m.position(0), from + m.position(0) + m.length(0)};
    }

    // Matches `check` after `from` (on the next line, for -next): why it cannot, or "".
    std::string matchAfter(const Check& check, size_t from, std::pair<size_t, size_t>* match) {
        std::optional<std::pair<size_t, size_t>> m = find(check, from, output_.size());
        if (!m) return failure(check, "no match after output line " + lineOf(from), from);
        const auto newlines = std::count(output_.begin() + from, output_.begin() + m->first, '\n');
        if (check.kind == CheckKind::Next && newlines != 1)
            return failure(check, "not on the line after output line " + lineOf(from), from);
        *match = *m;
        return "";
    }

    std::string checkNots(const std::vector<const Check*>& nots, size_t from, size_t to) {
        for (const Check* c : nots)
            if (auto m = find(*c, from, to)) return failure(*c, "matched at output line " + lineOf(m->first), m->first);
        return "";
    }

    std::string lineOf(size_t offset) const {
        return std::to_string(std::count(output_.begin(), output_.begin() + offset, '\n') + 1);
    }

    // The message, with the output from the line of `at` on: enough to see where the search was.
    std::string failure(const Check& c, const std::string& what, size_t at) const {
        size_t begin = at == 0 ? 0 : output_.rfind('\n', at - 1) + 1;  // npos + 1 is 0
        size_t end = begin;
        for (int lines = 0; lines < 30 && end < output_.size(); ++lines) {
            size_t newline = output_.find('\n', end);
            end = newline == std::string::npos ? output_.size() : newline + 1;
        }
        static const char* suffixes[] = {"", "-next", "-dag", "-not"};  // by CheckKind
        return label_ + suffixes[static_cast<int>(c.kind)] + " at case line " + std::to_string(c.line) + ": " +
               c.pattern + "\n" + what + ":\n" + output_.substr(begin, end - begin);
    }

    const std::string& output_;
    std::string label_;
    std::map<std::string, std::string> vars_;
};

void expectChecksPass(const std::string& output, const std::vector<Check>& checks, const std::string& label) {
    if (checks.empty()) return;
    try {
        std::string why = CheckRunner(output, label).run(checks);
        EXPECT_TRUE(why.empty()) << why;
    } catch (const std::exception& e) {  // a malformed pattern: std::regex_error or our own
        ADD_FAILURE() << label << ": bad pattern: " << e.what();
    }
}

// What sl2glsl writes: every stage's GLSL, in the order it writes the files.
std::string stagesGlsl(const sl::BackEndResult& compiled) {
    std::string all;
    for (const sl::ShaderOutput& shader : compiled.shaders)
        for (const sl::StageOutput& stage : shader.stages) all += stage.glsl;
    return all;
}

std::string shadeTrees(const sl::TranslationUnit& unit) {
    std::string all;
    for (const auto& shader : unit.shaders) all += sl::shadeTreeDot(*shader);
    return all;
}

// ---------------------------------------------------------------- tests

class CaseTest : public testing::TestWithParam<std::string> {};

TEST_P(CaseTest, DiagnosticsAreExactlyTheExpectedOnes) {
    fs::path file = kCases / GetParam();
    Expectations expected = readExpectations(file);
    std::string unknown;
    sl::FrontEndOptions options = frontEndOptions(file, expected.args, &unknown);
    ASSERT_TRUE(unknown.empty()) << "unknown args: word " << unknown;

    sl::FrontEndResult result = sl::compileFile(file.string(), options);
    ASSERT_EQ(result.status == sl::FrontEndStatus::Unreadable, false) << result.readError;
    const sl::Diagnostics& diags = *result.diagnostics;

    std::vector<std::string> actual;
    static const char* labels[] = {"note", "warning", "error"};
    bool wantsNotes = std::any_of(expected.diagnostics.begin(), expected.diagnostics.end(),
                                  [](const std::string& d) { return d.rfind("note ", 0) == 0; });
    for (const sl::Diagnostic& d : diags.all()) {
        if (d.severity == sl::Severity::Note && !wantsNotes) continue;
        std::string loc = diags.formatLoc(d.loc);
        // Normalise the path the same way the expectations are.
        size_t colon = loc.find(':');
        std::string path = fs::path(loc.substr(0, colon)).lexically_normal().string();
        actual.push_back(std::string(labels[static_cast<int>(d.severity)]) + " " + path +
                         (colon == std::string::npos ? "" : loc.substr(colon)) + ": " + d.message);
    }
    std::string rendered = diags.renderAll();
    EXPECT_EQ(actual, expected.diagnostics) << "rendered:\n" << rendered;
    for (const std::string& t : expected.texts)
        EXPECT_NE(rendered.find(t), std::string::npos) << "missing text: " << t << "\nrendered:\n" << rendered;
}

TEST_P(CaseTest, OutputPassesItsChecks) {
    fs::path file = kCases / GetParam();
    Expectations expected = readExpectations(file);
    if (expected.glslChecks.empty() && expected.dotChecks.empty()) {
        // Compiling without a diagnostic proves little: such a case must say what it produces.
        EXPECT_FALSE(expected.diagnostics.empty())
            << "the case has no expect: line and no check line: add check-glsl: or check-dot: lines "
               "that show what it tests (see cases_test.cpp)";
        return;
    }
    std::string unknown;
    sl::FrontEndResult result = sl::compileFile(file.string(), frontEndOptions(file, expected.args, &unknown));
    ASSERT_TRUE(unknown.empty()) << "unknown args: word " << unknown;
    ASSERT_EQ(result.status, sl::FrontEndStatus::Ok)
        << "a case with checks must compile\n" << result.readError
        << (result.diagnostics ? result.diagnostics->renderAll() : "");

    expectChecksPass(shadeTrees(*result.unit), expected.dotChecks, "check-dot");
    if (expected.glslChecks.empty()) return;
    const int frontEndErrors = result.diagnostics->errorCount();
    sl::BackEndResult compiled = sl::compileBackEnd(result, {});
    ASSERT_TRUE(compiled.ok && result.diagnostics->errorCount() == frontEndErrors)
        << "the back end reported errors:\n" << result.diagnostics->renderAll();
    expectChecksPass(stagesGlsl(compiled), expected.glslChecks, "check-glsl");
}

std::string testName(const testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Cases, CaseTest, testing::ValuesIn(caseFiles()), testName);

}  // namespace
