#include "dqn/extended_dqn.hpp"

#include <algorithm>
#include <cmath>

#include "dqn/network_algebra.hpp"
#include "nn/threads.hpp"

namespace ta::dqn {

DqnOptions DqnOptions::cpu(game::Setting setting) {
  DqnOptions o;
  if (setting == game::Setting::Discounted) o.gamma = game::rewards_of(setting).gamma;
  o.all_goals = setting == game::Setting::Relaxed;
  return o;
}

DqnOptions DqnOptions::relaxed(long lr_decay_steps) {
  DqnOptions o = cpu(game::Setting::Relaxed);
  o.batch = 64;
  o.clip_values = true;
  o.double_dqn = true;
  o.gamma = 0.9;
  o.wrong_goal_reward = -0.5;  // the exact ceiling of composition: -1 caps Blue ^ Square at a 0.24 gap, -0.5 at 0.07
  o.replay = 200'000;
  o.lr = 1e-3;
  o.lr_end = 1e-4;
  o.lr_decay_steps = lr_decay_steps;
  o.epsilon_end = 1;  // the behaviour stays random: the all-move targets value the moves not taken
  o.train_every = 16;
  o.target_every = 8000;
  o.near_share = 0.25;
  o.terminal_share = 0;
  o.all_moves = true;
  return o;
}

DqnOptions DqnOptions::thesis() {
  DqnOptions o;
  o.lr = 1e-4;
  o.batch = 32;
  o.train_every = 4;
  o.target_every = 1000;
  o.epsilon_end = 0.01;
  o.epsilon_steps = 100'000;
  o.replay = 1'000'000;
  o.learning_starts = 1000;
  o.gamma = std::numeric_limits<double>::quiet_NaN();
  o.wrong_goal_reward = std::numeric_limits<double>::quiet_NaN();
  o.terminal_share = 0;
  o.lr_decay_steps = 0;
  return o;
}

RewardSpec value_spec_of(game::Setting setting, const DqnOptions& opt) {
  RewardSpec r = game::reward_spec_of(setting);
  if (!std::isnan(opt.wrong_goal_reward)) r.rbar_min = opt.wrong_goal_reward;
  if (!std::isnan(opt.gamma)) r.gamma = opt.gamma;
  return r;
}

std::vector<MoveOutcome> relaxed_outcomes(const BoardState& s, std::size_t goal, const GoalSet& task, const RewardSpec& values) {
  std::vector<MoveOutcome> out;
  for (int a = 0; a < static_cast<int>(game::action_count(game::Setting::Relaxed)); ++a) {
    MoveOutcome m{s, std::numeric_limits<float>::quiet_NaN()};
    const int o = game::relaxed_move(m.next.layout, m.next.present, a);
    if (o >= 0 && task.contains(static_cast<std::size_t>(o))) m.ending = static_cast<float>(static_cast<std::size_t>(o) == goal ? values.r_full : values.rbar_min);
    out.push_back(m);
  }
  return out;
}

std::pair<double, double> value_range(const RewardSpec& r) {
  const double forever = r.gamma < 1 ? r.step_reward / (1 - r.gamma) : r.step_reward < 0 ? -std::numeric_limits<double>::infinity() : 0.0;
  return {std::min({forever, r.r_full, r.r_empty, r.rbar_min}), std::max({forever, r.r_full, r.r_empty, r.rbar_min})};
}

double minibatch_bytes(const nn::Network<float>& net, int batch) { return 2.0 * batch * net.activation_bytes(); }

ExtendedDqn::ExtendedDqn(game::Setting setting, GoalSet task, nn::Architecture arch, DqnOptions opt)
    : setting_(setting), task_(std::move(task)), opt_(opt),
      oracle_(setting == game::Setting::Relaxed ? nullptr : std::make_unique<game::GameOracle>(setting)), inputs_(arch.input.at(1)),
      env_(setting, task_, arch.input.at(1), opt.step_limit), online_(arch), target_(arch), seen_(game::kObjects, false), rng_(opt.seed),
      value_spec_(value_spec_of(setting, opt)), bounds_(value_range(value_spec_)), window_(opt.n_step, value_spec_.gamma) {
  if (arch.input[0] != 6 || arch.input[1] != arch.input[2]) throw std::invalid_argument("a game network takes 6 x S x S pictures");
  if (online_.outputs() != static_cast<int>(game::action_count(setting))) throw std::invalid_argument("the network's outputs must be the setting's actions");
  if (opt.batch <= 0 || opt.train_every <= 0 || opt.target_every <= 0 || opt.replay <= 0 || opt.n_step < 1 || opt.n_step > 100) throw std::invalid_argument("DQN sizes must be positive, n-step 1 to 100");
  if (minibatch_bytes(online_, opt.batch) > kMaxMinibatchBytes) throw std::invalid_argument("a minibatch of " + std::to_string(opt.batch) + " pictures needs more memory than the limit");
  if (opt.near_share < 0 || opt.terminal_share < 0 || opt.near_share + opt.terminal_share > 1) throw std::invalid_argument("the terminal and near shares must be at least 0 and sum to at most 1");
  if (opt.all_moves && (setting != game::Setting::Relaxed || opt.n_step != 1)) throw std::invalid_argument("all-move targets are for the relaxed game, with one-step targets");
  Rng init(opt.seed * 7919 + 1);
  online_.init(init);
  target_.copy_weights(online_);
  adam_ = std::make_unique<nn::Adam<float>>(online_.parameters(), opt.lr);
  env_.rng().reseed(opt.seed);
  if (opt.all_goals) seen_.assign(game::kObjects, true);
  ended_.assign(game::kObjects, false);
}

double ExtendedDqn::epsilon() const {
  const double f = std::min(1.0, static_cast<double>(progress_.steps) / static_cast<double>(std::max(1L, opt_.epsilon_steps)));
  return opt_.epsilon_start + f * (opt_.epsilon_end - opt_.epsilon_start);
}

double ExtendedDqn::learning_rate() const {
  if (opt_.lr_decay_steps <= 0) return opt_.lr;
  const double f = std::min(1.0, static_cast<double>(progress_.steps) / static_cast<double>(opt_.lr_decay_steps));
  return opt_.lr + f * (opt_.lr_end - opt_.lr);
}

std::vector<std::size_t> ExtendedDqn::buffered_goals() const {
  std::vector<std::size_t> goals;
  for (std::size_t g = 0; g < game::kObjects; ++g)
    if (seen_[g]) goals.push_back(g);
  return goals;
}

BoardState ExtendedDqn::board_state() const {
  const game::GameState& g = env_.state();
  return {g.layout, g.present, oracle_ ? static_cast<int>(oracle_->state_of(g.layout.player)) : -1};
}

void ExtendedDqn::write(nn::Tensor<float>& batch, int n, const BoardState& s, std::size_t goal) const {
  if (s.board >= 0) inputs_.write(batch, n, static_cast<std::size_t>(s.board), goal);
  else inputs_.write(batch, n, s.layout, s.present, goal);
}

int ExtendedDqn::act(const BoardState& s) {
  // ε-greedy; a random action too while no goal is known
  if (std::none_of(seen_.begin(), seen_.end(), [](bool b) { return b; }) || rng_.uniform() < epsilon())
    return static_cast<int>(rng_.below(static_cast<std::uint64_t>(online_.outputs())));
  return greedy_action(s);
}

int ExtendedDqn::greedy_action(std::size_t board) {
  if (!oracle_) throw std::logic_error("greedy_action(board): no fixed layout in the relaxed game");
  BoardState s{game::fixed_layout(), {}, static_cast<int>(board)};
  s.present.fill(true);
  s.layout.player = game::free_cells().at(board);
  return greedy_action(s);
}

int ExtendedDqn::greedy_action(const BoardState& s) {
  const int actions = online_.outputs();
  const std::vector<std::size_t> goals = buffered_goals();
  if (goals.empty()) return -1;
  // the goals in one batch, then argmax_a max_g Q(s, g, a)
  select_.reshape({static_cast<int>(goals.size()), 6, inputs_.size(), inputs_.size()});
  for (std::size_t i = 0; i < goals.size(); ++i) write(select_, static_cast<int>(i), s, goals[i]);
  const nn::Tensor<float>& q = online_.infer(select_);
  return gpi_action(std::vector<float>(q.data.begin(), q.data.end()), actions, 0, static_cast<int>(goals.size()));
}

DqnProgress ExtendedDqn::step(long n) {
  for (long i = 0; i < n && !progress_.diverged; ++i) {
    if (!episode_open_) {
      env_.reset();
      episode_open_ = true;
    }
    const BoardState now = board_state();
    const int a = act(now);
    const game::GameStep st = env_.step(a);
    if (st.terminated) {  // the goal buffer gains the object
      seen_[static_cast<std::size_t>(env_.state().collected)] = true;
      ended_[static_cast<std::size_t>(env_.state().collected)] = true;
    }
    // after a terminal step `next` is any board (unused)
    for (const Transition& t : window_.step(now, a, st.reward, st.terminated ? now : board_state(), st.terminated, st.truncated, env_.state().collected)) add(t);
    ++progress_.steps;
    if (st.terminated || st.truncated) {
      episode_open_ = false;
      ++progress_.episodes;
    }
    if (progress_.steps >= opt_.learning_starts && progress_.steps % opt_.train_every == 0) train_batch();
    if (progress_.steps % opt_.target_every == 0) target_.copy_weights(online_);
  }
  return progress_;
}

void ExtendedDqn::add(const Transition& t) {
  replay_.add(t, static_cast<std::size_t>(opt_.replay));
  if (t.done) terminal_.add(t, static_cast<std::size_t>(opt_.replay));
  if (opt_.near_share <= 0) return;
  const Cell p = t.now.layout.player;
  for (std::size_t o = 0; o < game::kObjects; ++o) {
    const Cell c = t.now.layout.objects[o];
    if (ended_[o] && t.now.present[o] && std::abs(c.row - p.row) + std::abs(c.col - p.col) == 1) {
      Transition near = t;
      near.near_goal = static_cast<std::int8_t>(o);
      near_.add(near, static_cast<std::size_t>(opt_.replay));
      return;
    }
  }
}

void ExtendedDqn::train_batch() {
  const std::vector<std::size_t> goals = buffered_goals();
  if (goals.empty() || replay_.items.empty()) return;
  const int b = opt_.batch, actions = online_.outputs();
  const int terminals = static_cast<int>(std::lround(opt_.terminal_share * b)), nears = static_cast<int>(std::lround(opt_.near_share * b));
  std::vector<const Transition*> picked;
  std::vector<std::size_t> goal;
  now_.reshape({b, 6, inputs_.size(), inputs_.size()});
  next_.reshape(now_.shape);
  for (int i = 0; i < b; ++i) {
    const bool terminal = !terminal_.items.empty() && i < terminals;
    const bool near = !terminal && !near_.items.empty() && i >= terminals && i < terminals + nears;
    const std::vector<Transition>& from = terminal ? terminal_.items : near ? near_.items : replay_.items;
    picked.push_back(&from[static_cast<std::size_t>(rng_.below(from.size()))]);
    goal.push_back(near ? static_cast<std::size_t>(picked.back()->near_goal) : goals[static_cast<std::size_t>(rng_.below(goals.size()))]);
  }
  // the pictures, 11 MB for a thesis batch: copying them is memory-bound, so both threads help
  nn::parallel_for(b, [&](int i) {
    const auto k = static_cast<std::size_t>(i);
    write(now_, i, picked[k]->now, goal[k]);
    if (!opt_.all_moves) write(next_, i, picked[k]->next, goal[k]);  // after a terminal step any board (unused)
  });
  nn::Tensor<float> target({b, actions});
  const nn::Tensor<float>& q = opt_.all_moves ? all_move_targets(picked, goal, target) : taken_move_targets(picked, goal, target);
  nn::Tensor<float> grad;
  const float loss = nn::huber_loss(q, target, grad);
  // the mean over the targets given: the taken actions, or every action
  const float scale = opt_.all_moves ? 1.0f : static_cast<float>(actions);
  for (float& g : grad.data) g *= scale;
  progress_.last_loss = loss * scale;
  if (!std::isfinite(loss)) {
    progress_.diverged = true;
    return;
  }
  online_.backward(grad);  // sets every gradient
  adam_->set_learning_rate(learning_rate());
  adam_->step();
  ++progress_.updates;
}

std::vector<float> bootstrap_values(const nn::Tensor<float>& q_target, const nn::Tensor<float>* chooser, const std::optional<std::pair<double, double>>& clip) {
  const int n = q_target.shape[0], actions = q_target.shape[1];
  const nn::Tensor<float>& pick_from = chooser ? *chooser : q_target;
  std::vector<float> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto row = pick_from.data.begin() + i * actions;
    const int pick = static_cast<int>(std::max_element(row, row + actions) - row);
    float best = q_target.data[static_cast<std::size_t>(i * actions + pick)];
    if (clip) best = static_cast<float>(std::clamp(static_cast<double>(best), clip->first, clip->second));
    out[static_cast<std::size_t>(i)] = best;
  }
  return out;
}

