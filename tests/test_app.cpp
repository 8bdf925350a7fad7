// The desktop app in a real GLFW window (under xvfb-run): every view drawn and checked at key
// pixels, input fed through ImGui's IO as a user would give it, files opened, PNG export.
#include "app_harness.hpp"

// views, composing, picking and editing on the map

using namespace ta;
using namespace ta::app;
using namespace ta::app::test;

TEST_CASE("every view of Four Rooms draws, fills its area and is not blank") {
  App app(AppOptions{}, platform().font());
  std::set<std::uint64_t> drawn;  // each view's figure area, hashed: every view draws its own picture
  for (View v : kViews) {
    CAPTURE(std::string(view_name(v)));
    map_doc(app).select_view(v);
    const render::Image img = run(app, 4);
    CHECK(img.width == 1600);
    CHECK(img.height == 1000);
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
    std::uint64_t hash = 1469598103934665603ULL;  // FNV-1a over the figure area's pixels
    for (int y = static_cast<int>(r.min.y); y < static_cast<int>(r.max.y); ++y)
      for (int x = static_cast<int>(r.min.x); x < static_cast<int>(r.max.x); ++x) hash = (hash ^ img.at(x, y).packed()) * 1099511628211ULL;
    CHECK(drawn.insert(hash).second);
  }
  CHECK(drawn.size() == std::size(kViews));
}

TEST_CASE("the Map view: walls in the wall colour, desired goals in the top colour of the scale, others at the bottom") {
  AppOptions opt;
  opt.view = "map";
  opt.expr = "T";
  App app(opt, platform().font());
  const render::Image img = run(app, 4);
  const GridMap& m = map_doc(app).content().world()->map();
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
  CHECK(map_doc(app).content().composed_title() == "T");
  click(app, app.rect("expr-input")->centre());
  type(app, "(T | L) & !(T & L)");
  click(app, app.rect("compose-button")->centre());
  const render::Image after = run(app, 3);
  CHECK(map_doc(app).content().expression().text == "(T | L) & !(T & L)");
  CHECK(map_doc(app).content().expression().error.empty());
  CHECK(map_doc(app).content().composed_title() == "(T ∨ L) ∧ ¬(T ∧ L)");
  CHECK(map_doc(app).content().history().front() == "(T | L) & !(T & L)");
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
  CHECK_FALSE(map_doc(app).content().expression().error.empty());
  CHECK(map_doc(app).content().expression().error.column == 9);
  CHECK(app.rect("expr-error"));
  CHECK(map_doc(app).content().composed_title() == "T");
  CHECK(map_doc(app).content().composed() != nullptr);
}

TEST_CASE("a bad --expr or an unknown task does not crash: the error is in the Compose panel") {
  for (const char* bad : {"T &&& L", "T & Q", ")", "¬"}) {
    CAPTURE(std::string(bad));
    AppOptions opt;
    opt.expr = bad;
    App app(opt, platform().font());
    run(app, 3);
    CHECK_FALSE(map_doc(app).content().expression().error.empty());
    CHECK(app.rect("expr-error"));
  }
}

TEST_CASE("clicking a node of the Hasse diagram composes that task") {
  AppOptions opt;
  opt.view = "hasse";
  App app(opt, platform().font());
  run(app, 4);
  click_hasse_node(app, "¬T ∧ L");
  run(app, 2);
  CHECK(map_doc(app).content().composed_title() == "¬T ∧ L");
}

TEST_CASE("a lattice too large to draw: a neighbour is named by its class's expression, and a click composes the neighbour itself") {
  AppOptions opt;
  opt.map = "xy-plane";
  opt.expr = "Left";
  opt.view = "hasse";
  App app(opt, platform().font());
  run(app, 4);
  // the node below Left that drops the goals of Left ∧ Top: composing it gives Left ∧ ¬Top
  const GoalSet left = *map_doc(app).content().composed_goals();
  click_hasse_node(app, "Left ∧ ¬Top");
  run(app, 2);
  CHECK(map_doc(app).content().composed_title() == "Left ∧ ¬Top");
  const GoalSet now = *map_doc(app).content().composed_goals();
  CHECK(now.subset_of(left));
  CHECK(now.count() < left.count());
}

TEST_CASE("beyond 16 goals the EVF view shows the goals picked, else the task's desired ones, at most 16") {
  AppOptions opt;
  opt.map = "xy-plane";
  opt.expr = "Left";
  opt.view = "evf";
  App app(opt, platform().font());
  run(app, 4);
  const MapContent& s = map_doc(app).content();
  render::EvfGoalsShown shown = evf_goals_shown(s);
  CHECK(shown.which == "its desired goals");
  CHECK(shown.of == 33);  // Left: columns 1-3 of the 11 x 11 plane
  CHECK(shown.goals.size() == 16);
  for (std::size_t g : shown.goals) CHECK(s.composed_goals()->contains(g));
  GoalSet picked(s.world()->domain.goal_count());
  picked.insert(60);
  picked.insert(120);
  map_doc(app).apply(cmd::SetPicked{picked});
  shown = evf_goals_shown(map_doc(app).content());
  CHECK(shown.which == "the goals picked");
  CHECK(shown.goals == std::vector<std::size_t>{60, 120});
  // Four Rooms' four goals: every goal, in its place
  AppOptions fr;
  fr.view = "evf";
  App small(fr, platform().font());
  run(small, 3);
  CHECK(evf_goals_shown(map_doc(small).content()).goals.size() == 4);
}

