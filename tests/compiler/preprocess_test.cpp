// Tests of the preprocessor: tokens, their locations through #include and
// macro expansion, directives, diagnostics, and inputs that must not crash.
// (Suite names are lower case so that `ctest -R preprocess` finds them.)
#include "compiler/compiler.h"
#include "compiler/frontend/preprocess.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace shadetree::sl {
namespace {

const std::string kData = std::string(SHADETREE_TEST_DATA) + "/data/preprocess/";

// One preprocessor run with everything it produced.
struct Run {
    SourceManager sources;
    Diagnostics diags{sources};
    std::vector<PPToken> tokens;

    // The texts of all tokens but the final EndOfFile.
    std::vector<std::string> texts() const {
        std::vector<std::string> out;
        for (const PPToken& t : tokens)
            if (t.kind != PPTokenKind::EndOfFile) out.push_back(t.text);
        return out;
    }
    const PPToken& token(const std::string& text, int nth = 0) const {
        for (const PPToken& t : tokens)
            if (t.text == text && nth-- == 0) return t;
        ADD_FAILURE() << "no token '" << text << "'";
        return tokens.back();
    }
    // "file:line:col", with the data folder left out of the file name.
    std::string where(SourceLoc loc) const {
        std::string s = diags.formatLoc(loc);
        if (s.rfind(kData, 0) == 0) s.erase(0, kData.size());
        return s;
    }
    std::string where(const std::string& text, int nth = 0) const { return where(token(text, nth).loc); }
    // The macros a location was expanded from, innermost first, each with its call site.
    std::vector<std::string> expansions(SourceLoc loc) const {
        std::vector<std::string> out;
        for (ExpansionId e = loc.expansion; e != kNoExpansion;) {
            const MacroExpansion& m = sources.expansion(e);
            out.push_back(m.macro + "@" + where(m.callSite));
            e = m.callSite.expansion;
        }
        return out;
    }
    std::vector<std::string> expansions(const std::string& text, int nth = 0) const {
        return expansions(token(text, nth).loc);
    }
    std::vector<std::string> messages() const {
        std::vector<std::string> out;
        for (const Diagnostic& d : diags.all()) out.push_back(d.message);
        return out;
    }
};

std::unique_ptr<Run> preprocessText(const std::string& text, const PreprocessOptions& options = {},
                                    const std::string& path = "test.sl") {
    auto run = std::make_unique<Run>();
    run->tokens = preprocess(path, std::make_shared<const std::string>(text), options,
                             run->sources, run->diags);
    return run;
}

std::unique_ptr<Run> preprocessFile(const std::string& name, const PreprocessOptions& options = {}) {
    std::ifstream in(kData + name, std::ios::binary);
    EXPECT_TRUE(in) << name;
    std::stringstream text;
    text << in.rdbuf();
    return preprocessText(text.str(), options, kData + name);
}

using Texts = std::vector<std::string>;

// Every run, whatever the input, ends with exactly one EndOfFile.
void expectOneEndOfFile(const Run& run) {
    ASSERT_FALSE(run.tokens.empty());
    EXPECT_EQ(run.tokens.back().kind, PPTokenKind::EndOfFile);
    EXPECT_EQ(std::count_if(run.tokens.begin(), run.tokens.end(),
                            [](const PPToken& t) { return t.kind == PPTokenKind::EndOfFile; }),
              1);
}

// --- Tokens ---------------------------------------------------------------------

TEST(preprocess, TokenKindsAndTexts) {
    auto run = preprocessText("float x = 1.5e3 + .5 * 0x1f; \"a\\\"b\" 'c' @ += == && || ^ .\n");
    EXPECT_EQ(run->texts(), (Texts{"float", "x", "=", "1.5e3", "+", ".5", "*", "0x1f", ";",
                                   "\"a\\\"b\"", "'c'", "@", "+=", "==", "&&", "||", "^", "."}));
    EXPECT_EQ(run->token("float").kind, PPTokenKind::Identifier);
    EXPECT_EQ(run->token("x").kind, PPTokenKind::Identifier);
    EXPECT_EQ(run->token("1.5e3").kind, PPTokenKind::Number);
    EXPECT_EQ(run->token(".5").kind, PPTokenKind::Number);
    EXPECT_EQ(run->token("0x1f").kind, PPTokenKind::Number);
    EXPECT_EQ(run->token("\"a\\\"b\"").kind, PPTokenKind::String);
    EXPECT_EQ(run->token("'c'").kind, PPTokenKind::Unknown);
    EXPECT_EQ(run->token("@").kind, PPTokenKind::Unknown);
    EXPECT_EQ(run->token("+=").kind, PPTokenKind::Punctuator);
    EXPECT_EQ(run->token("&&").kind, PPTokenKind::Punctuator);
    EXPECT_TRUE(run->diags.all().empty());
    expectOneEndOfFile(*run);
}

TEST(preprocess, CppKeywordsAndAlternativeOperatorsAreIdentifiers) {
    auto run = preprocessText("class new this and or not true delete int\n");
    EXPECT_EQ(run->texts(), (Texts{"class", "new", "this", "and", "or", "not", "true", "delete", "int"}));
    for (const PPToken& t : run->tokens)
        if (t.kind != PPTokenKind::EndOfFile) {
            EXPECT_EQ(t.kind, PPTokenKind::Identifier) << t.text;
        }
}

TEST(preprocess, CommentsWhitespaceAndContinuationsVanish) {
    auto run = preprocessText("a /* one\ntwo */ b // three\n\tc \\\nd\n");
    EXPECT_EQ(run->texts(), (Texts{"a", "b", "c", "d"}));
    EXPECT_TRUE(run->diags.all().empty());
}

TEST(preprocess, LocationsAreOneBasedLineAndColumn) {
    auto run = preprocessText("surface\n  plastic(float Ks = 1)\r\n\t\tKd\n");
    EXPECT_EQ(run->where("surface"), "test.sl:1:1");
    EXPECT_EQ(run->where("plastic"), "test.sl:2:3");
    EXPECT_EQ(run->where("Ks"), "test.sl:2:17");
    EXPECT_EQ(run->where("Kd"), "test.sl:3:3");  // a tab is one column
    EXPECT_EQ(run->token("Ks").loc.expansion, kNoExpansion);
    EXPECT_EQ(run->sources.file(run->token("Ks").loc.file).path, "test.sl");
    EXPECT_FALSE(run->sources.file(run->token("Ks").loc.file).includedFrom.valid());
}

TEST(preprocess, EndOfFileIsAtTheEndOfTheMainFile) {
    auto withNewline = preprocessText("a\nb\n");
    EXPECT_EQ(withNewline->where(withNewline->tokens.back().loc), "test.sl:3:1");
    auto without = preprocessText("a\nbcd");
    EXPECT_EQ(without->texts(), (Texts{"a", "bcd"}));
    EXPECT_EQ(without->where(without->tokens.back().loc), "test.sl:2:4");
    EXPECT_TRUE(without->diags.all().empty());  // no complaint about the missing newline
}

// --- Macros and their locations ---------------------------------------------------

TEST(preprocess, ObjectLikeMacroTokensPointIntoTheDefine) {
    auto run = preprocessText("#define ONE 1\nfloat y = ONE;\n");
    EXPECT_EQ(run->texts(), (Texts{"float", "y", "=", "1", ";"}));
    EXPECT_EQ(run->where("1"), "test.sl:1:13");
    EXPECT_EQ(run->expansions("1"), (Texts{"ONE@test.sl:2:11"}));
    EXPECT_EQ(run->token(";").loc.expansion, kNoExpansion);
}

TEST(preprocess, FunctionLikeMacroArgumentsPointToTheCallSite) {
    auto run = preprocessText("#define ADD(a, b) ((a) + b)\nz = ADD(x, 2);\n");
    EXPECT_EQ(run->texts(), (Texts{"z", "=", "(", "(", "x", ")", "+", "2", ")", ";"}));
    EXPECT_EQ(run->where("x"), "test.sl:2:9");      // the argument as written
    EXPECT_EQ(run->where("2"), "test.sl:2:12");
    EXPECT_EQ(run->where("+"), "test.sl:1:24");     // the body, in the #define
    EXPECT_EQ(run->where("(", 0), "test.sl:1:19");
    EXPECT_EQ(run->expansions("x"), (Texts{"ADD@test.sl:2:5"}));
    EXPECT_EQ(run->expansions("+"), (Texts{"ADD@test.sl:2:5"}));
    EXPECT_EQ(run->token("z").loc.expansion, kNoExpansion);
}

TEST(preprocess, NestedExpansionsChainTheirCallSites) {
    auto run = preprocessText(
        "#define ONE 1\n"
        "#define SCALE(x, k) ((x) * (k))\n"
        "#define TWICE(x) SCALE(x, 2)\n"
        "#define NEST TWICE(ONE)\n"
        "v = NEST;\n");
    EXPECT_EQ(run->texts(), (Texts{"v", "=", "(", "(", "1", ")", "*", "(", "2", ")", ")", ";"}));
    // '*' is SCALE's, called in TWICE's body, called in NEST's body, called at line 5.
    EXPECT_EQ(run->where("*"), "test.sl:2:26");
    EXPECT_EQ(run->expansions("*"),
              (Texts{"SCALE@test.sl:3:18", "TWICE@test.sl:4:14", "NEST@test.sl:5:5"}));
    // '2' was written in TWICE's body; '1' in ONE's, called in NEST's body.
    EXPECT_EQ(run->where("2"), "test.sl:3:27");
    EXPECT_EQ(run->expansions("2"), (Texts{"TWICE@test.sl:4:14", "NEST@test.sl:5:5"}));
    EXPECT_EQ(run->where("1"), "test.sl:1:13");
    EXPECT_EQ(run->expansions("1"), (Texts{"ONE@test.sl:4:20", "NEST@test.sl:5:5"}));
}

TEST(preprocess, SameMacroNestedInItsOwnArgumentGetsTwoExpansions) {
    auto run = preprocessText("#define SQ(x) ((x)*(x))\nSQ(SQ(a))\n");
    EXPECT_EQ(run->texts().size(), 25u);  // 9 - 2 + 2 * 9
    const PPToken& outerStar = run->token("*", 1);  // the outer body's '*' comes second
    const PPToken& innerStar = run->token("*", 0);
    EXPECT_EQ(run->expansions(outerStar.loc), (Texts{"SQ@test.sl:2:1"}));
    EXPECT_EQ(run->expansions(innerStar.loc), (Texts{"SQ@test.sl:2:4"}));
    EXPECT_NE(outerStar.loc.expansion, innerStar.loc.expansion);
}

TEST(preprocess, MacroFromAHeaderPointsIntoTheHeader) {
    auto run = preprocessFile("uses_header.sl");
    EXPECT_TRUE(run->diags.all().empty()) << run->diags.renderAll();
    const PPToken& half = run->token("0.5");
    EXPECT_EQ(half.kind, PPTokenKind::Number);
    EXPECT_EQ(run->where(half.loc), "macros.h:2:14");
    EXPECT_EQ(run->expansions(half.loc), (Texts{"HALF@uses_header.sl:2:11"}));
    // The header's FileId remembers the #include line.
    EXPECT_EQ(run->where(run->sources.file(half.loc.file).includedFrom), "uses_header.sl:1:1");
    EXPECT_NE(run->sources.file(half.loc.file).text, nullptr);
    // TWICE(a): SCALE's body, from the closed header, inside TWICE's expansion.
    EXPECT_EQ(run->where("*"), "macros.h:3:26");
    EXPECT_EQ(run->expansions("*"), (Texts{"SCALE@macros.h:4:18", "TWICE@uses_header.sl:3:11"}));
    EXPECT_EQ(run->where("a", 1), "uses_header.sl:3:17");

    // A diagnostic at such a token shows the macro's line and the call site.
    std::string text = run->diags.render(Diagnostic{Severity::Error, half.loc, "bad value", {}});
    EXPECT_NE(text.find("macros.h:2:14: error: bad value\n#define HALF 0.5\n             ^\n"),
              std::string::npos) << text;
    EXPECT_NE(text.find("uses_header.sl:2:11: note: in expansion of macro 'HALF'\nfloat a = HALF;\n"),
              std::string::npos) << text;
}

TEST(preprocess, StringizingAndPasting) {
    auto run = preprocessText("#define STR(x) #x\n#define CAT(a, b) a ## b\nSTR(hello world) CAT(foo, bar)\n");
    EXPECT_EQ(run->texts(), (Texts{"\"hello world\"", "foobar"}));
    EXPECT_EQ(run->token("\"hello world\"").kind, PPTokenKind::String);
    EXPECT_EQ(run->token("foobar").kind, PPTokenKind::Identifier);
    EXPECT_EQ(run->expansions("foobar"), (Texts{"CAT@test.sl:3:18"}));
}

TEST(preprocess, VariadicMacros) {
    auto run = preprocessText("#define P(fmt, ...) printf(fmt, __VA_ARGS__)\nP(\"%f %f\", a, b);\n");
    EXPECT_EQ(run->texts(), (Texts{"printf", "(", "\"%f %f\"", ",", "a", ",", "b", ")", ";"}));
    EXPECT_TRUE(run->diags.all().empty());
}

TEST(preprocess, MacroThatExpandsToItselfStops) {
    auto run = preprocessText("#define X X + 1\nX\n#define F(x) F(x)\nF(2)\n");
    EXPECT_EQ(run->texts(), (Texts{"X", "+", "1", "F", "(", "2", ")"}));
    EXPECT_TRUE(run->diags.all().empty());
}

TEST(preprocess, MacroDefinedAndUndefined) {
    auto run = preprocessText("#define A 1\nA\n#undef A\nA\n");
    EXPECT_EQ(run->texts(), (Texts{"1", "A"}));
}

// --- Conditionals ---------------------------------------------------------------

TEST(preprocess, Conditionals) {
    auto run = preprocessText(
        "#define TWO 2\n"
        "#if TWO > 1 && defined(TWO)\nyes1\n#else\nno1\n#endif\n"
        "#ifdef TWO\nyes2\n#endif\n"
        "#ifndef TWO\nno2\n#elif TWO == 2\nyes3\n#else\nno3\n#endif\n"
        "#if 0\n#if 1\nno4\n#endif\n#elif defined UNDEFINED\nno5\n#else\nyes4\n#endif\n");
    EXPECT_EQ(run->texts(), (Texts{"yes1", "yes2", "yes3", "yes4"}));
    EXPECT_TRUE(run->diags.all().empty()) << run->diags.renderAll();
}

// --- Includes -------------------------------------------------------------------

TEST(preprocess, IncludingFileFolderComesFirstThenIncludeDirsInOrder) {
    PreprocessOptions options;
    options.includeDirs = {kData + "incA", kData + "incB"};
    auto run = preprocessFile("search/main.sl", options);
    EXPECT_TRUE(run->diags.all().empty()) << run->diags.renderAll();
    // "common.h" is found beside main.sl, <common.h> only in the -I folders
    // (incA before incB), "only_b.h" in incB.
    EXPECT_EQ(run->texts(), (Texts{"search_dir_common", "incA_common", "incB_only"}));
    EXPECT_EQ(run->where("incA_common"), "incA/common.h:1:1");
    EXPECT_EQ(run->where(run->sources.file(run->token("incB_only").loc.file).includedFrom),
              "search/main.sl:3:1");

    options.includeDirs = {kData + "incB", kData + "incA"};
    auto swapped = preprocessFile("search/main.sl", options);
    EXPECT_EQ(swapped->texts(), (Texts{"search_dir_common", "incB_common", "incB_only"}));
}

TEST(preprocess, EachInclusionIsItsOwnFile) {
    auto run = preprocessFile("includes.sl");
    EXPECT_TRUE(run->diags.all().empty()) << run->diags.renderAll();
    EXPECT_EQ(run->texts(), (Texts{"twice_token", "twice_token", "once_token", "header_file", "=",
                                   "\"" + kData + "file_macro.h\"", ";", "header_line", "=", "2",
                                   ";", "no_newline_token", "main_token"}));
    FileId first = run->token("twice_token", 0).loc.file;
    FileId second = run->token("twice_token", 1).loc.file;
    EXPECT_NE(first, second);
    EXPECT_EQ(run->sources.file(first).path, run->sources.file(second).path);
    EXPECT_EQ(run->where(run->sources.file(first).includedFrom), "includes.sl:1:1");
    EXPECT_EQ(run->where(run->sources.file(second).includedFrom), "includes.sl:2:1");
    EXPECT_EQ(run->where("main_token"), "includes.sl:7:1");
    EXPECT_EQ(run->sources.lineText(run->token("no_newline_token").loc.file, 1), "no_newline_token");
}

TEST(preprocess, IncludeNamedByAMacro) {
    auto run = preprocessText("#define HEADER \"macros.h\"\n#include HEADER\nHALF\n", {}, kData + "main.sl");
    EXPECT_EQ(run->texts(), (Texts{"0.5"}));
    EXPECT_EQ(run->where("0.5"), "macros.h:2:14");
    EXPECT_TRUE(run->diags.all().empty()) << run->diags.renderAll();
}

TEST(preprocess, MissingIncludeIsALocatedErrorAndPreprocessingGoesOn) {
    auto run = preprocessFile("missing.sl");
    EXPECT_EQ(run->texts(), (Texts{"before", "after"}));
    ASSERT_EQ(run->diags.all().size(), 1u);
    const Diagnostic& d = run->diags.all()[0];
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.message, "cannot find include file 'does_not_exist.h'");
    EXPECT_EQ(run->where(d.loc), "missing.sl:2:1");

