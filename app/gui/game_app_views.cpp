#include "game_app_views.hpp"

#include <cmath>
#include <cstdio>

#include "draw_game.hpp"
#include "sprites.hpp"
#include "dqn_eval.hpp"
#include "task_expr.hpp"

namespace ta::app {

const char* game_view_name(GameView v) {
  switch (v) {
    case GameView::Board: return "board";
    case GameView::Evf: return "evf";
    case GameView::Policy: return "policy";
    case GameView::Trajectories: return "trajectories";
    case GameView::Laws: return "laws";
  }
  return "";
}

const char* game_view_label(GameView v) {
  switch (v) {
    case GameView::Board: return "Board";
    case GameView::Evf: return "EVF";
    case GameView::Policy: return "Value + policy";
    case GameView::Trajectories: return "Trajectories";
    case GameView::Laws: return "Laws";
  }
  return "";
}

std::optional<GameView> parse_game_view(const std::string& name) {
  for (GameView v : kGameViews)
    if (name == game_view_name(v)) return v;
  return std::nullopt;
}

std::string game_view_names() {
  std::string s;
  for (GameView v : kGameViews) s += (s.empty() ? "" : ", ") + std::string(game_view_name(v));
  return s;
}

std::string game_title(const GameSession& g) {
  const auto& e = g.expression();
  return (e.expr ? print_expr(*e.expr, game::predicate_names(), Notation::Unicode) : std::string("?")) + " (" + game::setting_name(g.setting()) + ")";
}

ViewFigure game_board_view(GameSession& g) {
  game::ObjectMask all;
  all.fill(true);
  const game::Frame board = game::render_board(g.layout(), all, 84);
  const GoalSet want = g.objects();
  ViewFigure f;
  f.name = "board";
  f.width = 900;
  f.height = 620;
  // the picture's place: square, left; a board cell is 8.4 of its pixels
  auto place = [](const render::Style& st, ImVec2 size) {
    const float side = std::min(size.x * 0.62f, size.y - st.size(60));
    return render::GridLayout{{st.size(16), st.size(44)}, side / static_cast<float>(game::kBoardSize), game::kBoardSize, game::kBoardSize};
  };
  f.grid = place;
  const std::string title = "The board as the agent sees it: " + game_title(g);
  const game::Layout layout = g.layout();
  f.draw = [=](ImDrawList* dl, const render::Style& st, ImVec2 size) {
    render::draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, render::kInk, title, 0.5f);
    const render::GridLayout l = place(st, size);
    render::draw_frame(dl, l.origin, l.cell * static_cast<float>(game::kBoardSize) / 84.0f, board);
    // the task's objects framed: click an object to add or remove it
    for (std::size_t o = 0; o < game::kObjects; ++o) {
      const ImVec2 a = l.cell_min(layout.objects[o].row, layout.objects[o].col);
      if (want.contains(o)) dl->AddRect(a, {a.x + l.cell, a.y + l.cell}, render::kGoal.packed(), 0, 0, std::max(2.0f, l.cell * 0.1f));
    }
    const float x = l.origin.x + l.cell * static_cast<float>(game::kBoardSize) + st.size(24);
    float y = l.origin.y;
    render::draw_text(dl, st, {x, y}, st.text, render::kInk, "the task's objects (framed in green):");
    for (std::size_t o = 0; o < game::kObjects; ++o) {
      y += st.size(st.text) * 1.5f;
      render::draw_text(dl, st, {x, y}, st.text, want.contains(o) ? render::kInk : render::Rgba{150, 150, 150, 255},
                        std::string(want.contains(o) ? "✓ " : "   ") + game::object_name(o));
    }
    y += st.size(st.text) * 2.5f;
    render::draw_text(dl, st, {x, y}, st.text * 0.9f, render::kInk, "click an object to add or remove it");
  };
  return f;
}

