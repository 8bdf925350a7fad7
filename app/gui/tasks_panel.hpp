#pragma once
// The Base tasks panel: the base tasks and their goals, adding and removing them, and the
// training controls (learner, seed, speed, Train / Pause / Step / Cancel, progress).
#include <string>
#include <vector>

#include "commands.hpp"
#include "ui_context.hpp"

namespace ta::app {

// The learners the Train button offers, by their place in the learner box.
LearnerKind trainable_learner(int index);
int trainable_index(LearnerKind k);

struct TrainingControls {
  int learner = 0;  // index into the trainable learners (the one that made the current EVFs)
  int seed = 1;
  long max_steps = 20'000'000;
  std::vector<double> speeds{0, 100'000, 10'000, 1'000};  // steps/s, 0: as fast as it goes
  int speed = 0;

  void draw(const MapContent& s, const UiContext& ui, Commands& out);
};

struct TasksPanel {
  std::string new_name = "X";
  std::string problem;  // why the last Add task was refused (set when it is applied)
  TrainingControls training;

  void draw(const MapContent& s, const MapEditing& e, const UiContext& ui, Commands& out);
};

}  // namespace ta::app
