// The app's frame: tour, shortcuts, layout, menus, undo and redo, text scale.
#include "app_harness.hpp"

using namespace ta;
using namespace ta::app;
using namespace ta::app::test;

TEST_CASE("the tour steps forward and back, each step with its own figure") {
  AppOptions opt;
  opt.view = "tour";
  App app(opt, platform().font());
  run(app, 3);
  CHECK(map_doc(app).tour_step() == 0);
  std::vector<render::Image> shots{run(app, 1)};
  for (int i = 1; i < 8; ++i) {
    click(app, app.rect("tour-next")->centre());
    CHECK(map_doc(app).tour_step() == i);
    shots.push_back(run(app, 2));
    const Rect r = *app.rect("figure");
    std::size_t changed = 0;
    for (int y = static_cast<int>(r.min.y); y < static_cast<int>(r.max.y); y += 4)
      for (int x = static_cast<int>(r.min.x); x < static_cast<int>(r.max.x); x += 4) changed += !same(shots[i - 1].at(x, y), shots[i].at(x, y), 0);
    CAPTURE(i);
    CHECK(changed > 100);
    if (i == 2) {  // step 3 frames in red the starts from which min(Q_T, Q_L) is not optimal
      std::size_t red = 0;
      for (int y = static_cast<int>(r.min.y); y < static_cast<int>(r.max.y); ++y)
        for (int x = static_cast<int>(r.min.x); x < static_cast<int>(r.max.x); ++x) red += same(shots[i].at(x, y), {230, 30, 30, 255}, 8);
      CHECK(red > 22 * 8);
    }
  }
  click(app, app.rect("tour-next")->centre());
  CHECK(map_doc(app).tour_step() == 7);  // the last step (beyond the thesis: temporal tasks) stays
  click(app, app.rect("tour-back")->centre());
  CHECK(map_doc(app).tour_step() == 6);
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
  const bool was = app.document().playing();
  press(app, 32);  // GLFW_KEY_SPACE
  CHECK(app.document().playing() != was);
  press(app, 69, true);  // Ctrl+E
  CHECK(app.browsing());
}

TEST_CASE("without any base task the app still runs: only the bounds compose, names are errors") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  while (!map_doc(app).content().bases().names.empty()) map_doc(app).content().remove_base_task(0);
  for (View v : kViews) {
    map_doc(app).select_view(v);
    run(app, 2);
  }
  CHECK(map_doc(app).content().compose("1"));
  run(app, 3);
  CHECK(map_doc(app).content().composed() != nullptr);
  CHECK_FALSE(map_doc(app).content().compose("T"));
  CHECK(map_doc(app).content().expression().error.message.find("unknown task") != std::string::npos);
  std::string problem;
  CHECK_FALSE(map_doc(app).content().add_base_task("not", &problem));  // a keyword
  CHECK_FALSE(problem.empty());
  CHECK(map_doc(app).content().add_base_task("Top", &problem));
  CHECK_FALSE(map_doc(app).content().add_base_task("Top", &problem));  // twice
}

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
  CHECK(map_doc(app).shown_steps() == 0);  // the corner starts' episodes drawn whole, then stepped: the starts alone
  CHECK_FALSE(app.document().playing());
  press(app, 263);  // GLFW_KEY_LEFT
  CHECK(ImGui::GetCurrentContext()->NavId != 0);
  CHECK_FALSE(ImGui::GetCurrentContext()->NavDisableHighlight);  // a visibly focused button
  press(app, 32);  // GLFW_KEY_SPACE
  CHECK(app.document().playing());
  press(app, 32);
  CHECK_FALSE(app.document().playing());
  // with the Train button focused, Space still plays and trains nothing
  const JobStatus before = map_doc(app).training_status();
  click(app, app.rect("train-button")->centre());
  run(app, 3);
  const std::uint64_t trained = map_doc(app).training_status().serial;
  CHECK(trained == before.serial + 1);
  while (!app.idle()) run(app, 1);
  map_doc(app).select_view(View::Trajectories);
  run(app, 2);
  press(app, 32);
  CHECK(app.document().playing());
  CHECK(map_doc(app).training_status().serial == trained);
  // played to the end, Step starts from the first step again
  for (int i = 0; i < 400 && app.document().playing(); ++i) run(app, 1);
  CHECK_FALSE(app.document().playing());
  CHECK(map_doc(app).shown_steps() > 0);
  click(app, app.rect("step-button")->centre());
  CHECK(map_doc(app).shown_steps() == 0);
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
  for (const char* e : {"T | L", "T & L", "!T"}) map_doc(app).content().compose(e);
  run(app, 2);
  const std::vector<std::string> before = map_doc(app).content().history();
  REQUIRE(before.size() >= 3);
  click(app, app.rect("history-T & L")->centre());
  CHECK(map_doc(app).content().expression().text == "T & L");
  CHECK(map_doc(app).content().history() == before);
}

