#include "algebra/minimise.hpp"

#include <algorithm>
#include <bit>
#include <bitset>
#include <climits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <unordered_set>

namespace ta {

namespace {

struct Cost {
  int leaves;
  int ops;
  bool operator<(const Cost& o) const { return leaves != o.leaves ? leaves < o.leaves : ops < o.ops; }
};

Cost cost_of(const TaskExpr& e) { return {e.leaves(), e.operators()}; }

// --- exact minimum formulas for up to 8 present codes -----------------------------------------

std::optional<TaskExpr> formula_dp(int k, const std::vector<std::uint32_t>& points, std::uint32_t target) {
  const std::size_t p = points.size();
  if (p > 8) return std::nullopt;
  const std::uint32_t all = p == 32 ? ~0U : (1U << p) - 1;
  struct Entry {
    Cost cost;
    TaskExpr expr;
  };
  std::map<std::uint32_t, Entry> best;
  std::vector<std::vector<std::uint32_t>> level(1);
  best[0] = {{0, 0}, TaskExpr::bottom()};
  best[all] = {{0, 0}, TaskExpr::top()};
  level[0] = {0, all};
  if (best.count(target)) return best[target].expr;

  std::map<std::uint32_t, Entry> cand;
  auto offer = [&](std::uint32_t f, TaskExpr e) {
    if (best.count(f)) return;
    Cost c = cost_of(e);
    auto it = cand.find(f);
    if (it == cand.end() || c < it->second.cost) cand[f] = {c, std::move(e)};
  };
  auto commit = [&](std::size_t lv) {
    // a negation of a same-size candidate may be cheaper in operators
    auto snapshot = cand;
    for (auto& [f, e] : snapshot) offer(all & ~f, TaskExpr::negate(e.expr));
    level.resize(lv + 1);
    for (auto& [f, e] : cand) {
      best[f] = e;
      level[lv].push_back(f);
    }
    cand.clear();
  };
  for (int j = 0; j < k; ++j) {
    std::uint32_t m = 0;
    for (std::size_t i = 0; i < p; ++i)
      if (points[i] >> j & 1U) m |= 1U << i;
    offer(m, TaskExpr::var(j));
  }
  commit(1);
  for (std::size_t c = 2; !best.count(target); ++c) {
    if (c > 16) return std::nullopt;  // cannot happen for 8 points; a guard, not a limit
    for (std::size_t a = 1; a <= c / 2; ++a) {
      for (auto f : level[a])
        for (auto g : level[c - a]) {
          const TaskExpr& ef = best[f].expr;
          const TaskExpr& eg = best[g].expr;
          offer(f & g, TaskExpr::binary(Op::And, ef, eg));
          offer(f | g, TaskExpr::binary(Op::Or, ef, eg));
          offer(f ^ g, TaskExpr::binary(Op::Xor, ef, eg));
        }
    }
    commit(c);
  }
  return best[target].expr;
}

// --- two-level minimisation --------------------------------------------------------------------

struct Cube {
  std::uint32_t value;  // fixed bits (zero where masked)
  std::uint32_t mask;   // free bits
  bool covers(std::uint32_t m) const { return (m & ~mask) == value; }
  int literals(int k) const { return k - std::popcount(mask); }
};

std::vector<Cube> prime_implicants(int k, const std::vector<std::uint32_t>& on, const std::vector<std::uint32_t>& dc) {
  auto key = [](const Cube& c) { return static_cast<std::uint64_t>(c.value) | static_cast<std::uint64_t>(c.mask) << 32; };
  std::vector<Cube> current;
  for (auto m : on) current.push_back({m, 0});
  for (auto m : dc) current.push_back({m, 0});
  std::vector<Cube> primes;
  while (!current.empty()) {
    std::unordered_set<std::uint64_t> present;
    for (const auto& c : current) present.insert(key(c));
    std::unordered_set<std::uint64_t> used, made;
    std::vector<Cube> next;
    for (const auto& c : current) {
      for (int b = 0; b < k; ++b) {
        const std::uint32_t bit = 1U << b;
        if ((c.mask & bit) || (c.value & bit)) continue;
        Cube partner{c.value | bit, c.mask};
        if (!present.count(key(partner))) continue;
        used.insert(key(c));
        used.insert(key(partner));
        Cube merged{c.value, c.mask | bit};
        if (made.insert(key(merged)).second) next.push_back(merged);
      }
    }
    for (const auto& c : current)
      if (!used.count(key(c))) primes.push_back(c);
    current = std::move(next);
  }
  return primes;
}

using Cover = std::vector<std::size_t>;

struct CoverSolver {
  int k = 0;
  std::vector<Cube> primes;
  std::vector<std::uint32_t> on;
  std::vector<std::vector<std::size_t>> covering;  // on-minterm -> primes
  std::vector<std::bitset<kMaxCoverCodes>> covers;            // prime -> on-minterms
  long budget = 50000;  // search nodes before settling for the greedy cover
  bool exhausted = false;
  long best_cost = 0;
  Cover best;

