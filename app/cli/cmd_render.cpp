// render: one view of any expression over a map's named tasks, drawn by the view builder the
// app uses, so the PNG equals the app's export of the same view.
#include <iostream>
#include <sstream>

#include "output_options.hpp"
#include "cli_common.hpp"
#include "evf/evf_algebra.hpp"
#include "figure_output.hpp"
#include "gif.hpp"
#include "support/file_access.hpp"
#include "render_views.hpp"
#include "learn/learning.hpp"
#include "algebra/map_tasks.hpp"
#include "evf/rollouts.hpp"
#include "temporal/formula.hpp"
#include "temporal_views.hpp"
#include "view_figures.hpp"

namespace ta::cli {


namespace {

// Each start is an episode drawn in the figure: more than this draws an unreadable tangle.
constexpr std::size_t kMaxStarts = 64;


struct RenderArgs {
  MapOptions map;
  std::string game;  // a game setting in place of a map
  std::string expr, view, learner = "exact", out, gif, task_class = "dsp", colormap = "auto";
  std::vector<std::string> starts, load;
  std::uint64_t seed = 1;
  int delay_cs = 25;
  float scale = 1.0f;
};

std::optional<render::ColorMap> colors_of(const RenderArgs& args) {
  // auto: chosen per view from its values (viridis, or diverging when they have both signs)
  return args.colormap == "auto" ? std::nullopt : render::parse_colormap(args.colormap);
}

GameViewArgs game_args_of(const RenderArgs& a) { return {a.game, a.expr, a.view, a.load, a.starts, a.seed, colors_of(a)}; }

// --start cells as states, checked before anything is computed.
std::vector<std::size_t> start_states(const GridDomain& domain, const std::vector<std::string>& cells) {
  std::vector<std::size_t> starts;
  for (const auto& text : cells) {
    int r = -1, c = -1;
    char comma = 0;
    std::istringstream in(text);
    if (!(in >> r >> comma >> c) || comma != ',' || !in.eof() || domain.state_at({r, c}) < 0)
      throw UsageError("--start '" + text + "' is not a free cell 'row,col' of " + domain.map().name);
    starts.push_back(static_cast<std::size_t>(domain.state_at({r, c})));
  }
  return starts.empty() ? domain.corner_starts() : starts;
}

// The base EVFs (exact or learned) and the bounds, then zero-shot composition.
Evf composed_evf(const TaskFamily& family, const MapTasks& named, const TaskExpr& expr, LearnerKind learner) {
  std::vector<Task> tasks = named.tasks;
  tasks.push_back(task_sup(family.goals(), family.spec()));
  const LearnedTables learned = learn_tables(family, tasks, learner, LearnerOptions{});
  const Evf& sup = learned.evfs.back();
  const Evf inf = inf_from_sup(family, sup);
  std::vector<const Evf*> ptrs;
  for (std::size_t i = 0; i + 1 < learned.evfs.size(); ++i) ptrs.push_back(&learned.evfs[i]);
  return compose(expr, ptrs, sup, inf);
}

// A map's task: its domain, family and expression, ready for any view.
struct MapTask {
  GridDomain domain;
  TaskFamily family;
  MapTasks named;
  TaskExpr expr;
  std::string title;
  explicit MapTask(const RenderArgs& args)
      : domain(args.map.load()),
        family(domain, RewardSpec::for_class(class_from(args.task_class), domain.diameter())),
        named(domain.map(), family.spec()),
        expr(named.parse(args.expr)),
        title(print_expr(expr, named.names, Notation::Unicode)) {}
};

TrajectoryView map_trajectory_view(const RenderArgs& args) {
  const MapTask m(args);
  const std::vector<std::size_t> starts = start_states(m.domain, args.starts);
  const Evf evf = composed_evf(m.family, m.named, m.expr, learner_from(args.learner));
  TrajectoryView out{render::policy_of(m.domain, evf), {}, m.title, {}};
  out.scale = render::value_scale({&out.policy.values}, colors_of(args));
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Trajectory t = rollout(m.family, m.named.task_of(m.expr), evf.greedy_policy(), starts[i], static_cast<int>(4 * m.domain.state_count()));
    render::Path path{{}, t.terminated, render::path_color(i)};
    for (std::size_t x : t.states) path.cells.push_back(m.domain.cell_of(x));
    out.paths.push_back(std::move(path));
  }
  return out;
}

// A temporal formula over the map's tasks (it has next, eventually, always, until, then or never):
// its views are the trajectories (the planner's episodes beside the automaton) and the automaton.
bool is_temporal_task(const RenderArgs& args) {
  if (!args.game.empty()) return false;  // the game's formulas: render_game.cpp
  const GridMap map = args.map.load();
  try {
    MapTasks(map, RewardSpec::dsp(1)).parse(args.expr);  // a Boolean task: its own views
  } catch (const ExprError&) {
    return is_temporal(parse_formula(args.expr, named_boolean_tasks(map).names));  // else its error names the column
  }
  if (args.view == "automaton") throw UsageError("--view automaton is a temporal formula's: '" + args.expr + "' is a Boolean task");
  return false;
}

figures::MapTemporalScene temporal_view(const RenderArgs& args, const GridDomain& domain) {
  if (args.view != "trajectories" && args.view != "automaton")
    throw UsageError("a temporal formula's views are trajectories and automaton (--view " + args.view + " is of a Boolean task)");
  const TaskFamily family(domain, RewardSpec::for_class(class_from(args.task_class), domain.diameter()));
  const BaseTasks bases = named_boolean_tasks(domain.map());
  const std::vector<std::size_t> starts = start_states(domain, args.starts);
  const EvfSource evfs = learn_temporal_evfs(family, bases, learner_from(args.learner), LearnerOptions{});  // as a Boolean task's views learn them
  return figures::map_temporal_scene(family, bases, args.expr, evfs, args.learner + " EVFs", TemporalAgent::Planner, starts);
}

render::Figure temporal_figure(const RenderArgs& args) {
  const GridDomain domain(args.map.load());
  const figures::MapTemporalScene s = temporal_view(args, domain);
  if (args.view == "automaton") return render::automaton_figure(s.scene.automaton, s.title);
  return figures::scene_figure("trajectories", s.title, s.scene);
}

TrajectoryView trajectory_view(const RenderArgs& args) { return args.game.empty() ? map_trajectory_view(args) : game_trajectory_view(game_args_of(args)); }

render::Figure view_figure(const RenderArgs& args) {
  if (!args.game.empty()) return game_view_figure(game_args_of(args));
  if (is_temporal_task(args)) return temporal_figure(args);
  if (args.view == "trajectories") {
    TrajectoryView t = map_trajectory_view(args);
    return render::trajectories_figure(t.policy, std::move(t.paths), t.title, t.scale);
  }
  const MapTask m(args);
  const std::optional<render::ColorMap> colors = colors_of(args);
  start_states(m.domain, args.starts);  // checked for every view
  if (args.view == "rewards") {
    const render::CellGrid g = render::goal_rewards(m.domain, m.named.task_of(m.expr));
    return render::rewards_figure(g, m.title, render::value_scale({&g}, colors));
  }
  const Evf evf = composed_evf(m.family, m.named, m.expr, learner_from(args.learner));
  if (args.view == "actions") {
    const render::ActionValueData data = render::action_values(m.domain, evf);
    return render::actions_figure(data, m.title, render::actions_scale(data, colors));
  }
  if (args.view == "evf") {
    // as the app draws it (beyond 16 goals the task's desired goals, at most 16)
    const double clip = m.family.spec().task_class == TaskClass::Dsp ? m.family.spec().rbar_min : render::kNoValue;
    return render::evf_view_figure(m.domain, evf, m.title, GoalSet(m.domain.goal_count()), desired_goals(m.named.task_of(m.expr), m.family.spec()),
                                   [&](const render::EvfGridData& data) { return render::value_scale(render::grids_of(data), colors, clip); });
  }
  const render::PolicyData p = render::policy_of(m.domain, evf);
  return render::policy_figure(p, m.title, render::value_scale({&p.values}, colors));
}

// The trajectories view animated, one frame per state of the longest path, written atomically.
void write_gif(render::OffscreenRenderer& r, const RenderArgs& args) {
  std::vector<render::Figure> figures;
  if (!args.game.empty() && is_game_formula(game_args_of(args))) {
    const figures::GameTemporalScene s = game_temporal_view(game_args_of(args));
    figures = figures::scene_frames("trajectories", s.title, s.scene, s.board);
  } else if (is_temporal_task(args)) {
    const GridDomain domain(args.map.load());
    const figures::MapTemporalScene s = temporal_view(args, domain);
    figures = figures::scene_frames("trajectories", s.title, s.scene, domain);
  } else {
    const TrajectoryView t = trajectory_view(args);
    figures = render::trajectory_frames(t.policy, t.paths, t.title, t.scale);
  }
  const float scale = r.style().scale;
  std::vector<render::Image> frames;
  for (const render::Figure& f : figures)
    frames.push_back(r.render(static_cast<int>(static_cast<float>(f.width) * scale), static_cast<int>(static_cast<float>(f.height) * scale), f.draw));
  write_file_atomically(args.gif, render::encode_gif(frames, args.delay_cs));
}

}  // namespace

