// figures and render: the thesis figures drawn by render/ and written as PNG through OSMesa.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "canonical.hpp"
#include "evf_algebra.hpp"
#include "learning.hpp"
#include "map_catalog.hpp"
#include "map_tasks.hpp"
#include "npz.hpp"
#include "offscreen.hpp"
#include "rollouts.hpp"
#include "view_figures.hpp"

namespace ta::cli {

LearnerKind learner_from(const std::string& value);

namespace {

std::string font_path() { return asset_dir() + "/fonts/DejaVuSans.ttf"; }

// A figure at its natural size times the renderer's scale, written atomically.
void write_png(render::OffscreenRenderer& r, const std::string& path, const render::Figure& f) {
  const float scale = r.style().scale;
  const render::Image img = r.render(static_cast<int>(static_cast<float>(f.width) * scale), static_cast<int>(static_cast<float>(f.height) * scale), f.draw);
  io::write_file_atomically(path, render::encode_png(img));
}

}  // namespace

std::size_t render_all_figures_for_bench() {
  const auto& figures = figures::canonical_figures();
  render::OffscreenRenderer r(font_path(), 1.0f);
  std::size_t bytes = 0;
  for (const auto& c : figures) {
    const render::Figure f = c.build();
    bytes += render::encode_png(r.render(f.width, f.height, f.draw)).size();
  }
  return bytes > 0 ? figures.size() : 0;
}

void register_figures(CLI::App& app, std::function<int()>& run) {
  struct Args {
    std::string out;
    std::vector<std::string> only;
    float scale = 1.0f;
    bool list = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("figures", "render the canonical thesis figures to DIR/NAME.png (headless, OSMesa)");
  cmd->add_option("--out", args->out, "the output folder");
  cmd->add_option("--only", args->only, "render only these figures");
  cmd->add_option("--scale", args->scale, "size multiplier (fonts, lines and pixels)")->check(CLI::Range(0.5f, 4.0f))->capture_default_str();
  cmd->add_flag("--list", args->list, "list the figures with what they show");
  cmd->callback([&run, args] {
    run = [args] {
      const auto start = std::chrono::steady_clock::now();
      const auto& figures = figures::canonical_figures();
      if (args->list) {
        for (const auto& f : figures) std::cout << f.name << "\t" << f.caption << "\n";
        return kOk;
      }
      if (args->out.empty()) throw UsageError("figures needs --out DIR (or --list)");
      for (const auto& name : args->only) {
        if (!figures::find_canonical(name)) {
          std::string names;
          for (const auto& f : figures) names += (names.empty() ? "" : ", ") + f.name;
          throw UsageError("unknown figure '" + name + "'; figures: " + names);
        }
      }
      std::filesystem::create_directories(args->out);
      render::OffscreenRenderer r(font_path(), args->scale);
      int count = 0;
      for (const auto& c : figures) {
        if (!args->only.empty() && std::find(args->only.begin(), args->only.end(), c.name) == args->only.end()) continue;
        const std::string path = args->out + "/" + c.name + ".png";
        write_png(r, path, c.build());
        std::cerr << "wrote " << path << "\n";
        ++count;
      }
      std::cerr << count << " figures in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
      return kOk;
    };
  });
}

void register_render(CLI::App& app, std::function<int()>& run) {
  struct Args {
    MapOptions map;
    std::string expr, view, learner = "exact", out, task_class = "dsp", colormap = "auto";
    std::vector<std::string> starts;
    float scale = 1.0f;
  };
  auto args = std::make_shared<Args>();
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
      const GridMap map = args->map.load();
      const GridDomain domain(map);
      const TaskFamily family(domain, RewardSpec::for_class(class_from(args->task_class), domain.diameter()));
      const MapTasks named(map, family.spec());
      const TaskExpr expr = named.parse(args->expr);
      const std::string title = print_expr(expr, named.names, Notation::Unicode);
      // auto: chosen per view from its values (viridis, or diverging when they have both signs)
      const std::optional<render::ColorMap> colors = args->colormap == "auto" ? std::nullopt : render::parse_colormap(args->colormap);
      // start cells for trajectories, checked before anything is computed
      std::vector<std::size_t> starts;
      for (const auto& text : args->starts) {
        int r = -1, c = -1;
        char comma = 0;
        std::istringstream in(text);
        if (!(in >> r >> comma >> c) || comma != ',' || !in.eof() || domain.state_at({r, c}) < 0)
          throw UsageError("--start '" + text + "' is not a free cell 'row,col' of " + map.name);
        starts.push_back(static_cast<std::size_t>(domain.state_at({r, c})));
      }
      render::OffscreenRenderer r(font_path(), args->scale);
      if (args->view == "rewards") {
        const render::CellGrid g = render::goal_rewards(domain, named.task_of(expr));
        write_png(r, args->out, render::rewards_figure(g, title, render::value_scale({&g}, colors)));
        return kOk;
      }
      // the base EVFs and the bounds, then zero-shot composition
      std::vector<Task> tasks = named.tasks;
      tasks.push_back(task_sup(domain.goal_count(), family.spec()));
      const LearnedTables learned = learn_tables(family, tasks, learner_from(args->learner), LearnOptions{});
      const Evf& sup = learned.evfs.back();
      const Evf inf = inf_from_sup(family, sup);
      std::vector<const Evf*> ptrs;
      for (std::size_t i = 0; i + 1 < learned.evfs.size(); ++i) ptrs.push_back(&learned.evfs[i]);
      const Evf evf = compose(expr, ptrs, sup, inf);
      if (args->view == "actions") {
        const render::ActionValueData data = render::action_values(domain, evf);
        write_png(r, args->out, render::actions_figure(data, title, render::actions_scale(data, colors)));
      } else if (args->view == "trajectories" || args->view == "policy") {
        const render::PolicyData p = render::policy_of(domain, evf);
        const render::Scale s = render::value_scale({&p.values}, colors);
        if (args->view == "policy") {
          write_png(r, args->out, render::policy_figure(p, title, s));
          return kOk;
        }
        if (starts.empty()) starts = domain.corner_starts();
        std::vector<render::Path> paths;
        for (std::size_t i = 0; i < starts.size(); ++i) {
          const Trajectory t = rollout(family, named.task_of(expr), evf.greedy_policy(), starts[i], static_cast<int>(4 * domain.state_count()));
          render::Path path{{}, t.terminated, render::path_color(i)};
          for (std::size_t x : t.states) path.cells.push_back(domain.cell_of(x));
          paths.push_back(std::move(path));
        }
        write_png(r, args->out, render::trajectories_figure(p, std::move(paths), title, s));
      } else {
        const render::EvfGridData data = render::evf_grid(domain, evf);
        const double clip = family.spec().task_class == TaskClass::Dsp ? family.spec().rbar_min : render::kNoValue;
        write_png(r, args->out, render::evf_figure(data, title, render::value_scale(render::grids_of(data), colors, clip)));
      }
      return kOk;
    };
  });
}

}  // namespace ta::cli
