// The object game in the app: opened from the Domain panel, its views drawn from the shipped
// networks, objects picked on the board, starts added on the trajectories view, and back.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app_harness.hpp"
#include "support/asset_dir.hpp"
#include "test_paths.hpp"
#include "gif.hpp"
#include "dqn/dqn_eval.hpp"
#include "dqn/extended_dqn.hpp"
#include "io/network_file.hpp"

using namespace ta;
using namespace ta::app;
using namespace ta::app::test;

namespace {
std::string temp_path(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }
}  // namespace

TEST_CASE("the object game: every view of every setting draws from the shipped networks") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  click(app, app.rect("open-game")->centre());
  run(app, 3);
  REQUIRE(game_content(app));
  CHECK(game_content(app)->setting() == game::Setting::Dsp);
  for (const char* setting : {"dsp", "discounted", "relaxed"}) {
    CAPTURE(setting);
    click(app, app.rect(std::string("game-") + setting)->centre());
    run(app, 3);
    REQUIRE(game_content(app));
    CHECK(std::string(game::setting_name(game_content(app)->setting())) == setting);
    for (GameView v : kGameViews) {
      CAPTURE(game_view_name(v));
      game_doc(app)->panels().select(v);
      const render::Image img = run(app, 3);
      REQUIRE(app.rect("figure"));
      CHECK(app.document().figure().name == game_view_name(v));
      std::set<std::uint32_t> inside;
      const Rect r = *app.rect("figure");
      for (int y = static_cast<int>(r.min.y); y < static_cast<int>(r.max.y); y += 4)
        for (int x = static_cast<int>(r.min.x); x < static_cast<int>(r.max.x); x += 4) inside.insert(img.at(x, y).packed());
      CHECK(inside.size() > 8);
    }
  }
  click(app, app.rect("close-game")->centre());
  run(app, 3);
  CHECK_FALSE(game_content(app));
}

TEST_CASE("the game opens over the map it was opened from: closing it shows that map as it was; a map file opened from the game replaces it") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  REQUIRE(map_doc(app).content().toggle_wall({0, 3}));
  map_doc(app).content().compose("T & !L");
  const std::vector<char> edited = map_doc(app).content().world()->map().cells;
  click(app, app.rect("open-game")->centre());
  run(app, 3);
  REQUIRE(game_doc(app));
  CHECK_FALSE(app.document().can_undo());  // the map's edits are not the game's to undo
  click(app, app.rect("close-game")->centre());
  run(app, 3);
  REQUIRE(app.document_as<MapDocument>());
  CHECK(map_doc(app).content().world()->map().cells == edited);
  CHECK(map_doc(app).content().expression().text == "T & !L");
  CHECK(map_doc(app).content().can_undo());
  // File > Open of a map while the game is shown: the game closes and the map opens
  click(app, app.rect("open-game")->centre());
  run(app, 3);
  REQUIRE(game_doc(app));
  app.open_path(asset_dir() + "/maps/xy-plane.map");
  run(app, 3);
  REQUIRE(app.document_as<MapDocument>());
  CHECK(map_doc(app).content().map_source().find("xy-plane.map") != std::string::npos);
  CHECK(app.notice().starts_with("opened"));
}

TEST_CASE("the object game: clicking objects on the board composes their minimal expression") {
  AppOptions opt;
  opt.game = "dsp";
  opt.expr = "Blue";
  opt.view = "board";
  App app(opt, platform().font());
  run(app, 3);
  REQUIRE(game_content(app));
  CHECK(game_content(app)->objects().members() == std::vector<std::size_t>{4, 5});
  // add the purple square: Blue or the purple square, which the networks make as one expression
  click(app, cell_on_screen(app, game::fixed_layout().objects[0]));
  run(app, 3);
  CHECK(game_content(app)->objects().members() == std::vector<std::size_t>{0, 4, 5});
  CHECK(game_content(app)->expression().error.empty());
  // and remove both blue ones: the purple square alone
  click(app, cell_on_screen(app, game::fixed_layout().objects[4]));
  run(app, 3);
  click(app, cell_on_screen(app, game::fixed_layout().objects[5]));
  run(app, 3);
  CHECK(game_content(app)->objects().members() == std::vector<std::size_t>{0});
  CHECK(game_content(app)->network_set().goals_of(game_content(app)->network_set().parse(game_content(app)->expression().text)).members() == std::vector<std::size_t>{0});
}

