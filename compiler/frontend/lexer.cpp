// Classifies the preprocessor's raw tokens. Wave lexes C++, so this is where
// everything C++ has and RSL lacks is rejected: operators such as `%` and
// `++`, integer suffixes, hex numbers, character constants.
#include "compiler/frontend/lexer.h"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <string_view>

namespace shadetree::sl {

namespace {

// Stops a binary file from producing millions of diagnostics.
constexpr int kMaxErrors = 100;

struct Spelling {
    std::string_view text;
    TokenKind kind;
};

constexpr Spelling kKeywords[] = {
    {"float", TokenKind::KwFloat},
    {"string", TokenKind::KwString},
    {"color", TokenKind::KwColor},
    {"point", TokenKind::KwPoint},
    {"vector", TokenKind::KwVector},
    {"normal", TokenKind::KwNormal},
    {"matrix", TokenKind::KwMatrix},
    {"void", TokenKind::KwVoid},
    {"uniform", TokenKind::KwUniform},
    {"varying", TokenKind::KwVarying},
    {"output", TokenKind::KwOutput},
    {"extern", TokenKind::KwExtern},
    {"surface", TokenKind::KwSurface},
    {"light", TokenKind::KwLight},
    {"displacement", TokenKind::KwDisplacement},
    {"volume", TokenKind::KwVolume},
    {"imager", TokenKind::KwImager},
    {"transformation", TokenKind::KwTransformation},
    {"if", TokenKind::KwIf},
    {"else", TokenKind::KwElse},
    {"while", TokenKind::KwWhile},
    {"for", TokenKind::KwFor},
    {"break", TokenKind::KwBreak},
    {"continue", TokenKind::KwContinue},
    {"return", TokenKind::KwReturn},
    {"illuminance", TokenKind::KwIlluminance},
    {"illuminate", TokenKind::KwIlluminate},
    {"solar", TokenKind::KwSolar},
    {"gather", TokenKind::KwGather},
};

constexpr Spelling kPunctuators[] = {
    {"(", TokenKind::LParen},       {")", TokenKind::RParen},
    {"{", TokenKind::LBrace},       {"}", TokenKind::RBrace},
    {"[", TokenKind::LBracket},     {"]", TokenKind::RBracket},
    {";", TokenKind::Semicolon},    {",", TokenKind::Comma},
    {"?", TokenKind::Question},     {":", TokenKind::Colon},
    {".", TokenKind::Dot},          {"+", TokenKind::Plus},
    {"-", TokenKind::Minus},        {"*", TokenKind::Star},
    {"/", TokenKind::Slash},        {"^", TokenKind::Caret},
    {"!", TokenKind::Not},          {"=", TokenKind::Assign},
    {"+=", TokenKind::PlusAssign},  {"-=", TokenKind::MinusAssign},
    {"*=", TokenKind::StarAssign},  {"/=", TokenKind::SlashAssign},
    {"==", TokenKind::Eq},          {"!=", TokenKind::Ne},
    {"<", TokenKind::Lt},           {"<=", TokenKind::Le},
    {">", TokenKind::Gt},           {">=", TokenKind::Ge},
    {"&&", TokenKind::AndAnd},      {"||", TokenKind::OrOr},
};

// C operators that RSL lacks, each with the RSL operator of the same shape
// that stands in for it once the error is reported, so that `a % b` gives
// one error rather than a second "expected ';'". Unary and postfix ones
// (`++`, `~`) have no stand-in: dropping them leaves a valid expression.
constexpr Spelling kStandIns[] = {
    {"%", TokenKind::Star},        {"<<", TokenKind::Star},       {">>", TokenKind::Star},
    {"&", TokenKind::AndAnd},      {"|", TokenKind::OrOr},        {"%=", TokenKind::StarAssign},
    {"&=", TokenKind::StarAssign}, {"|=", TokenKind::StarAssign}, {"^=", TokenKind::StarAssign},
    {"<<=", TokenKind::StarAssign}, {">>=", TokenKind::StarAssign}, {"->", TokenKind::Dot},
    {"->*", TokenKind::Dot},       {".*", TokenKind::Dot},        {"::", TokenKind::Dot},
};

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isOctal(char c) { return c >= '0' && c <= '7'; }
bool isIdentStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isIdentChar(char c) { return isIdentStart(c) || isDigit(c); }

// Printable ASCII as is, anything else as \xNN, so a message never carries
// raw control bytes or broken UTF-8.
std::string printable(std::string_view text) {
    std::string out;
    for (unsigned char c : text) {
        if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", c);
            out += buf;
        }
    }
    return out;
}

// RSL numbers: 1, 1.5, .5, 1e-3, 2., with an optional f/F suffix that
// C-style shaders write. Returns the length of the numeric part, or 0 when
// `text` is not such a number.
size_t numberLength(std::string_view text) {
    size_t i = 0, digits = 0;
    while (i < text.size() && isDigit(text[i])) ++i, ++digits;
    if (i < text.size() && text[i] == '.') {
        ++i;
        while (i < text.size() && isDigit(text[i])) ++i, ++digits;
    }
    if (digits == 0) return 0;
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        size_t j = i + 1;
        if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
        size_t expStart = j;
        while (j < text.size() && isDigit(text[j])) ++j;
        if (j == expStart) return 0;
        i = j;
    }
    size_t end = i;
    if (i < text.size() && (text[i] == 'f' || text[i] == 'F')) ++i;
    return i == text.size() ? end : 0;
}

