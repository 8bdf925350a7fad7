// Temporal tasks: the formula language, and its automaton against a brute-force reading of the
// formula (LTL over finite traces) on every event sequence up to length 6, on every shipped map
// and the object game.
#include <doctest/doctest.h>

#include <functional>
#include <map>

#include "algebra/algebra.hpp"
#include "algebra/task_lattice.hpp"
#include "game/objects.hpp"
#include "problem/map_catalog.hpp"
#include "temporal/automaton.hpp"

using namespace ta;

namespace {

// The formula's meaning on a finite trace of goals, straight from its definition (position i < n).
struct Reference {
  const std::vector<GoalSet>* bases;
  std::size_t goals;
  std::map<const Formula*, GoalSet> atoms;

  bool holds(const Formula& f, const std::vector<std::size_t>& trace, std::size_t i) {
    const std::size_t n = trace.size();
    switch (f.op) {
      case TemporalOp::Atom: {
        auto it = atoms.find(&f);
        if (it == atoms.end()) it = atoms.emplace(&f, evaluate(f.atom, GoalSetAlgebra{goals, bases})).first;
        return it->second.contains(trace[i]);
      }
      case TemporalOp::Not: return !holds(*f.lhs, trace, i);
      case TemporalOp::And: return holds(*f.lhs, trace, i) && holds(*f.rhs, trace, i);
      case TemporalOp::Or: return holds(*f.lhs, trace, i) || holds(*f.rhs, trace, i);
      case TemporalOp::Next: return i + 1 < n && holds(*f.lhs, trace, i + 1);
      case TemporalOp::Eventually:
        for (std::size_t j = i; j < n; ++j)
          if (holds(*f.lhs, trace, j)) return true;
        return false;
      case TemporalOp::Always:
        for (std::size_t j = i; j < n; ++j)
          if (!holds(*f.lhs, trace, j)) return false;
        return true;
      case TemporalOp::Until:
        for (std::size_t j = i; j < n; ++j) {
          if (holds(*f.rhs, trace, j)) return true;
          if (!holds(*f.lhs, trace, j)) return false;
        }
        return false;
    }
    return false;
  }
};

// One goal per distinct truth of the formula's atoms: goals alike in every atom are alike to
// the formula (found without the automaton).
std::vector<std::size_t> letters(const Formula& f, Reference& ref) {
  std::function<void(const Formula&)> collect = [&](const Formula& g) {
    if (g.op == TemporalOp::Atom) ref.atoms.emplace(&g, evaluate(g.atom, GoalSetAlgebra{ref.goals, ref.bases}));
    if (g.lhs) collect(*g.lhs);
    if (g.rhs) collect(*g.rhs);
  };
  collect(f);
  std::map<std::vector<bool>, std::size_t> seen;
  for (std::size_t g = 0; g < ref.goals; ++g) {
    std::vector<bool> truth;
    for (const auto& [atom, set] : ref.atoms) truth.push_back(set.contains(g));
    seen.emplace(truth, g);
  }
  std::vector<std::size_t> out;
  for (const auto& [truth, g] : seen) out.push_back(g);
  return out;
}

// Whether some continuation of `trace` of at most `room` more events satisfies the formula.
bool satisfiable_within(const Formula& f, Reference& ref, std::vector<std::size_t>& trace, const std::vector<std::size_t>& alphabet, std::size_t room) {
  if (!trace.empty() && ref.holds(f, trace, 0)) return true;
  if (room == 0) return false;
  for (std::size_t g : alphabet) {
    trace.push_back(g);
    const bool found = satisfiable_within(f, ref, trace, alphabet, room - 1);
    trace.pop_back();
    if (found) return true;
  }
  return false;
}

// Every event sequence up to length 6 (stopping where the episode ends): the automaton accepts
// exactly the traces the formula holds of; a rejecting state has no satisfying continuation
// (checked 4 events on), and a running one near the start has one.
void check_against_brute_force(const std::string& text, const std::vector<std::string>& names, const std::vector<GoalSet>& bases, std::size_t goals) {
  CAPTURE(text);
  const Formula f = parse_formula(text, names);
  Reference ref{&bases, goals, {}};
  const std::vector<std::size_t> alphabet = letters(f, ref);
  std::vector<std::size_t> trace;
  Automaton a;
  try {
    a = compile_automaton(f, bases, goals);
  } catch (const TemporalTaskError& e) {
    // refused as unsatisfiable: no trace of up to 6 events satisfies it
    const std::string why = e.what();
    CAPTURE(why);
    REQUIRE(why.find("no sequence") != std::string::npos);
    CHECK_FALSE(satisfiable_within(f, ref, trace, alphabet, 6));
    return;
  }
  CHECK(a.states <= kMaxAutomatonStates);
  long checked = 0;
  std::function<void(std::size_t)> walk = [&](std::size_t state) {
    for (std::size_t g : alphabet) {
      trace.push_back(g);
      const std::size_t next = a.step(state, g);
      ++checked;
      CHECK(a.accepting[next] == ref.holds(f, trace, 0));
      if (a.rejecting[next] && trace.size() <= 2) {
        std::vector<std::size_t> copy = trace;
        CHECK_FALSE(satisfiable_within(f, ref, copy, alphabet, 4));
      }
      if (!a.terminal(next) && trace.size() <= 1) {
        std::vector<std::size_t> copy = trace;
        CHECK(satisfiable_within(f, ref, copy, alphabet, 5));
      }
      if (!a.terminal(next) && trace.size() < 6) walk(next);
      trace.pop_back();
    }
  };
  walk(a.initial);
  CHECK(checked > 0);
}

const char* const kFormulas[] = {"F {0}", "{0} then {1}", "{0} then {1} then {0}", "({0} then {1}) & never {2}", "!{1} until {0}",
                                 "F {0} & F {1}", "X {1}", "G !{2} & F ({0} & X {1})", "({0} | F {1}) & !(X {2})", "{0} ^ F {1}",
                                 "eventually ({0} & next always !{1}) & eventually {1}", "(F {0} & F {1}) & G (!{2} | X {0})"};

std::string filled(const std::string& pattern, const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] == '{') {
      out += names[static_cast<std::size_t>(pattern[i + 1] - '0') % names.size()];
      i += 2;
    } else {
      out += pattern[i];
    }
  }
  return out;
}

}  // namespace

