#pragma once
// Extended DQN (thesis Algorithm 2) on the object game: a replay buffer, a goal buffer that gains
// every terminal object reached, a target network, ε-greedy GPI action selection
// (argmax_a max_{g in buffer} Q(s, g, a), the goals in one batch), the extended reward r̄_MIN for
// ending at an object other than g, and minibatches of (transition, goal) pairs. step(n) runs n
// environment steps, so a caller can pause, resume or cancel between calls. Deterministic: the
// same seed and thread count give the same weights bit for bit.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "game/game_env.hpp"
#include "dqn/game_inputs.hpp"
#include "game/game_oracle.hpp"
#include "nn/network.hpp"
#include "nn/optim.hpp"
#include "dqn/replay.hpp"

namespace ta::dqn {

struct DqnOptions {
  std::uint64_t seed = 1;
  double lr = 1e-3;
  // The learning rate falls linearly to lr_end over lr_decay_steps environment steps (0: constant),
  // so the last updates stop shaking values that differ by a step's 0.1 between neighbours.
  double lr_end = 1e-4;
  long lr_decay_steps = 30'000;
  int batch = 32;
  int train_every = 1;        // environment steps per update
  int target_every = 500;     // environment steps per copy into the target network
  long replay = 50'000;
  long learning_starts = 500;
  double epsilon_start = 1.0, epsilon_end = 0.1;
  long epsilon_steps = 20'000;  // linear annealing
  int step_limit = 50;          // per episode
  // The bootstrap's discount and the reward for ending at an object other than g (NaN: the
  // setting's γ and the oracle's r̄_MIN, the exact EVF's). Measured on dsp Blue, strided (then compact), seed 1:
  // with γ = 1 and r̄_MIN = -29.4 optimal from 43% of starts after 18,000 steps; with 0.95 and -2
  // (near the authors' 0.99 and -2) 98%, and all 58 from 21,000 steps on. The greedy policies of
  // the two agree: a shorter path to a desired object is worth more under both. Discounted Blue
  // with γ = 0.9: -2 gave 93% at 15,000 steps, the oracle's r̄_MIN = 0 57%.
  double gamma = 0.95;
  double wrong_goal_reward = -2.0;
  bool double_dqn = false;
  // Bootstrapped values clamped to the range every return lies in (value_range). Without it the
  // relaxed game's values ran away: max_b over noisy Q' adds a bias that 1 / (1 - γ) = 20 steps of
  // bootstrapping multiply (strided, then compact, Blue, 10,000 steps: Q̄ 4.2-4.5 where no return exceeds 2).
  bool clip_values = false;
  // The share of each minibatch drawn from the terminal transitions alone (they hold every reward
  // that differs between tasks; uniform draws found one that ended at a given object about once in
  // 20 updates, and Purple's network then never learned that the purple square pays: 52% of
  // starts). 0: uniform over the whole replay, as Algorithm 2 is printed.
  double terminal_share = 0.25;  // targets r + γ Q'(s', g, argmax_b Q(s', g, b)) (van Hasselt et al. 2016)
  // The goals the minibatches and GPI range over: the ones reached so far (Algorithm 2's goal
  // buffer), or all six objects from the first step. In the relaxed game a task's undesired objects
  // never end an episode, so its buffer never gains them and its network's values for them stay
  // untrained; yet composition asks every network about every goal (Blue | Purple takes the max of
  // Blue's and Purple's values at the purple goals). Knowing the six goals (they are the same images
  // in every layout) trains those values too: ending at a desired object other than g pays r̄_MIN.
  bool all_goals = false;
  // Relaxed game, measured on Blue (compact, gamma 0.9, r̄_MIN -1, batch 64, ε = 1, an update every
  // 16 steps, seed 1): Algorithm 2's one move a transition stayed at the fixed-direction level
  // (about 10% success) through 10,000 to 17,500 updates with or without near_share; with all_moves and
  // near_share 0.25 (terminal_share 0) 95% after 15,000 updates (13 minutes). See docs/notes/relaxed-record.md.
  // The share of each minibatch drawn from transitions that start next to an object an episode
  // ended at, with that object as the goal: TD values nothing until it has valued the step onto
  // the goal, and uniform draws rarely show it beside the other moves from the same cell.
  double near_share = 0;
  // Relaxed: targets for all four moves of each drawn state, their outcomes from the game's rules
  // on the replay's symbolic board (game::relaxed_move), not only for the move taken: beyond
  // Algorithm 2 (a model of the moves), and what lets the network compare the moves of a state.
  bool all_moves = false;
  // Steps per bootstrap (n-step returns, Sutton & Barto 7.1): the target sums n rewards before
  // Q' (fewer when the episode ends first), so a goal's value travels n cells per target copy.
  int n_step = 1;
  // The CPU defaults for a setting: discounted bootstraps with its own γ = 0.9; relaxed knows all goals. Measured (dsp,
  // strided, then compact, seed 1, 40,000 steps): with lr 1e-3 throughout Blue's greedy policy was optimal from
  // 98% of starts at 39,000 steps and 79% at 40,000; decaying to 1e-4 kept it at 100% from 27,000.
  static DqnOptions cpu(game::Setting setting);
  static DqnOptions thesis();
  // The relaxed game's recipe, the shipped relaxed networks' (docs/networks.md): all-move targets,
  // near draws, double DQN with clipped values, γ 0.9, r̄_MIN -0.5, batch 64 every 16 steps, ε = 1
  // throughout, the learning rate decaying from 1e-3 to 1e-4 over lr_decay_steps.
  static DqnOptions relaxed(long lr_decay_steps);
};

// The rewards a learner with `opt` learns values in: the setting's, with the bootstrap's γ and the
// wrong-goal reward (what ExtendedDqn::value_spec returns, without building a learner).
RewardSpec value_spec_of(game::Setting setting, const DqnOptions& opt);

// The smallest and largest return an episode can earn under `r` (Q̄ of every state, goal and
// action lies between): Σ_{t<k} γ^t r_step + γ^k r_end = (1 - γ^k) r_step / (1 - γ) + γ^k r_end is
// a mixture of r_step / (1 - γ) (never ending) and a terminal reward r_end (r_U, r_∅ or r̄_MIN);
// with γ = 1 a negative step reward has no lower bound (-infinity).
std::pair<double, double> value_range(const RewardSpec& r);

// What each move from board s does for goal g under the relaxed rules (game::relaxed_move): the
// board it leads to, and the reward when it ends the episode (r_U at g, r̄_MIN at another desired
// object), else NaN (the target bootstraps from the board).
struct MoveOutcome {
  BoardState next;
  float ending;
};
std::vector<MoveOutcome> relaxed_outcomes(const BoardState& s, std::size_t goal, const GoalSet& task, const RewardSpec& values);

// The bootstrapped values max_b Q'(s', g, b), one per row of q_target (rows: boards, columns:
// moves): b is picked on `chooser`'s row when given (double DQN: the online network's outputs),
// else on q_target's own; clamped to `clip` when given (clip_values).
std::vector<float> bootstrap_values(const nn::Tensor<float>& q_target, const nn::Tensor<float>* chooser, const std::optional<std::pair<double, double>>& clip);

struct DqnProgress {
  long steps = 0, episodes = 0, updates = 0;
  double last_loss = 0;
  bool diverged = false;  // a NaN or infinity in a loss
};

// What a minibatch update keeps of its pictures: the activations of the forward pass and their
// gradients, about twice a picture's activation bytes each (measured: thesis 1.5 MB, compact 0.26 MB
// a (transition, goal) pair). A batch beyond kMaxMinibatchBytes is refused before training.
inline constexpr double kMaxMinibatchBytes = 2e9;
double minibatch_bytes(const nn::Network<float>& net, int batch);

class ExtendedDqn {
 public:
  // The task's desired objects; the architecture's input size sets the pictures' size.
  ExtendedDqn(game::Setting setting, GoalSet task, nn::Architecture arch, DqnOptions opt = {});
  game::Setting setting() const { return setting_; }
  DqnProgress step(long n);
  const DqnProgress& progress() const { return progress_; }
  nn::Network<float>& network() { return online_; }
  const GameInputs& inputs() const { return inputs_; }
  const std::vector<bool>& goals_seen() const { return seen_; }
  const Ring& near_replay() const { return near_; }  // the transitions near_share draws from
  double epsilon() const;
  double learning_rate() const;
  // The rewards the network's values are in: the setting's, with the bootstrap's γ and the
  // wrong-goal reward as r̄_MIN (what Q̄_INF and the values' exact oracle use).
  const RewardSpec& value_spec() const { return value_spec_; }
  // One minibatch update (Algorithm 2's inner loop); step() calls it every train_every steps.
  void train_batch();
  // The GPI action argmax_a max_{g in the goal buffer} Q(s, g, a) (-1 while the buffer is empty).
  int greedy_action(const BoardState& s);
  int greedy_action(std::size_t board);  // a fixed-layout board