class Lexer {
public:
    explicit Lexer(Diagnostics& diags) : diags_(diags) {}

    std::vector<Token> run(const std::vector<PPToken>& raw) {
        std::vector<Token> out;
        out.reserve(raw.size() + 1);
        SourceLoc last;
        for (const PPToken& t : raw) {
            if (stopped_) break;
            last = t.loc;
            if (t.kind == PPTokenKind::EndOfFile) break;
            Token tok;
            tok.loc = t.loc;
            if (classify(t, tok)) out.push_back(std::move(tok));
        }
        // The end of file is where a truncated construct is reported, so it
        // needs a location; fall back to the last token's.
        Token eof;
        eof.loc = last.valid() || out.empty() ? last : out.back().loc;
        out.push_back(std::move(eof));
        return out;
    }

private:
    void error(SourceLoc loc, std::string message) {
        if (stopped_) return;
        if (errors_ == kMaxErrors) {
            diags_.error(loc, "too many errors, stopping");
            stopped_ = true;
            return;
        }
        ++errors_;
        diags_.error(loc, std::move(message));
    }

    // Fills `tok` from `t`; false when the token is dropped after an error.
    bool classify(const PPToken& t, Token& tok) {
        switch (t.kind) {
            case PPTokenKind::Identifier: return identifier(t, tok);
            case PPTokenKind::Number: return number(t, tok);
            case PPTokenKind::String: return string(t, tok);
            case PPTokenKind::Punctuator: return punctuator(t, tok);
            case PPTokenKind::Unknown:
            case PPTokenKind::EndOfFile: break;
        }
        // A lone quote is what is left of a string that never ends.
        if (!t.text.empty() && t.text[0] == '"')
            error(t.loc, "missing terminating '\"' character");
        else
            error(t.loc, "stray '" + printable(t.text) + "' in program");
        return false;
    }

    bool identifier(const PPToken& t, Token& tok) {
        bool valid = !t.text.empty() && isIdentStart(t.text[0]);
        for (char c : t.text) valid = valid && isIdentChar(c);
        if (!valid) {
            error(t.loc, "invalid identifier '" + printable(t.text) + "'");
            return false;
        }
        tok.kind = TokenKind::Identifier;
        for (const Spelling& k : kKeywords)
            if (k.text == t.text) tok.kind = k.kind;
        tok.text = t.text;
        return true;
    }

    bool number(const PPToken& t, Token& tok) {
        size_t len = numberLength(t.text);
        double value = 0;
        if (len != 0) {
            auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + len, value);
            if (ec == std::errc::result_out_of_range) {
                // Underflow is harmless (the value is 0); overflow is not.
                size_t e = t.text.find_first_of("eE");
                bool underflow = e != std::string::npos && e + 1 < len && t.text[e + 1] == '-';
                if (!underflow) {
                    error(t.loc, "number '" + printable(t.text) + "' is too large");
                    return false;
                }
                value = 0;
            } else if (ec != std::errc() || ptr != t.text.data() + len) {
                len = 0;
            }
        }
        if (len == 0) {
            error(t.loc, "invalid number '" + printable(t.text) + "'");
            return false;
        }
        tok.kind = TokenKind::Number;
        tok.text = t.text;
        tok.number = value;
        return true;
    }

    bool string(const PPToken& t, Token& tok) {
        const std::string& s = t.text;
        if (s.size() >= 1 && s[0] == '\'') {
            error(t.loc, "character constants are not RSL; use a \"string\"");
            return false;
        }
        if (s.size() < 2 || s.front() != '"' || s.back() != '"') {
            error(t.loc, "invalid string literal " + printable(s));
            return false;
        }
        std::string value;
        for (size_t i = 1; i + 1 < s.size(); ++i) {
            char c = s[i];
            if (c != '\\' || i + 2 >= s.size()) {
                value += c;
                continue;
            }
            char e = s[++i];
            switch (e) {
                case 'n': value += '\n'; break;
                case 't': value += '\t'; break;
                case 'r': value += '\r'; break;
                case '\\': value += '\\'; break;
                case '"': value += '"'; break;
                case '\'': value += '\''; break;
                case 'a': value += '\a'; break;
                case 'b': value += '\b'; break;
                case 'f': value += '\f'; break;
                case 'v': value += '\v'; break;
                case '?': value += '?'; break;
                case 'x': {
                    int code = 0, n = 0;
                    auto hex = [&] { return std::isxdigit(static_cast<unsigned char>(s[i + 1])); };
                    for (; n < 2 && i + 2 < s.size() && hex(); ++n) {
                        char h = s[++i];
                        code = code * 16 + (isDigit(h) ? h - '0' : (h | 0x20) - 'a' + 10);
                    }
                    if (n == 0) diags_.warning(t.loc, "\\x used with no following hex digits");
                    value += n ? static_cast<char>(code) : 'x';
                    break;
                }
                default:
                    if (isOctal(e)) {
                        // Up to three octal digits, all inside the quotes.
                        int code = e - '0';
                        for (int n = 1; n < 3 && i + 2 < s.size() && isOctal(s[i + 1]); ++n)
                            code = code * 8 + (s[++i] - '0');
                        value += static_cast<char>(code & 0xff);
                    } else {
                        diags_.warning(t.loc,
                                       "unknown escape sequence '\\" + printable({&e, 1}) + "'");
                        value += e;
                    }
            }
        }
        tok.kind = TokenKind::String;
        tok.text = std::move(value);
        return true;
    }

    bool punctuator(const PPToken& t, Token& tok) {
        // Wave reports C++'s alternative tokens (`and`, `not`, ...) as
        // operators; in RSL they are ordinary names.
        if (!t.text.empty() && isIdentStart(t.text[0])) return identifier(t, tok);
        for (const Spelling& p : kPunctuators) {
            if (p.text == t.text) {
                tok.kind = p.kind;
                tok.text = t.text;
                return true;
            }
        }
        error(t.loc, "'" + printable(t.text) + "' is not an RSL operator");
        for (const Spelling& p : kStandIns) {
            if (p.text == t.text) {
                tok.kind = p.kind;
                tok.text = t.text;
                return true;
            }
        }
        return false;
    }

    Diagnostics& diags_;
    int errors_ = 0;
    bool stopped_ = false;
};

}  // namespace