    auto system = preprocessText("#include <nowhere.h>\n");
    EXPECT_EQ(system->messages(), (Texts{"cannot find include file 'nowhere.h'"}));
}

TEST(preprocess, ErrorInANestedHeaderShowsTheIncludeChain) {
    auto run = preprocessFile("chain/main.sl");
    EXPECT_EQ(run->texts(), (Texts{"surface", "s", "(", ")", "{", "float", "ok", "=", "1", ";", "}"}));
    ASSERT_EQ(run->diags.all().size(), 1u);
    const Diagnostic& d = run->diags.all()[0];
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.message, "#error broken inner header");
    EXPECT_EQ(run->where(d.loc), "chain/inner.h:2:1");
    // The rendered text shows the line, then the include chain, innermost first.
    std::string text = run->diags.render(d);
    size_t at = 0;
    for (const std::string& part :
         {kData + "chain/inner.h:2:1: error: #error broken inner header\n#error broken inner header\n^\n",
          kData + "chain/outer.h:2:1: note: in file included from here\n",
          kData + "chain/main.sl:2:1: note: in file included from here\n"}) {
        size_t found = text.find(part, at);
        EXPECT_NE(found, std::string::npos) << "missing, in order: " << part << "\nin:\n" << text;
        if (found != std::string::npos) at = found + part.size();
    }
}

