#pragma once
// The object game's views as figures, built from the game session by render/'s builders (the
// ones `render --game` and the game figures use).
#include <optional>
#include <string>

#include "game_session.hpp"
#include "views.hpp"

namespace ta::app {

enum class GameView { Board, Evf, Policy, Trajectories, Laws };
inline constexpr GameView kGameViews[] = {GameView::Board, GameView::Evf, GameView::Policy, GameView::Trajectories, GameView::Laws};
const char* game_view_name(GameView v);   // board, evf, policy, trajectories, laws
const char* game_view_label(GameView v);  // the tab's label
std::optional<GameView> parse_game_view(const std::string& name);
std::string game_view_names();

// The board as the agent sees it (84 x 84), its cells clickable.
ViewFigure game_board_view(GameSession& g);
// Per-goal values of the composed task: the networks' above the exact EVF under their rewards.
ViewFigure game_evf_view(GameSession& g);
ViewFigure game_policy_view(GameSession& g);
// shown: steps of each episode drawn (the animation); longest: set to the longest episode's
ViewFigure game_trajectories_view(GameSession& g, std::size_t shown, std::size_t* longest);
// The composed networks against the oracle: the current task's scores, and all 64 tasks' return
// gaps (dsp, discounted) or the current task on 200 layouts (relaxed).
ViewFigure game_laws_view(GameSession& g);

// The task's name as the views title it.
std::string game_title(const GameSession& g);

}  // namespace ta::app
