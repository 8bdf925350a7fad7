// taskalgebra-bench-app: the desktop app's costs, measured without a window, for `taskalgebra-cli
// bench --only frame | app-training` (which runs this program, so the CLI itself links no UI). The
// UI is plain ImGui + render/, so its frames can be built (everything before GL) in a bare context.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <chrono>
#include <nlohmann/json.hpp>
#include <sched.h>

#include <thread>

#include "app.hpp"
#include "game_document.hpp"
#include "map_document.hpp"
#include "finite_options.hpp"
#include "frame.hpp"
#include "jobs.hpp"
#include "learn/learning.hpp"
#include "problem/map_catalog.hpp"

namespace ta::app {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// One UI frame of the app as the window would build it, up to the draw data GL would get.
double frame_seconds(App& a) {
  const auto start = Clock::now();
  ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
  ImGui::NewFrame();
  a.frame();
  ImGui::Render();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

nlohmann::ordered_json bench_frame(int runs) {
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = {1600, 1000};
  ImFont* font = render::load_figure_font(io, 16.0f);  // the app's font, as the window loads it
  unsigned char* px = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);  // what a renderer backend would upload
  nlohmann::ordered_json j;
  {
    AppOptions opt;
    opt.map = "four-rooms-40";
    opt.view = "evf";
    App a(opt, font);
    // until the exact EVFs are in and drawn
    for (int i = 0; i < 10 || !a.idle(); ++i) {
      frame_seconds(a);
      if (i > 10) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) t.push_back(frame_seconds(a));
    const std::size_t vertices = static_cast<std::size_t>(ImGui::GetDrawData()->TotalVtxCount);
    // the same with the view rebuilt every frame: a new expression composed and its figure data made
    std::vector<double> rebuild;
    for (int i = 0; i < runs; ++i) {
      a.document_as<MapDocument>()->content().compose(i % 2 ? "B0 | B3" : "B1 & !B2");
      rebuild.push_back(frame_seconds(a));
    }
    j["name"] = "frame";
    j["map"] = opt.map;
    j["view"] = opt.view;
    j["frame_ms"] = median(t) * 1e3;
    j["frame_rebuild_ms"] = median(rebuild) * 1e3;
    j["vertices"] = vertices;
    j["frames"] = runs;
  }
  {
    // the object game's EVF view while a network trains on the worker: frames at 60 a second for
    // 20 s; at each of the training's judgements (every 1,000 steps) the network joins the set and
    // the view's data is computed again on a worker
    AppOptions opt;
    opt.game = "dsp";
    opt.view = "evf";
    opt.expr = "Blue ^ Square";
    App a(opt, font);
    for (int i = 0; i < 5; ++i) frame_seconds(a);
    GameDocument& game = *a.document_as<GameDocument>();
    game.train("Blue", 30000, 1);
    std::vector<double> t;
    std::size_t updates = 0;  // new view data drawn: the views followed the training
    const auto end = Clock::now() + std::chrono::seconds(20);
    for (auto seen = game.figure_data(); Clock::now() < end;) {
      t.push_back(frame_seconds(a));
      if (game.figure_data() != seen) ++updates, seen = game.figure_data();
      std::this_thread::sleep_for(std::chrono::milliseconds(16));
    }
    const JobStatus st = game.training_status();
    j["game_view"] = "evf";
    j["game_frame_ms"] = median(t) * 1e3;
    j["game_frame_max_ms"] = *std::max_element(t.begin(), t.end()) * 1e3;
    j["game_frames"] = t.size();
    j["game_training_steps"] = st.samples;
    j["game_view_updates"] = updates;
  }
  ImGui::DestroyContext(ctx);
  return j;
}

nlohmann::ordered_json bench_app_training(int runs) {
  // the 40-goal map's 6 generators and Q̄_SUP by eql: learn_tables (as the CLI runs it) against
  // the app's worker job (chunks, progress reports, live snapshots)
  auto world = make_world(load_shipped_map("four-rooms-40"), WorldSettings{});
  const BaseTasks b = generators_from_well_order(world->domain.goal_count());
  std::vector<Task> tasks;
  for (const auto& s : b.sets) tasks.push_back(boolean_task(s, world->family.spec()));
  tasks.push_back(task_sup(world->domain.goal_count(), world->family.spec()));
  LearnerOptions opt;
  // both on one CPU (the worker thread inherits it): the cores of a shared machine can differ
  // by more than the 10% this compares
  cpu_set_t before, one;
  sched_getaffinity(0, sizeof before, &before);
  const int cpu = sched_getcpu();
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  const bool pinned = sched_setaffinity(0, sizeof one, &one) == 0;
  std::vector<double> cli, in_app;
  long steps = 0, app_steps = 0;
  std::size_t snapshots = 0;
  for (int r = 0; r < runs; ++r) {
    auto start = Clock::now();
    steps = learn_tables(world->family, tasks, LearnerKind::Eql, opt).samples;
    cli.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    Latest<TrainingSnapshot> out;
    Worker worker;
    start = Clock::now();
    worker.start("train", training_job(world, b.names, b.sets, LearnerKind::Eql, opt, 1, out));
    std::uint64_t seen = 0;
    while (worker.busy()) {
      // a UI at 60 frames a second, reading each new snapshot
      std::this_thread::sleep_for(std::chrono::microseconds(16667));
      if (out.version() != seen) {
        seen = out.version();
        snapshots += out.get()->bases.size() > 0;
      }
    }
    // the job's own running time, from its start to its last snapshot (the UI's polling
    // interval would otherwise be counted)
    in_app.push_back(worker.status().seconds);
    (void)start;
    app_steps = out.get()->samples;
  }
  // Cancel's latency mid-training: a job far from converging (slip), cancelled after 50 ms
  std::vector<double> cancel_ms;
  {
    WorldSettings slippery;
    slippery.slip = 0.3;
    const auto w = make_world(load_shipped_map("four-rooms"), slippery);
    const BaseTasks fb = named_boolean_tasks(w->map());
    LearnerOptions long_run;
    long_run.max_steps = 2'000'000'000;
    for (int r = 0; r < runs; ++r) {
      Latest<TrainingSnapshot> out;
      Worker worker;
      worker.start("train", training_job(w, fb.names, fb.sets, LearnerKind::Stream, long_run, 1, out));
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      const auto t0 = Clock::now();
      worker.cancel();
      cancel_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
  }
  sched_setaffinity(0, sizeof before, &before);
  nlohmann::ordered_json j;
  j["name"] = "app-training";
  j["map"] = "four-rooms-40";
  j["learner"] = "eql";
  j["steps"] = steps;
  j["app_steps"] = app_steps;
  j["cli_steps_per_sec"] = static_cast<double>(steps) / median(cli);
  j["app_steps_per_sec"] = static_cast<double>(app_steps) / median(in_app);
  j["app_vs_cli"] = (static_cast<double>(app_steps) / median(in_app)) / (static_cast<double>(steps) / median(cli));
  j["snapshots_read"] = snapshots;
  j["runs"] = runs;
  j["pinned_cpu"] = pinned ? cpu : -1;
  j["cancel_ms"] = median(cancel_ms);
  return j;
}

}  // namespace ta::app

int main(int argc, char** argv) {
  CLI::App cli{"taskalgebra-bench-app: the desktop app's frame and training costs, one JSON object per line"};
  std::vector<std::string> only;
  int runs = 0;
  cli.add_option("--only", only, "frame, app-training (default: both)")->check(CLI::IsMember({"frame", "app-training"}));
  cli.add_option("--runs", runs, "repetitions (default: 201 frames, 5 trainings)")->check(CLI::Range(1, 1000));
  try {
    ta::options::require_plain_numbers(cli);
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  auto wanted = [&](const std::string& n) { return only.empty() || std::find(only.begin(), only.end(), n) != only.end(); };
  if (wanted("frame")) std::cout << ta::app::bench_frame(runs ? runs : 201).dump() << std::endl;
  if (wanted("app-training")) std::cout << ta::app::bench_app_training(runs ? runs : 5).dump() << std::endl;
  return 0;
}
