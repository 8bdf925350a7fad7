// render: one view of any expression over a map's named tasks, drawn by the view builder the
// app uses, so the PNG equals the app's export of the same view.
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "evf_algebra.hpp"
#include "figure_output.hpp"
#include "learning.hpp"
#include "map_tasks.hpp"
#include "rollouts.hpp"
#include "view_figures.hpp"

namespace ta::cli {

LearnerKind learner_from(const std::string& value);

namespace {

struct RenderArgs {
  MapOptions map;
  std::string expr, view, learner = "exact", out, task_class = "dsp", colormap = "auto";
  std::vector<std::string> starts;
  float scale = 1.0f;
};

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

render::Figure view_figure(const RenderArgs& args) {
  const GridDomain domain(args.map.load());
  const TaskFamily family(domain, RewardSpec::for_class(class_from(args.task_class), domain.diameter()));
  const MapTasks named(domain.map(), family.spec());
  const TaskExpr expr = named.parse(args.expr);
  const std::string title = print_expr(expr, named.names, Notation::Unicode);
  // auto: chosen per view from its values (viridis, or diverging when they have both signs)
  const std::optional<render::ColorMap> colors = args.colormap == "auto" ? std::nullopt : render::parse_colormap(args.colormap);
  const std::vector<std::size_t> starts = start_states(domain, args.starts);
  if (args.view == "rewards") {
    const render::CellGrid g = render::goal_rewards(domain, named.task_of(expr));
    return render::rewards_figure(g, title, render::value_scale({&g}, colors));
  }
  const Evf evf = composed_evf(family, named, expr, learner_from(args.learner));
  if (args.view == "actions") {
    const render::ActionValueData data = render::action_values(domain, evf);
    return render::actions_figure(data, title, render::actions_scale(data, colors));
  }
  if (args.view == "evf") {
    const render::EvfGridData data = render::evf_grid(domain, evf);
    const double clip = family.spec().task_class == TaskClass::Dsp ? family.spec().rbar_min : render::kNoValue;
    return render::evf_figure(data, title, render::value_scale(render::grids_of(data), colors, clip));
  }
  const render::PolicyData p = render::policy_of(domain, evf);
  const render::Scale s = render::value_scale({&p.values}, colors);
  if (args.view == "policy") return render::policy_figure(p, title, s);
  std::vector<render::Path> paths;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Trajectory t = rollout(family, named.task_of(expr), evf.greedy_policy(), starts[i], static_cast<int>(4 * domain.state_count()));
    render::Path path{{}, t.terminated, render::path_color(i)};
    for (std::size_t x : t.states) path.cells.push_back(domain.cell_of(x));
    paths.push_back(std::move(path));
  }
  return render::trajectories_figure(p, std::move(paths), title, s);
}

}  // namespace

void register_render(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "one figure of any expression over the map's named tasks, as PNG");
  args->map.add_to(*cmd, true);
  cmd->add_option("--expr", args->expr, "the expression")->required();
  cmd->add_option("--view", args->view, "evf, policy, rewards, actions or trajectories")->required()
      ->check(CLI::IsMember({"evf", "policy", "rewards", "actions", "trajectories"}));
  cmd->add_option("--start", args->starts, "trajectories: a start cell 'r,c' (repeat; default: one start per room corner)");
  cmd->add_option("--colormap", args->colormap, "auto (viridis, or diverging for signed values), viridis, diverging or ylorrd")
      ->check(CLI::IsMember({"auto", "viridis", "diverging", "ylorrd"}))->capture_default_str();
  cmd->add_option("--learner", args->learner, "how the base EVFs are obtained: exact, eql, stream or model")
      ->check(CLI::IsMember({"exact", "eql", "stream", "model"}))->capture_default_str();
  add_class_option(*cmd, args->task_class);
  cmd->add_option("--scale", args->scale, "size multiplier")->check(CLI::Range(0.5f, 4.0f))->capture_default_str();
  cmd->add_option("--out", args->out, "the PNG to write")->required();
  cmd->callback([&run, args] {
    run = [args] {
      const render::Figure f = view_figure(*args);
      render::OffscreenRenderer r(font_path(), args->scale);
      write_png(r, args->out, f);
      return kOk;
    };
  });
}

}  // namespace ta::cli