TEST(preprocess, RecursiveIncludeStopsWithALocatedError) {
    auto run = preprocessFile("self.sl");
    ASSERT_FALSE(run->diags.all().empty());
    const Diagnostic& d = run->diags.all().back();
    EXPECT_EQ(d.message, "#include nested too deeply (more than 200 levels)");
    EXPECT_EQ(run->where(d.loc), "self.h:2:1");
    EXPECT_EQ(run->texts().size(), 200u);  // the header's one token, once per level
    expectOneEndOfFile(*run);
}

TEST(preprocess, ConditionalsStayInsideTheirFile) {
    auto run = preprocessFile("header_errors.sl");
    // The header's open #if is closed at its end, and the header's stray
    // #endif does not close the main file's #if.
    EXPECT_EQ(run->texts(), (Texts{"header_token", "inside", "after_header", "still_inside", "end"}));
    ASSERT_EQ(run->diags.all().size(), 2u) << run->diags.renderAll();
    EXPECT_EQ(run->diags.all()[0].message, "unterminated #if (missing #endif)");
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "unterminated.h:2:1");
    EXPECT_EQ(run->diags.all()[1].message, "unbalanced #endif");
    EXPECT_EQ(run->where(run->diags.all()[1].loc), "stray_endif.h:1:1");
    EXPECT_NE(run->diags.render(run->diags.all()[1]).find("header_errors.sl:4:1: note: in file included from here"),
              std::string::npos);
}

