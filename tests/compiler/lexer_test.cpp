// The lexer: keywords, numbers, strings and the C operators RSL lacks.
// Most cases go through the real preprocessor; a few feed raw tokens that
// Wave may or may not produce, to pin down the lexer's own contract.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "tests/compiler/test_support.h"
#include "compiler/frontend/lexer.h"
#include "compiler/frontend/preprocess.h"

namespace sl = shadetree::sl;
using sl::TokenKind;

namespace {

struct Lexed {
    sl::SourceManager sources;
    sl::Diagnostics diags{sources};
    std::vector<sl::Token> tokens;

    // "line:col: message" for every error
    std::vector<std::string> errors() const { return sl::test::errorLines(diags); }
    std::vector<TokenKind> kinds() const {
        std::vector<TokenKind> out;
        for (const sl::Token& t : tokens) out.push_back(t.kind);
        return out;
    }
};

std::unique_ptr<Lexed> lexText(const std::string& text) {
    auto r = std::make_unique<Lexed>();
    auto raw = sl::preprocess("lex.sl", std::make_shared<const std::string>(text), {}, r->sources,
                              r->diags);
    r->tokens = sl::lex(raw, r->diags);
    return r;
}

// Raw tokens on line 1 of a registered file, one column apart.
std::unique_ptr<Lexed> lexRaw(const std::vector<std::pair<sl::PPTokenKind, std::string>>& raw) {
    auto r = std::make_unique<Lexed>();
    sl::FileId f = r->sources.addFile("raw.sl", std::make_shared<const std::string>(""));
    std::vector<sl::PPToken> toks;
    uint32_t col = 1;
    for (const auto& [kind, text] : raw) toks.push_back({kind, text, sl::SourceLoc{f, 1, col++}});
    toks.push_back({sl::PPTokenKind::EndOfFile, "", sl::SourceLoc{f, 1, col}});
    r->tokens = sl::lex(toks, r->diags);
    return r;
}

TEST(Lexer, KeywordsByTheirText) {
    auto r = lexText(
        "float string color point vector normal matrix void uniform varying output extern "
        "surface light displacement volume imager transformation if else while for break "
        "continue return illuminance illuminate solar gather floaty Color _x");
    std::vector<TokenKind> want = {
        TokenKind::KwFloat, TokenKind::KwString, TokenKind::KwColor, TokenKind::KwPoint,
        TokenKind::KwVector, TokenKind::KwNormal, TokenKind::KwMatrix, TokenKind::KwVoid,
        TokenKind::KwUniform, TokenKind::KwVarying, TokenKind::KwOutput, TokenKind::KwExtern,
        TokenKind::KwSurface, TokenKind::KwLight, TokenKind::KwDisplacement, TokenKind::KwVolume,
        TokenKind::KwImager, TokenKind::KwTransformation, TokenKind::KwIf, TokenKind::KwElse,
        TokenKind::KwWhile, TokenKind::KwFor, TokenKind::KwBreak, TokenKind::KwContinue,
        TokenKind::KwReturn, TokenKind::KwIlluminance, TokenKind::KwIlluminate, TokenKind::KwSolar,
        TokenKind::KwGather, TokenKind::Identifier, TokenKind::Identifier, TokenKind::Identifier,
        TokenKind::EndOfFile};
    EXPECT_EQ(r->kinds(), want);
    EXPECT_TRUE(r->errors().empty());
    EXPECT_EQ(r->tokens[29].text, "floaty");
    EXPECT_EQ(r->tokens[0].text, "float");
}

TEST(Lexer, CppKeywordsAreIdentifiers) {
    auto r = lexText("int class return0 true");
    EXPECT_EQ(r->kinds(), (std::vector<TokenKind>{TokenKind::Identifier, TokenKind::Identifier,
                                                  TokenKind::Identifier, TokenKind::Identifier,
                                                  TokenKind::EndOfFile}));
    EXPECT_TRUE(r->errors().empty());
}

TEST(Lexer, Numbers) {
    auto r = lexText("1 1.5 .5 1e-3 2. 1.5f 2.F 2.5E+2 0 007");
    ASSERT_TRUE(r->errors().empty()) << r->errors()[0];
    std::vector<double> want = {1, 1.5, 0.5, 1e-3, 2, 1.5, 2, 250, 0, 7};
    ASSERT_EQ(r->tokens.size(), want.size() + 1);
    for (size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(r->tokens[i].kind, TokenKind::Number) << i;
        EXPECT_DOUBLE_EQ(r->tokens[i].number, want[i]) << i;
    }
    EXPECT_EQ(r->tokens[3].text, "1e-3");  // as written
}

TEST(Lexer, NumbersWaveAcceptsButRslDoesNot) {
    auto r = lexText("a = 0x10;\nb = 5u;\nc = 3L;\nd = 1.5L;");
    EXPECT_EQ(r->errors(), (std::vector<std::string>{
                               "1:5: invalid number '0x10'", "2:5: invalid number '5u'",
                               "3:5: invalid number '3L'", "4:5: invalid number '1.5L'"}));
    // Each bad number is dropped and lexing goes on.
    EXPECT_EQ(r->tokens.size(), 13u);
}

TEST(Lexer, MalformedNumberTokens) {
    auto r = lexRaw({{sl::PPTokenKind::Number, "1x"}, {sl::PPTokenKind::Number, "0x1g"},
                     {sl::PPTokenKind::Number, "1e"}, {sl::PPTokenKind::Number, "1..2"},
                     {sl::PPTokenKind::Number, "1e999"}, {sl::PPTokenKind::Number, "1e-999"}});
    EXPECT_EQ(r->errors(), (std::vector<std::string>{
                               "1:1: invalid number '1x'", "1:2: invalid number '0x1g'",
                               "1:3: invalid number '1e'", "1:4: invalid number '1..2'",
                               "1:5: number '1e999' is too large"}));
    ASSERT_EQ(r->tokens.size(), 2u);
    EXPECT_EQ(r->tokens[0].kind, TokenKind::Number);
    EXPECT_EQ(r->tokens[0].number, 0.0);  // underflow is just zero
}

TEST(Lexer, StringsAreDecoded) {
    auto r = lexText(R"(s = "a\nb\t\\\"\'\r\101\0z";)");
    ASSERT_TRUE(r->errors().empty());
    ASSERT_EQ(r->tokens[2].kind, TokenKind::String);
    EXPECT_EQ(r->tokens[2].text, std::string("a\nb\t\\\"'\rA\0z", 11));
    EXPECT_EQ(r->tokens[2].loc.column, 5u);
}

TEST(Lexer, HexAndUnknownEscapes) {
    auto r = lexText(R"(s = "\x41\x4a!";)");
    ASSERT_TRUE(r->errors().empty());
    EXPECT_EQ(r->tokens[2].text, "AJ!");
    // Wave lexes only valid escapes; an unknown one is kept with a warning.
    auto raw = lexRaw({{sl::PPTokenKind::String, R"("a\qb")"}});
    ASSERT_EQ(raw->diags.all().size(), 1u);
    EXPECT_EQ(raw->diags.all()[0].severity, sl::Severity::Warning);
    EXPECT_EQ(raw->diags.all()[0].message, "unknown escape sequence '\\q'");
    EXPECT_EQ(raw->tokens[0].text, "aqb");
}

TEST(Lexer, EmptyString) {
    auto r = lexText("\"\"");
    ASSERT_EQ(r->tokens[0].kind, TokenKind::String);
    EXPECT_EQ(r->tokens[0].text, "");
}

TEST(Lexer, CharacterConstantIsAnError) {
    auto r = lexRaw({{sl::PPTokenKind::String, "'a'"}});
    EXPECT_EQ(r->errors(),
              std::vector<std::string>{"1:1: character constants are not RSL; use a \"string\""});
}

TEST(Lexer, Punctuators) {
    auto r = lexText("( ) { } [ ] ; , ? : . + - * / ^ ! = += -= *= /= == != < <= > >= && ||");
    std::vector<TokenKind> want = {
        TokenKind::LParen, TokenKind::RParen, TokenKind::LBrace, TokenKind::RBrace,
        TokenKind::LBracket, TokenKind::RBracket, TokenKind::Semicolon, TokenKind::Comma,
        TokenKind::Question, TokenKind::Colon, TokenKind::Dot, TokenKind::Plus, TokenKind::Minus,
        TokenKind::Star, TokenKind::Slash, TokenKind::Caret, TokenKind::Not, TokenKind::Assign,
        TokenKind::PlusAssign, TokenKind::MinusAssign, TokenKind::StarAssign,
        TokenKind::SlashAssign, TokenKind::Eq, TokenKind::Ne, TokenKind::Lt, TokenKind::Le,
        TokenKind::Gt, TokenKind::Ge, TokenKind::AndAnd, TokenKind::OrOr, TokenKind::EndOfFile};
    EXPECT_EQ(r->kinds(), want);
    EXPECT_TRUE(r->errors().empty());
}

TEST(Lexer, CppOperatorsAreNotRsl) {
    auto r = lexText("a % b;\ni++;\nj--;\na & b | ~c;\na << b >> c;\np->q;\na |= b;\na ^= b;\na &= b;");
    EXPECT_EQ(r->errors(), (std::vector<std::string>{
                               "1:3: '%' is not an RSL operator", "2:2: '++' is not an RSL operator",
                               "3:2: '--' is not an RSL operator", "4:3: '&' is not an RSL operator",
                               "4:7: '|' is not an RSL operator", "4:9: '~' is not an RSL operator",
                               "5:3: '<<' is not an RSL operator", "5:8: '>>' is not an RSL operator",
                               "6:2: '->' is not an RSL operator", "7:3: '|=' is not an RSL operator",
                               "8:3: '^=' is not an RSL operator", "9:3: '&=' is not an RSL operator"}));
    // A binary one is replaced by an RSL operator so that parsing goes on
    // without a second error; `i++;` leaves `i ;`.
    EXPECT_EQ(r->tokens[1].kind, TokenKind::Star);
    EXPECT_EQ(r->tokens[1].text, "%");
    EXPECT_EQ(r->tokens[4].kind, TokenKind::Identifier);
    EXPECT_EQ(r->tokens[5].kind, TokenKind::Semicolon);
}

TEST(Lexer, StrayCharacters) {
    auto r = lexText("a @ b ` $c;");
    EXPECT_EQ(r->errors(), (std::vector<std::string>{"1:3: stray '@' in program",
                                                     "1:7: stray '`' in program",
                                                     "1:9: invalid identifier '$c'"}));
    auto raw = lexRaw({{sl::PPTokenKind::Unknown, "\x01"}, {sl::PPTokenKind::Unknown, "\xc2\xb0"},
                       {sl::PPTokenKind::Unknown, "`"}, {sl::PPTokenKind::Identifier, "a$b"}});
    EXPECT_EQ(raw->errors(), (std::vector<std::string>{
                                 "1:1: stray '\\x01' in program", "1:2: stray '\\xC2\\xB0' in program",
                                 "1:3: stray '`' in program", "1:4: invalid identifier 'a$b'"}));
    EXPECT_EQ(raw->tokens.size(), 1u);
}

TEST(Lexer, AlternativeTokensAreNames) {
    // Wave may report C++'s `and`, `not`, ... as operators.
    auto r = lexRaw({{sl::PPTokenKind::Punctuator, "and"}, {sl::PPTokenKind::Punctuator, "not"}});
    EXPECT_TRUE(r->errors().empty());
    EXPECT_EQ(r->tokens[0].kind, TokenKind::Identifier);
    EXPECT_EQ(r->tokens[1].text, "not");
}

TEST(Lexer, EndsWithOneEndOfFile) {
    auto r = lexText("");
    ASSERT_EQ(r->tokens.size(), 1u);
    EXPECT_EQ(r->tokens[0].kind, TokenKind::EndOfFile);
    sl::SourceManager sources;
    sl::Diagnostics diags(sources);
    EXPECT_EQ(sl::lex({}, diags).size(), 1u);  // even from nothing
    auto extra = lexRaw({});
    EXPECT_EQ(extra->tokens.size(), 1u);
}

TEST(Lexer, EndOfFileIsLocated) {
    auto r = lexText("surface s() {\n  x = 1");
    ASSERT_FALSE(r->tokens.empty());
    EXPECT_TRUE(r->tokens.back().loc.valid());
    EXPECT_GE(r->tokens.back().loc.line, 2u);
}

TEST(Lexer, TooManyErrorsStops) {
    std::string text;
    for (int i = 0; i < 300; ++i) text += "a % b;\n";
    auto r = lexText(text);
    auto errors = r->errors();
    ASSERT_EQ(errors.size(), 101u);
    EXPECT_EQ(errors.back(), "101:3: too many errors, stopping");
    EXPECT_EQ(r->tokens.back().kind, TokenKind::EndOfFile);
}

TEST(Lexer, TokenKindNames) {
    EXPECT_STREQ(sl::tokenKindName(TokenKind::Semicolon), "';'");
    EXPECT_STREQ(sl::tokenKindName(TokenKind::Identifier), "identifier");
    EXPECT_STREQ(sl::tokenKindName(TokenKind::Number), "number");
    EXPECT_STREQ(sl::tokenKindName(TokenKind::String), "string");
    EXPECT_STREQ(sl::tokenKindName(TokenKind::EndOfFile), "end of file");
    EXPECT_STREQ(sl::tokenKindName(TokenKind::KwFloat), "'float'");
    EXPECT_STREQ(sl::tokenKindName(TokenKind::PlusAssign), "'+='");
    EXPECT_STREQ(sl::tokenKindName(TokenKind::OrOr), "'||'");
    EXPECT_STREQ(sl::tokenKindName(TokenKind::KwGather), "'gather'");
}

TEST(Lexer, Locations) {
    auto r = lexText("surface\n  s ( )");
    ASSERT_GE(r->tokens.size(), 4u);
    EXPECT_EQ(r->tokens[1].loc.line, 2u);
    EXPECT_EQ(r->tokens[1].loc.column, 3u);
    EXPECT_EQ(r->tokens[3].loc.column, 7u);
}

}  // namespace