TEST_CASE("the object game: a click on the trajectories view adds a start and plays its episode") {
  AppOptions opt;
  opt.game = "discounted";
  opt.expr = "Square";
  opt.view = "trajectories";
  App app(opt, platform().font());
  run(app, 3);
  REQUIRE(game_content(app));
  const std::size_t before = game_content(app)->starts().size();
  click(app, cell_on_screen(app, {4, 1}));
  run(app, 3);
  REQUIRE(game_content(app)->starts().size() == before + 1);
  CHECK(game_content(app)->starts().back() == Cell{4, 1});
  // the new episode ends at a square (collected), as the composed networks play it
  REQUIRE(game_doc(app)->figure_data());
  const auto& paths = game_doc(app)->figure_data()->paths;
  REQUIRE(paths.size() == before + 1);
  CHECK(paths.back().cells.front() == Cell{4, 1});
  CHECK(paths.back().stopped);
}

TEST_CASE("File > Export animation: the trajectories view as a GIF, one frame per state of the longest path") {
  for (bool game : {false, true}) {
    CAPTURE(game);
    AppOptions opt;
    if (game) opt.game = "dsp";
    opt.expr = game ? "Blue | Square" : "T ^ L";
    opt.view = "trajectories";
    App app(opt, platform().font());
    app.export_gif = [](const std::vector<ViewFigure>& frames, int delay, const std::string& path, std::string* error) {
      return platform().export_gif(frames, delay, path, error);
    };
    run(app, 4);
    const std::vector<ViewFigure> frames = app.document().animation_frames();
    REQUIRE(frames.size() > 3);
    const std::string path = temp_path(std::string("taskalgebra-anim-") + (game ? "game" : "map") + ".gif");
    app.export_animation(path);
    CHECK(app.notice().starts_with("exported"));
    std::ifstream in(path, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::vector<render::Image> decoded = render::decode_gif(bytes);
    CHECK(decoded.size() == frames.size());
    CHECK(decoded.front().width == frames.front().width);
    std::remove(path.c_str());
    // on another view there is nothing to animate, and the app says so
    if (game) game_doc(app)->panels().select(GameView::Board);
    else map_doc(app).select_view(View::Evf);
    run(app, 2);
    CHECK(app.document().animation_frames().empty());
    app.export_animation(path);
    CHECK(app.notice().starts_with("error"));
  }
}

namespace {

// Trains Blue from the Train button until the job is done and its last snapshot applied; returns
// the set's Blue network, now the one trained in the app.
const dqn::NamedNetwork& train_blue_live(App& app, int steps, int seed, const char* shot_name) {
  game_doc(app)->panels().train_task = 0;  // Blue
  game_doc(app)->panels().train_steps = steps;
  game_doc(app)->panels().train_seed = seed;
  click(app, app.rect("game-train")->centre());
  // a few seconds here, minutes under ASan
  shot(shot_name, run(app, 3, std::chrono::seconds(900), std::chrono::milliseconds(100)));
  CHECK(game_doc(app)->training_status().state == JobState::Finished);
  CHECK(std::any_of(game_content(app)->networks().begin(), game_content(app)->networks().end(),
                    [&](const NetworkInfo& n) { return n.file == "trained in the app" && n.steps == steps; }));
  const auto& nets = game_content(app)->named_networks();
  const auto blue = std::find_if(nets.begin(), nets.end(), [](const dqn::NamedNetwork& n) { return n.task == "Blue"; });
  REQUIRE(blue != nets.end());
  return *blue;
}

// The rewards the CPU preset's values are in (γ 0.95, r̄_MIN -2 in dsp and relaxed).
RewardSpec cpu_preset_values(game::Setting s) { return dqn::value_spec_of(s, dqn::DqnOptions::cpu(s)); }

// `dqn train ARGS --out out` gives the same weights as `live`, bit for bit.
void check_cli_trains_the_same(const nn::Network<float>& live, const std::string& args, const std::string& out) {
  const std::string cmd = ta::test::cli_path() + " dqn train " + args + " --out " + out + " > /dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  io::SavedNetwork cli = io::load_network(out);
  nn::Network<float> copy = live;
  const auto a = copy.parameters(), b = cli.network.parameters();
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i]->value.data == b[i]->value.data);
}

}  // namespace