 private:
  BoardState board_state() const;  // the environment's, now
  void write(nn::Tensor<float>& batch, int n, const BoardState& s, std::size_t goal) const;
  int act(const BoardState& s);
  std::vector<std::size_t> buffered_goals() const;
  void add(const Transition& t);
  // max_b Q'(s', g, b) for each of the boards (double and clipped as the options say).
  std::vector<float> bootstrap(const nn::Tensor<float>& next);
  // Fill the minibatch's targets (the online network's outputs where there is none); return the
  // online network's outputs on the minibatch, its last forward pass (for backward).
  const nn::Tensor<float>& taken_move_targets(const std::vector<const Transition*>& picked, const std::vector<std::size_t>& goal, nn::Tensor<float>& target);
  const nn::Tensor<float>& all_move_targets(const std::vector<const Transition*>& picked, const std::vector<std::size_t>& goal, nn::Tensor<float>& target);

  game::Setting setting_;
  GoalSet task_;
  DqnOptions opt_;
  std::unique_ptr<game::GameOracle> oracle_;  // the fixed layout's board indices (dsp, discounted)
  GameInputs inputs_;
  game::GameEnv env_;
  nn::Network<float> online_, target_;
  std::unique_ptr<nn::Adam<float>> adam_;
  nn::Tensor<float> now_, next_, select_;  // the batches' inputs, kept to spare an allocation per update
  Ring replay_, terminal_, near_;
  std::vector<bool> seen_, ended_;  // the goal buffer; the objects an episode ended at
  Rng rng_;
  DqnProgress progress_;
  bool episode_open_ = false;
  RewardSpec value_spec_;
  std::pair<double, double> bounds_;  // value_range(value_spec_)
  NStepWindow window_;  // after value_spec_: it discounts with its γ
};

}  // namespace ta::dqn