// --- #line, __FILE__, __LINE__ ----------------------------------------------------

TEST(preprocess, FileAndLineMacros) {
    auto run = preprocessText("a\n__FILE__ __LINE__\n", {}, "shaders/plastic.sl");
    EXPECT_EQ(run->texts(), (Texts{"a", "\"shaders/plastic.sl\"", "2"}));
    EXPECT_EQ(run->token("\"shaders/plastic.sl\"").kind, PPTokenKind::String);
    EXPECT_EQ(run->token("2").kind, PPTokenKind::Number);
    EXPECT_EQ(run->where("2"), "shaders/plastic.sl:2:10");
}

TEST(preprocess, LineDirective) {
    auto run = preprocessText("a\n#line 100\nb __LINE__\n#line 7 \"other.sl\"\nc __FILE__ __LINE__\n");
    EXPECT_EQ(run->texts(), (Texts{"a", "b", "100", "c", "\"other.sl\"", "7"}));
    EXPECT_EQ(run->where("a"), "test.sl:1:1");
    EXPECT_EQ(run->where("b"), "test.sl:100:1");
    EXPECT_EQ(run->where("c"), "other.sl:7:1");
    const SourceFile& other = run->sources.file(run->token("c").loc.file);
    EXPECT_EQ(other.path, "other.sl");
    EXPECT_EQ(other.text, nullptr);
    EXPECT_TRUE(run->diags.all().empty()) << run->diags.renderAll();
}

