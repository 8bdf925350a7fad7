#include "io/model_set.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "algebra/map_tasks.hpp"
#include "algebra/task_lattice.hpp"

namespace ta::io {
namespace {

std::string cell_text(Cell c) { return "(" + std::to_string(c.row) + ", " + std::to_string(c.col) + ")"; }

bool is_wall_cell(char c) { return c == '#'; }

}  // namespace

std::string structural_difference(const GridMap& a, const RewardSpec& sa, const GridMap& b, const RewardSpec& sb) {
  if (a.rows != b.rows || a.cols != b.cols)
    return "another grid: " + std::to_string(b.rows) + " x " + std::to_string(b.cols) + " against " + std::to_string(a.rows) + " x " + std::to_string(a.cols);
  for (int r = 0; r < a.rows; ++r)
    for (int c = 0; c < a.cols; ++c)
      if (is_wall_cell(a.at(r, c)) != is_wall_cell(b.at(r, c))) return "another map: the walls differ at cell " + cell_text({r, c});
  if (a.goals.size() != b.goals.size()) return "another map: " + std::to_string(b.goals.size()) + " goals against " + std::to_string(a.goals.size());
  for (std::size_t g = 0; g < a.goals.size(); ++g)
    if (!(a.goals[g] == b.goals[g])) return "another map: goal " + std::to_string(g + 1) + " is at " + cell_text(b.goals[g]) + ", not " + cell_text(a.goals[g]);
  if (sa.task_class != sb.task_class) return std::string("another task class: ") + class_name(sb.task_class) + " against " + class_name(sa.task_class);
  const auto same = [](double x, double y) { return x == y || std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y)); };
  if (!same(sa.r_full, sb.r_full) || !same(sa.r_empty, sb.r_empty) || !same(sa.step_reward, sb.step_reward) || !same(sa.gamma, sb.gamma) ||
      !same(sa.rbar_min, sb.rbar_min))
    return "other reward constants (r_U, r_∅, step reward, γ or r̄_MIN)";
  return "";
}

void ModelSet::add(const std::string& path) {
  EvfModel m = load_evf_model(path);
  GridMap own;
  try {
    own = parse_map(m.map_text, path + " (its map)");
  } catch (const MapError& e) {
    throw ModelFileError(path, std::string("its map does not read: ") + e.what());
  }
  if (!models.empty())
    if (const std::string why = structural_difference(map, spec, own, m.spec); !why.empty())
      throw ModelFileError(path, "does not compose with " + paths.front() + ": " + why);
  for (const auto& other : models)
    if (other.task_name == m.task_name) throw ModelFileError(path, "two models are both named '" + m.task_name + "'");
  // the task from its stored expression, over the named tasks of the model's own map
  Task task;
  try {
    const MapTasks named(own, m.spec);
    task = named.task_of(named.parse(m.task));
  } catch (const std::exception& e) {
    throw ModelFileError(path, "the stored task '" + m.task + "' does not read over its map's tasks: " + e.what());
  }
  if (models.empty()) {
    map = std::move(own);
    spec = m.spec;
  }
  if (!bounds && m.sup && m.inf) bounds = models.size();
  tasks.push_back(std::move(task));
  paths.push_back(path);
  models.push_back(std::move(m));
}

ModelSet load_model_set(const std::vector<std::string>& paths) {
  if (paths.empty()) throw ModelFileError("(no file)", "no model to load");
  ModelSet set;
  for (const auto& path : paths) set.add(path);
  return set;
}

std::vector<std::size_t> ModelSet::saved_order() const {
  const std::vector<std::string> order = named_boolean_tasks(map).names;
  auto rank = [&](std::size_t i) { return static_cast<std::size_t>(std::find(order.begin(), order.end(), models[i].task_name) - order.begin()); };
  std::vector<std::size_t> by(models.size());
  for (std::size_t i = 0; i < by.size(); ++i) by[i] = i;
  std::stable_sort(by.begin(), by.end(), [&](std::size_t x, std::size_t y) { return rank(x) != rank(y) ? rank(x) < rank(y) : models[x].task_name < models[y].task_name; });
  return by;
}

ModelSet load_models_beside(const std::string& path, std::size_t* skipped) {
  namespace fs = std::filesystem;
  ModelSet set;
  set.add(path);
  *skipped = 0;
  std::error_code ec;
  const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    if (e.path().extension() != ".npz" || fs::equivalent(e.path(), path, ec)) continue;
    try {
      set.add(e.path().string());
    } catch (const std::exception&) {
      ++*skipped;  // not one of this set
    }
  }
  return set;
}

}  // namespace ta::io
