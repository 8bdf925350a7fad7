// The desktop app in a real GLFW window (under xvfb-run): every view drawn and checked at key
// pixels, input fed through ImGui's IO as a user would give it, files opened, PNG export.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include <imgui_internal.h>

#include "app.hpp"
#include "evf_file.hpp"
#include "npz.hpp"
#include "learning.hpp"
#include "map_catalog.hpp"
#include "platform.hpp"

using namespace ta;
using namespace ta::app;

namespace {

Platform& platform() {
  static Platform p(PlatformOptions{1600, 1000, 1.0f, "", true});
  return p;
}

// What the test's "user" is doing with mouse and keyboard; applied after the GLFW backend's
// own input in every frame, as a real device would hold it.
struct Input {
  ImVec2 mouse{-1, -1};
  bool down = false;
  bool ctrl = false, shift = false;
  int key = -1;
  std::string chars;
} g_input;

void apply_input(ImGuiIO& io) {
  io.MousePos = g_input.mouse;
  io.MouseDown[0] = g_input.down;
  io.KeyCtrl = g_input.ctrl;
  io.KeyShift = g_input.shift;
  for (bool& k : io.KeysDown) k = false;
  if (g_input.key >= 0) io.KeysDown[g_input.key] = true;
  if (!g_input.chars.empty()) io.AddInputCharactersUTF8(g_input.chars.c_str());
  g_input.chars.clear();
}

// Runs frames until the app is idle (and at least n frames), returning the last capture.
render::Image run(App& app, int n = 3) {
  render::Image img;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool waited = false;
  for (int i = 0; i < n || (!app.idle() && std::chrono::steady_clock::now() < end); ++i) {
    waited = i >= n;
    platform().frame([&] { app.frame(); }, apply_input, &img);
  }
  if (waited) platform().frame([&] { app.frame(); }, apply_input, &img);  // the finished state drawn
  return img;
}

std::size_t distinct_colours(const render::Image& img) {
  std::set<std::uint32_t> seen;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4 * 7)
    seen.insert(static_cast<std::uint32_t>(img.rgba[i]) << 16 | static_cast<std::uint32_t>(img.rgba[i + 1]) << 8 | img.rgba[i + 2]);
  return seen.size();
}

// Exactly n frames, whatever runs on the workers.
render::Image frames(App& app, int n) {
  render::Image img;
  for (int i = 0; i < n; ++i) platform().frame([&] { app.frame(); }, apply_input, &img);
  return img;
}

// A left click at p: move there, press in one frame, release in the next (frames only, so a
// click during a long training does not wait for it).
void click(App& app, ImVec2 p) {
  g_input.mouse = p;
  frames(app, 1);
  g_input.down = true;
  frames(app, 1);
  g_input.down = false;
  frames(app, 1);
}

// A key held for one frame (GLFW key codes index KeysDown).
void press(App& app, int key, bool ctrl = false) {
  g_input.key = key;
  g_input.ctrl = ctrl;
  run(app, 1);
  g_input.key = -1;
  g_input.ctrl = false;
  run(app, 1);
}

void type(App& app, const std::string& text) {
  g_input.ctrl = true;  // Ctrl+A selects what is there, so typing replaces it
  g_input.key = 65;
  run(app, 1);
  g_input.ctrl = false;
  g_input.key = -1;
  run(app, 1);
  g_input.chars = text;
  run(app, 1);
}

// Where a cell of the current single-grid view is on screen.
ImVec2 cell_on_screen(App& app, Cell c) {
  const ViewFigure& f = app.current_figure();
  const Rect r = *app.rect("figure");
  const ImVec2 size{r.max.x - r.min.x, r.max.y - r.min.y};
  const render::Style st = app.figure_style();
  REQUIRE(f.grid);
  const render::GridLayout g = f.grid(st, size);
  const ImVec2 local = g.cell_centre(c.row, c.col);
  return {r.min.x + local.x, r.min.y + local.y};
}

// With TASKALGEBRA_SHOTS=DIR (scripts/app-screenshots), a state a test reached by clicking is
// kept as DIR/app-NAME.png for the README.
void shot(const std::string& name, const render::Image& img) {
  if (const char* dir = std::getenv("TASKALGEBRA_SHOTS"); dir && *dir) io::write_file_atomically(std::string(dir) + "/app-" + name + ".png", render::encode_png(img));
}

render::Rgba pixel(const render::Image& img, ImVec2 p) { return img.at(static_cast<int>(p.x), static_cast<int>(p.y)); }

bool same(render::Rgba a, render::Rgba b, int tol = 2) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

}  // namespace