// --- #pragma ----------------------------------------------------------------------

TEST(preprocess, PragmasAreIgnoredWithANote) {
    auto run = preprocessText(
        "a\n#pragma fast_math on\nb\n  #pragma STDC FP_CONTRACT ON\n#pragma wave trace(enable)\n"
        "#pragma message(\"hi\")\nc\n");
    EXPECT_EQ(run->texts(), (Texts{"a", "b", "c"}));
    ASSERT_EQ(run->diags.all().size(), 4u) << run->diags.renderAll();
    for (const Diagnostic& d : run->diags.all()) EXPECT_EQ(d.severity, Severity::Note);
    EXPECT_EQ(run->diags.all()[0].message, "ignoring #pragma fast_math");
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:2:1");
    EXPECT_EQ(run->diags.all()[1].message, "ignoring #pragma STDC");
    EXPECT_EQ(run->where(run->diags.all()[1].loc), "test.sl:4:3");
    EXPECT_EQ(run->diags.all()[2].message, "ignoring #pragma wave trace");
    EXPECT_EQ(run->where(run->diags.all()[2].loc), "test.sl:5:1");
    EXPECT_EQ(run->diags.all()[3].message, "ignoring #pragma message");
    EXPECT_EQ(run->where(run->diags.all()[3].loc), "test.sl:6:1");
    EXPECT_FALSE(run->diags.hasErrors());
}

// PRMan's `#pragma nolint`, common in shader headers, is known: no note. An unknown pragma is
// noted once per name in each file, not at every line that repeats it.
TEST(preprocess, KnownPragmasAreSilentAndUnknownOnesNotedOncePerFile) {
    auto run = preprocessText("#pragma nolint\na\n#pragma nolint 2\n#pragma fast_math on\nb\n#pragma fast_math off\n"
                              "#pragma nounroll\nc\n");
    EXPECT_EQ(run->texts(), (Texts{"a", "b", "c"}));
    ASSERT_EQ(run->diags.all().size(), 2u) << run->diags.renderAll();
    EXPECT_EQ(run->diags.all()[0].message, "ignoring #pragma fast_math");
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:4:1");
    EXPECT_EQ(run->diags.all()[1].message, "ignoring #pragma nounroll");
    EXPECT_EQ(run->where(run->diags.all()[1].loc), "test.sl:7:1");
}

TEST(preprocess, EmptyPragmasAndPragmaOperators) {
    auto run = preprocessText(
        "#pragma\n#pragma /* nothing */\n#line 40\n#pragma\n"
        "_Pragma(\"omp parallel\") x\n#define P _Pragma(\"inner\") y\nP\n");
    EXPECT_EQ(run->texts(), (Texts{"x", "y"}));
    // The empty pragma is noted once before the #line and once after it (lines counted anew).
    EXPECT_EQ(run->messages(), (Texts{"ignoring #pragma", "ignoring #pragma", "ignoring #pragma omp",
                                      "ignoring #pragma inner"}));
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:1:1");
    EXPECT_EQ(run->where(run->diags.all()[1].loc), "test.sl:40:1");
    EXPECT_EQ(run->where(run->diags.all()[2].loc), "test.sl:41:1");
    EXPECT_EQ(run->where(run->diags.all()[3].loc), "test.sl:42:11");
    EXPECT_EQ(run->expansions(run->diags.all()[3].loc), (Texts{"P@test.sl:43:1"}));
    EXPECT_FALSE(run->diags.hasErrors());

    auto bad = preprocessText("#if 1\n_Pragma y\n_Pragma(1) z\n#endif\n");
    EXPECT_EQ(bad->messages(), (Texts{"_Pragma must be followed by (\"...\")", "_Pragma expects one string literal"}));
    EXPECT_EQ(bad->texts(), (Texts{"y", "z"}));
    expectOneEndOfFile(*bad);
}

