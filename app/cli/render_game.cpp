// render --game: the object game's views of a task composed from its networks (shipped or
// --load), drawn by the same builders as the grid maps' views.
#include "game/board.hpp"
#include "cli_common.hpp"
#include "game_args.hpp"
#include "game_task_grids.hpp"
#include "render_views.hpp"
#include "support/rng.hpp"
#include "algebra/task_expr.hpp"

namespace ta::cli {
namespace {

struct Loaded {
  dqn::NetworkSet set;
  TaskExpr expr;
  game::Layout layout;  // relaxed: the seeded layout; else the fixed one
  std::string title;
};

Loaded load(const GameViewArgs& a) {
  const game::Setting setting = setting_from(a.setting);
  dqn::NetworkSet set = game_networks(setting, a.load);
  const TaskExpr expr = set.parse(a.expr);
  Rng rng(a.seed);
  const game::Layout layout = setting == game::Setting::Relaxed ? game::random_layout(rng) : game::fixed_layout();
  return {std::move(set), expr, layout, print_expr(expr, game::predicate_names(), Notation::Unicode) + " (" + a.setting + ")"};
}

std::vector<Cell> starts_of(const GameViewArgs& a, const figures::GameTaskGrids& v, const game::Layout& layout, bool relaxed) {
  std::vector<Cell> out;
  for (const std::string& s : a.starts) {
    const Cell c = parse_cell(s, "--start");
    if (std::find(layout.objects.begin(), layout.objects.end(), c) != layout.objects.end() && relaxed)
      throw UsageError("--start '" + s + "' holds an object in this layout; the player starts on an empty cell");
    out.push_back(c);
  }
  if (!out.empty()) return out;
  if (relaxed) return {layout.player};
  for (std::size_t s : v.board.corner_starts()) out.push_back(v.board.cell_of(s));
  return out;
}

}  // namespace

TrajectoryView game_trajectory_view(const GameViewArgs& a) {
  Loaded l = load(a);
  const figures::GameTaskGrids v = figures::game_task_grids(l.set, l.expr, l.layout);
  const bool relaxed = l.set.setting() == game::Setting::Relaxed;
  std::vector<render::Path> paths = figures::game_paths(l.set, l.expr, l.layout, starts_of(a, v, l.layout, relaxed));
  return {{v.learned, v.learned_arrows}, std::move(paths), l.title, render::value_scale({&v.learned}, a.colors)};
}

render::Figure game_view_figure(const GameViewArgs& a) {
  if (a.view == "trajectories") {
    TrajectoryView t = game_trajectory_view(a);
    return render::trajectories_figure(t.policy, std::move(t.paths), t.title, t.scale);
  }
  if (a.view != "evf" && a.view != "policy") throw UsageError("--game draws the views evf, policy and trajectories, not '" + a.view + "'");
  Loaded l = load(a);
  const figures::GameTaskGrids v = figures::game_task_grids(l.set, l.expr, l.layout);
  if (a.view == "policy") return render::policy_figure({v.learned, v.learned_arrows}, l.title, render::value_scale({&v.learned}, a.colors));
  render::Figure f = render::evf_set_figure("evf", "EVF of " + l.title + ": the networks (top) and the exact values under their rewards (bottom)", {{"", v.evf}},
                                            render::value_scale(render::grids_of(v.evf), a.colors), 1, 1500, 560);
  return f;
}

}  // namespace ta::cli
