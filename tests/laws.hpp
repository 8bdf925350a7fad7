#pragma once
// The laws of a Boolean algebra (thesis Def. 2.3.6) as pairs of expressions over a, b, c, so
// the very same list is checked in every interpretation: goal sets, task rewards and EVFs.
#include <string>
#include <vector>

namespace ta::test {

struct Law {
  const char* name;
  const char* lhs;
  const char* rhs;
  bool de_morgan;  // holds in every De Morgan algebra, not only in Boolean ones
};

inline const std::vector<Law>& boolean_laws() {
  static const std::vector<Law> laws{
      {"commutative join", "a | b", "b | a", true},
      {"commutative meet", "a & b", "b & a", true},
      {"associative join", "(a | b) | c", "a | (b | c)", true},
      {"associative meet", "(a & b) & c", "a & (b & c)", true},
      {"absorption (join)", "a | (a & b)", "a", true},
      {"absorption (meet)", "a & (a | b)", "a", true},
      {"distributive (meet over join)", "a & (b | c)", "(a & b) | (a & c)", true},
      {"distributive (join over meet)", "a | (b & c)", "(a | b) & (a | c)", true},
      {"identity (bottom)", "a | 0", "a", true},
      {"identity (top)", "a & 1", "a", true},
      {"bounds", "a | 1", "1", true},
      {"bounds", "a & 0", "0", true},
      {"involution", "!!a", "a", true},
      {"De Morgan (join)", "!(a | b)", "!a & !b", true},
      {"De Morgan (meet)", "!(a & b)", "!a | !b", true},
      {"excluded middle", "a | !a", "1", false},
      {"non-contradiction", "a & !a", "0", false},
      {"exclusive or", "a ^ b", "(a & !b) | (!a & b)", false},
  };
  return laws;
}

inline const std::vector<std::string>& law_variables() {
  static const std::vector<std::string> v{"a", "b", "c"};
  return v;
}

}  // namespace ta::test