TEST_CASE("undo and redo: walls, goals of base tasks, settings and map switches; Ctrl+Z outside text fields; re-picking a map keeps it") {
  AppOptions opt;
  opt.view = "map";
  App app(opt, platform().font());
  run(app, 3);
  MapContent& s = map_doc(app).content();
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
  map_doc(app).open_shipped("four-rooms-40");
  CHECK(s.world()->domain.goal_count() == 40);
  CHECK(app.notice().find("Ctrl+Z") != std::string::npos);
  run(app, 2);
  // Ctrl+Z with no text field active
  press(app, 'Z', true);
  CHECK(s.world()->domain.goal_count() == 4);
  CHECK(s.world()->settings.slip == doctest::Approx(0.2));
  CHECK(s.map_source() == "four-rooms (edited)");
  map_doc(app).undo();
  CHECK(s.world()->settings.slip == 0.0);
  map_doc(app).undo();
  CHECK(s.bases().sets[0].count() == 2);
  map_doc(app).undo();
  CHECK(s.world()->map().at(5, 1) == cell51);
  CHECK(s.world()->map().at(0, 3) == '.');
  map_doc(app).redo();
  CHECK(s.world()->map().at(5, 1) != cell51);
  map_doc(app).undo();
  map_doc(app).undo();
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
  map_doc(app).open_shipped("four-rooms-40");
  CHECK(s.world() == w);
  run(app, 2);
  CHECK(s.has_evfs());
}

TEST_CASE("a refused edit frames its cell, names it by (row, column), and the message clears once the map is valid") {
  AppOptions opt;
  opt.view = "map";
  App app(opt, platform().font());
  run(app, 3);
  map_doc(app).editing().tool = EditTool::Wall;
  const render::Image before = run(app, 2);
  // opening the corner (0, 0) makes a free cell no goal can be reached from: refused
  click(app, cell_on_screen(app, {0, 0}));
  const Problem& p = map_doc(app).content().map_problem();
  CHECK(p.message.starts_with("cell (0, 0): this free cell is in a region with no goal"));
  CHECK(p.message.find("edited map") == std::string::npos);
  REQUIRE(p.cell);
  CHECK(*p.cell == Cell{0, 0});
  CHECK(app.notice().starts_with("error: cell (0, 0)"));
  CHECK(map_doc(app).content().world()->map().at(0, 0) == '#');  // the map is unchanged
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
  CHECK(map_doc(app).content().map_problem().empty());
  CHECK(app.notice().empty());
  const render::Image after = run(app, 2);
  CHECK(same(pixel(after, {c.x + half + 1, c.y}), render::kWall));
}

TEST_CASE("the Edit and View menus: Undo and Redo follow what can be undone; Reset layout is there") {
  AppOptions opt;
  opt.view = "map";
  App app(opt, platform().font());
  run(app, 3);
  REQUIRE(map_doc(app).content().toggle_wall({0, 3}));
  run(app, 2);
  click(app, app.rect("menu-edit")->centre());
  const render::Image open = frames(app, 2);
  shot("menu-edit", open);
  CHECK(ImGui::IsPopupOpen("##Menu_00", ImGuiPopupFlags_AnyPopupId));
  // Undo is the first item, just under the menu's label
  const Rect edit = *app.rect("menu-edit");
  click(app, {edit.min.x + 20, edit.max.y + ImGui::GetFrameHeight() * 0.6f});
  run(app, 2);
  CHECK(map_doc(app).content().world()->map().at(0, 3) == '#');
  CHECK(map_doc(app).content().can_redo());
  click(app, app.rect("menu-view")->centre());
  shot("menu-view", frames(app, 2));
  press(app, 256);
}

TEST_CASE("figure text grows with --ui-scale (the panels grow too, the figures' text must not shrink)") {
  AppOptions small, large;
  small.view = large.view = "hasse";
  large.ui_scale = 1.5f;
  App a(small, platform().font()), b(large, platform().font());
  run(a, 3);
  const float at_1 = a.document().figure_style().scale;
  run(b, 3);
  const float at_15 = b.document().figure_style().scale;
  MESSAGE("figure text scale at 1600x1000: " << at_1 << " at --ui-scale 1, " << at_15 << " at 1.5");
  CHECK(at_15 > 1.15f * at_1);
  CHECK(at_1 >= 1.0f);  // at 1600x1000 the figures' text is at least its natural size
}

TEST_CASE("removing a goal that base tasks hold is an edit like any other: the tasks lose it") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  MapContent& s = map_doc(app).content();
  const Cell a = s.world()->map().goals[0];  // a: in T and in L
  REQUIRE(s.toggle_goal(a));
  CHECK(s.map_problem().empty());
  CHECK(s.world()->domain.goal_count() == 3);
  CHECK(s.bases().sets[0].count() == 1);  // T: b
  CHECK(s.bases().sets[1].count() == 1);  // L: c
  REQUIRE(s.undo());
  CHECK(s.bases().sets[0].count() == 2);
}

TEST_CASE("undo keeps the last 200 steps: the 201st undo finds nothing, and the map is as the 50th edit left it") {
  AppOptions opt;
  opt.view = "map";
  App app(opt, platform().font());
  run(app, 3);
  MapContent& s = map_doc(app).content();
  // 250 edits, each recorded: the wall at (0, c) for c = 1..5 in turn, opened or closed
  std::vector<std::vector<char>> after;  // the grid after each edit
  for (int i = 0; i < 250; ++i) {
    REQUIRE(s.toggle_wall({0, 1 + i % 5}));
    after.push_back(s.world()->map().cells);
  }
  int undone = 0;
  while (s.undo()) ++undone;
  CHECK(undone == 200);
  CHECK(s.world()->map().cells == after[49]);
  CHECK(s.world()->map().cells != after[48]);
}
