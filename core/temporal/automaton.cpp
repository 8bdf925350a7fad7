#include "temporal/automaton.hpp"

#include <algorithm>
#include <map>
#include <tuple>

#include "algebra/algebra.hpp"

namespace ta {
namespace {

// Formulas in negation normal form, interned: equal formulas have one id. And / Or hold their
// operands sorted and without repeats, so the progressed formulas stay finitely many.
// Strong and Weak hold what a next operator left for the coming event: it must come (Strong) or
// may not (Weak), so a trace that ends there fails or satisfies it.
enum class Kind { False, True, Atom, And, Or, Next, WeakNext, Eventually, Always, Until, Release, Strong, Weak };

struct Node {
  Kind kind;
  std::vector<int> kids;  // And, Or: the operands; unary: one; Until, Release: two
  int atom = -1;          // Atom: index into the atoms' goal sets
  auto key() const { return std::tie(kind, kids, atom); }
};

class Progression {
 public:
  Progression(const std::vector<GoalSet>& base_goals, std::size_t goals) : algebra_{goals, &base_goals} {
    intern({Kind::False, {}, -1});
    intern({Kind::True, {}, -1});
  }

  int from(const Formula& f, bool negated) {
    const auto memo = memo_.find({&f, negated});
    if (memo != memo_.end()) return memo->second;
    int id = -1;
    switch (f.op) {
      case TemporalOp::Atom: {
        GoalSet s = evaluate(f.atom, algebra_);
        id = atom(negated ? s.complement() : s);
        break;
      }
      case TemporalOp::Not: id = from(*f.lhs, !negated); break;
      case TemporalOp::And:
      case TemporalOp::Or: {
        const bool conj = (f.op == TemporalOp::And) != negated;
        id = conj ? both(from(*f.lhs, negated), from(*f.rhs, negated)) : either(from(*f.lhs, negated), from(*f.rhs, negated));
        break;
      }
      case TemporalOp::Next: id = intern({negated ? Kind::WeakNext : Kind::Next, {from(*f.lhs, negated)}, -1}); break;
      case TemporalOp::Eventually: id = intern({negated ? Kind::Always : Kind::Eventually, {from(*f.lhs, negated)}, -1}); break;
      case TemporalOp::Always: id = intern({negated ? Kind::Eventually : Kind::Always, {from(*f.lhs, negated)}, -1}); break;
      case TemporalOp::Until: id = intern({negated ? Kind::Release : Kind::Until, {from(*f.lhs, negated), from(*f.rhs, negated)}, -1}); break;
    }
    memo_[{&f, negated}] = id;
    return id;
  }

  // What is left to satisfy after an event at `goal` (each shared subformula progressed once).
  int progress(int id, std::size_t goal) {
    std::map<int, int> done;
    return progress(id, goal, done);
  }

  // Whether the trace ending now satisfies what is left (each shared subformula read once).
  bool accepts_end(int id) const {
    std::map<int, bool> done;
    return accepts_end(id, done);
  }

  std::size_t size() const { return nodes_.size(); }
  static constexpr int kFalse = 0, kTrue = 1;

 private:
  bool accepts_end(int id, std::map<int, bool>& done) const {
    if (const auto it = done.find(id); it != done.end()) return it->second;
    const Node& n = nodes_[static_cast<std::size_t>(id)];
    bool result = false;
    switch (n.kind) {
      case Kind::True:
      case Kind::WeakNext:
      case Kind::Weak:
      case Kind::Always:
      case Kind::Release: result = true; break;
      case Kind::And: result = std::all_of(n.kids.begin(), n.kids.end(), [&](int k) { return accepts_end(k, done); }); break;
      case Kind::Or: result = std::any_of(n.kids.begin(), n.kids.end(), [&](int k) { return accepts_end(k, done); }); break;
      default: break;
    }
    done.emplace(id, result);
    return result;
  }
  int progress(int id, std::size_t goal, std::map<int, int>& done) {
    if (const auto it = done.find(id); it != done.end()) return it->second;
    if (++work_ > kMaxProgressionSteps) throw too_large();
    const int result = progress_once(id, goal, done);
    done.emplace(id, result);
    return result;
  }
  int progress_once(int id, std::size_t goal, std::map<int, int>& done) {
    const Node n = nodes_[static_cast<std::size_t>(id)];
    switch (n.kind) {
      case Kind::False:
      case Kind::True: return id;
      case Kind::Atom: return atoms_[static_cast<std::size_t>(n.atom)].contains(goal) ? kTrue : kFalse;
      case Kind::And:
      case Kind::Or: {
        int acc = n.kind == Kind::And ? kTrue : kFalse;
        for (int k : n.kids) acc = n.kind == Kind::And ? both(acc, progress(k, goal, done)) : either(acc, progress(k, goal, done));
        return acc;
      }
      case Kind::Next: return intern({Kind::Strong, {n.kids[0]}, -1});
      case Kind::WeakNext: return intern({Kind::Weak, {n.kids[0]}, -1});
      case Kind::Strong:
      case Kind::Weak: return progress(n.kids[0], goal, done);
      case Kind::Eventually: return either(progress(n.kids[0], goal, done), id);
      case Kind::Always: return both(progress(n.kids[0], goal, done), id);
      case Kind::Until: return either(progress(n.kids[1], goal, done), both(progress(n.kids[0], goal, done), id));
      case Kind::Release: return both(progress(n.kids[1], goal, done), either(progress(n.kids[0], goal, done), id));
    }
    return id;
  }

