#include "extended_dqn.hpp"

#include <algorithm>
#include <cmath>

#include "network_algebra.hpp"

namespace ta::dqn {

DqnOptions DqnOptions::cpu(game::Setting setting) {
  DqnOptions o;
  if (setting == game::Setting::Discounted) o.gamma = game::rewards_of(setting).gamma;
  o.all_goals = setting == game::Setting::Relaxed;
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

namespace {

// The rewards the values are in: the setting's, with the bootstrap's γ and the wrong-goal reward.
RewardSpec value_spec_of(game::Setting setting, const DqnOptions& opt) {
  RewardSpec r = game::reward_spec_of(setting);
  if (!std::isnan(opt.wrong_goal_reward)) r.rbar_min = opt.wrong_goal_reward;
  if (!std::isnan(opt.gamma)) r.gamma = opt.gamma;
  return r;
}

}  // namespace

std::pair<double, double> value_range(const RewardSpec& r) {
  const double forever = r.gamma < 1 ? r.step_reward / (1 - r.gamma) : r.step_reward < 0 ? -std::numeric_limits<double>::infinity() : 0.0;
  return {std::min({forever, r.r_full, r.r_empty, r.rbar_min}), std::max({forever, r.r_full, r.r_empty, r.rbar_min})};
}

ExtendedDqn::ExtendedDqn(game::Setting setting, GoalSet task, nn::Architecture arch, DqnOptions opt)
    : setting_(setting), task_(std::move(task)), opt_(opt),
      oracle_(setting == game::Setting::Relaxed ? nullptr : std::make_unique<game::GameOracle>(setting)), inputs_(arch.input.at(1)),
      env_(setting, task_, arch.input.at(1), opt.step_limit), online_(arch), target_(arch), seen_(game::kObjects, false), rng_(opt.seed),
      value_spec_(value_spec_of(setting, opt)), bounds_(value_range(value_spec_)), window_(opt.n_step, value_spec_.gamma) {
  if (arch.input[0] != 6 || arch.input[1] != arch.input[2]) throw std::invalid_argument("a game network takes 6 x S x S pictures");
  if (online_.outputs() != static_cast<int>(game::action_count(setting))) throw std::invalid_argument("the network's outputs must be the setting's actions");
  if (opt.batch <= 0 || opt.train_every <= 0 || opt.target_every <= 0 || opt.replay <= 0 || opt.n_step < 1 || opt.n_step > 100) throw std::invalid_argument("DQN sizes must be positive, n-step 1 to 100");
  Rng init(opt.seed * 7919 + 1);
  online_.init(init);
  target_.copy_weights(online_);
  adam_ = std::make_unique<nn::Adam<float>>(online_.parameters(), opt.lr);
  env_.rng().reseed(opt.seed);
  if (opt.all_goals) seen_.assign(game::kObjects, true);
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
  const nn::Tensor<float>& q = online_.forward(select_);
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
    if (st.terminated) seen_[static_cast<std::size_t>(env_.state().collected)] = true;  // the goal buffer gains the object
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
}

void ExtendedDqn::train_batch() {
  const std::vector<std::size_t> goals = buffered_goals();
  if (goals.empty() || replay_.items.empty()) return;
  const int b = opt_.batch, actions = online_.outputs();
  std::vector<const Transition*> picked;
  std::vector<std::size_t> goal;
  now_.reshape({b, 6, inputs_.size(), inputs_.size()});
  next_.reshape(now_.shape);
  for (int i = 0; i < b; ++i) {
    const bool terminal = !terminal_.items.empty() && i < static_cast<int>(std::lround(opt_.terminal_share * b));
    const std::vector<Transition>& from = terminal ? terminal_.items : replay_.items;
    picked.push_back(&from[static_cast<std::size_t>(rng_.below(from.size()))]);
    goal.push_back(goals[static_cast<std::size_t>(rng_.below(goals.size()))]);
    write(now_, i, picked.back()->now, goal.back());
    write(next_, i, picked.back()->next, goal.back());  // after a terminal step any board (unused)
  }
  // the usual DQN target r̄ + γ max_b Q'(s', g, b) with the target network Q' (Algorithm 2 as
  // printed swaps the two networks); r̄ is r̄_MIN when the episode ended at another object
  const nn::Tensor<float> q_next = target_.forward(next_);
  std::vector<int> pick(static_cast<std::size_t>(b), -1);  // double DQN: the online network's choice at s'
  if (opt_.double_dqn) {
    const nn::Tensor<float>& q_online = online_.forward(next_);
    for (int i = 0; i < b; ++i)
      pick[static_cast<std::size_t>(i)] = static_cast<int>(std::max_element(q_online.data.begin() + i * actions, q_online.data.begin() + (i + 1) * actions) - (q_online.data.begin() + i * actions));
  }
  nn::Tensor<float> target({b, actions});
  const nn::Tensor<float>& q = online_.forward(now_);
  target.data = q.data;  // no gradient for the actions not taken
  for (int i = 0; i < b; ++i) {
    const Transition& t = *picked[static_cast<std::size_t>(i)];
    double y = t.reward;  // the last step's; r̄_MIN when it ended at another object
    if (t.done) {
      if (t.collected != static_cast<int>(goal[static_cast<std::size_t>(i)])) y = value_spec_.rbar_min;
    } else {
      float best = -1e30f;
      for (int a = 0; a < actions; ++a) best = std::max(best, q_next.data[static_cast<std::size_t>(i * actions + a)]);
      if (opt_.double_dqn) best = q_next.data[static_cast<std::size_t>(i * actions + pick[static_cast<std::size_t>(i)])];
      if (opt_.clip_values) best = static_cast<float>(std::clamp(static_cast<double>(best), bounds_.first, bounds_.second));
      y += value_spec_.gamma * best;
    }
    y = t.prefix + std::pow(value_spec_.gamma, t.steps - 1) * y;
    target.data[static_cast<std::size_t>(i * actions + t.action)] = static_cast<float>(y);
  }
  nn::Tensor<float> grad;
  const float loss = nn::huber_loss(q, target, grad);
  for (float& g : grad.data) g *= static_cast<float>(actions);  // the mean over the batch's taken actions, not over every output
  progress_.last_loss = loss * static_cast<float>(actions);
  if (!std::isfinite(loss)) {
    progress_.diverged = true;
    return;
  }
  online_.zero_grad();
  online_.backward(grad);
  adam_->set_learning_rate(learning_rate());
  adam_->step();
  ++progress_.updates;
}

}  // namespace ta::dqn