TEST_CASE("every view of Four Rooms draws, fills its area and is not blank") {
  App app(AppOptions{}, platform().font());
  for (View v : kViews) {
    CAPTURE(std::string(view_name(v)));
    app.select_view(v);
    const render::Image img = run(app, 4);
    CHECK(img.width == 1600);
    CHECK(img.height == 1000);
    CHECK(app.view() == v);
    REQUIRE(app.rect("figure"));
    // the figure itself: wide enough to fill the view (half of it beside the Laws table), and
    // more in it than a blank page (its own colours, not the panels')
    const Rect r = *app.rect("figure");
    const ImGuiWindow* view = ImGui::FindWindowByName("View");
    REQUIRE(view);
    CHECK(r.max.x - r.min.x >= (v == View::Laws ? 0.4f : 0.85f) * view->Size.x);
    std::set<std::uint32_t> inside;
    std::size_t white = 0, seen = 0;
    for (int y = static_cast<int>(r.min.y); y < static_cast<int>(r.max.y); y += 3)
      for (int x = static_cast<int>(r.min.x); x < static_cast<int>(r.max.x); x += 3) {
        const render::Rgba p = img.at(x, y);
        inside.insert(p.packed());
        white += p.r == 255 && p.g == 255 && p.b == 255;
        ++seen;
      }
    CHECK(inside.size() > 8);
    CHECK(white < seen);  // something is drawn on the white page
  }
}

TEST_CASE("the Map view: walls in the wall colour, desired goals in the top colour of the scale, others at the bottom") {
  AppOptions opt;
  opt.view = "map";
  opt.expr = "T";
  App app(opt, platform().font());
  const render::Image img = run(app, 4);
  const GridMap& m = app.session().world()->map();
  CHECK(same(pixel(img, cell_on_screen(app, {0, 0})), render::kWall));
  // T holds goals a and b (the top room goals); c and d are not desired
  const render::Rgba top = render::sample(render::ColorMap::Viridis, 1.0), bottom = render::sample(render::ColorMap::Viridis, 0.0);
  for (char g : {'a', 'b', 'c', 'd'}) {
    CAPTURE(g);
    const Cell c = m.goals[static_cast<std::size_t>(m.goal_by_letter(g))];
    // a little off the centre: the letter is drawn there
    ImVec2 p = cell_on_screen(app, c);
    const ImVec2 q = cell_on_screen(app, {c.row, c.col + 1});
    p.x -= (q.x - p.x) * 0.3f;
    p.y -= (q.x - p.x) * 0.3f;
    CHECK(same(pixel(img, p), g == 'a' || g == 'b' ? top : bottom, 3));
  }
}

TEST_CASE("typing an expression and pressing Compose changes the result and the view") {
  AppOptions opt;
  opt.view = "policy";
  App app(opt, platform().font());
  const render::Image before = run(app, 4);
  CHECK(app.session().composed_title() == "T");
  click(app, app.rect("expr-input")->centre());
  type(app, "(T | L) & !(T & L)");
  click(app, app.rect("compose-button")->centre());
  const render::Image after = run(app, 3);
  CHECK(app.session().expression().text == "(T | L) & !(T & L)");
  CHECK(app.session().expression().error.empty());
  CHECK(app.session().composed_title() == "(T ∨ L) ∧ ¬(T ∧ L)");
  CHECK(app.session().history().front() == "(T | L) & !(T & L)");
  // the policy of T xor L differs from the policy of T in the figure
  const Rect r = *app.rect("figure");
  std::size_t changed = 0;
  for (int y = static_cast<int>(r.min.y); y < static_cast<int>(r.max.y); y += 3)
    for (int x = static_cast<int>(r.min.x); x < static_cast<int>(r.max.x); x += 3) changed += !same(before.at(x, y), after.at(x, y), 0);
  CHECK(changed > 500);
}

TEST_CASE("a bad expression shows its error under the field and keeps the last result") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  click(app, app.rect("expr-input")->centre());
  type(app, "T & (L |");
  click(app, app.rect("compose-button")->centre());
  run(app, 2);
  CHECK_FALSE(app.session().expression().error.empty());
  CHECK(app.session().expression().error.column == 9);
  CHECK(app.rect("expr-error"));
  CHECK(app.session().composed_title() == "T");
  CHECK(app.session().composed() != nullptr);
}

TEST_CASE("a bad --expr or an unknown task does not crash: the error is in the Compose panel") {
  for (const char* bad : {"T &&& L", "T & Q", ")", "¬"}) {
    CAPTURE(std::string(bad));
    AppOptions opt;
    opt.expr = bad;
    App app(opt, platform().font());
    run(app, 3);
    CHECK_FALSE(app.session().expression().error.empty());
    CHECK(app.rect("expr-error"));
  }
}

TEST_CASE("clicking a node of the Hasse diagram composes that task") {
  AppOptions opt;
  opt.view = "hasse";
  App app(opt, platform().font());
  run(app, 4);
  const ViewFigure& f = app.current_figure();
  const Rect r = *app.rect("figure");
  const ImVec2 size{r.max.x - r.min.x, r.max.y - r.min.y};
  const render::Style st = app.figure_style();
  const render::HasseLayout h = f.hasse(st, size);
  const auto it = std::find(f.node_expressions.begin(), f.node_expressions.end(), "¬T ∧ L");
  REQUIRE(it != f.node_expressions.end());
  const ImVec2 c = h.centre[static_cast<std::size_t>(it - f.node_expressions.begin())];
  click(app, {r.min.x + c.x, r.min.y + c.y});
  run(app, 2);
  CHECK(app.session().composed_title() == "¬T ∧ L");
}

