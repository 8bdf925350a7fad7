// taskalgebra: the desktop app. With --screenshot (the window) or --export (the current view's
// figure, as File > Export writes it) it draws --frames frames, waits for the worker to finish
// what the options started, writes the PNG and exits.
#include <CLI/CLI.hpp>

#include <cfloat>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include "output_options.hpp"
#include "app.hpp"
#include "game_app_views.hpp"
#include "finite_options.hpp"
#include "problem/map_catalog.hpp"
#include "io/network_set_file.hpp"
#include "io/npz.hpp"
#include "platform.hpp"

namespace {

using namespace ta;
using namespace ta::app;

volatile std::sig_atomic_t g_stop = 0;  // SIGINT or SIGTERM: close as the window's button would

struct Launch {
  AppOptions app;
  int frames = 0, width = 1600, height = 1000;
  std::string screenshot, exported;
  bool no_wait = false;
  double check_idle = 0;  // seconds; 0: no check
  bool capturing() const { return !screenshot.empty() || !exported.empty(); }
};

// --check-idle: the window as last drawn, with no input since, against the window drawn after a
// mouse move onto the status bar; equal when every finished job woke the window to draw it.
struct IdleCheck {
  double after = 0;
  render::Image last;  // the last frame drawn
  std::chrono::steady_clock::time_point last_drawn = std::chrono::steady_clock::now();

  bool on() const { return after > 0; }
  // the time has come, nothing computes, and the window has slept a second since it last drew
  bool due(App& app, std::chrono::steady_clock::time_point started) const {
    const auto now = std::chrono::steady_clock::now();
    return now - started > std::chrono::duration<double>(after) && (app.idle() || now - started > std::chrono::seconds(600)) &&
           now - last_drawn > std::chrono::seconds(1);
  }
  int finish(Platform& platform, App& app) const {
    if (!app.idle()) return std::cerr << "check-idle: the app never became idle (600 s)\n", 3;
    render::Image moved;
    const auto move = [](ImGuiIO& io) { io.MousePos = {io.DisplaySize.x * 0.5f, io.DisplaySize.y - 3}; };
    for (int i = 0; i < 4; ++i) platform.frame([&] { app.frame(); }, move, &moved);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < moved.rgba.size() && i < last.rgba.size(); ++i) differ += moved.rgba[i] != last.rgba[i];
    if (differ == 0 && moved.rgba.size() == last.rgba.size()) return std::cerr << "check-idle: the window showed its final state without input\n", 0;
    std::cerr << "check-idle: " << differ << " bytes of the window changed after a mouse move: finished work was not drawn until input came\n";
    return 3;
  }
};

