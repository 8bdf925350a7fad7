// render --game: the object game's views of a task composed from its networks (shipped or
// --load), drawn by the same builders as the grid maps' views.
#include "game/board.hpp"
#include "cli_common.hpp"
#include "game_args.hpp"
#include "game_task_grids.hpp"
#include "render_views.hpp"
#include "support/rng.hpp"
#include "algebra/task_expr.hpp"
#include "game/objects.hpp"
#include "temporal/formula.hpp"
#include "temporal/game_temporal.hpp"

namespace ta::cli {
namespace {

struct Loaded {
  dqn::NetworkSet set;
  TaskExpr expr;
  game::Layout layout;  // relaxed: the seeded layout; else the fixed one
  std::string title;
};

// relaxed: the seeded random layout; else the fixed one
game::Layout layout_of(game::Setting setting, std::uint64_t seed) {
  Rng rng(seed);
  return setting == game::Setting::Relaxed ? game::random_layout(rng) : game::fixed_layout();
}

Loaded load(const GameViewArgs& a) {
  const game::Setting setting = setting_from(a.setting);
  dqn::NetworkSet set = game_networks(setting, a.load);
  const TaskExpr expr = set.parse(a.expr);
  const game::Layout layout = layout_of(setting, a.seed);
  return {std::move(set), expr, layout, print_expr(expr, game::predicate_names(), Notation::Unicode) + " (" + a.setting + ")"};
}

std::vector<Cell> starts_of(const GameViewArgs& a, const GridDomain& board, const game::Layout& layout, bool relaxed) {
  std::vector<Cell> out;
  for (const std::string& s : a.starts) {
    const Cell c = parse_cell(s, "--start");
    if (std::find(layout.objects.begin(), layout.objects.end(), c) != layout.objects.end() && relaxed)
      throw UsageError("--start '" + s + "' holds an object in this layout; the player starts on an empty cell");
    out.push_back(c);
  }
  if (!out.empty()) return out;
  if (relaxed) return {layout.player};
  for (std::size_t s : board.corner_starts()) out.push_back(board.cell_of(s));
  return out;
}


}  // namespace

TrajectoryView game_trajectory_view(const GameViewArgs& a) {
  Loaded l = load(a);
  const figures::GameTaskGrids v = figures::game_task_grids(l.set, l.expr, l.layout);
  const bool relaxed = l.set.setting() == game::Setting::Relaxed;
  std::vector<render::Path> paths = figures::game_paths(l.set, l.expr, l.layout, starts_of(a, v.board, l.layout, relaxed));
  return {{v.learned, v.learned_arrows}, std::move(paths), l.title, render::value_scale({&v.learned}, a.colors)};
}

bool is_game_formula(const GameViewArgs& a) {
  try {
    (void)game::parse_game_task(a.expr);  // a Boolean task: its own views
    return false;
  } catch (const ExprError&) {
    return is_temporal(parse_formula(a.expr, game::predicate_names()));  // else its error names the column
  }
}

figures::GameTemporalScene game_temporal_view(const GameViewArgs& a) {
  if (a.view != "trajectories" && a.view != "automaton")
    throw UsageError("a temporal formula's views are trajectories and automaton (--view " + a.view + " is of a Boolean task)");
  const game::Setting setting = setting_from(a.setting);
  compile_game_automaton(a.expr);  // a refused formula refused before the networks load
  dqn::NetworkSet set = game_networks(setting, a.load);
  const game::Layout layout = layout_of(setting, a.seed);
  const GridDomain board(game::board_map(layout));
  return figures::game_temporal_scene(set, a.expr, layout, starts_of(a, board, layout, setting == game::Setting::Relaxed));
}

render::Figure game_view_figure(const GameViewArgs& a) {
  if (is_game_formula(a)) {
    const figures::GameTemporalScene s = game_temporal_view(a);
    return a.view == "automaton" ? render::automaton_figure(s.scene.automaton, s.title) : figures::scene_figure("trajectories", s.title, s.scene);
  }
  if (a.view == "trajectories") {
    TrajectoryView t = game_trajectory_view(a);
    return render::trajectories_figure(t.policy, std::move(t.paths), t.title, t.scale);
  }
  if (a.view != "evf" && a.view != "policy") throw UsageError("--game draws the views evf, policy and trajectories of a Boolean task (automaton: of a temporal formula), not '" + a.view + "'");
  Loaded l = load(a);
  const figures::GameTaskGrids v = figures::game_task_grids(l.set, l.expr, l.layout);
  if (a.view == "policy") return render::policy_figure({v.learned, v.learned_arrows}, l.title, render::value_scale({&v.learned}, a.colors));
  render::Figure f = render::evf_set_figure("evf", "EVF of " + l.title + ": the networks (top) and the exact values under their rewards (bottom)", {{"", v.evf}},
                                            render::value_scale(render::grids_of(v.evf), a.colors), 1, 1500, 560);
  return f;
}

}  // namespace ta::cli
