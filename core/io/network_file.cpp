#include "io/network_file.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "game/game_env.hpp"
#include "io/json_fields.hpp"
#include "io/npz.hpp"
#include "game/objects.hpp"
#include "support/numbers_text.hpp"

namespace ta::io {
namespace {

nlohmann::ordered_json layer_json(const nn::LayerSpec& l) {
  nlohmann::ordered_json j;
  if (!l.name.empty()) j["name"] = l.name;
  j["type"] = l.type;
  if (l.type == "conv2d") {
    j["in"] = l.in;
    j["out"] = l.out;
    j["kernel"] = l.kernel;
    j["stride"] = l.stride;
    j["padding"] = l.padding;
  } else if (l.type == "linear") {
    j["in"] = l.in;
    j["out"] = l.out;
  }
  return j;
}

// A size field of a layer: an integer in [lo, hi].
int size_field(const nlohmann::json& j, const char* key, int lo, int hi, const std::string& where) { return static_cast<int>(json_integer(j, key, lo, hi, where)); }

nn::LayerSpec layer_from(const nlohmann::json& j, std::size_t index) {
  const std::string where = "architecture layer " + std::to_string(index);
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) throw std::runtime_error(where + " needs a 'type'");
  nn::LayerSpec l{j["type"].get<std::string>(), "", 0, 0, 0, 1, 0};
  if (l.type == "relu" || l.type == "flatten") return l;
  if (l.type != "conv2d" && l.type != "linear") throw std::runtime_error(where + ": unknown type '" + l.type + "' (conv2d, linear, relu, flatten)");
  if (!j.contains("name") || !j["name"].is_string() || j["name"].get<std::string>().empty()) throw std::runtime_error(where + " needs a 'name'");
  l.name = j["name"].get<std::string>();
  l.in = size_field(j, "in", 1, 1 << 20, where);
  l.out = size_field(j, "out", 1, 1 << 16, where);
  if (l.type == "conv2d") {
    l.kernel = size_field(j, "kernel", 1, 64, where);
    l.stride = size_field(j, "stride", 1, 64, where);
    l.padding = size_field(j, "padding", 0, 64, where);
  }
  return l;
}

// The meta's goal list: object names, each once (none: a training that never reached an object).
std::vector<bool> goals_from(const nlohmann::json& list) {
  if (!list.is_array() || list.size() > game::kObjects) throw std::runtime_error("'goals' must list at most 6 objects (" + game::object_names() + ")");
  std::vector<bool> goals(game::kObjects, false);
  for (const auto& name : list) {
    const auto o = name.is_string() ? game::parse_object(name.get<std::string>()) : std::nullopt;
    if (!o) throw std::runtime_error("'goals' holds " + (name.is_string() ? "'" + printable(name.get<std::string>()) + "'" : std::string("a ") + name.type_name()) + ", not an object (" + game::object_names() + ")");
    if (goals[*o]) throw std::runtime_error("'goals' lists " + game::object_name(*o) + " twice");
    goals[*o] = true;
  }
  return goals;
}

}  // namespace

void save_network(const std::string& path, const nn::Network<float>& net, const NetworkMeta& m) {
  NpzArchive a;
  for (const auto* p : net.parameters()) {
    std::vector<std::size_t> shape;
    for (int d : p->value.shape) shape.push_back(static_cast<std::size_t>(d));
    a[p->name] = NpyArray::f4(shape, std::vector<float>(p->value.data.begin(), p->value.data.end()));
  }
  const nn::Architecture& arch = net.architecture();
  nlohmann::ordered_json meta;
  meta["format_version"] = kNetworkFormatVersion;
  meta["setting"] = m.setting;
  meta["task"] = m.task;
  meta["learner"] = m.learner;
  meta["seed"] = m.seed;
  meta["steps"] = m.steps;
  meta["input"] = {{"channels", arch.input[0]}, {"height", arch.input[1]}, {"width", arch.input[2]}, {"scale", 1.0 / 255.0}};
  meta["architecture_name"] = arch.name;
  meta["architecture"] = nlohmann::json::array();
  for (const auto& l : arch.layers) meta["architecture"].push_back(layer_json(l));
  meta["log"] = nlohmann::json::array();
  for (const auto& [steps, fraction] : m.log) meta["log"].push_back({steps, fraction});
  if (m.gamma && m.wrong_goal_reward) meta["values"] = {{"gamma", *m.gamma}, {"wrong_goal_reward", *m.wrong_goal_reward}};
  if (!m.command.empty()) meta["command"] = m.command;
  meta["goals"] = nlohmann::json::array();
  for (std::size_t o = 0; o < m.goals.size(); ++o)
    if (m.goals[o]) meta["goals"].push_back(game::object_name(o));
  a["meta"] = NpyArray::unicode(meta.dump());
  write_file_atomically(path, encode_npz(a));
}