TEST_CASE("the object game: a network trained live in the app has the weights dqn train gives, and joins the set") {
  AppOptions opt;
  opt.game = "dsp";
  opt.expr = "Blue ^ Square";
  opt.view = "policy";
  App app(opt, platform().font());
  run(app, 3);
  REQUIRE(game_content(app));
  const dqn::NamedNetwork& blue = train_blue_live(app, 1200, 2, "game-training");
  // the command line, same setting, task, seed and steps: the same weights, bit for bit
  const std::string out = temp_path("taskalgebra-live-blue.npz");
  check_cli_trains_the_same(blue.network, "--setting dsp --task Blue --steps 1200 --seed 2", out);
  // the finished run is shown while its network is in the set; one click brings the shipped one back
  run(app, 2);
  CHECK(app.rect("game-progress"));
  CHECK(app.rect("game-curve"));
  REQUIRE(app.rect("game-restore-Blue"));
  REQUIRE(inside(*app.rect("game-restore-Blue"), panel("Base tasks")));  // in view, where a click reaches it
  click(app, app.rect("game-restore-Blue")->centre());
  run(app, 2);
  CHECK(app.notice() == "the shipped Blue network is back in the set");
  CHECK(std::any_of(game_content(app)->networks().begin(), game_content(app)->networks().end(),
                    [&](const NetworkInfo& n) { return n.task == "Blue" && std::filesystem::path(n.file).filename() == "Blue.npz" && n.file != out; }));
  CHECK(game_content(app)->trained_in_app().empty());
  CHECK_FALSE(app.rect("game-progress"));  // the run is forgotten once its network left the set
  CHECK_FALSE(app.rect("game-restore-Blue"));
  // the CLI's file loaded into the app (Base tasks > Load network...) takes Blue's place, and the
  // views are computed again for it
  const auto before = game_doc(app)->figure_data();
  game_doc(app)->load_network(out);
  CHECK(app.notice() == "loaded " + out + " as the Blue network");
  CHECK(std::any_of(game_content(app)->networks().begin(), game_content(app)->networks().end(), [&](const NetworkInfo& n) { return n.file == out && n.steps == 1200; }));
  run(app, 3);
  REQUIRE(game_doc(app)->figure_data());
  CHECK(game_doc(app)->figure_data() != before);
  CHECK(game_doc(app)->figure_data()->views_key == game_content(app)->views_key());
  std::remove(out.c_str());
  // what this setting said does not stay in another
  click(app, app.rect("game-discounted")->centre());
  run(app, 3);
  REQUIRE(game_content(app));
  CHECK(game_content(app)->setting() == game::Setting::Discounted);
  CHECK(app.notice().empty());
}

