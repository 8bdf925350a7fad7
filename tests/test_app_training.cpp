// The app trains on its worker: progress, pause, step, cancel, live colours, experiments.
#include "app_harness.hpp"

using namespace ta;
using namespace ta::app;
using namespace ta::app::test;

TEST_CASE("training with eql on the worker from the Train button: progress, live EVFs, then the converged tables") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  CHECK(trainable_learner(map_doc(app).learner_index()) == LearnerKind::Exact);  // the box shows what made the EVFs
  map_doc(app).choose_learner(LearnerKind::Eql);
  click(app, app.rect("train-button")->centre());
  int live = 0;
  for (int i = 0; i < 4000 && !app.idle(); ++i) {
    run(app, 1);
    live += map_doc(app).content().trained() && !map_doc(app).content().trained()->finished;
  }
  REQUIRE(map_doc(app).content().trained());
  const auto t = map_doc(app).content().trained();
  CHECK(t->finished);
  CHECK(t->converged);
  CHECK(t->source == "trained with eql");
  CHECK(t->samples > 1000);
  const JobStatus st = map_doc(app).training_status();
  MESSAGE("eql in the app: " << st.samples << " steps in " << st.seconds << " s = " << st.samples_per_second << " steps/s; frames with live EVFs: " << live);
  CHECK(st.samples == t->samples);
}

TEST_CASE("an experiment runs from the app on the worker and its plot replaces the placeholder") {
  AppOptions opt;
  opt.view = "experiments";
  App app(opt, platform().font());
  const render::Image before = run(app, 3);
  CHECK(app.document().figure().width == 800);  // the "run an experiment" message
  click(app, app.rect("experiment-run")->centre());  // samples, 5 runs
  const render::Image after = run(app, 3);  // waits for the worker
  CHECK(app.document().figure().width == 860);  // the plot of thesis Fig. 4.5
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

TEST_CASE("an app closed mid-training stops its worker before its snapshots go (ASan checks the order)") {
  for (int i = 0; i < 3; ++i) {
    AppOptions opt;
    opt.map = "four-rooms-40";
    opt.learner = "eql";
    App app(opt, platform().font());
    platform().frame([&] { app.frame(); }, apply_input);  // starts training
    std::this_thread::sleep_for(std::chrono::milliseconds(5 * i));
    CHECK(map_doc(app).training_status().title == "train eql");
  }
}

TEST_CASE("training controls in the app: pause holds, Step adds one chunk, Cancel says the EVFs are partial and one click brings the exact ones back") {
  AppOptions opt;
  opt.map = "four-rooms-40";
  opt.learner = "eql";
  opt.speed = 1000;
  opt.view = "policy";
  App app(opt, platform().font());
  for (int i = 0; i < 200 && map_doc(app).training_status().samples == 0; ++i) frames(app, 1);
  CHECK(map_doc(app).training_status().state == JobState::Running);
  CHECK(app.rect("progress"));
  click(app, app.rect("pause-button")->centre());
  for (int i = 0; i < 100 && app.animating(); ++i) frames(app, 1);
  CHECK(map_doc(app).training_status().state == JobState::Paused);
  CHECK_FALSE(app.animating());  // parked: nothing moves, the window may sleep
  const long held = map_doc(app).training_status().samples;
  frames(app, 10);
  CHECK(map_doc(app).training_status().samples == held);
  const double seconds = map_doc(app).training_status().seconds;
  click(app, app.rect("step-training")->centre());  // 1,000 steps at 1k steps/s: about a second, live
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (map_doc(app).training_status().samples < held + 1000 && std::chrono::steady_clock::now() < until) frames(app, 1);
  CHECK(map_doc(app).training_status().samples == held + 1000);
  // the Step's time is running time: the 1,000 steps take at least 0.9 s at 1k steps/s (a limiter's
  // burst is 0.05 s), so steps/s stays near the speed instead of rising while the clock stands still
  CHECK(map_doc(app).training_status().seconds >= seconds + 0.5);
  CHECK(map_doc(app).training_status().state == JobState::Paused);
  shot("training-paused", frames(app, 2));
  click(app, app.rect("cancel-button")->centre());
  frames(app, 3);
  CHECK(map_doc(app).training_status().state == JobState::Cancelled);
  REQUIRE(map_doc(app).content().trained());
  CHECK_FALSE(map_doc(app).content().trained()->finished);
  REQUIRE(app.rect("use-exact"));  // "These EVFs are only partly learned ..."
  click(app, app.rect("use-exact")->centre());
  run(app, 3);  // until the exact EVFs are in
  REQUIRE(map_doc(app).content().trained());
  CHECK(map_doc(app).content().trained()->finished);
  CHECK(map_doc(app).content().trained()->learner == LearnerKind::Exact);
  CHECK(trainable_learner(map_doc(app).learner_index()) == LearnerKind::Exact);
  frames(app, 2);
  CHECK_FALSE(app.rect("use-exact"));
}

TEST_CASE("during live training the colour range stays fixed at the task class's bounds; finished EVFs use their own") {
  AppOptions opt;
  opt.learner = "eql";
  opt.speed = 20'000;
  opt.view = "evf";
  App app(opt, platform().font());
  for (int i = 0; i < 300 && !(map_doc(app).content().trained() && map_doc(app).content().trained()->samples > 0); ++i) frames(app, 1);
  REQUIRE(map_doc(app).content().trained());
  REQUIRE_FALSE(map_doc(app).content().trained()->finished);
  const long first_samples = map_doc(app).content().trained()->samples;
  const render::Scale first = *app.document().figure().colors;
  for (int i = 0; i < 300 && map_doc(app).content().trained()->samples == first_samples; ++i) frames(app, 1);
  REQUIRE(map_doc(app).content().trained()->samples > first_samples);
  REQUIRE_FALSE(map_doc(app).content().trained()->finished);
  const render::Scale later = *app.document().figure().colors;
  CHECK(first.lo == later.lo);
  CHECK(first.hi == later.hi);
  // r_U = 2 at the top; the bottom is r_MIN = -0.1 plus the diameter's 20 steps of -0.1
  CHECK(first.hi == doctest::Approx(2.0));
  CHECK(first.lo == doctest::Approx(-2.1));
  map_doc(app).set_speed(0);
  run(app, 3);
  REQUIRE(map_doc(app).content().trained()->finished);
  const render::Scale done = *app.document().figure().colors;
  CHECK(done.hi == doctest::Approx(2.0));
  CHECK(done.lo > -2.1);  // the exact values' own range
}