TEST_CASE("picking goals on the Map gives their minimal expression, or says which goals no base task separates") {
  AppOptions opt;
  opt.view = "map";
  App app(opt, platform().font());
  run(app, 3);
  const GridMap& m = app.session().world()->map();
  auto goal = [&](char g) { return m.goals[static_cast<std::size_t>(m.goal_by_letter(g))]; };
  click(app, cell_on_screen(app, goal('b')));
  click(app, cell_on_screen(app, goal('c')));
  bool ok = false;
  CHECK(app.session().picked().count() == 2);
  CHECK(app.session().picked_expression(&ok) == "T ^ L");
  CHECK(ok);
  // with T alone, b and a look alike: {a} cannot be expressed
  app.session().remove_base_task(1);
  run(app, 2);
  click(app, cell_on_screen(app, goal('a')));
  CHECK(app.session().picked_expression(&ok) == "not expressible with these base tasks: no base task separates a and b");
  CHECK_FALSE(ok);
}

TEST_CASE("editing the map by clicking: a wall opens and closes, goals appear and go; a map without reachable goals is refused") {
  AppOptions opt;
  opt.view = "map";
  App app(opt, platform().font());
  run(app, 3);
  app.session().tool = EditTool::Wall;
  run(app, 1);
  const std::uint64_t g0 = app.session().generation();
  click(app, cell_on_screen(app, {0, 3}));
  CHECK(app.session().world()->map().at(0, 3) == '.');
  CHECK(app.session().generation() > g0);
  click(app, cell_on_screen(app, {0, 3}));
  CHECK(app.session().world()->map().at(0, 3) == '#');
  app.session().tool = EditTool::Goal;
  click(app, cell_on_screen(app, {1, 1}));
  CHECK(app.session().world()->domain.goal_count() == 5);
  CHECK(app.session().bases().names.size() == 2);  // T and L keep their goals
  CHECK(app.session().bases().sets[0].count() == 2);
  click(app, cell_on_screen(app, {1, 1}));
  CHECK(app.session().world()->domain.goal_count() == 4);
  run(app, 3);
  CHECK(app.session().has_evfs());  // new exact EVFs for the edited map
}

TEST_CASE("training with eql on the worker from the Train button: progress, live EVFs, then the converged tables") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  CHECK(trainable_learner(app.learner_index()) == LearnerKind::Exact);  // the box shows what made the EVFs
  app.choose_learner(LearnerKind::Eql);
  click(app, app.rect("train-button")->centre());
  int live = 0;
  for (int i = 0; i < 4000 && !app.idle(); ++i) {
    run(app, 1);
    live += app.session().trained() && !app.session().trained()->finished;
  }
  REQUIRE(app.session().trained());
  const auto t = app.session().trained();
  CHECK(t->finished);
  CHECK(t->converged);
  CHECK(t->source == "trained with eql");
  CHECK(t->samples > 1000);
  const JobStatus st = app.training_status();
  MESSAGE("eql in the app: " << st.samples << " steps in " << st.seconds << " s = " << st.samples_per_second << " steps/s; frames with live EVFs: " << live);
  CHECK(st.samples == t->samples);
}

TEST_CASE("opening files: a broken map is refused with its line, a good one replaces the world; models save and load back") {
  App app(AppOptions{}, platform().font());
  app.export_png = [](const ViewFigure& f, const std::string& path, std::string* error) { return platform().export_png(f, path, error); };
  run(app, 3);
  const auto tmp = std::filesystem::temp_directory_path() / "taskalgebra-app-test";
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp);
  std::ofstream(tmp / "bad.map") << "name bad\n#####\n#a.x\n#####\n";
  const auto before = app.session().world();
  app.open_path((tmp / "bad.map").string());
  CHECK(app.notice().starts_with("error"));
  CHECK(app.notice().find("bad.map:3:") != std::string::npos);  // the line of the problem
  CHECK(app.session().world() == before);
  app.open_path(TASKALGEBRA_TEST_DATA "/tiny.map");
  CHECK(app.notice().starts_with("opened"));
  CHECK(app.session().world()->map().name != "four-rooms");

  app.open_path(TASKALGEBRA_ASSETS_DIR "/maps/four-rooms.map");
  run(app, 3);
  REQUIRE(app.session().has_evfs());
  app.save_models((tmp / "models").string());
  CHECK(app.notice().starts_with("saved 2 EVFs"));
  CHECK(std::filesystem::exists(tmp / "models" / "T.npz"));
  CHECK(std::filesystem::exists(tmp / "models" / "L.npz"));
  app.session().compose("T ^ L");
  const Evf composed = *app.session().composed();

  AppOptions other_opt;
  other_opt.map = "four-rooms-40";
  App other(other_opt, platform().font());
  run(other, 3);
  other.open_path((tmp / "models" / "L.npz").string());
  CHECK(other.notice().starts_with("loaded 2 EVFs"));
  run(other, 2);
  CHECK(other.session().world()->domain.goal_count() == 4);
  REQUIRE(other.session().bases().names.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& name = other.session().bases().names[i];
    const auto j = static_cast<std::size_t>(std::find(app.session().bases().names.begin(), app.session().bases().names.end(), name) - app.session().bases().names.begin());
    REQUIRE(j < 2);
    CHECK(other.session().bases().sets[i] == app.session().bases().sets[j]);
  }
  REQUIRE(other.session().compose("T ^ L"));
  CHECK(other.session().composed()->q == composed.q);
  CHECK(other.session().trained()->source.starts_with("loaded from"));
  // a file that is not a model is refused and changes nothing
  std::ofstream(tmp / "junk.npz") << "not a zip";
  const auto w = other.session().world();
  other.open_path((tmp / "junk.npz").string());
  CHECK(other.notice().starts_with("error"));
  CHECK(other.session().world() == w);

  // export: the view's own figure at its natural size
  app.select_view(View::Evf);
  run(app, 2);
  app.export_view((tmp / "view.png").string());
  CHECK(app.notice().starts_with("exported"));
  std::ifstream in(tmp / "view.png", std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  const render::Image img = render::decode_png(bytes);
  CHECK(img.width == app.current_figure().width);
  CHECK(img.height == app.current_figure().height);
  CHECK(distinct_colours(img) > 20);
  // the white page of the headless figures
  CHECK(same(img.at(2, 2), render::Rgba{255, 255, 255, 255}, 0));
  app.export_view((tmp / "no-such-folder" / "view.png").string());
  CHECK(app.notice().starts_with("error"));

  // the composed EVF as a model file: its expression, its values and the bounds
  app.export_evf((tmp / "xor.npz").string());
  CHECK(app.notice().starts_with("exported"));
  const io::EvfModel m = io::load_evf_model((tmp / "xor.npz").string());
  CHECK(m.task == "T ^ L");
  CHECK(m.q.q == composed.q);
  CHECK(m.sup.has_value());
  CHECK(m.inf.has_value());
}