TEST_CASE("the object game, relaxed: a live training follows the shipped networks' recipe, so it joins their set") {
  AppOptions opt;
  opt.game = "relaxed";
  opt.view = "evf";
  App app(opt, platform().font());
  run(app, 3);
  REQUIRE(game_content(app));
  const dqn::NamedNetwork& blue = train_blue_live(app, 1000, 2, "game-training-relaxed");
  const std::string out = temp_path("taskalgebra-live-relaxed-blue.npz");
  check_cli_trains_the_same(blue.network, "--setting relaxed --task Blue --preset relaxed --steps 1000 --seed 2", out);
  std::remove(out.c_str());
  // a network whose values are in other rewards (the CPU preset's) is refused, the set kept
  const std::uint64_t key = game_content(app)->views_key();
  NetworkSnapshot other{game::Setting::Relaxed, "Blue", blue.network, std::vector<bool>(game::kObjects, true), cpu_preset_values(game::Setting::Relaxed), 10, 10, 1, {}, true};
  const std::string why = game_content(app)->accept(other);
  CHECK(why.find("other rewards (gamma 0.95, wrong-goal reward -2) than the set's (0.9, -0.5)") != std::string::npos);
  CHECK(game_content(app)->views_key() == key);
}

TEST_CASE("the object game: network files that do not fit the set are refused with the reason, and the set stays") {
  AppOptions opt;
  opt.game = "dsp";
  opt.view = "evf";
  App app(opt, platform().font());
  run(app, 3);
  REQUIRE(game_content(app));
  const std::uint64_t key = game_content(app)->views_key();
  const std::vector<NetworkInfo> nets = game_content(app)->networks();
  auto unchanged = [&] {
    CHECK(game_content(app)->views_key() == key);
    CHECK(game_content(app)->networks().size() == nets.size());
    for (std::size_t i = 0; i < nets.size(); ++i) CHECK(game_content(app)->networks()[i].file == nets[i].file);
    // the refused network was put back out of the set's networks, which the views are drawn from
    REQUIRE(game_content(app)->named_networks().size() == nets.size());
    for (const dqn::NamedNetwork& n : game_content(app)->named_networks()) CHECK(n.network.outputs() == 5);
  };
  // another setting's network (relaxed: 4 actions)
  game_doc(app)->load_network(asset_dir() + "/networks/relaxed/Blue.npz");
  CHECK(app.notice().find("a network of the relaxed setting, not dsp") != std::string::npos);
  unchanged();
  // a map, a file that is not there
  for (const std::string& f : {ta::test::test_data_dir() + "/tiny.map", std::string("/nonexistent/Blue.npz")}) {
    CAPTURE(f);
    game_doc(app)->load_network(f);
    CHECK(app.notice().starts_with("error: " + f + ": "));
    unchanged();
  }
  // a trained snapshot of another setting, and one whose network has the wrong actions
  NetworkSnapshot other{game::Setting::Relaxed, "Blue", io::load_network(asset_dir() + "/networks/relaxed/Blue.npz").network, {}, {}, 10, 10, 1, {}, true};
  CHECK_FALSE(game_content(app)->accept(other).empty());
  other.setting = game::Setting::Dsp;
  other.goals.assign(game::kObjects, true);
  other.values = cpu_preset_values(game::Setting::Dsp);  // the shipped dsp set's
  const std::string why = game_content(app)->accept(other);
  CHECK(why.find("action") != std::string::npos);
  unchanged();
  // while the game is open, dropping a network file loads it; a tabular EVF model opens as models
  app.open_path(asset_dir() + "/networks/dsp/Square.npz");
  CHECK(game_content(app));
  CHECK(app.notice().ends_with("as the Square network"));
  const std::string model = temp_path("taskalgebra-tabular-T.npz");
  const std::string cmd = ta::test::cli_path() + " learn --map four-rooms --task T --learner exact --out " + model + " > /dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  app.open_path(model);
  CHECK_FALSE(game_content(app));
  CHECK(app.notice().find("error") == std::string::npos);
  std::remove(model.c_str());
}

