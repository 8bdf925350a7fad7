// Temporal formulas in the app (beyond the thesis, its section 6.1): typed in Compose, compiled
// at once (refusals inline), judged on the worker, played in Trajectories with the automaton lit,
// drawn in Automaton.
#include "app_harness.hpp"

using namespace ta;
using namespace ta::app;
using namespace ta::app::test;

TEST_CASE("a temporal formula typed in Compose: its automaton at once, the planner's episodes once judged, played step by step") {
  AppOptions opt;
  opt.map = "office";
  opt.view = "automaton";
  App app(opt, platform().font());
  run(app, 3);
  CHECK(app.document().figure().name == "automaton");
  CHECK_FALSE(app.document().figure().grid);  // the message that asks for a formula
  click(app, app.rect("expr-input")->centre());
  type(app, "(coffee then office) & never plant");
  click(app, app.rect("compose-button")->centre());
  run(app, 3);
  const MapContent& c = map_doc(app).content();
  REQUIRE(c.expression().error.empty());
  REQUIRE(c.expression().temporal());
  CHECK(c.expression().automaton->states == 4);
  CHECK(c.composed() == nullptr);  // no Boolean EVF: the temporal views show it
  CHECK(c.history().front() == "(coffee then office) & never plant");
  CHECK(app.document().figure().name == "automaton");
  CHECK(app.document().figure().width > 600);
  // Trajectories: the judged episodes beside the automaton, on a grid one can click
  map_doc(app).select_view(View::Trajectories);
  shot("temporal", run(app, 3));
  CHECK(app.idle());
  const ViewFigure& f = app.document().figure();
  CHECK(f.name == "trajectories");
  CHECK(f.grid);
  const std::vector<ViewFigure> frames = app.document().animation_frames();
  CHECK(frames.size() > 10);  // a frame per step of the longest episode
  // Step shows the starts alone; Space plays on from there
  click(app, app.rect("step-button")->centre());
  CHECK(map_doc(app).shown_steps() == 0);
  press(app, 32);  // GLFW_KEY_SPACE
  CHECK(app.document().playing());
  for (int i = 0; i < 600 && app.document().playing(); ++i) run(app, 1);
  CHECK_FALSE(app.document().playing());
  CHECK(map_doc(app).shown_steps() + 1 == frames.size());
  // the other views say where the formula is shown
  map_doc(app).select_view(View::Evf);
  run(app, 2);
  CHECK_FALSE(app.document().figure().grid);
}

TEST_CASE("a temporal formula refused (satisfied before any event, unknown task, a missing operand) shows why in Compose and keeps the last result") {
  AppOptions opt;
  opt.map = "office";
  opt.expr = "coffee";
  App app(opt, platform().font());
  run(app, 3);
  for (const auto& [bad, why] : {std::pair{"never plant", "satisfied before any event"}, std::pair{"coffee then tea", "column 13"},
                                 std::pair{"coffee until", "column 13"}, std::pair{"F (coffee & !coffee)", "no sequence"}}) {
    CAPTURE(std::string(bad));
    click(app, app.rect("expr-input")->centre());
    type(app, bad);
    click(app, app.rect("compose-button")->centre());
    run(app, 2);
    const MapContent& c = map_doc(app).content();
    CHECK(c.expression().error.message.find(why) != std::string::npos);
    CHECK(app.rect("expr-error"));
    CHECK(c.composed_title() == "coffee");
    CHECK_FALSE(c.expression().temporal());
  }
}

TEST_CASE("the judgement follows the starts and the EVFs: a new start is judged again, training publishes and the formula is judged on the new EVFs") {
  AppOptions opt;
  opt.map = "four-rooms";
  opt.expr = "T then L";
  opt.view = "trajectories";
  App app(opt, platform().font());
  run(app, 3);
  CHECK(app.idle());
  const std::size_t before = app.document().animation_frames().size();
  CHECK(before > 1);
  click(app, cell_on_screen(app, {11, 11}));  // a start of one's own replaces the corners
  run(app, 3);
  CHECK(app.idle());
  CHECK(map_doc(app).content().starts().size() == 1);
  CHECK(app.document().figure().grid);
  map_doc(app).train(LearnerKind::Model);
  run(app, 3, std::chrono::seconds(120));
  CHECK(app.idle());
  CHECK(map_doc(app).content().trained()->learner == LearnerKind::Model);
  CHECK(app.document().figure().grid);
}

TEST_CASE("the object game takes temporal formulas too: dsp and relaxed play the planner's episodes from the networks beside the automaton") {
  for (const char* setting : {"dsp", "relaxed"}) {
    CAPTURE(setting);
    AppOptions opt;
    opt.game = setting;
    opt.expr = "(Blue & Square then Circle) & never Beige";
    opt.view = "trajectories";
    App app(opt, platform().font());
    shot(std::string("game-temporal-") + setting, run(app, 3, std::chrono::seconds(120)));
    REQUIRE(game_content(app));
    CHECK(game_content(app)->expression().temporal());
    CHECK(app.idle());
    CHECK(app.document().figure().name == "trajectories");
    CHECK(app.document().figure().grid);
    CHECK(app.document().animation_frames().size() > 2);
    game_doc(app)->panels().select(GameView::Automaton);
    run(app, 3);
    CHECK(app.document().figure().name == "automaton");
    CHECK(app.document().figure().width > 600);
    game_doc(app)->panels().select(GameView::Evf);
    run(app, 3);
    CHECK_FALSE(app.document().figure().grid);  // says where the formula is shown
  }
}

TEST_CASE("the object game: a wrong formula names its column; the last task stays") {
  AppOptions opt;
  opt.game = "dsp";
  opt.expr = "Blue";
  App app(opt, platform().font());
  run(app, 3, std::chrono::seconds(120));
  REQUIRE(game_content(app));
  click(app, app.rect("game-expr-input")->centre());
  type(app, "Blue then Red");
  press(app, 257);  // GLFW_KEY_ENTER
  run(app, 2);
  CHECK(game_content(app)->expression().error.message.find("column 11") != std::string::npos);
  CHECK_FALSE(game_content(app)->expression().temporal());
  CHECK(game_title(*game_content(app)) == "Blue (dsp)");
}