// The command line; an exit code when the program should stop here (help, a usage error).
std::optional<int> parse(int argc, char** argv, Launch& l) {
  CLI::App cli{"taskalgebra: train base tasks, compose Boolean expressions of them zero-shot, and explore every view"};
  AppOptions& opt = l.app;
  auto* map = cli.add_option("--map", opt.map, "a shipped map: " + [] {
    std::string s;
    for (const auto& n : shipped_map_names()) s += (s.empty() ? "" : ", ") + n;
    return s;
  }())->capture_default_str();
  cli.add_option("--map-file", opt.map_file, "a map file (docs/formats.md: the map format)")->excludes(map);
  cli.add_option("--game", opt.game, "open the object game in a setting instead of a map: dsp, discounted or relaxed (views: board, evf, policy, trajectories, laws)")
      ->check(CLI::IsMember({"dsp", "discounted", "relaxed"}))->excludes(map);
  cli.add_option("--networks", opt.networks, "with --game: network files (.npz from taskalgebra-cli dqn train), each in place of its task's shipped one")
      ->check(CLI::ExistingFile);
  cli.add_option("--expr", opt.expr, "the expression to compose, e.g. \"(T | L) & !(T & L)\"");
  cli.add_option("--view", opt.view, "the view to show: " + view_names())->capture_default_str();
  cli.add_option("--slip", opt.slip, "slip probability of the moves")->check(CLI::Range(0.0, kMaxSlip))->capture_default_str();
  cli.add_option("--class", opt.task_class, "task class: dsp or discounted")->check(CLI::IsMember({"dsp", "discounted"}))->capture_default_str();
  cli.add_option("--learner", opt.learner, "train the base tasks at start with exact, eql, stream or model")
      ->check(CLI::IsMember({"exact", "eql", "stream", "model"}));
  cli.add_option("--speed", opt.speed, "with --learner: at most this many steps a second (0: full speed)")->check(CLI::Range(0.0, 1e12))->capture_default_str();
  cli.add_flag("--no-wait", l.no_wait, "with --screenshot or --export: capture after --frames frames even while training runs");
  cli.add_option("--frames", l.frames, "frames to draw before capturing (--screenshot) or before closing (the last one given counts)")
      ->check(CLI::Range(1, 100000))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  cli.add_option("--screenshot", l.screenshot, "write the window to FILE.png after --frames frames and exit (a name without an extension gets .png)")
      ->transform(ta::options::output_file_ending(".png"));
  cli.add_option("--export", l.exported, "write the current view's figure (as File > Export) to FILE.png after --frames frames and exit")
      ->transform(ta::options::output_file_ending(".png"));
  cli.add_flag("--present", opt.present, "start in presentation mode (View > Present, F5): the view alone fills the window; Esc leaves");
  cli.add_option("--ui-scale", opt.ui_scale, "multiplies the monitor's content scale")->check(CLI::Range(0.5f, 4.0f))->capture_default_str();
  cli.add_option("--check-idle", l.check_idle,
                 "a check for CI: after SECONDS, once nothing computes and the window has slept a second, the window as drawn must equal "
                 "the window after a mouse move (finished work is drawn without input); exit 0, or 3 when they differ")
      ->check(CLI::Range(0.1, 600.0));
  cli.add_option("--width", l.width, "window width")->check(CLI::Range(320, 8192))->capture_default_str();
  cli.add_option("--height", l.height, "window height")->check(CLI::Range(240, 8192))->capture_default_str();
  try {
    ta::options::require_plain_numbers(cli);
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and exits 0; a usage error exits 2, as taskalgebra-cli does
    return cli.exit(e) == 0 ? 0 : 2;
  }
  // CLI11's range check lets NaN through: the domain's own rule decides
  if (const std::string why = slip_problem(opt.slip); !why.empty()) {
    std::cerr << "error: --slip: " << why << "\n";
    return 2;
  }
  if (!opt.networks.empty() && opt.game.empty()) {
    std::cerr << "error: --networks needs --game (the setting the networks are of)\n";
    return 2;
  }
  if (!opt.game.empty()) {
    if (!parse_game_view(opt.view)) {
      std::cerr << "error: unknown view '" << opt.view << "' of the object game; views: " << game_view_names() << "\n";
      return 2;
    }
    // each file read as it will be (its setting, its tensors): a bad one is a usage error
    if (const auto s = game::parse_setting(opt.game))
      for (const std::string& f : opt.networks) try {
          (void)io::load_networks(*s, {f});
        } catch (const io::NetworkFileError& e) {
          std::cerr << "error: --networks: " << e.what() << "\n";
          return 2;
        }
  } else if (!parse_view(opt.view)) {
    std::cerr << "error: unknown view '" << opt.view << "'; views: " << view_names() << "\n";
    return 2;
  }
  try {
    if (opt.map_file.empty()) (void)load_shipped_map(opt.map);
    else (void)load_map_file(opt.map_file);
  } catch (const MapError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return std::nullopt;
}

// The last frame of a capture: the window and/or the current view's figure as PNG.
void capture(const Launch& l, Platform& platform, App& app, const std::function<void(ImGuiIO&)>& inject, int drawn) {
  render::Image img;
  // one frame settles what the last result asked of the layout (a scroll to a row), the next is kept
  platform.frame([&] { app.frame(); }, inject, nullptr);
  platform.frame([&] { app.frame(); }, inject, l.screenshot.empty() ? nullptr : &img);
  if (!l.screenshot.empty()) {
    io::write_file_atomically(l.screenshot, render::encode_png(img));
    std::cerr << "wrote " << l.screenshot << " (" << img.width << "x" << img.height << ", " << drawn + 2 << " frames)\n";
  }
  if (!l.exported.empty()) {
    const ViewFigure& f = app.document().figure();
    std::string error;
    if (!platform.export_png(f, l.exported, &error)) throw std::runtime_error("cannot export " + l.exported + ": " + error);
    std::cerr << "wrote " << l.exported << " (the " << f.name << " view, " << f.width << "x" << f.height << ")\n";
  }
}

int run(Launch& l) {
  PlatformOptions po;
  po.width = l.width;
  po.height = l.height;
  po.ui_scale = l.app.ui_scale;
  po.ini_path = l.capturing() ? "" : default_ini_path();  // captures do not depend on a saved layout
  Platform platform(po);
  // the workers wake the window while it exists (the guard resets it before the window goes)
  struct WakeHook {
    WakeHook() { set_wake_hook(&Platform::wake_from_any_thread); }
    ~WakeHook() { set_wake_hook(nullptr); }
  } wake_hook;
  l.app.ui_scale = platform.ui_scale();
  l.app.startup_notice = platform.layout_notice();
  if (!platform.layout_notice().empty()) std::cerr << "note: " << platform.layout_notice() << "\n";
  l.app.first_launch = !l.capturing() && !po.ini_path.empty() && !std::filesystem::exists(po.ini_path);
  // the file dialogs' last folder is kept beside the layout
  if (!po.ini_path.empty()) l.app.folder_memory = (std::filesystem::path(po.ini_path).parent_path() / "last-folder").string();
  App app(l.app, platform.font());
  app.export_png = [&platform](const ViewFigure& f, const std::string& path, std::string* error) { return platform.export_png(f, path, error); };
  app.export_gif = [&platform](const std::vector<ViewFigure>& frames, int delay, const std::string& path, std::string* error) {
    return platform.export_gif(frames, delay, path, error);
  };
  // captures show the app, not wherever the X server's pointer happens to be
  const auto no_pointer = [](ImGuiIO& io) { io.MousePos = {-FLT_MAX, -FLT_MAX}; };
  const std::function<void(ImGuiIO&)> inject = l.capturing() || l.check_idle > 0 ? std::function<void(ImGuiIO&)>(no_pointer) : nullptr;
  IdleCheck check{l.check_idle, {}};
  int drawn = 0;
  const auto started = std::chrono::steady_clock::now();
  std::signal(SIGINT, [](int) { g_stop = 1; });
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  // interactive: draw only while something moves, and for a few frames after each input event
  // (ImGui settles hover and focus over two or three frames); otherwise sleep until an event
  const bool interactive = !l.capturing() && l.frames == 0;
  int settle = 3;
  bool was_animating = false;
  auto last_frame = std::chrono::steady_clock::now();
  while (!platform.should_close() && !app.quit_requested() && !g_stop) {
    if (check.on() && check.due(app, started)) return check.finish(platform, app);
    const bool animating = app.animating();
    if (was_animating && !animating) settle = 3;  // an animation's end is drawn (Play, not Pause)
    was_animating = animating;
    if (interactive && settle <= 0 && !animating) {
      platform.wait_events(0.5);
      // a worker's wake-up (a result published, a job ended) draws as an input event does
      if (platform.take_events() == 0 && !platform.take_wake() && !app.animating()) continue;
      settle = 3;
    }
    for (const auto& p : platform.take_dropped()) app.open_path(p);
    // a capture: enough frames, and whatever the options started has finished (at most 120 s)
    const bool waited_out = std::chrono::steady_clock::now() - started > std::chrono::seconds(120);
    if (l.capturing() && drawn >= std::max(l.frames, 1) && (l.no_wait || app.idle() || waited_out)) {
      capture(l, platform, app, inject, drawn);
      return 0;
    }
    // while animating: 60 frames a second for playing trajectories, 20 for training (its live
    // EVFs arrive 20 times a second); swap intervals are not honoured everywhere
    if (interactive) std::this_thread::sleep_until(last_frame + std::chrono::microseconds(app.document().playing() || settle > 0 ? 16'600 : 50'000));
    last_frame = std::chrono::steady_clock::now();
    platform.frame([&] { app.frame(); }, inject, check.on() ? &check.last : nullptr);
    check.last_drawn = std::chrono::steady_clock::now();
    ++drawn;
    settle = platform.take_events() > 0 ? 3 : settle - 1;
    // a layout is saved only when it fits the window (never an off-screen or overlapping one)
    if (platform.layout_save_due() && app.layout_fits()) platform.save_layout();
    if (!l.capturing() && l.frames > 0 && drawn >= l.frames) break;  // closes as the window's close button would
    if (l.capturing() && drawn >= l.frames) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (app.layout_fits()) platform.save_layout();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Launch launch;
  if (const auto code = parse(argc, argv, launch)) return *code;
  try {
    return run(launch);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
