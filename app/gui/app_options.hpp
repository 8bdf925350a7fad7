#pragma once
// What the app opens with (the command line's options).
#include <string>
#include <vector>

namespace ta::app {

struct AppOptions {
  std::string map = "four-rooms";  // a shipped map
  std::string map_file;            // or a map file
  std::string expr;
  std::string view = "evf";
  float ui_scale = 1.0f;
  double slip = 0.0;
  std::string task_class = "dsp";  // dsp or discounted
  std::string learner;             // train the base tasks with it at start (default: exact)
  double speed = 0;                // steps a second for that training (0: full speed)
  bool present = false;            // start in presentation mode
  std::string folder_memory;        // the file that keeps the file dialogs' last folder ("": none)
  bool first_launch = false;       // no saved layout yet: greet and point to the Tour
  std::string startup_notice;      // shown first (a saved layout that could not be used)
  std::string game;                // dsp, discounted or relaxed: open the object game instead of a map
  std::vector<std::string> networks;  // with game: network files, each in place of its task's shipped one
};

}  // namespace ta::app