TEST(preprocess, PragmaOnceIncludesAHeaderOnce) {
    auto run = preprocessText("#include \"once.h\"\n#include \"once.h\"\n", {}, kData + "main.sl");
    EXPECT_EQ(run->texts(), (Texts{"once_token"}));
    EXPECT_TRUE(run->diags.all().empty()) << run->diags.renderAll();
}

// --- Predefined macros, -D, -U ----------------------------------------------------

TEST(preprocess, PredefinedMacros) {
    auto predefined = predefinedMacros();
    using Pair = std::pair<std::string, std::string>;
    EXPECT_NE(std::find(predefined.begin(), predefined.end(), Pair{"SHADETREE", "1"}), predefined.end());
    EXPECT_NE(std::find(predefined.begin(), predefined.end(), Pair{"SHADETREE_VERSION", "100"}),
              predefined.end());
    EXPECT_NE(std::find(predefined.begin(), predefined.end(), Pair{"AQSIS", "1"}), predefined.end());

    auto run = preprocessText(
        "SHADETREE SHADETREE_VERSION AQSIS\n#if defined(SHADETREE) && SHADETREE_VERSION >= 100\nok\n#endif\n");
    EXPECT_EQ(run->texts(), (Texts{"1", "100", "1", "ok"}));
    EXPECT_EQ(run->expansions(run->tokens[1].loc), (Texts{"SHADETREE_VERSION@test.sl:1:11"}));
    EXPECT_TRUE(run->diags.all().empty());
}

TEST(preprocess, CommandLineDefinesAndUndefines) {
    PreprocessOptions options;
    options.defines = {{"FLAG", ""}, {"LEVEL", "3"}, {"SQ(x)", "((x)*(x))"}, {"AQSIS", "0"}};
    options.undefines = {"SHADETREE"};
    auto run = preprocessText("FLAG LEVEL SQ(k) AQSIS\n#ifdef SHADETREE\nno\n#endif\n", options);
    EXPECT_EQ(run->texts(), (Texts{"1", "3", "(", "(", "k", ")", "*", "(", "k", ")", ")", "0"}));
    EXPECT_EQ(run->expansions("3"), (Texts{"LEVEL@test.sl:1:6"}));
    EXPECT_EQ(run->sources.file(run->token("3").loc.file).path, "<command line>");
    EXPECT_EQ(run->sources.file(run->token("3").loc.file).text, nullptr);
    EXPECT_TRUE(run->diags.all().empty()) << run->diags.renderAll();

    PreprocessOptions bad;
    bad.defines = {{"2BAD", "1"}, {"", "1"}};
    auto invalid = preprocessText("x\n", bad);
    EXPECT_EQ(invalid->texts(), (Texts{"x"}));
    EXPECT_EQ(invalid->messages(), (Texts{"invalid macro name '2BAD' in -D", "invalid macro name '' in -D"}));
}

// --- Errors -----------------------------------------------------------------------

TEST(preprocess, UnterminatedIf) {
    auto run = preprocessText("a\n#ifdef A\n#if 1\nb\n#endif\n");
    ASSERT_EQ(run->diags.all().size(), 1u);
    EXPECT_EQ(run->diags.all()[0].severity, Severity::Error);
    EXPECT_EQ(run->diags.all()[0].message, "unterminated #ifdef (missing #endif)");
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:2:1");
    expectOneEndOfFile(*run);
}

TEST(preprocess, UnbalancedElseElifEndif) {
    auto run = preprocessText("a\n#endif\nb\n#else\nc\n#elif 1\nd\n");
    EXPECT_EQ(run->texts(), (Texts{"a", "b", "c", "d"}));
    EXPECT_EQ(run->messages(), (Texts{"unbalanced #endif", "unbalanced #else", "unbalanced #elif"}));
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:2:1");
    EXPECT_EQ(run->where(run->diags.all()[2].loc), "test.sl:6:1");
}

TEST(preprocess, InvalidInclude) {
    auto run = preprocessText("#include nothing\nafter\n");
    EXPECT_EQ(run->texts(), (Texts{"after"}));
    EXPECT_EQ(run->messages(), (Texts{"invalid #include: expected \"file\" or <file>, found nothing"}));
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:1:1");
}

