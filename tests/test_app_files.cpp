// The app's files: maps and models opened, saved and loaded, also together with the CLI's.
#include "app_harness.hpp"
#include "support/asset_dir.hpp"
#include "test_paths.hpp"

using namespace ta;
using namespace ta::app;
using namespace ta::app::test;

TEST_CASE("opening files: a broken map is refused with its line, a good one replaces the world; models save and load back") {
  App app(AppOptions{}, platform().font());
  app.export_png = [](const ViewFigure& f, const std::string& path, std::string* error) { return platform().export_png(f, path, error); };
  run(app, 3);
  const auto tmp = std::filesystem::temp_directory_path() / "taskalgebra-app-test";
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp);
  std::ofstream(tmp / "bad.map") << "name bad\n#####\n#a.x\n#####\n";
  const auto before = map_doc(app).content().world();
  app.open_path((tmp / "bad.map").string());
  CHECK(app.notice().starts_with("error"));
  CHECK(app.notice().find("bad.map:3:") != std::string::npos);  // the line of the problem
  CHECK(map_doc(app).content().world() == before);
  app.open_path((ta::test::test_data_dir() + "/tiny.map"));
  CHECK(app.notice().starts_with("opened"));
  CHECK(map_doc(app).content().world()->map().name != "four-rooms");

  app.open_path((asset_dir() + "/maps/four-rooms.map"));
  run(app, 3);
  REQUIRE(map_doc(app).content().has_evfs());
  map_doc(app).save_models((tmp / "models").string());
  CHECK(app.notice().starts_with("saved 2 EVFs"));
  CHECK(std::filesystem::exists(tmp / "models" / "T.npz"));
  CHECK(std::filesystem::exists(tmp / "models" / "L.npz"));
  map_doc(app).content().compose("T ^ L");
  const Evf composed = *map_doc(app).content().composed();

  AppOptions other_opt;
  other_opt.map = "four-rooms-40";
  App other(other_opt, platform().font());
  run(other, 3);
  other.open_path((tmp / "models" / "L.npz").string());
  CHECK(other.notice().starts_with("loaded 2 EVFs"));
  run(other, 2);
  // the map keeps its name (it is Four Rooms as shipped), unedited, and the switch is an undo step
  CHECK(map_doc(other).content().map_source() == "four-rooms");
  CHECK(map_doc(other).content().can_undo());
  // loaded back where they were saved, the expression history stays
  const std::vector<std::string> history = map_doc(app).content().history();
  REQUIRE_FALSE(history.empty());
  app.open_path((tmp / "models" / "T.npz").string());
  CHECK(app.notice().starts_with("loaded 2 EVFs"));
  CHECK(map_doc(app).content().history() == history);
  CHECK(map_doc(app).content().map_source() == "four-rooms");
  CHECK(map_doc(other).content().world()->domain.goal_count() == 4);
  REQUIRE(map_doc(other).content().bases().names.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& name = map_doc(other).content().bases().names[i];
    const auto j = static_cast<std::size_t>(std::find(map_doc(app).content().bases().names.begin(), map_doc(app).content().bases().names.end(), name) - map_doc(app).content().bases().names.begin());
    REQUIRE(j < 2);
    CHECK(map_doc(other).content().bases().sets[i] == map_doc(app).content().bases().sets[j]);
  }
  REQUIRE(map_doc(other).content().compose("T ^ L"));
  CHECK(map_doc(other).content().composed()->q == composed.q);
  CHECK(map_doc(other).content().trained()->source.starts_with("loaded from"));
  // a file that is not a model is refused and changes nothing
  std::ofstream(tmp / "junk.npz") << "not a zip";
  const auto w = map_doc(other).content().world();
  other.open_path((tmp / "junk.npz").string());
  CHECK(other.notice().starts_with("error"));
  CHECK(map_doc(other).content().world() == w);

  // export: the view's own figure at its natural size
  map_doc(app).select_view(View::Evf);
  run(app, 2);
  app.export_view((tmp / "view.png").string());
  CHECK(app.notice().starts_with("exported"));
  std::ifstream in(tmp / "view.png", std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  const render::Image img = render::decode_png(bytes);
  CHECK(img.width == app.document().figure().width);
  CHECK(img.height == app.document().figure().height);
  CHECK(distinct_colours(img) > 20);
  // the white page of the headless figures
  CHECK(same(img.at(2, 2), render::Rgba{255, 255, 255, 255}, 0));
  app.export_view((tmp / "no-such-folder" / "view.png").string());
  CHECK(app.notice().starts_with("error"));

  // the composed EVF as a model file: its expression, its values and the bounds
  map_doc(app).export_evf((tmp / "xor.npz").string());
  CHECK(app.notice().starts_with("exported"));
  const io::EvfModel m = io::load_evf_model((tmp / "xor.npz").string());
  CHECK(m.task == "T ^ L");
  CHECK(m.q.q == composed.q);
  CHECK(m.sup.has_value());
  CHECK(m.inf.has_value());
}

