// The temporal formula parser and compiler: any input over the game's predicates parses or is
// refused with ExprError (naming a column), and what parses prints, and compiles to an automaton
// within its bound or is refused for what it means (TemporalTaskError), never anything else.
#include <cstdint>
#include <string>

#include "game/objects.hpp"
#include "temporal/automaton.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ta::Formula f;
  try {
    f = ta::parse_formula(text, ta::game::predicate_names());
  } catch (const ta::ExprError& e) {
    if (e.column() < 1) __builtin_trap();
    return 0;
  }
  ta::print_formula(f, ta::game::predicate_names(), ta::Notation::Unicode);
  try {
    const ta::Automaton a = ta::compile_automaton(f, ta::game::predicate_goals(), ta::game::kObjects);
    if (a.states == 0 || a.states > ta::kMaxAutomatonStates || a.terminal(a.initial)) __builtin_trap();
  } catch (const ta::TemporalTaskError&) {
  }
  return 0;
}
