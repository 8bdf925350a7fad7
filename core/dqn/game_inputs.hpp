#pragma once
// The networks' inputs for the game: NCHW float32, value = byte / 255, channels 0-2 the
// observation and 3-5 the goal image. On the fixed layout every observation is one of the 58
// boards (the player's cell), converted once; other layouts are painted when asked.
#include <vector>

#include "game/game_oracle.hpp"
#include "nn/tensor.hpp"

namespace ta::dqn {

class GameInputs {
 public:
  explicit GameInputs(int size);
  int size() const { return size_; }
  std::size_t boards() const { return boards_.size(); }  // in the oracle's state order
  // The input of (board, goal object) at batch index n of a (N, 6, size, size) tensor.
  void write(nn::Tensor<float>& batch, int n, std::size_t board, std::size_t goal) const;
  // The same for any layout and objects left (the relaxed game's boards), drawn on the fly.
  void write(nn::Tensor<float>& batch, int n, const game::Layout& layout, const game::ObjectMask& present, std::size_t goal) const;
  nn::Tensor<float> batch(int n) const { return nn::Tensor<float>({n, 6, size_, size_}); }

 private:
  int size_;
  std::vector<std::vector<float>> boards_, goals_;  // CHW, 3 channels each
  game::BoardPainter painter_;
};

// A picture as CHW floats in [0, 1].
std::vector<float> chw_of(const game::Frame& f);

}  // namespace ta::dqn
