#pragma once
// Saved EVF models (.npz). Entries, all readable by numpy.load(..., allow_pickle=False):
//   Q      float64 [states, goals, 5]  the EVF, states = free cells in row-major order
//   cells  int64 [states, 2]           (row, col) of each state
//   goals  int64 [goals, 2]            (row, col) of each goal, in the well order
//   walls  bool [rows, cols]
//   Q_sup, Q_inf  float64 [states, goals, 5]  the bounds, when the file carries them (NOT needs them)
//   meta   a JSON string: format_version, map_text, task_name, task, class, constants,
//          learner, seed, samples, layout
#include <optional>
#include <stdexcept>
#include <string>

#include "problem/domain.hpp"
#include "evf/evf.hpp"
#include "problem/task.hpp"

namespace ta::io {

inline constexpr int kModelFormatVersion = 1;

class ModelFileError : public std::runtime_error {
 public:
  ModelFileError(const std::string& path, const std::string& what) : std::runtime_error(path + ": " + what) {}
};

struct EvfModel {
  std::string map_text;   // the map in its text format
  std::string task_name;  // the name this EVF has in expressions
  std::string task;       // the task's expression over the map's named tasks
  RewardSpec spec;
  std::string learner;
  std::uint64_t seed = 0;
  long samples = 0;       // environment steps spent learning
  Evf q;
  std::optional<Evf> sup, inf;
};

// Atomic: a temporary file, then a rename; an existing file is never left half-written.
void save_evf_model(const std::string& path, const EvfModel& model);
// Validates everything (entries, dtypes, shapes, the map, the constants, finite values).
EvfModel load_evf_model(const std::string& path);
// The same from a file's bytes (`path` names it in messages).
EvfModel parse_evf_model(const std::vector<std::uint8_t>& bytes, const std::string& path);

}  // namespace ta::io
