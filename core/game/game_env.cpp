#include "game/game_env.hpp"

#include <stdexcept>

namespace ta::game {

const char* setting_name(Setting s) {
  switch (s) {
    case Setting::Dsp: return "dsp";
    case Setting::Discounted: return "discounted";
    case Setting::Relaxed: return "relaxed";
  }
  return "?";
}

std::optional<Setting> parse_setting(const std::string& name) {
  for (Setting s : {Setting::Dsp, Setting::Discounted, Setting::Relaxed})
    if (name == setting_name(s)) return s;
  return std::nullopt;
}

GameRewards rewards_of(Setting s) {
  if (s == Setting::Discounted) return {2.0, 0.0, 0.0, 0.9};
  return {2.0, -0.1, -0.1, 1.0};
}

Cell move_on_board(Cell c, int action) {
  static const int dr[] = {-1, 0, 1, 0}, dc[] = {0, 1, 0, -1};
  if (action < 0 || action >= 4) return c;
  const Cell n{c.row + dr[action], c.col + dc[action]};
  return is_wall(n) ? c : n;
}

GameEnv::GameEnv(Setting setting, GoalSet desired, int image_size, int step_limit)
    : setting_(setting), desired_(std::move(desired)), rewards_(rewards_of(setting)), image_size_(image_size), step_limit_(step_limit), cache_(image_size), painter_(image_size) {
  if (desired_.universe() != kObjects) throw std::invalid_argument("a game task desires a subset of the six objects");
  if (step_limit <= 0) throw std::invalid_argument("the step limit must be positive");
}

const Frame& GameEnv::reset(std::uint64_t seed) {
  rng_.reseed(seed);
  return reset();
}

const Frame& GameEnv::reset() {
  if (setting_ == Setting::Relaxed) return reset_to(random_layout(rng_));
  Layout l = fixed_layout();
  const auto& cells = free_cells();
  l.player = cells[static_cast<std::size_t>(rng_.below(cells.size()))];
  return reset_to(l);
}

const Frame& GameEnv::reset_to(const Layout& layout) {
  if (is_wall(layout.player)) throw std::invalid_argument("the player must stand on a free cell");
  state_ = GameState{layout, {}, 0, -1, false};
  state_.present.fill(true);
  return observe();
}

const char* game_action_name(int action) {
  static const char* const names[] = {"UP", "RIGHT", "DOWN", "LEFT", "PICKUP"};
  return action >= 0 && action < 5 ? names[action] : "?";
}

int object_on(const Layout& layout, const ObjectMask& present, Cell c) {
  for (std::size_t o = 0; o < kObjects; ++o)
    if (present[o] && layout.objects[o] == c) return static_cast<int>(o);
  return -1;
}

int relaxed_move(Layout& layout, ObjectMask& present, int action) {
  layout.player = move_on_board(layout.player, action);
  const int o = object_on(layout, present, layout.player);
  if (o >= 0) present[static_cast<std::size_t>(o)] = false;
  return o;
}

const Frame& GameEnv::observe() {
  if (state_.collected >= 0) {
    observation_ = &cache_.goal(static_cast<std::size_t>(state_.collected));
  } else if (setting_ != Setting::Relaxed && state_.layout.objects == fixed_layout().objects) {
    observation_ = &cache_.board(state_.layout.player);
  } else {
    painter_.paint(state_.layout, state_.present, scratch_);  // render_board's frame, in microseconds
    observation_ = &scratch_;
  }
  return *observation_;
}

GameStep GameEnv::step(int action) {
  if (state_.done) throw std::logic_error("step() after the episode ended; call reset()");
  if (action < 0 || action >= static_cast<int>(action_count(setting_))) throw std::out_of_range("action out of range");
  ++state_.steps;
  GameStep out{nullptr, rewards_.step, false, false};
  if (setting_ == Setting::Relaxed) {
    if (const int o = relaxed_move(state_.layout, state_.present, action); o >= 0) {  // collected, desired or not
      if (desired_.contains(static_cast<std::size_t>(o))) {
        out.reward = rewards_.r_full;
        out.terminated = true;
        state_.collected = o;
      }
    }
  } else if (action == kPickup) {
    if (const int o = object_on(state_.layout, state_.present, state_.layout.player); o >= 0) {
      out.reward = desired_.contains(static_cast<std::size_t>(o)) ? rewards_.r_full : rewards_.r_empty;
      out.terminated = true;
      state_.collected = o;
    }
  } else {
    state_.layout.player = move_on_board(state_.layout.player, action);
  }
  out.truncated = !out.terminated && state_.steps >= step_limit_;
  state_.done = out.terminated || out.truncated;
  out.observation = &observe();
  return out;
}

}  // namespace ta::game