  int intern(Node n) {
    const auto it = index_.find(n.key());
    if (it != index_.end()) return it->second;
    if (nodes_.size() >= kMaxSubformulas || n.kids.size() > kMaxOperands) throw too_large();
    nodes_.push_back(n);
    const int id = static_cast<int>(nodes_.size() - 1);
    index_.emplace(nodes_.back().key(), id);
    return id;
  }
  int atom(const GoalSet& s) {
    if (s.empty()) return kFalse;
    if (s.count() == s.universe()) return kTrue;
    const auto it = std::find(atoms_.begin(), atoms_.end(), s);
    const int a = static_cast<int>(it - atoms_.begin());
    if (it == atoms_.end()) atoms_.push_back(s);
    return intern({Kind::Atom, {}, a});
  }
  // And / Or with their identities and annihilators, flattened, sorted, without repeats.
  int combine(Kind kind, int a, int b) {
    const int unit = kind == Kind::And ? kTrue : kFalse, zero = kind == Kind::And ? kFalse : kTrue;
    if (a == zero || b == zero) return zero;
    std::vector<int> kids;
    for (int x : {a, b}) {
      if (x == unit) continue;
      const Node& n = nodes_[static_cast<std::size_t>(x)];
      if (n.kind == kind) kids.insert(kids.end(), n.kids.begin(), n.kids.end());
      else kids.push_back(x);
    }
    std::sort(kids.begin(), kids.end());
    kids.erase(std::unique(kids.begin(), kids.end()), kids.end());
    if (kids.empty()) return unit;
    if (kids.size() == 1) return kids[0];
    return intern({kind, std::move(kids), -1});
  }
  int both(int a, int b) { return combine(Kind::And, a, b); }
  int either(int a, int b) { return combine(Kind::Or, a, b); }

  static TemporalTaskError too_large() {
    return TemporalTaskError("the formula's automaton is too large to build (more than " + std::to_string(kMaxSubformulas) + " subformulas or " +
                             std::to_string(kMaxProgressionSteps) + " progression steps; at most " + std::to_string(kMaxAutomatonStates) + " states)");
  }
  // what building an automaton may take before it is refused: deep alternations of always and
  // eventually grow their progressions exponentially
  static constexpr std::size_t kMaxSubformulas = 5'000, kMaxOperands = 512;
  static constexpr long kMaxProgressionSteps = 200'000;