std::vector<float> ExtendedDqn::bootstrap(const nn::Tensor<float>& next) {
  const nn::Tensor<float> q_next = target_.infer(next);
  // double DQN: the online network picks b at s'
  return bootstrap_values(q_next, opt_.double_dqn ? &online_.infer(next) : nullptr, opt_.clip_values ? std::optional(bounds_) : std::nullopt);
}

const nn::Tensor<float>& ExtendedDqn::taken_move_targets(const std::vector<const Transition*>& picked, const std::vector<std::size_t>& goal, nn::Tensor<float>& target) {
  // the usual DQN target r̄ + γ max_b Q'(s', g, b) with the target network Q' (Algorithm 2 as
  // printed swaps the two networks); r̄ is r̄_MIN when the episode ended at another object
  const int b = opt_.batch, actions = online_.outputs();
  const std::vector<float> next_value = bootstrap(next_);
  const nn::Tensor<float>& q = online_.forward(now_);
  target.data = q.data;  // no gradient for the actions not taken
  for (int i = 0; i < b; ++i) {
    const Transition& t = *picked[static_cast<std::size_t>(i)];
    double y = t.reward;  // the last step's; r̄_MIN when it ended at another object
    if (t.done) {
      if (t.collected != static_cast<int>(goal[static_cast<std::size_t>(i)])) y = value_spec_.rbar_min;
    } else {
      y += value_spec_.gamma * next_value[static_cast<std::size_t>(i)];
    }
    y = t.prefix + std::pow(value_spec_.gamma, t.steps - 1) * y;
    target.data[static_cast<std::size_t>(i * actions + t.action)] = static_cast<float>(y);
  }
  return q;
}

