// Every view on every shipped map, and every view of the object game in each setting, at
// 1600x1000 and at 1024x700, opened as the command line opens them (--map/--game and --view):
// the window is not blank (many colours in all, and in the view area at the right).
#include "app_harness.hpp"

#include "game_app_views.hpp"
#include "problem/map_catalog.hpp"

using namespace ta;
using namespace ta::app;
using namespace ta::app::test;

namespace {

// Distinct colours on every third pixel of every third row, in all and where x >= 0.45 width.
struct ColourCount {
  std::size_t all = 0, right = 0;
};

ColourCount count_colours(const render::Image& img) {
  std::set<std::uint32_t> all, right;
  for (int y = 0; y < img.height; y += 3)
    for (int x = 0; x < img.width; x += 3) {
      const std::uint32_t p = img.at(x, y).packed() & 0xFFFFFFu;  // the colour, not its alpha
      all.insert(p);
      if (x >= 0.45 * img.width) right.insert(p);
    }
  return {all.size(), right.size()};
}

void check_not_blank(AppOptions opt, int width, int height) {
  CAPTURE(opt.game.empty() ? opt.map : "game " + opt.game);
  CAPTURE(opt.view);
  CAPTURE(width);
  App app(opt, platform().font());
  const render::Image img = run(app, 4, std::chrono::seconds(600));
  CHECK(app.idle());
  REQUIRE(img.width == width);
  REQUIRE(img.height == height);
  const ColourCount c = count_colours(img);
  CHECK(c.all >= 40);
  CHECK(c.right >= 12);
}

}  // namespace

TEST_CASE("every view of every shipped map and of the object game draws something, at two window sizes") {
  for (const auto& [w, h] : {std::pair{1600, 1000}, std::pair{1024, 700}}) {
    platform().set_size(w, h);
    for (const std::string& map : shipped_map_names())
      for (View v : kViews) {
        AppOptions opt;
        opt.map = map;
        opt.view = std::string(view_name(v));
        check_not_blank(opt, w, h);
      }
    for (const char* setting : {"dsp", "discounted", "relaxed"})
      for (GameView v : kGameViews) {
        AppOptions opt;
        opt.game = setting;
        opt.view = std::string(game_view_name(v));
        check_not_blank(opt, w, h);
      }
  }
  platform().set_size(1600, 1000);
}
