#pragma once
// The laws of a Boolean algebra (thesis Def. 2.3.6) and those that follow from them, as pairs of
// expressions over a, b, c: one list, checked in every interpretation (goal sets, task rewards,
// EVF tables) by the tests and measured on learned EVFs by law_check.
#include <string>
#include <vector>

namespace ta {

struct BooleanLaw {
  const char* name;  // e.g. "commutative  a ∨ b = b ∨ a"
  const char* lhs;
  const char* rhs;
  int arity;       // how many of a, b, c it uses
  bool de_morgan;  // holds in every De Morgan algebra, not only in Boolean ones (thesis 3.3)
};

inline const std::vector<BooleanLaw>& boolean_laws() {
  static const std::vector<BooleanLaw> laws{
      {"commutative  a ∨ b = b ∨ a", "a | b", "b | a", 2, true},
      {"commutative  a ∧ b = b ∧ a", "a & b", "b & a", 2, true},
      {"associative  (a ∨ b) ∨ c = a ∨ (b ∨ c)", "(a | b) | c", "a | (b | c)", 3, true},
      {"associative  (a ∧ b) ∧ c = a ∧ (b ∧ c)", "(a & b) & c", "a & (b & c)", 3, true},
      {"absorption  a ∨ (a ∧ b) = a", "a | (a & b)", "a", 2, true},
      {"absorption  a ∧ (a ∨ b) = a", "a & (a | b)", "a", 2, true},
      {"distributive  a ∧ (b ∨ c) = (a ∧ b) ∨ (a ∧ c)", "a & (b | c)", "(a & b) | (a & c)", 3, true},
      {"distributive  a ∨ (b ∧ c) = (a ∨ b) ∧ (a ∨ c)", "a | (b & c)", "(a | b) & (a | c)", 3, true},
      {"identity  a ∨ ⊥ = a", "a | 0", "a", 1, true},
      {"identity  a ∧ ⊤ = a", "a & 1", "a", 1, true},
      {"bounds  a ∨ ⊤ = ⊤", "a | 1", "1", 1, true},
      {"bounds  a ∧ ⊥ = ⊥", "a & 0", "0", 1, true},
      {"double negation  ¬¬a = a", "!!a", "a", 1, true},
      {"De Morgan  ¬(a ∨ b) = ¬a ∧ ¬b", "!(a | b)", "!a & !b", 2, true},
      {"De Morgan  ¬(a ∧ b) = ¬a ∨ ¬b", "!(a & b)", "!a | !b", 2, true},
      {"complement  a ∨ ¬a = ⊤", "a | !a", "1", 1, false},
      {"complement  a ∧ ¬a = ⊥", "a & !a", "0", 1, false},
      {"exclusive or  a ⊻ b = (a ∧ ¬b) ∨ (¬a ∧ b)", "a ^ b", "(a & !b) | (!a & b)", 2, false},
  };
  return laws;
}

inline const std::vector<std::string>& law_variables() {
  static const std::vector<std::string> v{"a", "b", "c"};
  return v;
}

}  // namespace ta