const nn::Tensor<float>& ExtendedDqn::all_move_targets(const std::vector<const Transition*>& picked, const std::vector<std::size_t>& goal, nn::Tensor<float>& target) {
  const int b = opt_.batch, actions = online_.outputs();
  next_.reshape({b * actions, 6, inputs_.size(), inputs_.size()});
  std::vector<float> ending(static_cast<std::size_t>(b * actions), std::numeric_limits<float>::quiet_NaN());  // a terminal reward, or NaN: bootstrap
  nn::parallel_for(b, [&](int i) {  // each sample's moves are painted into its own pictures
    const std::vector<MoveOutcome> moves = relaxed_outcomes(picked[static_cast<std::size_t>(i)]->now, goal[static_cast<std::size_t>(i)], task_, value_spec_);
    for (int a = 0; a < actions; ++a) {
      const std::size_t k = static_cast<std::size_t>(i * actions + a);
      ending[k] = moves[static_cast<std::size_t>(a)].ending;
      write(next_, static_cast<int>(k), moves[static_cast<std::size_t>(a)].next, goal[static_cast<std::size_t>(i)]);  // after a terminal move any board (unused)
    }
  });
  const std::vector<float> next_value = bootstrap(next_);
  for (std::size_t k = 0; k < target.data.size(); ++k)
    target.data[k] = std::isnan(ending[k]) ? static_cast<float>(value_spec_.step_reward + value_spec_.gamma * next_value[k]) : ending[k];
  return online_.forward(now_);
}

}  // namespace ta::dqn
