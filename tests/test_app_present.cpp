// Presentation mode: the view alone over the whole window, a presenter's keys, and back.
#include <imgui_internal.h>

#include "app_harness.hpp"

using namespace ta;
using namespace ta::app;
using namespace ta::app::test;

namespace {

// GLFW key codes
constexpr int kF5 = 294, kEsc = 256, kKeyRight = 262, kKeyLeft = 263, kKeyDown = 264, kKeyUp = 265, kPageUp = 266, kPageDown = 267, kF1 = 290;

bool drawn(const char* window) {
  const ImGuiWindow* w = ImGui::FindWindowByName(window);
  return w && w->Active;
}

}  // namespace

TEST_CASE("presentation: F5 shows the view alone over the whole window; PageDown, PageUp and the arrows step the Tour; Esc leaves with the layout as it was") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  const Rect view_before = panel("View"), domain_before = panel("Domain");
  const float normal_text = app.document().figure_style().scale;
  CHECK_FALSE(app.presenting());

  press(app, kF5);
  run(app, 2);
  CHECK(app.presenting());
  for (const char* side : {"Domain", "Base tasks", "Compose", "View", "##MainMenuBar", "##status"}) {
    CAPTURE(side);
    CHECK_FALSE(drawn(side));
  }
  const ImVec2 display = ImGui::GetMainViewport()->Size;
  const Rect fig = *app.rect("figure");
  CHECK(fig.max.x - fig.min.x > 0.95f * display.x);  // the figure fills the window's width
  CHECK(fig.max.y - fig.min.y > 0.85f * display.y);
  CHECK(app.document().figure_style().scale > normal_text);  // text for a projector

  // from the EVF view the clicker opens the Tour where it was left, then steps it both ways
  press(app, kPageDown);
  CHECK(map_doc(app).view() == View::Tour);
  CHECK(map_doc(app).tour_step() == 0);
  const std::pair<int, int> steps[] = {{kPageDown, 1}, {kKeyRight, 2}, {kKeyDown, 3}, {kPageUp, 2}, {kKeyLeft, 1}, {kKeyUp, 0}, {kKeyUp, 0}};
  for (const auto& [key, step] : steps) {
    CAPTURE(key);
    press(app, key);
    CHECK(map_doc(app).tour_step() == step);
  }
  for (int i = 0; i < 12; ++i) press(app, kPageDown);
  CHECK(map_doc(app).tour_step() == TourTab::step_count() - 1);  // the last step stays
  shot("present-tour", run(app, 2));

  // F1 lists the keys over the presentation; the first Esc closes it, the second leaves
  press(app, kF1);
  CHECK(app.rect("help-window"));
  press(app, kEsc);
  CHECK_FALSE(app.rect("help-window"));
  CHECK(app.presenting());
  press(app, kEsc);
  run(app, 2);
  CHECK_FALSE(app.presenting());
  CHECK(drawn("Domain"));
  CHECK(drawn("##MainMenuBar"));
  const Rect view_after = panel("View"), domain_after = panel("Domain");
  CHECK(view_after.min.x == view_before.min.x);
  CHECK(view_after.max.y == view_before.max.y);
  CHECK(domain_after.max.x == domain_before.max.x);
  // outside presentation the arrow keys leave the Tour alone
  const int step = map_doc(app).tour_step();
  press(app, kPageUp);
  CHECK(map_doc(app).tour_step() == step);
}

TEST_CASE("presentation: the View menu's Present, --present at launch, and the game's views stepped by the clicker") {
  AppOptions opt;
  opt.present = true;
  App app(opt, platform().font());
  run(app, 3);
  CHECK(app.presenting());
  CHECK_FALSE(drawn("Domain"));
  press(app, kF5);
  CHECK_FALSE(app.presenting());
  click(app, app.rect("menu-view")->centre());
  run(app, 1);
  click(app, app.rect("menu-present")->centre());
  run(app, 2);
  CHECK(app.presenting());
  press(app, kEsc);

  click(app, app.rect("open-game")->centre());
  run(app, 3);
  REQUIRE(game_doc(app));
  press(app, kF5);
  CHECK(game_doc(app)->panels().view == GameView::Board);
  press(app, kPageDown);
  CHECK(game_doc(app)->panels().view == GameView::Evf);
  press(app, kKeyRight);
  CHECK(game_doc(app)->panels().view == GameView::Policy);
  press(app, kPageUp);
  CHECK(game_doc(app)->panels().view == GameView::Evf);
  run(app, 3);
  const Rect fig = *app.rect("figure");
  CHECK(fig.max.x - fig.min.x > 0.95f * ImGui::GetMainViewport()->Size.x);
  CHECK_FALSE(drawn("Domain"));
  press(app, kEsc);
  CHECK_FALSE(app.presenting());
}

TEST_CASE("a projector's 1024 x 700: the game's Compose buttons all in their panel, the steps field and its label not cut at the side") {
  platform().set_size(1024, 700);
  AppOptions opt;
  opt.game = "dsp";
  App app(opt, platform().font());
  run(app, 3);
  REQUIRE(game_content(app));
  REQUIRE(app.rect("game-clear"));
  CHECK(inside(*app.rect("game-clear"), panel("Compose")));  // the last button of the wrapped row
  REQUIRE(app.rect("game-steps-field"));
  CHECK(app.rect("game-steps-field")->max.x <= panel("Base tasks").max.x + 1);
  platform().set_size(1600, 1000);
}
