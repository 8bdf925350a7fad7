#pragma once
// Saved models that compose together, matched by structure rather than by the text of their
// maps: the same grid (walls), the same goal cells in the same (well) order, the same task class
// and reward constants. Two files learned on one map compose however each wrote the map (goal
// letters or "r,c" cells, other task lines, comments); a model of another map is refused with
// what differs. Each model's task comes from its stored expression, read over its own map.
#include <string>
#include <vector>

#include "io/evf_file.hpp"
#include "problem/grid_map.hpp"

namespace ta::io {

struct ModelSet {
  GridMap map;                   // the first model's map
  RewardSpec spec;
  std::vector<std::string> paths;
  std::vector<EvfModel> models;  // in the order given
  std::vector<Task> tasks;       // each model's task: its expression over its own map's tasks
  std::optional<std::size_t> bounds;  // the first model that carries Q_sup and Q_inf, if any

  // Loads one more file into the set; throws ModelFileError (the set unchanged) when it cannot
  // be read or does not compose with the first: another map, other rewards, a name used twice,
  // a task that does not read.
  void add(const std::string& path);
  // The models' indices in the order they were saved in: the order of the task lines of the
  // set's map, then by name.
  std::vector<std::size_t> saved_order() const;
};

// "" when a model made on map b with spec sb composes with one made on a with sa; else what differs.
std::string structural_difference(const GridMap& a, const RewardSpec& sa, const GridMap& b, const RewardSpec& sb);

// Loads and checks the files (ModelSet::add on each); throws on the first that does not compose.
ModelSet load_model_set(const std::vector<std::string>& paths);

// The models saved together with `path`: that file (which must load) and every .npz beside it
// that composes with it, each read once; *skipped: the other .npz files there.
ModelSet load_models_beside(const std::string& path, std::size_t* skipped);

}  // namespace ta::io
