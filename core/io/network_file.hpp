#pragma once
// Saved game networks (.npz), readable by numpy.load(..., allow_pickle=False) and by PyTorch:
//   one float32 entry per tensor under its state_dict name and layout ("conv1.weight"
//   [out, in, kh, kw], "linear1.weight" [out, in], "conv1.bias" [out], ...), and
//   meta  a JSON string: format_version, setting, task (its expression), learner "dqn", seed,
//         steps, input {"channels", "height", "width", "scale": 1/255}, architecture (the layers
//         in order: {"name", "type": "conv2d", "in", "out", "kernel", "stride", "padding"},
//         {"type": "relu"}, {"type": "flatten"}, {"name", "type": "linear", "in", "out"}), and
//         log (optional: the training's [steps, optimal_fraction] pairs), values (optional: the
//         rewards the outputs are in, {"gamma", "wrong_goal_reward"}: the training's bootstrap
//         discount and its reward for ending at another object), command (optional: how it was
//         made, to train it again), goals (optional, default all six: the goal objects the
//         network was trained on, its goal buffer at the end).
// nn.Sequential built from `architecture` and loaded with these tensors gives the same outputs
// (inputs NCHW, channels 0-2 the observation and 3-5 the goal, flattening in C, H, W order).
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "nn/network.hpp"

namespace ta::io {

inline constexpr int kNetworkFormatVersion = 1;
inline constexpr long kMaxNetworkWeights = 50'000'000;  // 200 MB of float32; the thesis network has 1.7 M
// One picture's cost through a loaded network: beyond these, evaluating a board costs seconds and
// gigabytes (the thesis network: 11 M multiply-adds and 1.2 MB of activations a picture).
inline constexpr double kMaxMultiplyAdds = 100e6;
inline constexpr double kMaxActivationBytes = 16e6;

class NetworkFileError : public std::runtime_error {
 public:
  NetworkFileError(const std::string& path, const std::string& what) : std::runtime_error(path + ": " + what) {}
};

struct NetworkMeta {
  std::string setting;  // dsp, discounted or relaxed
  std::string task;     // the expression over Blue, Purple, Beige, Square, Circle (SUP: "1")
  std::string learner = "dqn";
  std::uint64_t seed = 0;
  long steps = 0;
  std::vector<std::pair<long, double>> log;  // (steps, optimal_fraction) during training
  std::optional<double> gamma, wrong_goal_reward;  // the values' rewards, when known
  std::string command;
  std::vector<bool> goals = std::vector<bool>(6, true);  // per object: in the network's goal buffer
};

struct SavedNetwork {
  NetworkMeta meta;
  nn::Network<float> network;
};

// Atomic: a temporary file, then a rename.
void save_network(const std::string& path, const nn::Network<float>& net, const NetworkMeta& meta);
// Checks the meta (setting, a task that parses over the game's names, finite values' rewards),
// the architecture (layer types and sizes, that they chain), every tensor's
// dtype, shape and finiteness, and that nothing else is in the file; throws NetworkFileError
// naming the problem.
SavedNetwork load_network(const std::string& path);
// The same from a file's bytes (`path` names it in messages).
SavedNetwork parse_network(const std::vector<std::uint8_t>& bytes, const std::string& path);
// A .npz that is meant as a network (a meta and no tabular "Q"), whether or not it loads; false
// for a tabular EVF model and for what cannot be read as a .npz at all.
bool is_network_file(const std::string& path);

}  // namespace ta::io
