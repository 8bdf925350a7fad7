#include "dqn/network_probe.hpp"

#include <cmath>
#include <limits>

#include "game/board.hpp"

namespace ta::dqn {

double hidden_activity(nn::Network<float>& net, const GameInputs& inputs, game::Setting setting, int boards, std::uint64_t seed) {
  const auto& layers = net.architecture().layers;
  std::size_t last = layers.size();
  for (std::size_t i = 0; i < layers.size(); ++i)
    if (layers[i].type == "relu") last = i;
  if (last == layers.size() || boards <= 0) return std::numeric_limits<double>::quiet_NaN();
  const int goals = static_cast<int>(game::kObjects);
  nn::Tensor<float> batch = inputs.batch(boards * goals);
  Rng rng(seed);
  game::ObjectMask all{};
  all.fill(true);
  for (int b = 0; b < boards; ++b) {
    const std::size_t board = static_cast<std::size_t>(b) % inputs.boards();
    const game::Layout layout = setting == game::Setting::Relaxed ? game::random_layout(rng) : game::Layout{};
    for (int g = 0; g < goals; ++g) {
      if (setting == game::Setting::Relaxed) inputs.write(batch, b * goals + g, layout, all, static_cast<std::size_t>(g));
      else inputs.write(batch, b * goals + g, board, static_cast<std::size_t>(g));
    }
  }
  net.infer(batch);
  const nn::Tensor<float>& a = net.activation(last);
  std::size_t active = 0;
  for (const float v : a.data) active += v > 0;
  return static_cast<double>(active) / static_cast<double>(a.data.size());
}

}  // namespace ta::dqn
