// dqn: extended DQN on the object game (thesis Algorithm 2), judged against the game's oracle.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "output_options.hpp"
#include "cli_common.hpp"
#include "game_args.hpp"
#include "dqn/dqn_eval.hpp"
#include "dqn/dqn_training.hpp"
#include "dqn/network_probe.hpp"
#include "dqn/network_set.hpp"
#include "io/network_file.hpp"
#include "game/objects.hpp"
#include "nn/threads.hpp"
#include "support/numbers_text.hpp"

namespace ta::cli {
namespace {

struct TrainArgs {
  std::string setting = "dsp", task, net = "compact", out, preset = "cpu", goals;  // goals: "" for the preset's
  long steps = 30'000, report = 3'000;
  std::uint64_t seed = 1;
  int threads = 1;
  bool json = false;
  std::optional<double> gamma, wrong_goal_reward;  // given: they replace the preset's
  // the other hyper-parameters; given ones replace the preset's
  std::optional<double> lr, lr_end, epsilon_start, epsilon_end, terminal_share, near_share;
  std::optional<int> batch, train_every, target_every, step_limit, n_step;
  std::optional<long> replay, learning_starts, epsilon_steps, lr_decay_steps;
  std::optional<std::size_t> judge_layouts;  // relaxed: layouts of each report's success rate
  bool double_dqn = false, all_moves = false;
  std::string clip_values;  // "on", "off" or "" (the preset's)
};

// The preset's options with the given ones in their place.
dqn::DqnOptions options_of(const TrainArgs& a, game::Setting setting) {
  if (a.preset == "relaxed" && setting != game::Setting::Relaxed)
    throw UsageError("--preset relaxed is the relaxed game's recipe; for " + a.setting + " use cpu or thesis");
  dqn::DqnOptions o = a.preset == "thesis"    ? dqn::DqnOptions::thesis()
                      : a.preset == "relaxed" ? dqn::DqnOptions::relaxed(a.lr_decay_steps.value_or(a.steps))  // its decay: the whole run
                                              : dqn::DqnOptions::cpu(setting);
  o.seed = a.seed;
  auto set = [](auto& field, const auto& given) {
    if (given) field = *given;
  };
  set(o.gamma, a.gamma);
  set(o.wrong_goal_reward, a.wrong_goal_reward);
  set(o.lr, a.lr);
  set(o.lr_end, a.lr_end);
  set(o.terminal_share, a.terminal_share);
  set(o.near_share, a.near_share);
  set(o.lr_decay_steps, a.lr_decay_steps);
  set(o.epsilon_start, a.epsilon_start);
  set(o.epsilon_end, a.epsilon_end);
  set(o.batch, a.batch);
  set(o.train_every, a.train_every);
  set(o.target_every, a.target_every);
  set(o.step_limit, a.step_limit);
  set(o.n_step, a.n_step);
  set(o.replay, a.replay);
  set(o.learning_starts, a.learning_starts);
  set(o.epsilon_steps, a.epsilon_steps);
  if (a.double_dqn) o.double_dqn = true;
  if (a.all_moves) o.all_moves = true;
  if (!a.clip_values.empty()) o.clip_values = a.clip_values == "on";
  if (!a.goals.empty()) o.all_goals = a.goals == "all";
  return o;
}

// The command that trains the same network again (kept in its meta).
std::string command_of(const TrainArgs& a) {
  std::string c = "taskalgebra-cli dqn train --setting " + a.setting + " --task " + a.task + " --net " + a.net + " --preset " + a.preset + " --steps " +
                  std::to_string(a.steps) + " --seed " + std::to_string(a.seed) + " --threads " + std::to_string(a.threads);
  auto add = [&c](const char* flag, const auto& v) {
    if (v) c += std::string(" ") + flag + " " + nlohmann::json(*v).dump();
  };
  add("--gamma", a.gamma);
  add("--wrong-goal-reward", a.wrong_goal_reward);
  add("--lr", a.lr);
  add("--lr-end", a.lr_end);
  add("--terminal-share", a.terminal_share);
  add("--near-share", a.near_share);
  add("--lr-decay-steps", a.lr_decay_steps);
  add("--batch", a.batch);
  add("--train-every", a.train_every);
  add("--target-every", a.target_every);
  add("--replay", a.replay);
  add("--learning-starts", a.learning_starts);
  add("--epsilon-start", a.epsilon_start);
  add("--epsilon-end", a.epsilon_end);
  add("--epsilon-steps", a.epsilon_steps);
  add("--step-limit", a.step_limit);
  add("--n-step", a.n_step);
  add("--judge-layouts", a.judge_layouts);
  if (a.double_dqn) c += " --double";
  if (a.all_moves) c += " --all-moves";
  if (!a.clip_values.empty()) c += " --clip-values " + a.clip_values;
  if (!a.goals.empty()) c += " --goals " + a.goals;
  return c + " --out " + std::filesystem::path(a.out).filename().string();
}

// More layouts than one block of games: the report takes long enough to say how far it is.
bool run_judges_long(const TrainArgs& a) { return a.judge_layouts.value_or(dqn::DqnTraining::kJudgeLayouts) > 1024; }

int train(const TrainArgs& a) {
  const game::Setting setting = setting_from(a.setting);
  nn::set_threads(a.threads);
  const GoalSet task = task_goals(a.task);
  if (const std::string why = dqn::network_task_problem(a.task); !why.empty()) throw UsageError("--task: " + why);
  const int actions = static_cast<int>(game::action_count(setting));
  const nn::Architecture arch = a.net == "thesis" ? nn::thesis_architecture(actions) : a.net == "strided" ? nn::strided_architecture(actions)
                                 : a.net == "grid"  ? nn::grid_architecture(actions)
                                                    : nn::compact_architecture(actions);
  const dqn::DqnOptions opt = options_of(a, setting);
  if (const double bytes = dqn::minibatch_bytes(nn::Network<float>(arch), opt.batch); bytes > dqn::kMaxMinibatchBytes)
    throw UsageError("--batch " + std::to_string(opt.batch) + " with --net " + a.net + " needs about " + gigabytes(bytes) + " for each update's activations, more than the limit of " +
                     gigabytes(dqn::kMaxMinibatchBytes) + ": a smaller --batch (at most " + std::to_string(static_cast<long>(opt.batch * dqn::kMaxMinibatchBytes / bytes)) +
                     " with this network) or --net compact");
  dqn::DqnTraining run(setting, task, arch, opt, a.steps, a.report, a.judge_layouts.value_or(dqn::DqnTraining::kJudgeLayouts));
  dqn::ExtendedDqn& learner = run.learner();
  if (setting == game::Setting::Relaxed && run_judges_long(a))
    run.judge_progress = [](std::size_t done, std::size_t total) { std::cerr << "judging: " << done << " of " << total << " layouts played\n"; };
  io::NetworkMeta meta{a.setting, a.task == "SUP" ? "1" : a.task, "dqn", a.seed, 0, {}, learner.value_spec().gamma, learner.value_spec().rbar_min, command_of(a)};
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  // the network as it is now, with what it has learned so far in its meta
  auto save = [&] {
    meta.log = run.log();
    meta.steps = learner.progress().steps;
    meta.goals = learner.goals_seen();
    io::save_network(a.out, learner.network(), meta);
  };
  while (!run.finished()) {
    const std::size_t reports = run.log().size();
    run.advance(a.report);
    if (run.log().size() == reports) continue;
    const auto [steps, fraction] = run.log().back();
    if (a.json) std::cout << nlohmann::ordered_json{{"steps", steps}, {"seconds", seconds()}, {"optimal_fraction", fraction}}.dump() << "\n" << std::flush;
    else std::cerr << steps << " steps, " << seconds() << " s: optimal from " << fraction * 100 << "% of starts, loss " << learner.progress().last_loss << "\n";
    if (run.finished()) break;
    try {  // a snapshot with each report: a run stopped late keeps the last one
      save();
    } catch (const std::exception& e) {
      std::cerr << "warning: the snapshot at " << steps << " steps was not written (training goes on): " << shown_error(e) << "\n";
    }
  }
  const double fraction = run.log().back().second, error = run.evf_error();  // judged at the last step
  const double active = dqn::hidden_activity(learner.network(), learner.inputs(), setting);
  save();
  nlohmann::ordered_json summary{{"steps", meta.steps}, {"seconds", seconds()}, {"optimal_fraction", fraction}, {"evf_error_median", std::isfinite(error) ? nlohmann::json(error) : nlohmann::json(nullptr)},
                                 {"hidden_active", std::isfinite(active) ? nlohmann::json(active) : nlohmann::json(nullptr)}};
  if (a.json) std::cout << nlohmann::ordered_json{{"summary", summary}}.dump() << "\n";
  else std::cout << summary.dump(2) << "\n";
  return kOk;
}

}  // namespace

// In cmd_dqn_eval.cpp: dqn eval and dqn q.
void register_dqn_eval(CLI::App& dqn, std::function<int()>& run);
// In cmd_temporal.cpp: dqn temporal.
void register_dqn_temporal(CLI::App& dqn, std::function<int()>& run);

void register_dqn(CLI::App& app, std::function<int()>& run) {
  auto* dqn = app.add_subcommand("dqn", "extended DQN on the object game (thesis Algorithm 2): train networks, judged against the exact oracle");
  dqn->require_subcommand(1);
  auto args = std::make_shared<TrainArgs>();
  auto* t = dqn->add_subcommand("train", "train one base network (its EVF) and save it as .npz");
  t->add_option("--setting", args->setting, "dsp, discounted or relaxed")->capture_default_str();
  t->add_option("--task", args->task, "Blue, Purple, Beige, Square, Circle, or SUP (their expressions are composed from these networks)")->required();
  t->add_option("--net", args->net, "compact, thesis, strided or grid")->check(CLI::IsMember({"compact", "thesis", "strided", "grid"}))->capture_default_str();
  t->add_option("--preset", args->preset, "cpu (the default schedule), thesis (4.4.2's hyper-parameters) or relaxed (the shipped relaxed networks' recipe; relaxed only)")->check(CLI::IsMember({"cpu", "thesis", "relaxed"}))->capture_default_str();
  t->add_option("--steps", args->steps, "environment steps")->check(CLI::Range(1L, 100'000'000L))->capture_default_str();
  t->add_option("--report", args->report, "steps between progress lines")->check(CLI::Range(1L, 100'000'000L))->capture_default_str();
  t->add_option("--seed", args->seed, "seed")->capture_default_str();
  add_threads_option(*t, args->threads, "threads for the networks (the weights are the same for the same seed and thread count)")->capture_default_str();
  t->add_option("--gamma", args->gamma, "the bootstrap's discount (default: 0.95 for dsp and relaxed, 0.9 for discounted; the thesis preset: the setting's γ)")->check(CLI::Range(0.0, 1.0));
  t->add_option("--wrong-goal-reward", args->wrong_goal_reward, "the reward for ending at another object (default -2; the thesis preset: the oracle's r̄_MIN)")->check(CLI::Range(-1000.0, 0.0));
  t->add_option("--lr", args->lr, "Adam's learning rate (default 1e-3; thesis 1e-4)")->check(CLI::Range(1e-8, 1.0));
  t->add_option("--lr-end", args->lr_end, "the learning rate after its linear decay (default 1e-4)")->check(CLI::Range(0.0, 1.0));
  t->add_option("--lr-decay-steps", args->lr_decay_steps, "steps of the learning rate's linear decay to --lr-end (default 30000, with --preset relaxed the whole run; 0: none)")->check(CLI::Range(0L, 100'000'000L));
  t->add_option("--terminal-share", args->terminal_share, "share of each minibatch drawn from terminal transitions (default 0.25; 0: uniform, as Algorithm 2 is printed)")->check(CLI::Range(0.0, 1.0));
  t->add_option("--batch", args->batch, "(transition, goal) pairs per update (default 32)")->check(CLI::Range(1, 4096));
  t->add_option("--train-every", args->train_every, "environment steps per update (default 1; thesis 4)")->check(CLI::Range(1, 1000));
  t->add_option("--target-every", args->target_every, "steps per copy into the target network (default 500; thesis 1000)")->check(CLI::Range(1, 10'000'000));
  t->add_option("--replay", args->replay, "replay buffer size (default 50000)")->check(CLI::Range(1L, 10'000'000L));
  t->add_option("--learning-starts", args->learning_starts, "steps before the first update (default 500)")->check(CLI::Range(0L, 100'000'000L));
  t->add_option("--epsilon-start", args->epsilon_start, "exploration at the start (default 1)")->check(CLI::Range(0.0, 1.0));
  t->add_option("--epsilon-end", args->epsilon_end, "exploration after annealing (default 0.1; thesis 0.01)")->check(CLI::Range(0.0, 1.0));
  t->add_option("--epsilon-steps", args->epsilon_steps, "steps of linear annealing (default 20000; thesis 100000)")->check(CLI::Range(1L, 100'000'000L));
  t->add_option("--step-limit", args->step_limit, "steps per episode before truncation (default 50)")->check(CLI::Range(1, 100'000));
  t->add_option("--n-step", args->n_step, "rewards summed per bootstrap (n-step returns; default 1)")->check(CLI::Range(1, 100));
  t->add_option("--judge-layouts", args->judge_layouts, "relaxed: seeded layouts for each report's success rate (default 200, at most 10,000: about 2 minutes a report, its progress on stderr; the EVF error uses a twentieth of them)")->check(CLI::Range(1, 10'000));
  t->add_option("--near-share", args->near_share, "relaxed: share of each minibatch from transitions that start next to an object an episode ended at, the goal that object (default 0)")->check(CLI::Range(0.0, 1.0));
  t->add_flag("--all-moves", args->all_moves, "relaxed: targets for all four moves of each drawn state, their outcomes from the game's rules (beyond Algorithm 2: a model of the moves)");
  t->add_flag("--double", args->double_dqn, "double DQN targets: the online network picks b, the target network values it");
  t->add_option("--clip-values", args->clip_values, "on: clamp bootstrapped values to the range a return can take (default off)")->check(CLI::IsMember({"on", "off"}));
  t->add_option("--goals", args->goals, "seen: the goal buffer gains each object as an episode ends there (Algorithm 2; default for dsp and discounted); all: the six objects from the start (default for relaxed, where undesired objects never end an episode)")->check(CLI::IsMember({"seen", "all"}));
  t->add_option("--out", args->out, "the .npz to write (checked before training; rewritten with each report, so a run stopped late keeps its last one)")->required()->check(options::output_file());
  t->add_flag("--json", args->json, "progress and summary as JSON lines");
  t->callback([&run, args] { run = [args] { return train(*args); }; });
  register_dqn_eval(*dqn, run);
  register_dqn_temporal(*dqn, run);
}

}  // namespace ta::cli
