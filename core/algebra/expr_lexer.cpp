#include "algebra/expr_lexer.hpp"

#include <algorithm>
#include <cctype>

#include "algebra/task_expr.hpp"
#include "support/utf8.hpp"

namespace ta {

std::vector<Token> tokenize(const std::string& s) {
  if (s.size() > kMaxExprLength)
    throw ExprError(static_cast<int>(kMaxExprLength) + 1, "expression too long: " + std::to_string(s.size()) + " bytes, at most " + std::to_string(kMaxExprLength));
  std::vector<Token> out;
  std::size_t i = 0;
  int column = 1;
  auto starts = [&](const char* lit) { return s.compare(i, std::char_traits<char>::length(lit), lit) == 0; };
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (std::isspace(c)) { ++i; ++column; continue; }
    auto sym = [&](Tok k, std::size_t bytes) {
      out.push_back({k, s.substr(i, bytes), column});
      i += bytes;
      ++column;
    };
    if (starts("||")) { out.push_back({Tok::Or, "||", column}); i += 2; column += 2; continue; }
    if (starts("&&")) { out.push_back({Tok::And, "&&", column}); i += 2; column += 2; continue; }
    if (starts("∨")) { sym(Tok::Or, 3); continue; }
    if (starts("∧")) { sym(Tok::And, 3); continue; }
    if (starts("¬")) { sym(Tok::Not, 2); continue; }
    if (starts("⊻")) { sym(Tok::Xor, 3); continue; }
    if (starts("⊤")) { sym(Tok::Top, 3); continue; }
    if (starts("⊥")) { sym(Tok::Bottom, 3); continue; }
    switch (c) {
      case '|': sym(Tok::Or, 1); continue;
      case '&': sym(Tok::And, 1); continue;
      case '!': case '~': sym(Tok::Not, 1); continue;
      case '^': sym(Tok::Xor, 1); continue;
      case '(': sym(Tok::LParen, 1); continue;
      case ')': sym(Tok::RParen, 1); continue;
      case '1': sym(Tok::Top, 1); continue;
      case '0': sym(Tok::Bottom, 1); continue;
      default: break;
    }
    if (std::isalpha(c) || c == '_') {
      std::size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      std::string word = s.substr(i, j - i);
      Tok k = Tok::Name;
      if (word == "or") k = Tok::Or;
      else if (word == "and") k = Tok::And;
      else if (word == "not") k = Tok::Not;
      else if (word == "xor") k = Tok::Xor;
      else if (word == "true" || word == "top") k = Tok::Top;
      else if (word == "false" || word == "bottom") k = Tok::Bottom;
      out.push_back({k, word, column});
      column += static_cast<int>(j - i);
      i = j;
      continue;
    }
    // one UTF-8 character, reported whole
    const std::size_t len = std::max<std::size_t>(1, utf8_length(c));
    throw ExprError(column, "unexpected character '" + s.substr(i, len) + "' at column " + std::to_string(column) +
                                "; expected a task name, a constant (0, 1), an operator (| & ^ !) or a parenthesis");
  }
  out.push_back({Tok::End, "", column});
  return out;
}

}  // namespace ta