TEST(preprocess, WrongArgumentCountStopsWithTheCounts) {
    auto few = preprocessText("#define F(a, b) a b\nbefore\nF(1)\nafter\n");
    EXPECT_EQ(few->texts(), (Texts{"before"}));
    EXPECT_EQ(few->messages(), (Texts{"macro 'F' expects 2 arguments, got 1"}));
    EXPECT_EQ(few->where(few->diags.all()[0].loc), "test.sl:3:1");
    expectOneEndOfFile(*few);

    auto many = preprocessText("#define G(a) a\nx = G((1, 2), 3 /* , */, \",\");\n");
    EXPECT_EQ(many->messages(), (Texts{"macro 'G' expects 1 argument, got 3"}));
    EXPECT_EQ(many->where(many->diags.all()[0].loc), "test.sl:2:5");
}

TEST(preprocess, UnterminatedMacroCall) {
    auto run = preprocessText("#define F(x) x\na\nF(1\n");
    EXPECT_EQ(run->texts(), (Texts{"a"}));
    EXPECT_EQ(run->messages(), (Texts{"unterminated argument list in call of macro 'F'"}));
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:3:1");
    expectOneEndOfFile(*run);
}

TEST(preprocess, ErrorAndWarningDirectives) {
    auto run = preprocessText("#error this shader is broken\na\n#warning slow path\nb\n");
    EXPECT_EQ(run->texts(), (Texts{"a", "b"}));
    ASSERT_EQ(run->diags.all().size(), 2u);
    EXPECT_EQ(run->diags.all()[0].severity, Severity::Error);
    EXPECT_EQ(run->diags.all()[0].message, "#error this shader is broken");
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:1:1");
    EXPECT_EQ(run->diags.all()[1].severity, Severity::Warning);
    EXPECT_EQ(run->diags.all()[1].message, "#warning slow path");
    EXPECT_EQ(run->where(run->diags.all()[1].loc), "test.sl:3:1");
}

TEST(preprocess, MalformedDirectives) {
    auto run = preprocessText(
        "#foo bar\n#if\n#endif\n#if 1/0\n#endif\n#define\n#define X(a, a) a\n#line abc\nok\n");
    EXPECT_EQ(run->texts(), (Texts{"ok"}));
    EXPECT_EQ(run->messages(), (Texts{"unknown preprocessor directive '#foo'", "#if with no expression",
                                      "division by zero in #if", "macro name missing in #define",
                                      "duplicate macro parameter 'a'", "invalid #line directive"}));
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:1:1");
    EXPECT_EQ(run->where(run->diags.all()[1].loc), "test.sl:2:1");
    EXPECT_EQ(run->where(run->diags.all()[4].loc), "test.sl:7:1");
    for (const Diagnostic& d : run->diags.all()) EXPECT_EQ(d.severity, Severity::Error) << d.message;
}

TEST(preprocess, BrokenIfExpressionsStillPairWithTheirEndif) {
    auto run = preprocessText("#if 1 +\nno1\n#endif\n#if defined(\nno2\n#else\nyes\n#endif\n#define X(\nend\n");
    EXPECT_EQ(run->texts(), (Texts{"yes", "end"}));
    EXPECT_EQ(run->messages(), (Texts{"invalid expression in #if: 1 +", "'defined' must be followed by a macro name",
                                      "invalid #define directive"}));
    EXPECT_EQ(run->where(run->diags.all()[1].loc), "test.sl:4:1");
}

TEST(preprocess, MacroRedefinitionWarns) {
    auto run = preprocessText("#define A 1\n#define A 1\n#define A 2\nA\n");
    ASSERT_EQ(run->diags.all().size(), 1u);
    EXPECT_EQ(run->diags.all()[0].severity, Severity::Warning);
    EXPECT_EQ(run->diags.all()[0].message, "macro 'A' redefined");
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:3:1");
}

// --- Inputs that must not crash or hang --------------------------------------------

TEST(preprocessRobustness, EmptyFile) {
    auto run = preprocessText("");
    ASSERT_EQ(run->tokens.size(), 1u);
    EXPECT_EQ(run->where(run->tokens[0].loc), "test.sl:1:1");
    EXPECT_TRUE(run->diags.all().empty());
}

TEST(preprocessRobustness, NulBytes) {
    auto run = preprocessText(std::string("a\0b\n\0#define X 1\nX\n", 18));
    EXPECT_TRUE(run->diags.hasErrors());
    EXPECT_EQ(run->diags.all()[0].message, "invalid character '\\000'");
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:1:2");
    EXPECT_EQ(run->token("a").kind, PPTokenKind::Identifier);
    EXPECT_EQ(run->token("b").kind, PPTokenKind::Identifier);
    Texts texts = run->texts();
    EXPECT_EQ(std::count(texts.begin(), texts.end(), "a"), 1);  // no repeats
    expectOneEndOfFile(*run);
}

TEST(preprocessRobustness, BinaryGarbage) {
    std::mt19937 random(1234);
    for (int round = 0; round < 20; ++round) {
        std::string text(4096, '\0');
        for (char& c : text) c = static_cast<char>(random() & 0xff);
        auto run = preprocessText(text);
        expectOneEndOfFile(*run);
    }
}