TEST_CASE("an experiment runs from the app on the worker and its plot replaces the placeholder") {
  AppOptions opt;
  opt.view = "experiments";
  App app(opt, platform().font());
  const render::Image before = run(app, 3);
  CHECK(app.current_figure().width == 800);  // the "run an experiment" message
  click(app, app.rect("experiment-run")->centre());  // samples, 5 runs
  const render::Image after = run(app, 3);  // waits for the worker
  CHECK(app.current_figure().width == 860);  // the plot of thesis Fig. 4.5
  // the figure's area: a few text colours before, the plot's lines, bands and ticks after
  const Rect r = *app.rect("figure");
  auto colours_in = [&](const render::Image& img) {
    std::set<std::uint32_t> seen;
    for (int y = static_cast<int>(r.min.y); y < static_cast<int>(r.max.y); y += 2)
      for (int x = static_cast<int>(r.min.x); x < static_cast<int>(r.max.x); x += 2) seen.insert(img.at(x, y).packed());
    return seen.size();
  };
  CHECK(colours_in(after) > colours_in(before));
}

TEST_CASE("the tour steps forward and back, each step with its own figure") {
  AppOptions opt;
  opt.view = "tour";
  App app(opt, platform().font());
  run(app, 3);
  CHECK(app.tour_step() == 0);
  std::vector<render::Image> shots{run(app, 1)};
  for (int i = 1; i < 7; ++i) {
    click(app, app.rect("tour-next")->centre());
    CHECK(app.tour_step() == i);
    shots.push_back(run(app, 2));
    const Rect r = *app.rect("figure");
    std::size_t changed = 0;
    for (int y = static_cast<int>(r.min.y); y < static_cast<int>(r.max.y); y += 4)
      for (int x = static_cast<int>(r.min.x); x < static_cast<int>(r.max.x); x += 4) changed += !same(shots[i - 1].at(x, y), shots[i].at(x, y), 0);
    CAPTURE(i);
    CHECK(changed > 100);
  }
  click(app, app.rect("tour-next")->centre());
  CHECK(app.tour_step() == 6);  // the last step stays
  click(app, app.rect("tour-back")->centre());
  CHECK(app.tour_step() == 5);
}

TEST_CASE("shortcuts: F1 toggles the help, Ctrl+E opens the export dialog, Space plays trajectories") {
  AppOptions opt;
  opt.view = "trajectories";
  App app(opt, platform().font());
  run(app, 3);
  CHECK_FALSE(app.rect("help-window"));
  press(app, 290);  // GLFW_KEY_F1
  CHECK(app.rect("help-window"));
  press(app, 290);
  CHECK_FALSE(app.rect("help-window"));
  const bool was = app.playing();
  press(app, 32);  // GLFW_KEY_SPACE
  CHECK(app.playing() != was);
  press(app, 69, true);  // Ctrl+E
  CHECK(app.browsing());
}

TEST_CASE("without any base task the app still runs: only the bounds compose, names are errors") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  while (!app.session().bases().names.empty()) app.session().remove_base_task(0);
  for (View v : kViews) {
    app.select_view(v);
    run(app, 2);
  }
  CHECK(app.session().compose("1"));
  run(app, 3);
  CHECK(app.session().composed() != nullptr);
  CHECK_FALSE(app.session().compose("T"));
  CHECK(app.session().expression().error.message.find("unknown task") != std::string::npos);
  std::string problem;
  CHECK_FALSE(app.session().add_base_task("not", &problem));  // a keyword
  CHECK_FALSE(problem.empty());
  CHECK(app.session().add_base_task("Top", &problem));
  CHECK_FALSE(app.session().add_base_task("Top", &problem));  // twice
}