  long cost(const Cover& c) const {
    long lits = 0;
    for (auto i : c) lits += primes[i].literals(k);
    return lits * 1024 + static_cast<long>(c.size());
  }
  long prime_cost(std::size_t i) const { return primes[i].literals(k) * 1024L + 1; }

  void greedy() {
    std::bitset<kMaxCoverCodes> done;
    Cover chosen;
    while (done.count() < on.size()) {
      std::size_t pick = 0;
      double score = -1;
      for (std::size_t i = 0; i < primes.size(); ++i) {
        auto gain = (covers[i] & ~done).count();
        if (!gain) continue;
        double s = static_cast<double>(gain) / static_cast<double>(prime_cost(i));
        if (s > score) { score = s; pick = i; }
      }
      chosen.push_back(pick);
      done |= covers[pick];
    }
    best = chosen;
    best_cost = cost(chosen);
  }

  // lower bound pieces: every prime costs at least min_cost and covers at most max_cover
  long min_cost = 0;
  std::size_t max_cover = 1;
  std::vector<std::size_t> cover_count;

  void prepare() {
    cover_count.resize(primes.size());
    min_cost = LONG_MAX;
    for (std::size_t i = 0; i < primes.size(); ++i) {
      cover_count[i] = covers[i].count();
      max_cover = std::max(max_cover, cover_count[i]);
      min_cost = std::min(min_cost, prime_cost(i));
    }
  }