TEST_CASE("the object game: the views are computed on a worker; the window draws the last ones meanwhile") {
  AppOptions opt;
  opt.game = "dsp";
  opt.expr = "Blue";
  opt.view = "laws";
  App app(opt, platform().font());
  run(app, 3);
  REQUIRE(game_content(app));
  const auto first = game_doc(app)->figure_data();
  REQUIRE(first);
  REQUIRE(first->laws);
  REQUIRE(first->laws->gaps);
  REQUIRE(first->laws->evf_errors);
  // all 64 tasks in both plots, in the same order; Blue's bar is Blue's own EVF error
  REQUIRE(first->laws->evf_errors->plot.boxes.size() == 64);
  REQUIRE(first->laws->gaps->plot.boxes.size() == 64);
  dqn::NetworkSet set(game::Setting::Dsp, game_content(app)->named_networks(), game_content(app)->network_set().value_spec());
  const double blue = dqn::evaluate_composed(set, {"Blue"}).scores[0].evf_error_max();
  for (std::size_t t = 0; t < 64; ++t) {
    const render::Box& e = first->laws->evf_errors->plot.boxes[t];
    CHECK(e.label == first->laws->gaps->plot.boxes[t].label);
    CHECK(e.median >= 0);
    CHECK(e.median <= first->laws->evf_errors->top);
    if (e.label == "000011") CHECK(e.median == doctest::Approx(blue).epsilon(1e-12));
  }
  // a new expression: the Laws view's 64 tasks take seconds, so the frame right after it draws
  // the previous data, marked as updating, and the app is not idle until the new data arrives
  game_content(app)->compose("Blue & Square");
  frames(app, 1);
  CHECK(game_doc(app)->figure_data() == first);
  CHECK(app.rect("game-updating"));
  CHECK_FALSE(app.idle());
  run(app, 3, std::chrono::seconds(600));
  REQUIRE(game_doc(app)->figure_data() != first);
  CHECK(game_doc(app)->figure_data()->views_key == game_content(app)->views_key());
  CHECK(app.document().figure().name == "laws");
  frames(app, 1);
  CHECK_FALSE(app.rect("game-updating"));
  // relaxed: the views are of the layout on screen, after New layout too
  click(app, app.rect("game-relaxed")->centre());
  game_doc(app)->panels().select(GameView::Trajectories);
  run(app, 3, std::chrono::seconds(600));
  REQUIRE(game_content(app)->setting() == game::Setting::Relaxed);
  for (int i = 0; i < 2; ++i) {
    REQUIRE(game_doc(app)->figure_data());
    CHECK(game_doc(app)->figure_data()->setting == game::Setting::Relaxed);
    CHECK(game_doc(app)->figure_data()->layout.objects == game_content(app)->layout().objects);
    CHECK(game_doc(app)->figure_data()->paths.front().cells.front() == game_content(app)->layout().player);
    click(app, app.rect("new-layout")->centre());
    run(app, 3, std::chrono::seconds(600));
  }
  // relaxed Laws: the networks' score and, beside it, the exact EVFs composed the same way
  game_content(app)->compose("Blue ^ Square");
  game_doc(app)->panels().select(GameView::Laws);
  run(app, 3, std::chrono::seconds(600));
  REQUIRE(game_doc(app)->figure_data()->laws);
  const GameLaws& laws = *game_doc(app)->figure_data()->laws;
  CHECK_FALSE(laws.gaps);
  REQUIRE(laws.ceiling);
  dqn::NetworkSet relaxed(game::Setting::Relaxed, game_content(app)->named_networks(), game_content(app)->network_set().value_spec());
  auto success = [&](dqn::ComposedValues values) {
    const dqn::RelaxedScore s = dqn::evaluate_composed_relaxed(relaxed, {"Blue ^ Square"}, 100, 1, {}, values).scores[0];
    char text[64];
    std::snprintf(text, sizeof text, "success %.1f%%, optimal %.1f%%", 100 * s.success_rate(), 100 * s.optimal_fraction());
    return std::string(text);
  };
  CHECK(success(dqn::ComposedValues::Networks) != success(dqn::ComposedValues::Exact));  // else the checks below could not tell them apart
  CHECK(laws.current.find(success(dqn::ComposedValues::Networks)) != std::string::npos);
  CHECK(laws.ceiling->find("ceiling") != std::string::npos);
  CHECK(laws.ceiling->find(success(dqn::ComposedValues::Exact)) != std::string::npos);
  CHECK(app.document().figure().name == "laws");
}