TEST_CASE("an app closed mid-training stops its worker before its snapshots go (ASan checks the order)") {
  for (int i = 0; i < 3; ++i) {
    AppOptions opt;
    opt.map = "four-rooms-40";
    opt.learner = "eql";
    App app(opt, platform().font());
    platform().frame([&] { app.frame(); }, apply_input);  // starts training
    std::this_thread::sleep_for(std::chrono::milliseconds(5 * i));
    CHECK(app.training_status().title == "train eql");
  }
}

TEST_CASE("clicking a row of the Boolean table composes that task") {
  AppOptions opt;
  opt.view = "table";
  App app(opt, platform().font());
  run(app, 4);
  const ViewFigure& f = app.current_figure();
  REQUIRE(f.table_row);
  const Rect r = *app.rect("figure");
  const ImVec2 size{r.max.x - r.min.x, r.max.y - r.min.y};
  const render::Style st = app.figure_style();
  const auto it = std::find(f.node_expressions.begin(), f.node_expressions.end(), "T ⊻ L");
  REQUIRE(it != f.node_expressions.end());
  // find the row's height by asking the layout, then click in its middle
  float y = -1;
  for (float t = 0; t < size.y && y < 0; t += 1)
    if (f.table_row(st, size, t) == static_cast<int>(it - f.node_expressions.begin())) y = t;
  REQUIRE(y >= 0);
  click(app, {r.min.x + size.x * 0.3f, r.min.y + y + st.size(10)});
  run(app, 2);
  CHECK(app.session().composed_title() == "T ⊻ L");
  CHECK(app.notice() == "composed T ⊻ L from the table");
}

namespace {

// The four panels' rectangles, as ImGui has them now.
Rect panel(const char* name) {
  const ImGuiWindow* w = ImGui::FindWindowByName(name);
  REQUIRE(w);
  return {w->Pos, {w->Pos.x + w->Size.x, w->Pos.y + w->Size.y}};
}

bool inside(const Rect& r, const Rect& outer) {
  return r.min.x >= outer.min.x - 1 && r.min.y >= outer.min.y - 1 && r.max.x <= outer.max.x + 1 && r.max.y <= outer.max.y + 1;
}

}  // namespace

TEST_CASE("shrinking the window to 800x500 and enlarging it again re-fits every panel; a dragged layout resets") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  CHECK(app.layout_fits());
  platform().set_size(800, 500);
  run(app, 3);
  CHECK(ImGui::GetMainViewport()->Size.x == 800);
  CHECK(app.layout_fits());
  platform().set_size(1600, 1000);
  run(app, 3);
  CHECK(app.layout_fits());
  // the Compose field and the Train button are visible inside their own panels
  CHECK(inside(*app.rect("expr-input"), panel("Compose")));
  CHECK(inside(*app.rect("train-button"), panel("Base tasks")));
  CHECK(panel("Compose").min.y >= panel("Base tasks").max.y - 1);
  CHECK(panel("View").max.x >= 1599);
  // a panel dragged over another: not a layout to save, and View > Reset layout puts it back
  ImGui::SetWindowPos("Compose", {600, 300});
  run(app, 2);
  CHECK_FALSE(app.layout_fits());
  app.reset_layout();
  run(app, 2);
  CHECK(app.layout_fits());
  CHECK(panel("Compose").min.x == 0);
}

TEST_CASE("Space plays trajectories even when a button has the keyboard focus; Step after the end starts again") {
  AppOptions opt;
  opt.view = "trajectories";
  App app(opt, platform().font());
  run(app, 3);
  // Step clicked, then the Left arrow: keyboard navigation moves the focus onto Play, which
  // Space must not press as well (Play pressed plus the play key would cancel out)
  click(app, app.rect("step-button")->centre());
  CHECK(app.shown_steps() == 1);  // the corner starts drawn whole, then stepped from the start
  CHECK_FALSE(app.playing());
  press(app, 263);  // GLFW_KEY_LEFT
  CHECK(ImGui::GetCurrentContext()->NavId != 0);
  CHECK_FALSE(ImGui::GetCurrentContext()->NavDisableHighlight);  // a visibly focused button
  press(app, 32);  // GLFW_KEY_SPACE
  CHECK(app.playing());
  press(app, 32);
  CHECK_FALSE(app.playing());
  // with the Train button focused, Space still plays and trains nothing
  const JobStatus before = app.training_status();
  click(app, app.rect("train-button")->centre());
  run(app, 3);
  const std::uint64_t trained = app.training_status().serial;
  CHECK(trained == before.serial + 1);
  while (!app.idle()) run(app, 1);
  app.select_view(View::Trajectories);
  run(app, 2);
  press(app, 32);
  CHECK(app.playing());
  CHECK(app.training_status().serial == trained);
  // played to the end, Step starts from the first step again
  for (int i = 0; i < 400 && app.playing(); ++i) run(app, 1);
  CHECK_FALSE(app.playing());
  CHECK(app.shown_steps() > 1);
  click(app, app.rect("step-button")->centre());
  CHECK(app.shown_steps() == 1);
}