TEST(preprocessRobustness, UnterminatedStringAndComment) {
    auto str = preprocessText("x = \"unterminated\ny\n");
    EXPECT_EQ(str->token("\"").kind, PPTokenKind::Unknown);  // the lexer reports it
    EXPECT_EQ(str->token("y").kind, PPTokenKind::Identifier);
    expectOneEndOfFile(*str);

    auto comment = preprocessText("x /* unterminated\ny\n");
    EXPECT_EQ(comment->texts(), (Texts{"x"}));
    EXPECT_EQ(comment->messages(), (Texts{"unterminated comment"}));
    EXPECT_EQ(comment->where(comment->diags.all()[0].loc), "test.sl:1:3");
    expectOneEndOfFile(*comment);
}

TEST(preprocessRobustness, OnlyAnIf) {
    auto run = preprocessText("#if 1");
    EXPECT_EQ(run->messages(), (Texts{"unterminated #if (missing #endif)"}));
    EXPECT_EQ(run->where(run->diags.all()[0].loc), "test.sl:1:1");
    expectOneEndOfFile(*run);
}

TEST(preprocessRobustness, DeeplyNestedParentheses) {
    std::string deep = std::string(10000, '(') + "1" + std::string(10000, ')');
    auto code = preprocessText("x = " + deep + ";\n");
    EXPECT_EQ(code->texts().size(), 20004u);
    EXPECT_TRUE(code->diags.all().empty());

    auto argument = preprocessText("#define F(x) x\nF(" + deep + ")\n");
    EXPECT_EQ(argument->texts().size(), 20001u);
    EXPECT_TRUE(argument->diags.all().empty());

    auto condition = preprocessText("#if " + deep + "\nyes\n#endif\nafter\n");
    EXPECT_EQ(condition->messages(), (Texts{"#if expression nested too deeply (more than 1024 parentheses)"}));
    expectOneEndOfFile(*condition);

    std::string calls;
    for (int i = 0; i < 10000; ++i) calls += "F(";
    calls += "1" + std::string(10000, ')');
    auto nested = preprocessText("#define F(x) x\n" + calls + "\n");
    EXPECT_EQ(nested->messages(), (Texts{"macro calls nested too deeply (more than 512 levels)"}));
    expectOneEndOfFile(*nested);

    auto fine = preprocessText("#if " + std::string(500, '(') + "1" + std::string(500, ')') + "\nyes\n#endif\n");
    EXPECT_EQ(fine->texts(), (Texts{"yes"}));
}

TEST(preprocessRobustness, ParenthesisLimitCountsOnlyTheIfLine) {
    // Many parentheses from macros after an #elif that is never evaluated.
    std::string text = "#define P(x) ((((((((((x))))))))))\n#if 1\nyes\n#elif P(1)\n#endif\n";
    for (int i = 0; i < 300; ++i) text += "P(a)\n";
    auto run = preprocessText(text);
    EXPECT_TRUE(run->diags.all().empty()) << run->messages()[0];
    EXPECT_EQ(run->texts().size(), 1u + 300 * 21);
}

TEST(preprocessRobustness, ExponentialMacroIsCutOff) {
    std::string calls;
    for (int i = 0; i < 30; ++i) calls += "D(";
    calls += "q" + std::string(30, ')');
    auto run = preprocessText("#define D(x) x x\n" + calls + "\n");
    EXPECT_EQ(run->messages(), (Texts{"macro expansion too large"}));
    expectOneEndOfFile(*run);
}

TEST(preprocessRobustness, FiveMegabyteFile) {
    std::string line = "vector a_rather_long_variable_name_for_size = another_long_name_for_size;\n";
    std::string text;
    while (text.size() < 5'000'000) text += line;
    auto run = preprocessText(text);
    size_t lines = text.size() / line.size();
    EXPECT_EQ(run->tokens.size(), lines * 5 + 1);
    EXPECT_EQ(run->where(run->tokens[run->tokens.size() - 2].loc),
              "test.sl:" + std::to_string(lines) + ":" + std::to_string(line.size() - 1));
    EXPECT_TRUE(run->diags.all().empty());
}

}  // namespace
}  // namespace shadetree::sl

// After `#line N` with no file name the reported lines follow N; the caret
// line is left out, since the text at those line numbers is another line.
TEST(preprocess, BareLineDirectiveShowsNoWrongSourceLine) {
    shadetree::sl::FrontEndResult r = shadetree::sl::compileSource("bare_line.sl",
                                             "surface bare_line()\n{\n#line 100\n    float x = 1;\n"
                                             "    Ci = nothere;\n}\n",
                                             {});
    ASSERT_EQ(r.diagnostics->all().size(), 1u) << r.diagnostics->renderAll();
    const shadetree::sl::Diagnostic& d = r.diagnostics->all()[0];
    EXPECT_EQ(d.loc.line, 101u);
    EXPECT_EQ(d.loc.column, 10u);
    EXPECT_EQ(r.diagnostics->formatLoc(d.loc), "bare_line.sl:101:10");
    EXPECT_EQ(r.diagnostics->render(d), "bare_line.sl:101:10: error: use of undeclared identifier 'nothere'\n");
}
