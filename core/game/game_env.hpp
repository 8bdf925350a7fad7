#pragma once
// The object-collection game as an environment, gymnasium-shaped like GridEnv: reset(seed) and
// step(action) -> observation, reward, terminated, truncated, and the symbolic state (player,
// objects left) for evaluation. Three settings (thesis 4.4.2, 5.4, 5.5.2):
//   dsp        5 actions (UP RIGHT DOWN LEFT PICKUP), the fixed layout, a random player start;
//              PICKUP on an object ends the episode: r_U if the task desires it, else r_∅; every
//              other step pays the step reward; γ = 1.
//   discounted the same with goal rewards 2 / 0, no step reward, γ = 0.9.
//   relaxed    4 actions; entering an object's cell collects it (removed from the board); only a
//              desired object ends the episode; player and objects placed at random every reset.
// The terminal observation is the collected object's goal image.
#include <cstdint>
#include <optional>
#include <string>

#include "game/sprites.hpp"

namespace ta::game {

enum class Setting { Dsp, Discounted, Relaxed };
const char* setting_name(Setting s);
std::optional<Setting> parse_setting(const std::string& name);

struct GameRewards {
  double r_full = 2.0, r_empty = -0.1, step = -0.1, gamma = 1.0;
};
GameRewards rewards_of(Setting s);
inline std::size_t action_count(Setting s) { return s == Setting::Relaxed ? 4 : 5; }
inline constexpr int kPickup = 4;
const char* game_action_name(int action);  // UP, RIGHT, DOWN, LEFT, PICKUP

struct GameState {
  Layout layout;
  ObjectMask present{};
  int steps = 0;
  int collected = -1;  // the object that ended the episode, or -1
  bool done = true;
};

// The object on cell c among those present, or -1.
int object_on(const Layout& layout, const ObjectMask& present, Cell c);

// One relaxed move on a symbolic board (thesis 5.5.2): the player moves; an object on the cell it
// enters is collected (removed from `present`). Returns that object, or -1. The environment and
// extended DQN's all-move targets share it.
int relaxed_move(Layout& layout, ObjectMask& present, int action);

struct GameStep {
  const Frame* observation;  // valid until the next step or reset
  double reward = 0;
  bool terminated = false, truncated = false;
};

class GameEnv {
 public:
  // desired: the task's objects; step_limit truncates an episode (50 in relaxed).
  GameEnv(Setting setting, GoalSet desired, int image_size = 84, int step_limit = 50);

  const Frame& reset(std::uint64_t seed);
  const Frame& reset();                          // continues the current random stream
  const Frame& reset_to(const Layout& layout);   // a chosen layout (all objects present)
  GameStep step(int action);

  Setting setting() const { return setting_; }
  const GameState& state() const { return state_; }
  const GoalSet& desired() const { return desired_; }
  const Frame& observation() const { return *observation_; }
  Rng& rng() { return rng_; }

 private:
  const Frame& observe();

  Setting setting_;
  GoalSet desired_;
  GameRewards rewards_;
  int image_size_, step_limit_;
  FrameCache cache_;  // the fixed layout's boards and the goal images
  BoardPainter painter_;
  Frame scratch_;     // a relaxed layout's board, drawn per step
  const Frame* observation_ = nullptr;
  GameState state_;
  Rng rng_;
};

// Where a move leads on the board (walls and the edge block); PICKUP stays.
Cell move_on_board(Cell c, int action);

}  // namespace ta::game
