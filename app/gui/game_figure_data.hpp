#pragma once
// What the object game's views draw that takes network passes (values over the board, episodes,
// the Laws view's scores), computed from a self-contained copy of the content's inputs, so the
// app computes it on a worker while the window draws the last result. No threads here.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "game_task_grids.hpp"
#include "temporal_views.hpp"
#include "dqn/network_set.hpp"

namespace ta::app {

// A moment of the content: its networks (copied), the expression, the board and the starts.
// views_key changes with the networks, the expression or the layout; starts_key with the starts.
struct GameSnapshot {
  game::Setting setting = game::Setting::Dsp;
  std::vector<dqn::NamedNetwork> nets;
  RewardSpec values;
  std::string task;     // the expression, in the set's language (a formula's: the last Boolean one)
  std::string formula;  // a temporal formula, when that is what the content holds
  std::string title;  // the task as the views title it
  game::Layout layout;
  std::vector<Cell> starts;
  bool laws = false;  // also the Laws view's scores (seconds of work: 64 tasks, or 200 layouts)
  std::uint64_t views_key = 0, starts_key = 0;
};

// The Laws view's numbers: the current task against the oracle, (dsp, discounted) the return
// gaps of all 64 tasks, and (relaxed) the same task composed from exact EVFs.
struct GameLaws {
  std::string current;
  std::optional<figures::RangedBoxPlot> gaps, evf_errors;
  std::optional<std::string> ceiling;
};

struct GameFigureData {
  std::uint64_t views_key = 0, starts_key = 0;
  game::Setting setting = game::Setting::Dsp;
  game::Layout layout;  // the board the views are of
  std::string title;
  figures::GameTaskGrids views;
  std::vector<dqn::GameEpisode> episodes;
  std::vector<render::Path> paths;
  std::optional<GameLaws> laws;
  std::optional<figures::GameTemporalScene> temporal;  // a temporal formula's episodes and automaton
  // computed for this moment of the content (and with the laws when they are wanted)
  bool answers(std::uint64_t views, std::uint64_t starts, bool with_laws) const {
    return views_key == views && starts_key == starts && (!with_laws || laws);
  }
};

// `previous`: its parts whose keys still hold are reused, not computed again. `check` is called
// between the parts (it may throw to stop the computation).
GameFigureData compute_game_figure_data(const GameSnapshot& in, const GameFigureData* previous, const std::function<void()>& check = [] {});

}  // namespace ta::app