TEST_CASE("Esc closes the file dialog and the help window") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  press(app, 69, true);  // Ctrl+E
  CHECK(app.browsing());
  press(app, 256);  // GLFW_KEY_ESCAPE
  CHECK_FALSE(app.browsing());
  press(app, 290);  // F1
  CHECK(app.rect("help-window"));
  press(app, 256);
  run(app, 1);
  CHECK_FALSE(app.rect("help-window"));
}

TEST_CASE("a history entry clicked is composed where it is: the list does not move under the cursor") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  for (const char* e : {"T | L", "T & L", "!T"}) app.session().compose(e);
  run(app, 2);
  const std::vector<std::string> before = app.session().history();
  REQUIRE(before.size() >= 3);
  click(app, app.rect("history-T & L")->centre());
  CHECK(app.session().expression().text == "T & L");
  CHECK(app.session().history() == before);
}

TEST_CASE("training controls in the app: pause holds, Step adds one chunk, Cancel says the EVFs are partial and one click brings the exact ones back") {
  AppOptions opt;
  opt.map = "four-rooms-40";
  opt.learner = "eql";
  opt.speed = 1000;
  opt.view = "policy";
  App app(opt, platform().font());
  for (int i = 0; i < 200 && app.training_status().samples == 0; ++i) frames(app, 1);
  CHECK(app.training_status().state == JobState::Running);
  CHECK(app.rect("progress"));
  click(app, app.rect("pause-button")->centre());
  for (int i = 0; i < 100 && app.animating(); ++i) frames(app, 1);
  CHECK(app.training_status().state == JobState::Paused);
  CHECK_FALSE(app.animating());  // parked: nothing moves, the window may sleep
  const long held = app.training_status().samples;
  frames(app, 10);
  CHECK(app.training_status().samples == held);
  click(app, app.rect("step-training")->centre());  // 1,000 steps at 1k steps/s
  for (int i = 0; i < 200 && app.training_status().samples == held; ++i) frames(app, 1);
  CHECK(app.training_status().samples == held + 1000);
  CHECK(app.training_status().state == JobState::Paused);
  shot("training-paused", frames(app, 2));
  click(app, app.rect("cancel-button")->centre());
  frames(app, 3);
  CHECK(app.training_status().state == JobState::Cancelled);
  REQUIRE(app.session().trained());
  CHECK_FALSE(app.session().trained()->finished);
  REQUIRE(app.rect("use-exact"));  // "These EVFs are only partly learned ..."
  click(app, app.rect("use-exact")->centre());
  run(app, 3);  // until the exact EVFs are in
  REQUIRE(app.session().trained());
  CHECK(app.session().trained()->finished);
  CHECK(app.session().trained()->learner == LearnerKind::Exact);
  CHECK(trainable_learner(app.learner_index()) == LearnerKind::Exact);
  frames(app, 2);
  CHECK_FALSE(app.rect("use-exact"));
}

TEST_CASE("during live training the colour range stays fixed at the task class's bounds; finished EVFs use their own") {
  AppOptions opt;
  opt.learner = "eql";
  opt.speed = 20'000;
  opt.view = "evf";
  App app(opt, platform().font());
  for (int i = 0; i < 300 && !(app.session().trained() && app.session().trained()->samples > 0); ++i) frames(app, 1);
  REQUIRE(app.session().trained());
  REQUIRE_FALSE(app.session().trained()->finished);
  const long first_samples = app.session().trained()->samples;
  const render::Scale first = *app.current_figure().colors;
  for (int i = 0; i < 300 && app.session().trained()->samples == first_samples; ++i) frames(app, 1);
  REQUIRE(app.session().trained()->samples > first_samples);
  REQUIRE_FALSE(app.session().trained()->finished);
  const render::Scale later = *app.current_figure().colors;
  CHECK(first.lo == later.lo);
  CHECK(first.hi == later.hi);
  // r_U = 2 at the top; the bottom is r_MIN = -0.1 plus the diameter's 20 steps of -0.1
  CHECK(first.hi == doctest::Approx(2.0));
  CHECK(first.lo == doctest::Approx(-2.1));
  app.set_speed(0);
  run(app, 3);
  REQUIRE(app.session().trained()->finished);
  const render::Scale done = *app.current_figure().colors;
  CHECK(done.hi == doctest::Approx(2.0));
  CHECK(done.lo > -2.1);  // the exact values' own range
}