void register_render(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "one figure of any expression over the map's named tasks, as PNG");
  args->map.add_to(*cmd, false);
  auto* game = cmd->add_option("--game", args->game, "the object game's setting in place of a map: dsp, discounted or relaxed (views evf, policy, trajectories)")
                   ->check(CLI::IsMember({"dsp", "discounted", "relaxed"}));
  auto* what = cmd->add_option_group("domain", "a map or the game");
  for (const char* name : {"--map", "--map-file"}) what->add_option(cmd->get_option(name));
  what->add_option(game);
  what->require_option(1);
  cmd->add_option("--load", args->load, "--game: network files (default: the setting's shipped Blue, Purple, Square and SUP)");
  cmd->add_option("--seed", args->seed, "--game relaxed: the seed of the random layout shown")->capture_default_str();
  cmd->add_option("--expr", args->expr, "the expression, or a temporal formula (views trajectories and automaton; taskalgebra-cli temporal)")->required();
  cmd->add_option("--view", args->view, "evf, policy, rewards, actions or trajectories; automaton for a temporal formula")->required()
      ->check(CLI::IsMember({"evf", "policy", "rewards", "actions", "trajectories", "automaton"}));
  cmd->add_option("--start", args->starts, "trajectories: a start cell 'r,c' (repeat, at most " + std::to_string(kMaxStarts) + "; default: one start per room corner)");
  cmd->add_option("--colormap", args->colormap, "auto (viridis, or diverging for signed values), viridis, diverging or ylorrd")
      ->check(CLI::IsMember({"auto", "viridis", "diverging", "ylorrd"}))->capture_default_str();
  cmd->add_option("--learner", args->learner, "how the base EVFs are obtained: exact, eql, stream or model")
      ->check(CLI::IsMember({"exact", "eql", "stream", "model"}))->capture_default_str();
  add_class_option(*cmd, args->task_class);
  cmd->add_option("--scale", args->scale, "size multiplier")->check(CLI::Range(0.5f, 4.0f))->capture_default_str();
  auto* png = cmd->add_option("--out", args->out, "the PNG to write")->transform(options::output_file_ending(".png"));
  auto* gif = cmd->add_option("--gif", args->gif, "--view trajectories: also (or only) the animation, one frame per step, as an animated GIF")->transform(options::output_file_ending(".gif"));
  cmd->add_option("--delay", args->delay_cs, "--gif: hundredths of a second per frame")->check(CLI::Range(1, 1000))->capture_default_str();
  auto* outputs = cmd->add_option_group("output", "what to write");
  outputs->add_option(png);
  outputs->add_option(gif);
  outputs->require_option(1, 2);
  cmd->callback([&run, args] {
    run = [args] {
      if (!args->gif.empty() && args->view != "trajectories") throw UsageError("--gif animates the trajectories view: give --view trajectories");
      if (args->starts.size() > kMaxStarts)
        throw UsageError("--start given " + std::to_string(args->starts.size()) + " times: at most " + std::to_string(kMaxStarts) + " (each is an episode drawn in the figure)");
      render::OffscreenRenderer r(font_path(), args->scale);
      if (!args->out.empty()) write_png(r, args->out, view_figure(*args));
      if (!args->gif.empty()) write_gif(r, *args);
      return kOk;
    };
  });
}

}  // namespace ta::cli