  GoalSetAlgebra algebra_;
  long work_ = 0;
  std::vector<Node> nodes_;
  std::map<std::tuple<Kind, std::vector<int>, int>, int> index_;
  std::vector<GoalSet> atoms_;
  std::map<std::pair<const Formula*, bool>, int> memo_;
};

// The goals with one label (the same base tasks desire them) move every automaton alike: one
// representative each.
std::vector<std::size_t> label_representatives(const std::vector<GoalSet>& base_goals, std::size_t goals, std::vector<std::size_t>& class_of) {
  std::map<std::vector<bool>, std::size_t> seen;
  std::vector<std::size_t> reps;
  class_of.assign(goals, 0);
  for (std::size_t g = 0; g < goals; ++g) {
    std::vector<bool> label;
    for (const GoalSet& b : base_goals) label.push_back(b.contains(g));
    const auto [it, fresh] = seen.emplace(label, reps.size());
    if (fresh) reps.push_back(g);
    class_of[g] = it->second;
  }
  return reps;
}

}  // namespace

GoalSet Automaton::goals_between(std::size_t from, std::size_t to) const {
  GoalSet s(goals);
  for (std::size_t g = 0; g < goals; ++g)
    if (step(from, g) == to) s.insert(g);
  return s;
}

Automaton compile_automaton(const Formula& f, const std::vector<GoalSet>& base_goals, std::size_t goals) {
  Progression p(base_goals, goals);
  std::vector<std::size_t> class_of;
  const std::vector<std::size_t> reps = label_representatives(base_goals, goals, class_of);
  // explore the progressions from the formula, one per label
  std::vector<int> formulas{p.from(f, false)};
  std::map<int, std::size_t> state_of{{formulas[0], 0}};
  std::vector<std::vector<std::size_t>> next;  // [state][label]
  for (std::size_t s = 0; s < formulas.size(); ++s) {
    next.emplace_back();
    for (std::size_t r : reps) {
      const int after = p.progress(formulas[s], r);
      const auto [it, fresh] = state_of.emplace(after, formulas.size());
      if (fresh) {
        if (formulas.size() >= kMaxProgressedFormulas)
          throw TemporalTaskError("the formula's automaton has more than " + std::to_string(kMaxAutomatonStates) + " states (the bound)");
        formulas.push_back(after);
      }
      next[s].push_back(it->second);
    }
  }
  const std::size_t n = formulas.size();
  // accepting: the trace may end; rejecting: no accepting state is reachable
  std::vector<bool> accepting(n), live(n);
  for (std::size_t s = 0; s < n; ++s) live[s] = accepting[s] = p.accepts_end(formulas[s]);
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t s = 0; s < n; ++s)
      if (!live[s] && std::any_of(next[s].begin(), next[s].end(), [&](std::size_t t) { return live[t]; })) live[s] = grew = true;
  }
  if (accepting[0]) throw TemporalTaskError("the formula is satisfied before any event: an episode would end at once (give it something to do, e.g. 'eventually A')");
  if (!live[0]) throw TemporalTaskError("no sequence of this domain's goals satisfies the formula");
  // Moore's refinement: success and failure are one state each (episodes end there); the others
  // split by where each label takes them
  std::vector<std::size_t> block(n);
  for (std::size_t s = 0; s < n; ++s) block[s] = accepting[s] ? 0 : !live[s] ? 1 : 2;
  for (std::size_t blocks = 0;;) {
    std::map<std::vector<std::size_t>, std::size_t> signature;
    std::vector<std::size_t> refined(n);
    for (std::size_t s = 0; s < n; ++s) {
      std::vector<std::size_t> sig{block[s]};
      if (!accepting[s] && live[s])
        for (std::size_t t : next[s]) sig.push_back(block[t]);
      refined[s] = signature.emplace(sig, signature.size()).first->second;
    }
    block = refined;
    if (signature.size() == blocks) break;
    blocks = signature.size();
  }
  // number the merged states from the initial one, in the order they are reached
  std::vector<std::size_t> number(n, SIZE_MAX), order;
  std::map<std::size_t, std::size_t> of_block;
  for (std::size_t s = 0; s < n; ++s) {
    const auto [it, fresh] = of_block.emplace(block[s], of_block.size());
    if (fresh) order.push_back(s);
    number[s] = it->second;
  }
  Automaton a;
  a.states = of_block.size();
  if (a.states > kMaxAutomatonStates)
    throw TemporalTaskError("the formula's automaton has " + std::to_string(a.states) + " states, more than " + std::to_string(kMaxAutomatonStates) + " (the bound)");
  a.goals = goals;
  a.initial = number[0];
  a.accepting.assign(a.states, false);
  a.rejecting.assign(a.states, false);
  a.next.assign(a.states * goals, 0);
  for (std::size_t q = 0; q < a.states; ++q) {
    const std::size_t s = order[q];
    a.accepting[q] = accepting[s];
    a.rejecting[q] = !live[s];
    for (std::size_t g = 0; g < goals; ++g)
      a.next[q * goals + g] = static_cast<std::uint32_t>(a.terminal(q) ? q : number[next[s][class_of[g]]]);
  }
  return a;
}

}  // namespace ta
