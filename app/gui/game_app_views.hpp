#pragma once
// The object game's views as figures, built by render/'s builders (the ones `render --game` and
// the game figures use) from the content and the data computed for it.
#include <optional>
#include <string>

#include "game_content.hpp"
#include "views.hpp"

namespace ta::app {

const char* game_view_name(GameView v);   // board, evf, policy, trajectories, laws
const char* game_view_label(GameView v);  // the tab's label
std::optional<GameView> parse_game_view(const std::string& name);
std::string game_view_names();

// The board as the agent sees it (84 x 84), its cells clickable.
ViewFigure game_board_view(const GameContent& g);
// The other views draw what the worker computed (game_view_data), titled by its task.
// Per-goal values of the composed task: the networks' above the exact EVF under their rewards.
ViewFigure game_evf_view(const GameFigureData& d);
ViewFigure game_policy_view(const GameFigureData& d);
// Episodes drawn on their board; shown: steps of each episode drawn (the animation); longest: set
// to the longest episode's
ViewFigure game_trajectories_view(const GameFigureData& d, std::size_t shown, std::size_t* longest);
// A temporal formula's automaton (its skills once the worker judged it: `d`, when current).
ViewFigure game_automaton_view(const GameContent& g, const GameFigureData* d);
// The composed networks against the oracle: the current task's scores, and all 64 tasks' return
// gaps (dsp, discounted) or the current task on 100 layouts (relaxed).
ViewFigure game_laws_view(const GameFigureData& d);

}  // namespace ta::app
