#pragma once
// What extended DQN remembers: boards as symbols (redrawn for each minibatch), transitions, a ring
// buffer of them, and the window that turns an episode's steps into n-step transitions
// (Sutton & Barto 7.1: a target sums n rewards before it bootstraps, so a goal's value travels n
// cells per target copy).
#include <cstdint>
#include <vector>

#include "game/game_env.hpp"

namespace ta::dqn {

// Where the player stands and what is left: enough to draw the observation again.
struct BoardState {
  game::Layout layout;
  game::ObjectMask present{};
  int board = -1;  // the fixed layout's board index (the oracle's state), else -1
};

struct Transition {
  BoardState now, next;
  std::uint8_t action;
  bool done;               // next is the end of the episode, at an object
  std::int8_t collected;   // the object that ended the episode, or -1
  float reward;            // of the last of its steps (the goal's, when done)
  float prefix = 0;        // the discounted rewards of the steps before the last
  std::uint8_t steps = 1;  // environment steps from now to next
  std::int8_t near_goal = -1;  // in the near ring: the object next to `now` an episode ended at
};

// A ring buffer of transitions.
struct Ring {
  std::vector<Transition> items;
  std::size_t next = 0;
  void add(const Transition& t, std::size_t capacity);
};

// The open episode's steps, each waiting until n steps follow it (or the episode ends).
class NStepWindow {
 public:
  NStepWindow(int n, double gamma) : n_(n), gamma_(gamma) {}
  // One step from `now` by `action` with `reward`; returns the transitions it completes:
  // the oldest step's after n steps, or all the waiting ones when the episode ends (done: at
  // object `collected`; truncated: cut at `next`, to bootstrap from there).
  std::vector<Transition> step(const BoardState& now, int action, double reward, const BoardState& next, bool done, bool truncated, int collected);

 private:
  struct Step {
    BoardState now;
    std::uint8_t action;
    float reward;
  };
  std::vector<Transition> emit(std::size_t count, const BoardState& next, bool done, int collected);
  int n_;
  double gamma_;
  std::vector<Step> waiting_;
};

}  // namespace ta::dqn