SavedNetwork load_network(const std::string& path) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = read_file(path);
  } catch (const FileError& e) {
    throw NetworkFileError(path, e.reason());
  }
  return parse_network(bytes, path);
}

bool is_network_file(const std::string& path) {
  try {
    const std::vector<std::string> members = npz_file_members(path);
    auto has = [&](const char* name) { return std::find(members.begin(), members.end(), name) != members.end(); };
    return has("meta") && !has("Q");
  } catch (const std::exception&) {
    return false;
  }
}

// The network a meta's input and architecture describe, its weights bounded before they are
// allocated. Built on its own, never inside an aggregate initialiser: a constructor that threw
// there made GCC 12 destroy a member twice (a double free on layers that do not chain).
nn::Network<float> network_of(const nlohmann::json& meta) {
  if (!meta.contains("input") || !meta["input"].is_object()) throw std::runtime_error("meta needs the object 'input'");
  const auto& input = meta.at("input");
  nn::Architecture arch{meta.value("architecture_name", std::string("custom")),
                        {size_field(input, "channels", 1, 64, "input"), size_field(input, "height", 1, 1024, "input"), size_field(input, "width", 1, 1024, "input")},
                        {}};
  // the game draws a board and a goal, 3 colour channels each, as square pictures of 10 to 1024 pixels
  if (arch.input[0] != 6 || arch.input[1] != arch.input[2] || arch.input[1] < 10)
    throw std::runtime_error("meta 'input': a game network takes 6 x S x S pictures (the board's and the goal's colours, S from 10 to 1024), not " +
                             std::to_string(arch.input[0]) + " x " + std::to_string(arch.input[1]) + " x " + std::to_string(arch.input[2]));
  if (!meta.contains("architecture") || !meta["architecture"].is_array() || meta["architecture"].size() > 64) throw std::runtime_error("'architecture' must be a list of at most 64 layers");
  for (std::size_t i = 0; i < meta["architecture"].size(); ++i) arch.layers.push_back(layer_from(meta["architecture"][i], i));
  // the weights are allocated from the architecture before the tensors are read: bound them
  double weights = 0;
  for (const auto& l : arch.layers) weights += (static_cast<double>(l.in) * l.kernel * l.kernel * (l.type == "conv2d") + l.in * (l.type == "linear") + 1) * l.out;
  if (weights > kMaxNetworkWeights)
    throw std::runtime_error("the architecture has " + std::to_string(static_cast<long long>(weights)) + " weights, more than the limit of " + std::to_string(kMaxNetworkWeights));
  std::optional<nn::Network<float>> net;
  try {
    net.emplace(arch);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("meta 'architecture': ") + e.what());
  }
  if (net->multiply_adds() > kMaxMultiplyAdds)
    throw std::runtime_error("meta 'architecture': " + millions(net->multiply_adds()) + " multiply-adds a picture, more than the limit of " + millions(kMaxMultiplyAdds));
  if (net->activation_bytes() > kMaxActivationBytes)
    throw std::runtime_error("meta 'architecture' and 'input': " + millions(net->activation_bytes()) + "B of activations a picture, more than the limit of " +
                             millions(kMaxActivationBytes) + "B");
  return std::move(*net);
}

