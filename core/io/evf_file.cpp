#include "io/evf_file.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/json_fields.hpp"
#include "algebra/map_tasks.hpp"
#include "io/npz.hpp"

namespace ta::io {

namespace {

NpyArray evf_array(const Evf& e) { return NpyArray::f8({e.states, e.goals, kActions}, e.q); }

}  // namespace

void save_evf_model(const std::string& path, const EvfModel& m) {
  const GridDomain domain(parse_map(m.map_text, path));
  if (m.q.states != domain.state_count() || m.q.goals != domain.goal_count())
    throw std::invalid_argument("the EVF does not fit the map it is saved with");
  nlohmann::ordered_json meta;
  meta["format_version"] = kModelFormatVersion;
  meta["map_text"] = m.map_text;
  meta["task_name"] = m.task_name;
  meta["task"] = m.task;
  meta["class"] = class_name(m.spec.task_class);
  meta["constants"] = {{"step_reward", m.spec.step_reward}, {"r_empty", m.spec.r_empty}, {"r_full", m.spec.r_full},
                       {"gamma", m.spec.gamma}, {"rbar_min", m.spec.rbar_min}, {"diameter", m.spec.diameter}};
  meta["learner"] = m.learner;
  meta["seed"] = m.seed;
  meta["samples"] = m.samples;
  meta["layout"] = "Q[state, goal, action]; states are the free cells in row-major order (see cells), goals in the map's "
                   "row-major well order (see goals), actions UP RIGHT DOWN LEFT STAY";
  NpzArchive a;
  a["Q"] = evf_array(m.q);
  if (m.sup) a["Q_sup"] = evf_array(*m.sup);
  if (m.inf) a["Q_inf"] = evf_array(*m.inf);
  std::vector<std::int64_t> cells, goals;
  for (std::size_t s = 0; s < domain.state_count(); ++s) {
    cells.push_back(domain.cell_of(s).row);
    cells.push_back(domain.cell_of(s).col);
  }
  for (const Cell g : domain.map().goals) {
    goals.push_back(g.row);
    goals.push_back(g.col);
  }
  std::vector<bool> walls;
  for (int r = 0; r < domain.map().rows; ++r)
    for (int c = 0; c < domain.map().cols; ++c) walls.push_back(domain.map().is_wall(r, c));
  a["cells"] = NpyArray::i8({domain.state_count(), 2}, cells);
  a["goals"] = NpyArray::i8({domain.goal_count(), 2}, goals);
  a["walls"] = NpyArray::b1({static_cast<std::size_t>(domain.map().rows), static_cast<std::size_t>(domain.map().cols)}, walls);
  a["meta"] = NpyArray::unicode(meta.dump());
  write_file_atomically(path, encode_npz(a));
}

namespace {

// The constants a map and class allow (the learners' and the solver's assumptions): DSP steps cost,
// a desired goal pays at least an undesired one, and the diameter is the map's own (it sets r̄_MIN);
// discounted tasks pay only at goals, with γ < 1. Empty when they fit.
std::string constants_problem(const RewardSpec& k, const GridMap& map) {
  for (double v : {k.step_reward, k.r_empty, k.r_full, k.gamma, k.rbar_min})
    if (!std::isfinite(v) || std::abs(v) > 1e6) return "a constant is not a finite number of at most 1e6 in size";
  if (!(k.r_empty <= k.r_full)) return "r_empty " + std::to_string(k.r_empty) + " exceeds r_full " + std::to_string(k.r_full);
  if (k.task_class == TaskClass::Dsp) {
    if (!(k.step_reward < 0)) return "a DSP step reward must be negative, got " + std::to_string(k.step_reward);
    if (k.gamma != 1) return "DSP tasks are undiscounted (gamma 1), got " + std::to_string(k.gamma);
    if (k.diameter < 0 || k.diameter > static_cast<int>(kMaxMapStates)) return "diameter " + std::to_string(k.diameter) + " is impossible";
    const int diameter = GridDomain(map).diameter();
    if (k.diameter != diameter) return "diameter " + std::to_string(k.diameter) + ", the map's is " + std::to_string(diameter);
    if (k.rbar_min != RewardSpec::dsp(diameter, k.step_reward, k.r_empty, k.r_full).rbar_min) return "rbar_min does not follow from the others";
  } else {
    if (k.step_reward != 0 || k.r_empty != 0) return "discounted tasks reward goals only (step 0, r_empty 0)";
    if (!(k.gamma > 0 && k.gamma < 1)) return "a discounted task needs 0 < gamma < 1, got " + std::to_string(k.gamma);
    if (!(k.r_full > 0)) return "a discounted task's r_full must be positive";
    if (k.rbar_min != RewardSpec::discounted(k.gamma, k.r_full).rbar_min) return "rbar_min does not follow from the others";
  }
  return "";
}

// The model's fields from its meta entry (the map, task, learner, seed, samples, class, constants).
EvfModel model_from_meta(const NpyArray& entry, const std::string& path) {
  EvfModel m;
  nlohmann::json meta;
  try {
    meta = parse_meta_json(entry.as_unicode());
    if (json_integer(meta, "format_version", 0, 1'000'000, "meta") != kModelFormatVersion)
      throw ModelFileError(path, "format version " + meta.at("format_version").dump() + ", this build reads version " + std::to_string(kModelFormatVersion));
    m.map_text = meta.at("map_text").get<std::string>();
    m.task_name = meta.at("task_name").get<std::string>();
    m.task = meta.at("task").get<std::string>();
    m.learner = meta.at("learner").get<std::string>();
    m.seed = json_seed(meta, "seed", "meta");
    m.samples = json_integer(meta, "samples", 0, std::numeric_limits<long>::max(), "meta");
    const auto cls = parse_class(meta.at("class").get<std::string>());
    if (!cls) throw ModelFileError(path, "unknown task class " + meta.at("class").dump());
    const auto& k = meta.at("constants");
    const double big = 1e6;
    m.spec = RewardSpec{*cls, json_number(k, "step_reward", -big, big, "constants"), json_number(k, "r_empty", -big, big, "constants"), json_number(k, "r_full", -big, big, "constants"),
                        json_number(k, "gamma", 0, 1, "constants"), json_number(k, "rbar_min", -1e12, big, "constants"),
                        static_cast<int>(json_integer(k, "diameter", 0, static_cast<std::int64_t>(kMaxMapStates), "constants"))};
  } catch (const nlohmann::json::exception& e) {
    throw ModelFileError(path, std::string("bad meta entry: ") + e.what());
  } catch (const ModelFileError&) {
    throw;
  } catch (const std::runtime_error& e) {  // NpzError and the field readers'
    throw ModelFileError(path, std::string("bad meta entry: ") + e.what());
  }
  return m;
}

}  // namespace

EvfModel load_evf_model(const std::string& path) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = read_file(path);
  } catch (const FileError& e) {
    throw ModelFileError(path, e.reason());
  }
  return parse_evf_model(bytes, path);
}

