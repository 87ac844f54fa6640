// Turns the preprocessor's raw tokens into RSL tokens: keywords, operators,
// numbers and decoded strings. Reports tokens that RSL does not have.
#pragma once

#include <string>
#include <vector>

#include "compiler/basic/diagnostics.h"
#include "compiler/frontend/preprocess.h"

namespace shadetree::sl {

enum class TokenKind : uint8_t {
    EndOfFile,
    Identifier,
    Number,
    String,
    // type names
    KwFloat, KwString, KwColor, KwPoint, KwVector, KwNormal, KwMatrix, KwVoid,
    // storage and declaration
    KwUniform, KwVarying, KwOutput, KwExtern,
    // shader types
    KwSurface, KwLight, KwDisplacement, KwVolume, KwImager, KwTransformation,
    // statements
    KwIf, KwElse, KwWhile, KwFor, KwBreak, KwContinue, KwReturn,
    KwIlluminance, KwIlluminate, KwSolar, KwGather,
    // punctuation
    LParen, RParen, LBrace, RBrace, LBracket, RBracket, Semicolon, Comma,
    Question, Colon, Dot,
    Plus, Minus, Star, Slash, Caret, Not,
    Assign, PlusAssign, MinusAssign, StarAssign, SlashAssign,
    Eq, Ne, Lt, Le, Gt, Ge, AndAnd, OrOr,
};

const char* tokenKindName(TokenKind k);  // "'+='", "identifier", "end of file", ...

struct Token {
    TokenKind kind = TokenKind::EndOfFile;
    std::string text;    // identifier name, number as written, string *decoded*
    double number = 0;   // for Number
    SourceLoc loc;
};

// Always ends with one EndOfFile token. A raw token RSL has no use for (`%`,
// `++`, a stray character) is an error; lexing goes on after it.
std::vector<Token> lex(const std::vector<PPToken>& raw, Diagnostics& diags);

}  // namespace shadetree::sl