SavedNetwork parse_network(const std::vector<std::uint8_t>& bytes, const std::string& path) {
  try {
    // the meta first (its architecture sets every tensor's size), then only those tensors
    NpzArchive a = decode_npz(bytes, {{"meta", npy_bytes(4u << 20, 4)}});
    if (!a.count("meta")) throw std::runtime_error("no 'meta' entry: not a saved network");
    const nlohmann::json meta = parse_meta_json(a.at("meta").as_unicode());
    if (meta.is_object() && meta.contains("map_text") && !meta.contains("setting"))
      throw std::runtime_error("this is an EVF model of a gridworld map (from learn or the app's map), not a network of the object game: "
                               "load it with compose --load, or File > Open models in the app's map");
    if (!meta.is_object() || json_integer(meta, "format_version", 0, 1'000'000, "meta") != kNetworkFormatVersion)
      throw std::runtime_error("format_version must be " + std::to_string(kNetworkFormatVersion));
    for (const char* key : {"setting", "task", "learner"})
      if (!meta.contains(key) || !meta[key].is_string()) throw std::runtime_error(std::string("meta needs the string '") + key + "'");
    if (!game::parse_setting(meta["setting"].get<std::string>())) throw std::runtime_error("unknown setting '" + meta["setting"].get<std::string>() + "' (dsp, discounted, relaxed)");
    try {
      game::parse_game_task(meta["task"].get<std::string>());
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("the meta's task does not parse: ") + e.what());
    }
    nn::Network<float> network = network_of(meta);  // before the aggregate, never inside it (above)
    SavedNetwork out{{meta["setting"].get<std::string>(), meta["task"].get<std::string>(), meta["learner"].get<std::string>(),
                      meta.contains("seed") ? json_seed(meta, "seed", "meta") : 0, meta.contains("steps") ? json_integer(meta, "steps", 0, 1'000'000'000'000, "meta") : 0L,
                      {}, {}, {}, {}},
                     std::move(network)};
    if (meta.contains("log") && meta["log"].is_array())
      for (const auto& e : meta["log"])
        if (e.is_array() && e.size() == 2) {
          const nlohmann::json entry{{"steps", e[0]}, {"fraction", e[1]}};
          out.meta.log.push_back({json_integer(entry, "steps", 0, 1'000'000'000'000, "a log entry"), json_number(entry, "fraction", 0, 1, "a log entry")});
        }
    if (meta.contains("values")) {
      const auto& v = meta["values"];
      const bool ok = v.is_object() && v.contains("gamma") && v["gamma"].is_number() && v.contains("wrong_goal_reward") && v["wrong_goal_reward"].is_number();
      const double g = ok ? v["gamma"].get<double>() : NAN, w = ok ? v["wrong_goal_reward"].get<double>() : NAN;
      if (!(g > 0 && g <= 1) || !(w <= 0 && w > -1e6)) throw std::runtime_error("'values' needs gamma in (0, 1] and wrong_goal_reward in (-1e6, 0]");
      out.meta.gamma = g;
      out.meta.wrong_goal_reward = w;
    }
    if (meta.contains("command") && meta["command"].is_string()) out.meta.command = meta["command"].get<std::string>();
    if (meta.contains("goals")) out.meta.goals = goals_from(meta["goals"]);
    std::set<std::string> expected{"meta"};
    NpzLimits tensors;
    for (auto* p : out.network.parameters()) tensors[p->name] = npy_bytes(p->value.data.size(), 4);
    for (auto& [name, t] : decode_npz(bytes, tensors)) a.emplace(name, std::move(t));
    for (auto* p : out.network.parameters()) {
      expected.insert(p->name);
      if (!a.count(p->name)) throw std::runtime_error("no tensor '" + p->name + "'");
      const NpyArray& t = a.at(p->name);
      std::vector<std::size_t> want;
      for (int d : p->value.shape) want.push_back(static_cast<std::size_t>(d));
      if (t.shape != want) throw std::runtime_error("'" + p->name + "' has the wrong shape for the architecture (expected " + nn::shape_text(p->value.shape) + ")");
      const std::vector<float> values = t.as_f4();
      p->value.data.assign(values.begin(), values.end());
      for (float v : p->value.data)
        if (!std::isfinite(v)) throw std::runtime_error("'" + p->name + "' holds a NaN or infinity");
    }
    for (const std::string& name : npz_members(bytes))
      if (!expected.count(name)) throw std::runtime_error("unexpected entry '" + printable(name) + "'");
    return out;
  } catch (const NetworkFileError&) {
    throw;
  } catch (const std::exception& e) {
    throw NetworkFileError(path, e.what());
  }
}

}  // namespace ta::io