TEST_CASE("undo and redo: walls, goals of base tasks, settings and map switches; Ctrl+Z outside text fields; re-picking a map keeps it") {
  AppOptions opt;
  opt.view = "map";
  App app(opt, platform().font());
  run(app, 3);
  Session& s = app.session();
  CHECK_FALSE(s.can_undo());
  REQUIRE(s.toggle_wall({0, 3}));
  CHECK(s.world()->map().at(0, 3) == '.');
  const char cell51 = s.world()->map().at(5, 1);
  REQUIRE(s.toggle_wall({5, 1}));
  CHECK(s.map_source() == "four-rooms (edited)");  // once, however many edits
  s.toggle_goal_of_base(0, 3);                     // T gets d
  CHECK(s.bases().sets[0].count() == 3);
  WorldSettings ws = s.world()->settings;
  ws.slip = 0.2;
  REQUIRE(s.apply_settings(ws));
  app.open_shipped("four-rooms-40");
  CHECK(s.world()->domain.goal_count() == 40);
  CHECK(app.notice().find("Ctrl+Z") != std::string::npos);
  run(app, 2);
  // Ctrl+Z with no text field active
  press(app, 'Z', true);
  CHECK(s.world()->domain.goal_count() == 4);
  CHECK(s.world()->settings.slip == doctest::Approx(0.2));
  CHECK(s.map_source() == "four-rooms (edited)");
  app.undo();
  CHECK(s.world()->settings.slip == 0.0);
  app.undo();
  CHECK(s.bases().sets[0].count() == 2);
  app.undo();
  CHECK(s.world()->map().at(5, 1) == cell51);
  CHECK(s.world()->map().at(0, 3) == '.');
  app.redo();
  CHECK(s.world()->map().at(5, 1) != cell51);
  app.undo();
  app.undo();
  CHECK(s.world()->map().at(0, 3) == '#');
  CHECK_FALSE(s.can_undo());
  CHECK(s.map_source() == "four-rooms");
  // redo all the way, with Ctrl+Shift+Z
  g_input.shift = true;
  for (int i = 0; i < 5; ++i) press(app, 'Z', true);
  g_input.shift = false;
  CHECK(s.world()->domain.goal_count() == 40);
  CHECK_FALSE(s.can_redo());
  // re-picking the map that is open changes nothing
  const auto w = s.world();
  app.open_shipped("four-rooms-40");
  CHECK(s.world() == w);
  run(app, 2);
  CHECK(s.has_evfs());
}

TEST_CASE("a refused edit frames its cell, names it by (row, column), and the message clears once the map is valid") {
  AppOptions opt;
  opt.view = "map";
  App app(opt, platform().font());
  run(app, 3);
  app.session().tool = EditTool::Wall;
  const render::Image before = run(app, 2);
  // opening the corner (0, 0) makes a free cell no goal can be reached from: refused
  click(app, cell_on_screen(app, {0, 0}));
  const Problem& p = app.session().map_problem();
  CHECK(p.message.starts_with("cell (0, 0): this free cell is in a region with no goal"));
  CHECK(p.message.find("edited map") == std::string::npos);
  REQUIRE(p.cell);
  CHECK(*p.cell == Cell{0, 0});
  CHECK(app.notice().starts_with("error: cell (0, 0)"));
  CHECK(app.session().world()->map().at(0, 0) == '#');  // the map is unchanged
  const render::Image framed = run(app, 2);
  shot("refused-edit", framed);
  // the red frame: on the cell's border, where the wall colour was
  const ImVec2 c = cell_on_screen(app, {0, 0}), right = cell_on_screen(app, {0, 1});
  const float half = (right.x - c.x) / 2;
  const render::Rgba edge = pixel(framed, {c.x + half + 1, c.y});
  CHECK(edge.r > 200);
  CHECK(edge.g < 60);
  CHECK(same(pixel(before, {c.x + half + 1, c.y}), render::kWall));
  // a good edit: the message and the frame go
  click(app, cell_on_screen(app, {0, 3}));
  CHECK(app.session().map_problem().empty());
  CHECK(app.notice().empty());
  const render::Image after = run(app, 2);
  CHECK(same(pixel(after, {c.x + half + 1, c.y}), render::kWall));
}

TEST_CASE("Save map as .map round-trips through parse_map with the edits and the base tasks") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  Session& s = app.session();
  REQUIRE(s.toggle_wall({0, 3}));
  s.tool = EditTool::None;
  REQUIRE(s.toggle_goal({1, 1}));  // a fifth goal
  std::string problem;
  REQUIRE(s.add_base_task("Corner", &problem));
  s.toggle_goal_of_base(2, static_cast<std::size_t>(s.world()->map().goal_at({1, 1})));
  const auto tmp = std::filesystem::temp_directory_path() / "taskalgebra-save-map";
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp);
  app.save_map((tmp / "edited.map").string());
  CHECK(app.notice().starts_with("saved the map"));
  const GridMap back = load_map_file((tmp / "edited.map").string());
  const GridMap& now = s.world()->map();
  CHECK(back.cells == now.cells);
  CHECK(back.goals == now.goals);
  const BaseTasks tasks = named_boolean_tasks(back);
  CHECK(tasks.names == s.bases().names);
  CHECK(tasks.sets == s.bases().sets);
  // the file opens as the same map, its name shown in the selector's place
  App other(AppOptions{}, platform().font());
  other.open_path((tmp / "edited.map").string());
  CHECK(other.session().world()->map().cells == now.cells);
  CHECK(other.session().bases().names == s.bases().names);
  // and a folder that does not exist yet is no error for Save (it is created)
  other.open_dialog(cmd::Dialog::SaveModels);
  other.browser().go_to((tmp / "new-folder").string());
  CHECK(other.browser().error().empty());
  CHECK_FALSE(other.browser().note().empty());
  other.browser().go_to((tmp / "edited.map" / "x").string());  // not a folder: not creatable
  press(other, 256);
}

