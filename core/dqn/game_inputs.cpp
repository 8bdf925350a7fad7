#include "dqn/game_inputs.hpp"

#include <algorithm>

namespace ta::dqn {

std::vector<float> chw_of(const game::Frame& f) {
  const std::size_t plane = static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height);
  std::vector<float> out(3 * plane);
  for (std::size_t i = 0; i < plane; ++i)
    for (std::size_t c = 0; c < 3; ++c) out[c * plane + i] = static_cast<float>(f.rgb[i * 3 + c]) / 255.0f;
  return out;
}

GameInputs::GameInputs(int size) : size_(size), painter_(size) {
  const game::FrameCache cache(size);
  for (const Cell c : game::free_cells()) boards_.push_back(chw_of(cache.board(c)));  // row-major: the oracle's state order
  for (std::size_t o = 0; o < game::kObjects; ++o) goals_.push_back(chw_of(cache.goal(o)));
}

void GameInputs::write(nn::Tensor<float>& batch, int n, std::size_t board, std::size_t goal) const {
  const std::size_t per = 3 * static_cast<std::size_t>(size_) * static_cast<std::size_t>(size_);
  float* dst = batch.data.data() + static_cast<std::size_t>(n) * 2 * per;
  std::copy(boards_.at(board).begin(), boards_[board].end(), dst);
  std::copy(goals_.at(goal).begin(), goals_[goal].end(), dst + per);
}

}  // namespace ta::dqn

namespace ta::dqn {

void GameInputs::write(nn::Tensor<float>& batch, int n, const game::Layout& layout, const game::ObjectMask& present, std::size_t goal) const {
  const std::size_t per = 3 * static_cast<std::size_t>(size_) * static_cast<std::size_t>(size_);
  float* dst = batch.data.data() + static_cast<std::size_t>(n) * 2 * per;
  painter_.paint(layout, present, dst);
  std::copy(goals_.at(goal).begin(), goals_[goal].end(), dst + per);
}

}  // namespace ta::dqn
