// figures and render: the thesis figures drawn by render/ and written as PNG through OSMesa.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "evf_algebra.hpp"
#include "rollouts.hpp"
#include "exact_solver.hpp"
#include "figures.hpp"
#include "learning.hpp"
#include "map_catalog.hpp"
#include "map_tasks.hpp"
#include "npz.hpp"
#include "offscreen.hpp"

namespace ta::cli {

LearnerKind learner_from(const std::string& value);

namespace {

std::string font_path() { return asset_dir() + "/fonts/DejaVuSans.ttf"; }

void write_png(render::OffscreenRenderer& r, const std::string& path, int w, int h,
               const std::function<void(ImDrawList*, const render::Style&, ImVec2)>& draw) {
  const render::Image img = r.render(w, h, draw);
  io::write_file_atomically(path, render::encode_png(img));
}

}  // namespace

std::size_t render_all_figures_for_bench() {
  const auto figures = render::canonical_figures();
  render::OffscreenRenderer r(font_path(), 1.0f);
  std::size_t bytes = 0;
  for (const auto& f : figures) bytes += render::encode_png(r.render(f.width, f.height, f.draw)).size();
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
      const auto figures = render::canonical_figures();
      if (args->list) {
        for (const auto& f : figures) std::cout << f.name << "\t" << f.caption << "\n";
        return kOk;
      }
      if (args->out.empty()) throw UsageError("figures needs --out DIR (or --list)");
      for (const auto& name : args->only) {
        bool known = false;
        for (const auto& f : figures) known = known || f.name == name;
        if (!known) {
          std::string names;
          for (const auto& f : figures) names += (names.empty() ? "" : ", ") + f.name;
          throw UsageError("unknown figure '" + name + "'; figures: " + names);
        }
      }
      std::filesystem::create_directories(args->out);
      render::OffscreenRenderer r(font_path(), args->scale);
      int count = 0;
      for (const auto& f : figures) {
        if (!args->only.empty() && std::find(args->only.begin(), args->only.end(), f.name) == args->only.end()) continue;
        const std::string path = args->out + "/" + f.name + ".png";
        write_png(r, path, static_cast<int>(static_cast<float>(f.width) * args->scale), static_cast<int>(static_cast<float>(f.height) * args->scale), f.draw);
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
      const bool auto_map = args->colormap == "auto";
      const render::ColorMap chosen = auto_map ? render::ColorMap::Viridis : *render::parse_colormap(args->colormap);
      auto pick = [&](const std::vector<const render::CellGrid*>& grids, double clip = render::kNoValue) {
        return auto_map ? render::default_map_for(grids, clip) : chosen;
      };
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
      const auto px = [&](int v) { return static_cast<int>(static_cast<float>(v) * args->scale); };
      if (args->view == "rewards") {
        const render::CellGrid g = render::goal_rewards(domain, named.task_of(expr));
        const render::Scale s = render::scale_of({&g}, pick({&g}));
        write_png(r, args->out, px(640), px(600), [&](ImDrawList* dl, const render::Style& st, ImVec2 size) {
          render::draw_panel_row(dl, st, size, "Rewards of " + title, {{title, g, {}}}, s, "goal reward");
        });
        return kOk;
      }
      // the base EVFs and the bounds, then zero-shot composition
      std::vector<Task> tasks = named.tasks;
      tasks.push_back(task_sup(domain.goal_count(), family.spec()));
      LearnOptions opt;
      const LearnedTables learned = learn_tables(family, tasks, learner_from(args->learner), opt);
      const Evf& sup = learned.evfs.back();
      const Evf inf = inf_from_sup(family, sup);
      std::vector<const Evf*> ptrs;
      for (std::size_t i = 0; i + 1 < learned.evfs.size(); ++i) ptrs.push_back(&learned.evfs[i]);
      const Evf evf = compose(expr, ptrs, sup, inf);
      if (args->view == "actions") {
        const render::ActionValueData data = render::action_values(domain, evf);
        render::CellGrid all = render::empty_grid(domain);
        all.value = data.q;
        const render::Scale s = render::scale_of({&all}, pick({&all}));
        write_png(r, args->out, px(700), px(620), [&](ImDrawList* dl, const render::Style& st, ImVec2 size) {
          render::draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, render::kInk, "Action values of " + title, 0.5f);
          const render::GridLayout g = render::layout_grid({st.size(12), st.size(44)}, {size.x - st.size(120), size.y - st.size(12)}, data.rows, data.cols);
          render::draw_action_values(dl, st, g, data, s);
          render::draw_colorbar(dl, st, {size.x - st.size(100), st.size(44)}, {size.x - st.size(8), size.y - st.size(12)}, s, "Q(s, a)");
        });
      } else if (args->view == "trajectories") {
        const render::PolicyData p = render::policy_of(domain, evf);
        const render::Scale s = render::scale_of({&p.values}, pick({&p.values}));
        if (starts.empty()) starts = domain.corner_starts();
        const Task task = named.task_of(expr);
        const render::Rgba colors[] = {{220, 40, 60, 255}, {250, 140, 20, 255}, {30, 120, 220, 255}, {150, 60, 200, 255}};
        render::Panel panel{title, p.values, {}};
        for (std::size_t i = 0; i < starts.size(); ++i) {
          const Trajectory t = rollout(family, task, evf.greedy_policy(), starts[i], static_cast<int>(4 * domain.state_count()));
          render::Path path{{}, t.terminated, colors[i % 4]};
          for (std::size_t x : t.states) path.cells.push_back(domain.cell_of(x));
          panel.paths.push_back(std::move(path));
        }
        write_png(r, args->out, px(640), px(600), [&](ImDrawList* dl, const render::Style& st, ImVec2 size) {
          render::draw_panel_row(dl, st, size, "Greedy trajectories of " + title, {panel}, s, "value");
        });
      } else if (args->view == "policy") {
        const render::PolicyData p = render::policy_of(domain, evf);
        const render::Scale s = render::scale_of({&p.values}, pick({&p.values}));
        write_png(r, args->out, px(640), px(600), [&](ImDrawList* dl, const render::Style& st, ImVec2 size) {
          render::draw_panel_row(dl, st, size, "Value and policy of " + title, {{title, p.values, p.action}}, s, "value");
        });
      } else {
        const render::EvfGridData data = render::evf_grid(domain, evf);
        std::vector<const render::CellGrid*> grids;
        for (const auto& p : data.panels) grids.push_back(&p.values);
        const double clip = family.spec().task_class == TaskClass::Dsp ? family.spec().rbar_min : render::kNoValue;
        const render::Scale s = render::scale_of(grids, pick(grids, clip), clip);
        write_png(r, args->out, px(760), px(700), [&](ImDrawList* dl, const render::Style& st, ImVec2 size) {
          render::draw_text(dl, st, {size.x / 2, st.size(8)}, st.title, render::kInk, "EVF of " + title + " per goal", 0.5f);
          render::draw_evf_grid(dl, st, {st.size(12), st.size(44)}, {size.x - st.size(120), size.y - st.size(12)}, data, s);
          render::draw_colorbar(dl, st, {size.x - st.size(100), st.size(44)}, {size.x - st.size(8), size.y - st.size(12)}, s, "value");
        });
      }
      return kOk;
    };
  });
}

}  // namespace ta::cli