EvfModel parse_evf_model(const std::vector<std::uint8_t>& bytes, const std::string& path) {
  // the meta first (its map sets every other entry's size), then only what the map needs
  NpzArchive a;
  try {
    a = decode_npz(bytes, {{"meta", npy_bytes(kMaxMapFileBytes + (1u << 20), 4)}});
  } catch (const NpzError& e) {
    throw ModelFileError(path, e.what());
  }
  auto entry = [&](const char* name) -> const NpyArray& {
    auto it = a.find(name);
    if (it == a.end()) throw ModelFileError(path, std::string("missing entry '") + name + "'; is this a taskalgebra model?");
    return it->second;
  };
  EvfModel m = model_from_meta(entry("meta"), path);
  if (!is_valid_task_name(m.task_name)) throw ModelFileError(path, "task name '" + m.task_name + "' is not a valid name");
  GridMap map;
  try {
    map = parse_map(m.map_text, path + " (meta.map_text)");
  } catch (const MapError& e) {
    throw ModelFileError(path, std::string("its map does not load: ") + e.what());
  }
  try {
    MapTasks(map, m.spec).parse(m.task);
  } catch (const ExprError& e) {
    throw ModelFileError(path, "its meta field 'task' ('" + m.task.substr(0, 80) + (m.task.size() > 80 ? "...'" : "'") + ") does not read over its map's tasks: " + e.what());
  }
  // the free cells in row-major order, as GridDomain numbers its states (no domain is built: its
  // breadth-first searches would run before the shapes are checked)
  std::vector<Cell> free_cells;
  for (int r = 0; r < map.rows; ++r)
    for (int c = 0; c < map.cols; ++c)
      if (!map.is_wall(r, c)) free_cells.push_back({r, c});
  const std::size_t S = free_cells.size(), G = map.goals.size();
  try {
    const std::size_t evf = npy_bytes(S * G * kActions, 8);
    for (auto& [name, x] : decode_npz(bytes, {{"Q", evf}, {"Q_sup", evf}, {"Q_inf", evf}, {"cells", npy_bytes(2 * S, 8)}, {"goals", npy_bytes(2 * G, 8)}}))
      a.emplace(name, std::move(x));
  } catch (const NpzError& e) {
    throw ModelFileError(path, e.what());
  }
  auto load_evf = [&](const NpyArray& x, const char* name) {
    if (x.descr != "<f8") throw ModelFileError(path, std::string(name) + " must be float64, found '" + x.descr + "'");
    if (x.shape != std::vector<std::size_t>{S, G, kActions})
      throw ModelFileError(path, std::string(name) + " has the wrong shape for its map (expected [" + std::to_string(S) + ", " + std::to_string(G) + ", 5])");
    Evf e(S, G);
    e.q = x.as_f8();
    for (double v : e.q)
      if (!std::isfinite(v)) throw ModelFileError(path, std::string(name) + " holds a NaN or infinite value");
    return e;
  };
  m.q = load_evf(entry("Q"), "Q");
  if (a.count("Q_sup")) m.sup = load_evf(a.at("Q_sup"), "Q_sup");
  if (a.count("Q_inf")) m.inf = load_evf(a.at("Q_inf"), "Q_inf");
  try {
    const auto cells = entry("cells").as_i8();
    const auto goals = entry("goals").as_i8();
    if (cells.size() != 2 * S || goals.size() != 2 * G) throw ModelFileError(path, "cells or goals do not match the map");
    for (std::size_t s = 0; s < S; ++s)
      if (cells[2 * s] != free_cells[s].row || cells[2 * s + 1] != free_cells[s].col) throw ModelFileError(path, "cells do not match the map");
    for (std::size_t g = 0; g < G; ++g)
      if (goals[2 * g] != map.goals[g].row || goals[2 * g + 1] != map.goals[g].col) throw ModelFileError(path, "goals do not match the map");
  } catch (const NpzError& e) {
    throw ModelFileError(path, e.what());
  }
  if (const std::string why = constants_problem(m.spec, map); !why.empty()) throw ModelFileError(path, "its reward constants do not fit its map and class: " + why);
  return m;
}

}  // namespace ta::io
