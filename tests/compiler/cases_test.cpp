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
// What a case produces is checked by LLVM's FileCheck (Debian's
// llvm-14-tools), run on the case file with the prefix check-glsl over the
// GLSL of every stage (sl2glsl's NAME.STAGE.glsl files, one after another in
// the order it writes them: NAME.frag.glsl, the G-buffer stage, first for a
// surface), and with the prefix check-dot over the shade tree (sl2glsl --dot):
//
//   // check-glsl: float v_f = rsl_noise_f_p(     found after the previous check's match
//   // check-glsl-NEXT: return v_f;               found on the line after the previous match
//   // check-glsl-SAME: , 0.5)                    found on the previous match's line, after it
//   // check-glsl-DAG: ...                        a run of -DAG checks matches in any order
//   // check-glsl-NOT: rsl_noise_c_p(             not found between its neighbours' matches
//   // check-dot: [label="normal -> point"        the same, over the --dot graph
//
// The patterns are FileCheck's (https://llvm.org/docs/CommandGuide/FileCheck.html):
// literal text, except that {{regex}} is a POSIX extended regex (`{{$}}`: the
// end of a line; no \w or \d), [[NAME:regex]] one whose match NAME names, and
// [[NAME]] the text NAME matched earlier in the same output ([[#NAME:]] and
// [[#NAME+1]]: a number and an expression of it); a literal `[[` or
// `{{` is written {{\[\[}} or {{\{\{}}. A run of spaces and tabs matches any
// such run. The suffixes are upper case: this test fails on a line that looks
// like a check but which FileCheck would skip (`check-glsl-next:`).
// Each stage holds the prelude functions its module calls, so a pattern names
// the shader's own code (`v_f = rsl_noise_f_p(`), not a bare prelude function.
// Statements are separated by #line directives, so -NEXT suits declarations
// and braces more than statements. Derivative-site numbers, string ids and the
// _N suffixes of overloaded functions follow the source, whichever compiler
// built the emitter (operators/source_order.sl), so a check may name them;
// string ids count from the predefined strings, so they are better matched
// by a variable. A case with checks must compile, and the
// back end must report no error. FileCheck's path comes from CMake
// (SHADETREE_FILECHECK).
//
// Every case must state what it proves: a case with no `expect:` line fails
// unless it has a check.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

struct Expectations {
    std::vector<std::string> diagnostics;  // "error path:line:col: message"
    std::vector<std::string> texts;
    std::vector<std::string> args;
    int glslChecks = 0, dotChecks = 0;  // FileCheck's lines with each prefix
    std::vector<std::string> misspelled;  // "line N: ..." of check lines FileCheck would not read
};

Expectations readExpectations(const fs::path& file) {
    Expectations e;
    std::ifstream in(file);
    std::string line;
    std::regex expect(R"(//\s*expect:\s*(error|warning|note)\s+(?:([^\s:]+):)?(\d+):(\d+):\s*(.*\S)\s*$)");
    std::regex text(R"(//\s*expect-text:\s*(.*\S)\s*$)");
    std::regex args(R"(//\s*args:\s*(.*\S)\s*$)");
    // A directive FileCheck reads, and what looks like one (it skips a
    // suffix it does not know, or a lower-case one, without a word).
    std::regex check(R"(check-(glsl|dot)(-NEXT|-SAME|-DAG|-NOT|-EMPTY|-LABEL|-COUNT-[0-9]+)?:)");
    std::regex nearCheck(R"(check-(glsl|dot)[-\w]*:)", std::regex::icase);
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
            ++(m[1] == "glsl" ? e.glslChecks : e.dotChecks);
        } else if (std::regex_search(line, m, nearCheck)) {
            e.misspelled.push_back("line " + std::to_string(number) + ": " + line);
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

// `text` as one word of a POSIX shell command line.
std::string shellQuoted(const std::string& text) {
    std::string q = "'";
    for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Runs LLVM's FileCheck with the case's `prefix` lines over `output`, which
// it reads from a temporary file named after the case: "" when they pass,
// else what FileCheck says.
std::string fileCheck(const fs::path& caseFile, const std::string& prefix, const std::string& output) {
    std::string name = fs::relative(caseFile, kCases).replace_extension().string();
    std::replace(name.begin(), name.end(), '/', '_');
    const fs::path input = fs::temp_directory_path() /
                           ("shadetree_cases_" + std::to_string(::getpid()) + "_" + name + "." + prefix);
    if (!(std::ofstream(input, std::ios::binary) << output)) return "cannot write " + input.string();
    const std::string command = shellQuoted(SHADETREE_FILECHECK) + " --check-prefix=" + prefix + " " +
                                shellQuoted(caseFile.string()) + " --input-file " + shellQuoted(input.string()) +
                                " 2>&1";
    std::string said;
    int status = -1;
    if (FILE* p = popen(command.c_str(), "r")) {
        std::array<char, 4096> buffer;
        for (size_t n; (n = fread(buffer.data(), 1, buffer.size(), p)) > 0;) said.append(buffer.data(), n);
        status = pclose(p);
    }
    std::error_code ignored;
    fs::remove(input, ignored);
    if (status == 0) return "";
    return command + "\nexited with status " +
           std::to_string(status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ":\n" + said;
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
    for (const std::string& m : expected.misspelled)
        ADD_FAILURE() << "FileCheck does not read this as a check (the prefixes are check-glsl and check-dot, "
                         "the suffixes -NEXT, -DAG, -NOT, ...): "
                      << m;
    if (expected.glslChecks == 0 && expected.dotChecks == 0) {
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

    if (expected.dotChecks > 0) {
        std::string why = fileCheck(file, "check-dot", shadeTrees(*result.unit));
        EXPECT_TRUE(why.empty()) << why;
    }
    if (expected.glslChecks == 0) return;
    const int frontEndErrors = result.diagnostics->errorCount();
    sl::BackEndResult compiled = sl::compileBackEnd(result, {});
    ASSERT_TRUE(compiled.ok && result.diagnostics->errorCount() == frontEndErrors)
        << "the back end reported errors:\n" << result.diagnostics->renderAll();
    std::string why = fileCheck(file, "check-glsl", stagesGlsl(compiled));
    EXPECT_TRUE(why.empty()) << why;
}

std::string testName(const testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Cases, CaseTest, testing::ValuesIn(caseFiles()), testName);

}  // namespace
