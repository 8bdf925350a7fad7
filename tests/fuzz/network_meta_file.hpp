#pragma once
// A saved network's bytes with a given meta text and the tensors of the corpus's tiny network
// (conv1 2@4x4/4 on 6 x 10 x 10, linear1 8 -> 5): what the network-meta fuzzer and the GCC unit
// test feed parse_network, so a meta whose architecture does not fit its tensors is exercised too.
#include <cstdint>
#include <string>
#include <vector>

#include "io/npz.hpp"

namespace ta::fuzz {

inline std::vector<std::uint8_t> network_file_with_meta(const std::string& meta) {
  io::NpzArchive a;
  a["meta"] = io::NpyArray::unicode(meta);
  a["conv1.weight"] = io::NpyArray::f4({2, 6, 4, 4}, std::vector<float>(2 * 6 * 16, 0.01f));
  a["conv1.bias"] = io::NpyArray::f4({2}, {0.0f, 0.1f});
  a["linear1.weight"] = io::NpyArray::f4({5, 8}, std::vector<float>(40, -0.02f));
  a["linear1.bias"] = io::NpyArray::f4({5}, std::vector<float>(5, 0.0f));
  return io::encode_npz(a);
}

// The tiny network's own meta (it loads).
inline const char* const kTinyNetworkMeta =
    R"({"format_version": 1, "setting": "dsp", "task": "Blue", "learner": "dqn", "seed": 1, "steps": 0, )"
    R"("input": {"channels": 6, "height": 10, "width": 10, "scale": 0.00392156862745098}, "architecture_name": "tiny", )"
    R"("architecture": [{"name": "conv1", "type": "conv2d", "in": 6, "out": 2, "kernel": 4, "stride": 4, "padding": 0}, {"type": "relu"}, )"
    R"({"type": "flatten"}, {"name": "linear1", "type": "linear", "in": 8, "out": 5}], "log": [[0, 0.5]], "values": {"gamma": 0.95, "wrong_goal_reward": -2.0}})";

}  // namespace ta::fuzz
