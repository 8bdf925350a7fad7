#pragma once
// How much of a game network is alive: the share of its last hidden layer's ReLU units that are
// active (positive) per input, over boards it may see. A network whose units are nearly all off
// outputs its last bias for most boards, the same values whatever the state and goal (the shipped
// relaxed networks of 60,000 steps: 0.7 to 5% of 64 units per input).
#include "game/game_env.hpp"
#include "dqn/game_inputs.hpp"
#include "nn/network.hpp"

namespace ta::dqn {

// The mean share over `boards` boards, each with every goal image: in dsp and discounted the fixed
// layout's in player-cell order (58: each once), in relaxed seeded random layouts. NaN without a ReLU.
double hidden_activity(nn::Network<float>& net, const GameInputs& inputs, game::Setting setting, int boards = 58, std::uint64_t seed = 12345);

}  // namespace ta::dqn
