#pragma once
// The tokens of the composition language, shared by the Boolean expressions (task_expr.hpp) and
// the temporal formulas (temporal/formula.hpp): names, constants, operators and parentheses, each
// with its 1-based column counted in characters. Words other than the Boolean ones (or, and, not,
// xor, true, top, false, bottom) are names; a grammar on top may read some as its own operators.
#include <string>
#include <vector>

namespace ta {

enum class Tok { Name, Top, Bottom, Not, And, Or, Xor, LParen, RParen, End };

struct Token {
  Tok kind;
  std::string text;
  int column;
};

// Throws ExprError at the first character that starts no token, or when the text is longer than
// kMaxExprLength; the last token is End.
std::vector<Token> tokenize(const std::string& text);

}  // namespace ta