TEST_CASE("temporal formulas: words and letters, then and never, a task named X, and errors that name the column") {
  const std::vector<std::string> names{"T", "L"};
  CHECK(print_formula(parse_formula("eventually T & F L", names), names) == "F T & F L");
  CHECK(print_formula(parse_formula("T then L", names), names) == "F (T & X F L)");
  CHECK(print_formula(parse_formula("never T", names), names) == "G !T");
  CHECK(print_formula(parse_formula("!T until L & T", names), names) == "!T U L & T");  // & is looser than until
  CHECK(print_formula(parse_formula("!T until (L & T)", names), names) == "!T U (L & T)");
  CHECK(print_formula(parse_formula("always !(T & L)", names), names) == "G !(T & L)");
  CHECK_FALSE(is_temporal(parse_formula("(T | L) & !(T & L)", names)));
  CHECK(is_temporal(parse_formula("next T", names)));
  // a map's task named X is the task; the word stays an operator
  const std::vector<std::string> with_x{"X", "Y"};
  CHECK(print_formula(parse_formula("X & next Y", with_x), with_x) == "X & X Y");
  CHECK_FALSE(is_temporal(parse_formula("X | Y", with_x)));
  auto column = [&](const std::string& text) {
    try {
      parse_formula(text, names);
    } catch (const ExprError& e) {
      return e.column();
    }
    return -1;
  };
  CHECK(column("T then Q") == 8);  // unknown task
  CHECK(column("until L") == 1);
  CHECK(column("T until") == 8);
  CHECK(column("F (T") == 5);
  CHECK(column("T L") == 3);
  CHECK(column(std::string(300, '(') + "T" + std::string(300, ')')) == 257);
  std::string chain = "F T";
  for (int i = 0; i < 1100; ++i) chain += " & F T";
  CHECK(column(chain) > 0);  // more than 1024 operators between formulas
}

TEST_CASE("temporal tasks refused for what they mean: satisfied before any event, never satisfiable, each with its reason") {
  const std::vector<std::string> names{"T", "L"};
  const std::vector<GoalSet> bases = named_boolean_tasks(load_shipped_map("four-rooms")).sets;
  auto refusal = [&](const std::string& text) {
    try {
      compile_automaton(parse_formula(text, names), bases, 4);
    } catch (const TemporalTaskError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(refusal("never T").find("before any event") != std::string::npos);
  CHECK(refusal("G T").find("before any event") != std::string::npos);
  CHECK(refusal("F (T & !T)").find("no sequence") != std::string::npos);
  CHECK(refusal("F T & G !T").find("no sequence") != std::string::npos);
  CHECK(refusal("T then L") == "");
  // a Boolean task is decided by the first event: three states (start, success, failure)
  const Automaton boolean = compile_automaton(parse_formula("T & !L", names), bases, 4);
  CHECK(boolean.states == 3);
  CHECK(boolean.accepting[boolean.step(boolean.initial, 1)]);  // b: top, not left
  CHECK(boolean.rejecting[boolean.step(boolean.initial, 0)]);  // a: top and left
}

TEST_CASE("the automaton of every test formula agrees with the formula on every sequence up to 6 events: every shipped map and the game") {
  for (const std::string& map : shipped_map_names()) {
    CAPTURE(map);
    const GridMap m = load_shipped_map(map);
    const BaseTasks b = named_boolean_tasks(m);
    REQUIRE(b.names.size() >= 2);
    for (const char* pattern : kFormulas) check_against_brute_force(filled(pattern, b.names), b.names, b.sets, m.goals.size());
  }
  const auto& names = game::predicate_names();
  for (const char* text : {"(Blue & Square then Circle) & never Beige", "eventually Purple & eventually Blue", "!Square until (Blue & Circle)",
                           "Purple then Beige then Blue"})
    check_against_brute_force(text, names, game::predicate_goals(), game::kObjects);
  for (const char* pattern : kFormulas) check_against_brute_force(filled(pattern, {"Blue", "Square", "Beige"}), names, game::predicate_goals(), game::kObjects);
}

TEST_CASE("the office world's classic tasks: small automata with the states their machines have") {
  const GridMap m = load_shipped_map("office");
  const BaseTasks b = named_boolean_tasks(m);
  auto states = [&](const std::string& text) { return compile_automaton(parse_formula(text, b.names), b.sets, m.goals.size()).states; };
  CHECK(states("(coffee then office) & never plant") == 4);  // start, coffee held, success, failure
  CHECK(states("(mail then office) & never plant") == 4);
  CHECK(states("((coffee then mail then office) | (mail then coffee then office)) & never plant") == 6);
  CHECK(states("(A then B then C then D) & never plant") == 6);
  for (const char* text : {"(coffee then office) & never plant", "(A then B then C then D) & never plant"})
    check_against_brute_force(text, b.names, b.sets, m.goals.size());
}
