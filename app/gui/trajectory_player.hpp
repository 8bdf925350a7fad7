#pragma once
// The trajectories' animation, one for every document: how many steps of each episode are drawn,
// Play / Pause (Space), Step, and the starts' reset. The starts themselves are the content's.
#include <cstddef>

#include "commands.hpp"
#include "ui_context.hpp"

namespace ta::app {

struct TrajectoryPlayer {
  static constexpr std::size_t kWhole = std::size_t{1} << 30;  // every step of every episode
  std::size_t shown = kWhole;  // steps of each episode drawn (0: the starts alone)
  std::size_t longest = 0;     // steps of the longest episode, set by the view that draws them
  bool playing = false;
  double clock = 0;

  void toggle();   // Play / Pause; played to the end, it starts again from the starts
  void step();     // one step, paused; past the end, the starts again
  void replay() {  // a new start: its episode played from the beginning
    shown = 0;
    playing = true;
  }
  void show_whole() {  // new content: the episodes drawn whole, not playing
    shown = kWhole;
    playing = false;
  }
  // Play, Step and Reset starts with a hint, and the animation's clock (a step every 0.15 s).
  void draw_controls(const UiContext& ui, Commands& out, const char* hint);
};

}  // namespace ta::app