TEST_CASE("Save map as .map round-trips through parse_map with the edits and the base tasks") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  MapContent& s = map_doc(app).content();
  REQUIRE(s.toggle_wall({0, 3}));
  REQUIRE(s.toggle_goal({1, 1}));  // a fifth goal
  std::string problem;
  REQUIRE(s.add_base_task("Corner", &problem));
  s.toggle_goal_of_base(2, static_cast<std::size_t>(s.world()->map().goal_at({1, 1})));
  const auto tmp = std::filesystem::temp_directory_path() / "taskalgebra-save-map";
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp);
  map_doc(app).save_map((tmp / "edited.map").string());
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
  run(other, 3);  // its exact EVFs, which Save saves
  CHECK(map_doc(other).content().world()->map().cells == now.cells);
  CHECK(map_doc(other).content().bases().names == s.bases().names);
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
  REQUIRE(map_doc(app).content().add_base_task("Alpha", &problem));  // after T and L: not alphabetical
  map_doc(app).content().toggle_goal_of_base(2, 3);
  run(app, 3);
  const auto tmp = std::filesystem::temp_directory_path() / "taskalgebra-load-order";
  std::filesystem::remove_all(tmp);
  map_doc(app).save_models((tmp / "set").string());
  REQUIRE(app.notice().starts_with("saved 3 EVFs"));
  App other(AppOptions{}, platform().font());
  map_doc(other).load_models((tmp / "set" / "Alpha.npz").string());
  REQUIRE(other.notice().starts_with("loaded 3 EVFs"));
  CHECK(map_doc(other).content().bases().names == std::vector<std::string>{"T", "L", "Alpha"});
  CHECK(map_doc(other).content().bases().sets == map_doc(app).content().bases().sets);
}

TEST_CASE("models saved by the app and learned by the CLI on the same map compose together, in the CLI and in the app") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  const auto tmp = std::filesystem::temp_directory_path() / "taskalgebra-mixed-models";
  std::filesystem::remove_all(tmp);
  map_doc(app).save_models((tmp / "set").string());
  REQUIRE(app.notice().starts_with("saved 2 EVFs"));
  const std::string cli = ta::test::cli_path();
  const std::string learned = (tmp / "set" / "Lcli.npz").string(), out = (tmp / "out.json").string();
  REQUIRE(std::system((cli + " learn --map four-rooms --task L --name Lcli --learner exact --out " + learned + " > /dev/null").c_str()) == 0);
  // the CLI composes the app's T with its own L (the two map texts differ; the structure does not)
  REQUIRE(std::system((cli + " compose --load " + (tmp / "set" / "T.npz").string() + " --load " + learned + " --expr 'T & !Lcli' --json > " + out).c_str()) == 0);
  std::ifstream in(out);
  const std::string json((std::istreambuf_iterator<char>(in)), {});
  CHECK(json.find("\"optimal_starts\":104") != std::string::npos);
  // the app loads the mixed folder: its two tasks in the saved order, the CLI's after them
  App other(AppOptions{}, platform().font());
  map_doc(other).load_models((tmp / "set" / "T.npz").string());
  REQUIRE(other.notice().starts_with("loaded 3 EVFs"));
  CHECK(map_doc(other).content().bases().names == std::vector<std::string>{"T", "L", "Lcli"});
  CHECK(map_doc(other).content().bases().sets[2] == map_doc(other).content().bases().sets[1]);  // L's goals, read from "L" over its map
  // a model of another map beside them is skipped, and said so
  REQUIRE(std::system((cli + " learn --map four-rooms-40 --task B0 --learner exact --out " + (tmp / "set" / "B0.npz").string() + " > /dev/null").c_str()) == 0);
  map_doc(other).load_models((tmp / "set" / "T.npz").string());
  CHECK(other.notice().find("loaded 3 EVFs") == 0);
  CHECK(other.notice().find("1 other files skipped") != std::string::npos);
}

TEST_CASE("file dialogs start in the folder last used (kept between launches), else the home folder; a new folder is made and entered") {
  const auto tmp = std::filesystem::temp_directory_path() / "taskalgebra-dialog-test";
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp / "home");
  const std::string memory = (tmp / "last-folder").string();
  const char* home = std::getenv("HOME");
  const std::string saved_home = home ? home : "";
  setenv("HOME", (tmp / "home").c_str(), 1);
  AppOptions opt;
  opt.folder_memory = memory;
  {
    App app(opt, platform().font());
    app.export_png = [](const ViewFigure& f, const std::string& path, std::string* error) { return platform().export_png(f, path, error); };
    run(app, 3);
    press(app, 69, true);  // Ctrl+E: export the view
    REQUIRE(app.browsing());
    CHECK(app.browser().folder() == (tmp / "home").string());  // nothing used yet: home, never the working directory
    app.browser().create_folder("../x");  // a name, not a path
    CHECK_FALSE(app.browser().error().empty());
    app.browser().create_folder("figures");
    CHECK(app.browser().error().empty());
    CHECK(app.browser().folder() == (tmp / "home" / "figures").string());
    shot("file-dialog", run(app, 2));
    CHECK(app.browser().confirm());  // Save, with the suggested name
    CHECK_FALSE(app.browsing());
    CHECK(std::filesystem::exists(tmp / "home" / "figures" / "evf.png"));
    app.open_dialog(cmd::Dialog::Open);
    CHECK(app.browser().folder() == (tmp / "home" / "figures").string());  // the next dialog starts there
    press(app, 256);  // Esc
  }
  {
    App app(opt, platform().font());
    run(app, 3);
    app.open_dialog(cmd::Dialog::Open);
    CHECK(app.browser().folder() == (tmp / "home" / "figures").string());  // and at the next launch
    press(app, 256);
  }
  std::filesystem::remove_all(tmp / "home" / "figures");
  {
    App app(opt, platform().font());
    run(app, 3);
    app.open_dialog(cmd::Dialog::Open);
    CHECK(app.browser().folder() == (tmp / "home").string());  // a remembered folder that is gone: home
    press(app, 256);
  }
  if (saved_home.empty()) unsetenv("HOME");
  else setenv("HOME", saved_home.c_str(), 1);
}