  void search(const std::bitset<kMaxCoverCodes>& done, std::size_t covered, Cover& chosen, long so_far) {
    if (--budget < 0) { exhausted = true; return; }
    if (covered == on.size()) {
      if (so_far < best_cost) { best_cost = so_far; best = chosen; }
      return;
    }
    const std::size_t left = on.size() - covered;
    if (so_far + static_cast<long>((left + max_cover - 1) / max_cover) * min_cost >= best_cost) return;
    // branch on the uncovered minterm with the fewest candidates
    std::size_t pick = 0, fewest = SIZE_MAX;
    for (std::size_t m = 0; m < on.size(); ++m)
      if (!done[m] && covering[m].size() < fewest) { fewest = covering[m].size(); pick = m; }
    std::vector<std::size_t> options = covering[pick];
    std::sort(options.begin(), options.end(), [&](auto a, auto b) {
      return prime_cost(a) != prime_cost(b) ? prime_cost(a) < prime_cost(b) : cover_count[a] > cover_count[b];
    });
    for (auto i : options) {
      if (so_far + prime_cost(i) >= best_cost) continue;
      const std::bitset<kMaxCoverCodes> next = done | covers[i];
      chosen.push_back(i);
      search(next, next.count(), chosen, so_far + prime_cost(i));
      chosen.pop_back();
      if (exhausted) return;
    }
  }
};

struct TwoLevel {
  std::vector<Cube> terms;
  bool exact;
};

TwoLevel two_level(int k, const std::vector<std::uint32_t>& on, const std::vector<std::uint32_t>& off) {
  if (on.empty()) return {{}, true};
  std::vector<Cube> primes;
  bool exact = k <= 8;
  if (exact) {
    std::unordered_set<std::uint32_t> present(on.begin(), on.end());
    present.insert(off.begin(), off.end());
    std::vector<std::uint32_t> dc;
    for (std::uint32_t m = 0; m < (1U << k); ++m)
      if (!present.count(m)) dc.push_back(m);
    primes = prime_implicants(k, on, dc);
  } else {
    // expand each on-minterm as far as the off-set allows, in variable order
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    for (auto m : on) {
      Cube c{m, 0};
      for (int b = 0; b < k; ++b) {
        Cube wider{c.value & ~(1U << b), c.mask | (1U << b)};
        bool hits_off = std::any_of(off.begin(), off.end(), [&](auto o) { return wider.covers(o); });
        if (!hits_off) c = wider;
      }
      if (seen.insert({c.value, c.mask}).second) primes.push_back(c);
    }
  }
  CoverSolver solver;
  solver.k = k;
  solver.on = on;
  for (const auto& p : primes) {
    std::bitset<kMaxCoverCodes> bits;
    for (std::size_t m = 0; m < on.size(); ++m)
      if (p.covers(on[m])) bits.set(m);
    if (bits.any()) {
      solver.primes.push_back(p);
      solver.covers.push_back(bits);
    }
  }
  solver.covering.resize(on.size());
  for (std::size_t i = 0; i < solver.primes.size(); ++i)
    for (std::size_t m = 0; m < on.size(); ++m)
      if (solver.covers[i][m]) solver.covering[m].push_back(i);
  solver.greedy();
  if (exact) {
    Cover chosen;
    solver.prepare();
    solver.search({}, 0, chosen, 0);
    exact = !solver.exhausted;
  }
  TwoLevel out{{}, exact};
  for (auto i : solver.best) out.terms.push_back(solver.primes[i]);
  std::sort(out.terms.begin(), out.terms.end(), [](const Cube& a, const Cube& b) {
    return a.mask != b.mask ? a.mask > b.mask : a.value > b.value;
  });
  return out;
}

TaskExpr sop_expr(int k, const std::vector<Cube>& terms) {
  if (terms.empty()) return TaskExpr::bottom();
  std::optional<TaskExpr> sum;
  for (const auto& t : terms) {
    std::optional<TaskExpr> product;
    for (int j = 0; j < k; ++j) {
      if (t.mask >> j & 1U) continue;
      TaskExpr lit = (t.value >> j & 1U) ? TaskExpr::var(j) : TaskExpr::negate(TaskExpr::var(j));
      product = product ? TaskExpr::binary(Op::And, *product, lit) : lit;
    }
    TaskExpr term = product ? *product : TaskExpr::top();
    sum = sum ? TaskExpr::binary(Op::Or, *sum, term) : term;
  }
  return *sum;
}

}  // namespace

MinimalExpr minimal_expression(int k, const std::vector<std::uint32_t>& on, const std::vector<std::uint32_t>& off) {
  if (k < 0 || k > 31) throw std::invalid_argument("minimal_expression supports 0 to 31 base tasks");
  if (on.empty()) return {TaskExpr::bottom(), "formula", true};
  if (off.empty()) return {TaskExpr::top(), "formula", true};
  // the cover solver holds at most kMaxCoverCodes codes a side; refused before any work
  if (on.size() > kMaxCoverCodes || off.size() > kMaxCoverCodes)
    throw std::invalid_argument("a minimal expression covers at most " + std::to_string(kMaxCoverCodes) + " goal classes on each side; this task has " +
                                std::to_string(on.size()) + " inside and " + std::to_string(off.size()) + " outside");
  if (k <= 3) {
    std::vector<std::uint32_t> points = on;
    points.insert(points.end(), off.begin(), off.end());
    std::sort(points.begin(), points.end());
    std::uint32_t target = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (std::find(on.begin(), on.end(), points[i]) != on.end()) target |= 1U << i;
    if (auto e = formula_dp(k, points, target)) return {*e, "formula", true};
  }
  TwoLevel direct = two_level(k, on, off);
  TwoLevel inverse = two_level(k, off, on);
  TaskExpr a = sop_expr(k, direct.terms);
  TaskExpr b = TaskExpr::negate(sop_expr(k, inverse.terms));
  const bool use_inverse = cost_of(b) < cost_of(a);
  const bool exact = direct.exact && inverse.exact;
  return {use_inverse ? b : a, exact ? "two-level" : "greedy", exact};
}

}  // namespace ta