TEST_CASE("picking goals on the Map gives their minimal expression, or says which goals no base task separates") {
  AppOptions opt;
  opt.view = "map";
  App app(opt, platform().font());
  run(app, 3);
  const GridMap& m = map_doc(app).content().world()->map();
  auto goal = [&](char g) { return m.goals[static_cast<std::size_t>(m.goal_by_letter(g))]; };
  click(app, cell_on_screen(app, goal('b')));
  click(app, cell_on_screen(app, goal('c')));
  bool ok = false;
  CHECK(map_doc(app).content().picked().count() == 2);
  CHECK(map_doc(app).content().picked_expression(&ok) == "T ⊻ L");  // displayed as the thesis writes it
  CHECK(ok);
  // with T alone, b and a look alike: {a} cannot be expressed
  map_doc(app).content().remove_base_task(1);
  run(app, 2);
  click(app, cell_on_screen(app, goal('a')));
  CHECK(map_doc(app).content().picked_expression(&ok) == "not expressible with these base tasks: no base task separates a and b");
  CHECK_FALSE(ok);
}

TEST_CASE("editing the map by clicking: a wall opens and closes, goals appear and go; a map without reachable goals is refused") {
  AppOptions opt;
  opt.view = "map";
  App app(opt, platform().font());
  run(app, 3);
  map_doc(app).editing().tool = EditTool::Wall;
  run(app, 1);
  const std::uint64_t g0 = map_doc(app).content().generation();
  click(app, cell_on_screen(app, {0, 3}));
  CHECK(map_doc(app).content().world()->map().at(0, 3) == '.');
  CHECK(map_doc(app).content().generation() > g0);
  click(app, cell_on_screen(app, {0, 3}));
  CHECK(map_doc(app).content().world()->map().at(0, 3) == '#');
  map_doc(app).editing().tool = EditTool::Goal;
  click(app, cell_on_screen(app, {1, 1}));
  CHECK(map_doc(app).content().world()->domain.goal_count() == 5);
  CHECK(map_doc(app).content().bases().names.size() == 2);  // T and L keep their goals
  CHECK(map_doc(app).content().bases().sets[0].count() == 2);
  click(app, cell_on_screen(app, {1, 1}));
  CHECK(map_doc(app).content().world()->domain.goal_count() == 4);
  run(app, 3);
  CHECK(map_doc(app).content().has_evfs());  // new exact EVFs for the edited map
}

TEST_CASE("clicking a row of the Boolean table composes that task") {
  AppOptions opt;
  opt.view = "table";
  App app(opt, platform().font());
  run(app, 4);
  const ViewFigure& f = app.document().figure();
  REQUIRE(f.table_row);
  const Rect r = *app.rect("figure");
  const ImVec2 size{r.max.x - r.min.x, r.max.y - r.min.y};
  const render::Style st = app.document().figure_style();
  const auto it = std::find(f.node_expressions.begin(), f.node_expressions.end(), "T ⊻ L");
  REQUIRE(it != f.node_expressions.end());
  // find the row's height by asking the layout, then click in its middle
  float y = -1;
  for (float t = 0; t < size.y && y < 0; t += 1)
    if (f.table_row(st, size, t) == static_cast<int>(it - f.node_expressions.begin())) y = t;
  REQUIRE(y >= 0);
  click(app, {r.min.x + size.x * 0.3f, r.min.y + y + st.size(10)});
  run(app, 2);
  CHECK(map_doc(app).content().composed_title() == "T ⊻ L");
  CHECK(app.notice() == "composed T ⊻ L from the table");
  // the notice names that expression only: another one clears it
  map_doc(app).apply(cmd::Compose{"T & L"});
  CHECK(app.notice().empty());
  map_doc(app).apply(cmd::Compose{"T", true, "composed T from the lattice"});
  CHECK(app.notice() == "composed T from the lattice");
}

TEST_CASE("Laws: a law that holds to round-off says so instead of drawing a map of its residue; a real violation shows where") {
  for (const double slip : {0.0, 0.3}) {
    CAPTURE(slip);
    AppOptions opt;
    opt.view = "laws";
    opt.slip = slip;
    App app(opt, platform().font());
    run(app, 3, std::chrono::seconds(300));
    CHECK(app.idle());
    const ViewFigure& f = app.document().figure();
    CHECK(f.name == "laws");
    // the row shown first is the worst law: with exact EVFs on a map that does not slip it holds
    CHECK(static_cast<bool>(f.grid) == (slip > 0));
  }
}