const char* tokenKindName(TokenKind k) {
    switch (k) {
        case TokenKind::EndOfFile: return "end of file";
        case TokenKind::Identifier: return "identifier";
        case TokenKind::Number: return "number";
        case TokenKind::String: return "string";
        case TokenKind::KwFloat: return "'float'";
        case TokenKind::KwString: return "'string'";
        case TokenKind::KwColor: return "'color'";
        case TokenKind::KwPoint: return "'point'";
        case TokenKind::KwVector: return "'vector'";
        case TokenKind::KwNormal: return "'normal'";
        case TokenKind::KwMatrix: return "'matrix'";
        case TokenKind::KwVoid: return "'void'";
        case TokenKind::KwUniform: return "'uniform'";
        case TokenKind::KwVarying: return "'varying'";
        case TokenKind::KwOutput: return "'output'";
        case TokenKind::KwExtern: return "'extern'";
        case TokenKind::KwSurface: return "'surface'";
        case TokenKind::KwLight: return "'light'";
        case TokenKind::KwDisplacement: return "'displacement'";
        case TokenKind::KwVolume: return "'volume'";
        case TokenKind::KwImager: return "'imager'";
        case TokenKind::KwTransformation: return "'transformation'";
        case TokenKind::KwIf: return "'if'";
        case TokenKind::KwElse: return "'else'";
        case TokenKind::KwWhile: return "'while'";
        case TokenKind::KwFor: return "'for'";
        case TokenKind::KwBreak: return "'break'";
        case TokenKind::KwContinue: return "'continue'";
        case TokenKind::KwReturn: return "'return'";
        case TokenKind::KwIlluminance: return "'illuminance'";
        case TokenKind::KwIlluminate: return "'illuminate'";
        case TokenKind::KwSolar: return "'solar'";
        case TokenKind::KwGather: return "'gather'";
        case TokenKind::LParen: return "'('";
        case TokenKind::RParen: return "')'";
        case TokenKind::LBrace: return "'{'";
        case TokenKind::RBrace: return "'}'";
        case TokenKind::LBracket: return "'['";
        case TokenKind::RBracket: return "']'";
        case TokenKind::Semicolon: return "';'";
        case TokenKind::Comma: return "','";
        case TokenKind::Question: return "'?'";
        case TokenKind::Colon: return "':'";
        case TokenKind::Dot: return "'.'";
        case TokenKind::Plus: return "'+'";
        case TokenKind::Minus: return "'-'";
        case TokenKind::Star: return "'*'";
        case TokenKind::Slash: return "'/'";
        case TokenKind::Caret: return "'^'";
        case TokenKind::Not: return "'!'";
        case TokenKind::Assign: return "'='";
        case TokenKind::PlusAssign: return "'+='";
        case TokenKind::MinusAssign: return "'-='";
        case TokenKind::StarAssign: return "'*='";
        case TokenKind::SlashAssign: return "'/='";
        case TokenKind::Eq: return "'=='";
        case TokenKind::Ne: return "'!='";
        case TokenKind::Lt: return "'<'";
        case TokenKind::Le: return "'<='";
        case TokenKind::Gt: return "'>'";
        case TokenKind::Ge: return "'>='";
        case TokenKind::AndAnd: return "'&&'";
        case TokenKind::OrOr: return "'||'";
    }
    return "token";
}

std::vector<Token> lex(const std::vector<PPToken>& raw, Diagnostics& diags) {
    return Lexer(diags).run(raw);
}

}  // namespace shadetree::sl
