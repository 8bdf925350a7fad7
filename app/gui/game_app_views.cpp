#include "game_app_views.hpp"

#include <cmath>

#include "draw_game.hpp"
#include "game/sprites.hpp"

namespace ta::app {

const char* game_view_name(GameView v) {
  switch (v) {
    case GameView::Board: return "board";
    case GameView::Evf: return "evf";
    case GameView::Policy: return "policy";
    case GameView::Trajectories: return "trajectories";
    case GameView::Automaton: return "automaton";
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
    case GameView::Automaton: return "Automaton";
    case GameView::Laws: return "Gaps and errors";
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

ViewFigure game_board_view(const GameContent& g) {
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
    render::draw_title(dl, st, size, title);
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

namespace {

// The composed task's views have none for a temporal formula.
ViewFigure temporal_elsewhere(const char* name) {
  return message_figure(name, "A temporal formula: the planner's episodes are in Trajectories,\nits automaton in Automaton.");
}

}  // namespace

ViewFigure game_evf_view(const GameFigureData& d) {
  if (d.temporal) return temporal_elsewhere("evf");
  const figures::GameTaskGrids& v = d.views;
  const render::Scale values = render::value_scale(render::grids_of(v.evf), render::ColorMap::Viridis);
  const render::Scale diff = render::value_scale(render::grids_of(v.difference), render::ColorMap::Diverging);
  const std::string title = "EVF of " + d.title + ": the networks, the exact values under their rewards, and their difference";
  const render::EvfGridData evf = v.evf, difference = v.difference;
  ViewFigure f;
  f.name = "evf";
  f.width = 1500;
  f.height = 820;
  f.colors = values;
  f.draw = [=](ImDrawList* dl, const render::Style& st, ImVec2 size) {
    render::draw_title(dl, st, size, title);
    const float split = st.size(40) + (size.y - st.size(40)) * 0.64f;
    render::draw_evf_set(dl, st, {st.size(12), st.size(40)}, {size.x - st.size(120), split}, {{"networks (top), exact (bottom)", evf}}, values, 1);
    render::draw_colorbar(dl, st, {size.x - st.size(100), st.size(44)}, {size.x - st.size(8), split}, values, "V̄(s, g)");
    render::draw_evf_set(dl, st, {st.size(12), split}, {size.x - st.size(120), size.y - st.size(8)}, {{"networks − exact", difference}}, diff, 1);
    render::draw_colorbar(dl, st, {size.x - st.size(100), split + st.size(4)}, {size.x - st.size(8), size.y - st.size(8)}, diff, "difference");
  };
  return f;
}

namespace {

// A line under the figure saying which object each goal letter is (the cells show a to f).
ViewFigure with_object_legend(ViewFigure f) {
  std::string legend = "objects:";
  for (std::size_t o = 0; o < game::kObjects; ++o) legend += std::string(o ? "," : "") + " " + static_cast<char>('a' + o) + " " + game::object_name(o);
  auto above = [](const render::Style& st, ImVec2 size) { return ImVec2{size.x, size.y - st.size(st.text) * 1.6f}; };
  f.draw = [draw = f.draw, above, legend](ImDrawList* dl, const render::Style& st, ImVec2 size) {
    draw(dl, st, above(st, size));
    render::draw_text(dl, st, {size.x / 2, size.y - st.size(st.text) * 1.4f}, st.text, render::kInk, legend, 0.5f);
  };
  if (f.grid) f.grid = [grid = f.grid, above](const render::Style& st, ImVec2 size) { return grid(st, above(st, size)); };
  return f;
}

}  // namespace

ViewFigure game_policy_view(const GameFigureData& d) {
  if (d.temporal) return temporal_elsewhere("policy");
  const figures::GameTaskGrids& v = d.views;
  return with_object_legend(render::policy_figure({v.learned, v.learned_arrows}, d.title, render::value_scale({&v.learned}, render::ColorMap::Viridis)));
}

ViewFigure game_trajectories_view(const GameFigureData& d, std::size_t shown, std::size_t* longest) {
  if (d.temporal) {
    const figures::TemporalScene at = figures::scene_at(d.temporal->scene, d.temporal->board, shown, longest);
    return with_object_legend(figures::scene_figure("trajectories", d.temporal->title, at));
  }
  std::size_t most = 0;
  for (const auto& p : d.paths) most = std::max(most, p.cells.size() - 1);
  if (longest) *longest = most;
  // the picture the agent of the first episode sees after `shown` steps (objects collected in
  // relaxed gone), every episode's path so far drawn over it
  game::Layout layout = d.layout;
  game::ObjectMask present;
  present.fill(true);
  if (!d.episodes.empty()) {
    const std::size_t k = std::min(shown, d.episodes[0].cells.size() - 1);
    layout.player = d.episodes[0].cells[k];
    present = d.episodes[0].present[k];
  }
  return render::board_paths_figure("Greedy episodes of " + d.title + " on the board" + (d.paths.empty() ? ": click cells to start them" : ""),
                                    game::render_board(layout, present, 84), render::paths_after(d.paths, shown));
}

ViewFigure game_automaton_view(const GameContent& g, const GameFigureData* d) {
  const auto& automaton = g.expression().automaton;
  if (!automaton)
    return message_figure("automaton", "The automaton of a temporal formula: type one in Compose,\ne.g. (Blue & Square then Circle) & never Beige.");
  if (d && d->temporal && d->views_key == g.views_key()) return render::automaton_figure(d->temporal->scene.automaton, d->temporal->title);
  // before the worker's judgement: the automaton without its skills
  std::vector<std::string> objects;
  for (std::size_t o = 0; o < game::kObjects; ++o) objects.push_back(game::object_name(o));
  return render::automaton_figure(figures::automaton_data(*automaton, {game::predicate_names(), game::predicate_goals()}, objects, {}), game_title(g));
}

ViewFigure game_laws_view(const GameFigureData& d) {
  if (!d.laws) return message_figure("laws", "computing the composed networks' scores ...");
  const GameLaws& laws = *d.laws;
  if (!laws.gaps) return message_figure("laws", laws.ceiling ? laws.current + "\n" + *laws.ceiling : laws.current);
  const std::string current = laws.current;
  const figures::RangedBoxPlot gaps = *laws.gaps, errors = *laws.evf_errors;
  ViewFigure f;
  f.name = "laws";
  f.width = 1500;
  f.height = 900;
  f.draw = [=](ImDrawList* dl, const render::Style& st, ImVec2 size) {
    render::draw_title(dl, st, size, current);
    const float split = st.size(40) + (size.y - st.size(40)) * 0.55f;
    render::draw_boxplot(dl, st, {st.size(8), st.size(40)}, {size.x - st.size(8), split}, gaps.plot, 0.0, gaps.top);
    render::draw_boxplot(dl, st, {st.size(8), split + st.size(8)}, {size.x - st.size(8), size.y - st.size(8)}, errors.plot, 0.0, errors.top);
  };
  return f;
}

}  // namespace ta::app