ViewFigure game_evf_view(GameSession& g) {
  const figures::GameTaskViews& v = g.views();
  const render::Scale values = render::value_scale(render::grids_of(v.evf), render::ColorMap::Viridis);
  const render::Scale diff = render::value_scale(render::grids_of(v.difference), render::ColorMap::Diverging);
  const std::string title = "EVF of " + game_title(g) + ": the networks, the exact values under their rewards, and their difference";
  const render::EvfGridData evf = v.evf, difference = v.difference;
  ViewFigure f;
  f.name = "evf";
  f.width = 1500;
  f.height = 820;
  f.colors = values;
  f.draw = [=](ImDrawList* dl, const render::Style& st, ImVec2 size) {
    render::draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, render::kInk, title, 0.5f);
    const float split = st.size(40) + (size.y - st.size(40)) * 0.64f;
    render::draw_evf_set(dl, st, {st.size(12), st.size(40)}, {size.x - st.size(120), split}, {{"networks (top), exact (bottom)", evf}}, values, 1);
    render::draw_colorbar(dl, st, {size.x - st.size(100), st.size(44)}, {size.x - st.size(8), split}, values, "V̄(s, g)");
    render::draw_evf_set(dl, st, {st.size(12), split}, {size.x - st.size(120), size.y - st.size(8)}, {{"networks − exact", difference}}, diff, 1);
    render::draw_colorbar(dl, st, {size.x - st.size(100), split + st.size(4)}, {size.x - st.size(8), size.y - st.size(8)}, diff, "difference");
  };
  return f;
}

ViewFigure game_policy_view(GameSession& g) {
  const figures::GameTaskViews& v = g.views();
  return render::policy_figure({v.learned, v.learned_arrows}, game_title(g), render::value_scale({&v.learned}, render::ColorMap::Viridis));
}

ViewFigure game_trajectories_view(GameSession& g, std::size_t shown, std::size_t* longest) {
  const std::vector<render::Path>& paths = g.paths();
  const std::vector<dqn::GameEpisode>& episodes = g.episodes();
  std::size_t most = 0;
  for (const auto& p : paths) most = std::max(most, p.cells.size() - 1);
  if (longest) *longest = most;
  // the picture the agent of the first episode sees after `shown` steps (objects collected in
  // relaxed gone), every episode's path so far drawn over it
  game::Layout layout = g.layout();
  game::ObjectMask present;
  present.fill(true);
  if (!episodes.empty()) {
    const std::size_t k = std::min(shown, episodes[0].cells.size() - 1);
    layout.player = episodes[0].cells[k];
    present = episodes[0].present[k];
  }
  return render::board_paths_figure("Greedy episodes of " + game_title(g) + " on the board" + (paths.empty() ? ": click cells to start them" : ""),
                                    game::render_board(layout, present, 84), render::paths_after(paths, shown));
}

ViewFigure game_laws_view(GameSession& g) {
  dqn::NetworkSet& set = g.network_set();
  // the expression on screen (the last that parsed), in the language the set reads
  const std::string task = print_expr(*g.expression().expr, game::predicate_names());
  char line[256];
  std::string current;
  if (g.setting() == game::Setting::Relaxed) {
    const dqn::ComposedRelaxedResult r = dqn::evaluate_composed_relaxed(set, {task}, 200, 1);
    const dqn::RelaxedScore& s = r.scores[0];
    std::snprintf(line, sizeof line, "%s on 200 seeded layouts: success %.1f%%, optimal %.1f%%, mean return gap %.3f", game_title(g).c_str(),
                  100 * s.success_rate(), 100 * s.optimal_fraction(), s.mean_return_gap);
    return message_figure("laws", line);
  }
  const dqn::ComposedResult r = dqn::evaluate_composed(set, {task});
  const dqn::TableScore& s = r.scores[0];
  std::snprintf(line, sizeof line, "%s: optimal from %zu of %zu starts, mean return gap %.4f, EVF error %.3f", game_title(g).c_str(), s.policy.optimal_starts,
                s.policy.starts, s.policy.mean_return_gap, s.evf_error_max());
  current = line;
  const render::BoxPlotData gaps = figures::game_return_gaps(set);
  double top = 0.25;
  for (const auto& b : gaps.boxes) top = std::max(top, std::ceil(b.whisker_high * 4) / 4);
  render::BoxPlotData plot = gaps;
  plot.tick = top <= 1 ? 0.25 : top <= 3 ? 0.5 : 1.0;
  ViewFigure f;
  f.name = "laws";
  f.width = 1500;
  f.height = 620;
  f.draw = [=](ImDrawList* dl, const render::Style& st, ImVec2 size) {
    render::draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, render::kInk, current, 0.5f);
    render::draw_boxplot(dl, st, {st.size(8), st.size(40)}, {size.x - st.size(8), size.y - st.size(8)}, plot, 0.0, top);
  };
  return f;
}

}  // namespace ta::app