TEST_CASE("Load keeps the saved order and names of the base tasks") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  std::string problem;
  REQUIRE(app.session().add_base_task("Alpha", &problem));  // after T and L: not alphabetical
  app.session().toggle_goal_of_base(2, 3);
  run(app, 3);
  const auto tmp = std::filesystem::temp_directory_path() / "taskalgebra-load-order";
  std::filesystem::remove_all(tmp);
  app.save_models((tmp / "set").string());
  REQUIRE(app.notice().starts_with("saved 3 EVFs"));
  App other(AppOptions{}, platform().font());
  other.load_models((tmp / "set" / "Alpha.npz").string());
  REQUIRE(other.notice().starts_with("loaded 3 EVFs"));
  CHECK(other.session().bases().names == std::vector<std::string>{"T", "L", "Alpha"});
  CHECK(other.session().bases().sets == app.session().bases().sets);
}

TEST_CASE("the Edit and View menus: Undo and Redo follow what can be undone; Reset layout is there") {
  AppOptions opt;
  opt.view = "map";
  App app(opt, platform().font());
  run(app, 3);
  REQUIRE(app.session().toggle_wall({0, 3}));
  run(app, 2);
  click(app, app.rect("menu-edit")->centre());
  const render::Image open = frames(app, 2);
  shot("menu-edit", open);
  CHECK(ImGui::IsPopupOpen("##Menu_00", ImGuiPopupFlags_AnyPopupId));
  // Undo is the first item, just under the menu's label
  const Rect edit = *app.rect("menu-edit");
  click(app, {edit.min.x + 20, edit.max.y + ImGui::GetFrameHeight() * 0.6f});
  run(app, 2);
  CHECK(app.session().world()->map().at(0, 3) == '#');
  CHECK(app.session().can_redo());
  click(app, app.rect("menu-view")->centre());
  shot("menu-view", frames(app, 2));
  press(app, 256);
}

TEST_CASE("models saved by the app and learned by the CLI on the same map compose together, in the CLI and in the app") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  const auto tmp = std::filesystem::temp_directory_path() / "taskalgebra-mixed-models";
  std::filesystem::remove_all(tmp);
  app.save_models((tmp / "set").string());
  REQUIRE(app.notice().starts_with("saved 2 EVFs"));
  const std::string cli = TASKALGEBRA_CLI;
  const std::string learned = (tmp / "set" / "Lcli.npz").string(), out = (tmp / "out.json").string();
  REQUIRE(std::system((cli + " learn --map four-rooms --task L --name Lcli --learner exact --out " + learned + " > /dev/null").c_str()) == 0);
  // the CLI composes the app's T with its own L (the two map texts differ; the structure does not)
  REQUIRE(std::system((cli + " compose --load " + (tmp / "set" / "T.npz").string() + " --load " + learned + " --expr 'T & !Lcli' --json > " + out).c_str()) == 0);
  std::ifstream in(out);
  const std::string json((std::istreambuf_iterator<char>(in)), {});
  CHECK(json.find("\"optimal_starts\":104") != std::string::npos);
  // the app loads the mixed folder: its two tasks in the saved order, the CLI's after them
  App other(AppOptions{}, platform().font());
  other.load_models((tmp / "set" / "T.npz").string());
  REQUIRE(other.notice().starts_with("loaded 3 EVFs"));
  CHECK(other.session().bases().names == std::vector<std::string>{"T", "L", "Lcli"});
  CHECK(other.session().bases().sets[2] == other.session().bases().sets[1]);  // L's goals, read from "L" over its map
  // a model of another map beside them is skipped, and said so
  REQUIRE(std::system((cli + " learn --map four-rooms-40 --task B0 --learner exact --out " + (tmp / "set" / "B0.npz").string() + " > /dev/null").c_str()) == 0);
  other.load_models((tmp / "set" / "T.npz").string());
  CHECK(other.notice().find("loaded 3 EVFs") == 0);
  CHECK(other.notice().find("1 other files skipped") != std::string::npos);
}

TEST_CASE("figure text grows with --ui-scale (the panels grow too, the figures' text must not shrink)") {
  AppOptions small, large;
  small.view = large.view = "hasse";
  large.ui_scale = 1.5f;
  App a(small, platform().font()), b(large, platform().font());
  run(a, 3);
  const float at_1 = a.figure_style().scale;
  run(b, 3);
  const float at_15 = b.figure_style().scale;
  MESSAGE("figure text scale at 1600x1000: " << at_1 << " at --ui-scale 1, " << at_15 << " at 1.5");
  CHECK(at_15 > 1.15f * at_1);
  CHECK(at_1 >= 1.0f);  // at 1600x1000 the figures' text is at least its natural size
}

TEST_CASE("removing a goal that base tasks hold is an edit like any other: the tasks lose it") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  Session& s = app.session();
  const Cell a = s.world()->map().goals[0];  // a: in T and in L
  REQUIRE(s.toggle_goal(a));
  CHECK(s.map_problem().empty());
  CHECK(s.world()->domain.goal_count() == 3);
  CHECK(s.bases().sets[0].count() == 1);  // T: b
  CHECK(s.bases().sets[1].count() == 1);  // L: c
  REQUIRE(s.undo());
  CHECK(s.bases().sets[0].count() == 2);
}
