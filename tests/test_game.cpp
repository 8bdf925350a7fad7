// The object-collection game: board, tasks, pictures, the environment's rules, and its oracle
// checked against shortest paths computed independently and against play in the environment.
#include <doctest/doctest.h>

#include <cmath>
#include <set>

#include "game/board.hpp"
#include "game/game_env.hpp"
#include "dqn/game_inputs.hpp"
#include "game/game_oracle.hpp"
#include "game/objects.hpp"
#include "game/sprites.hpp"

using namespace ta;
using namespace ta::game;

namespace {

// Every subset of the six objects.
std::vector<GoalSet> all_object_sets() {
  std::vector<GoalSet> out;
  for (unsigned mask = 0; mask < 64; ++mask) {
    GoalSet s(kObjects);
    for (std::size_t o = 0; o < kObjects; ++o)
      if (mask >> o & 1U) s.insert(o);
    out.push_back(s);
  }
  return out;
}

// A frame's bytes as one number (FNV-1a), to count distinct frames.
std::uint64_t digest(const Frame& f) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::uint8_t b : f.rgb) h = (h ^ b) * 1099511628211ULL;
  return h;
}

int distance(Cell a, Cell b) { return board_distances(a)[static_cast<std::size_t>(b.row * kBoardSize + b.col)]; }

// V*(start) from shortest paths alone: walk to an object, pick it up, take its reward.
double optimal_by_paths(Setting s, Cell start, const GoalSet& desired) {
  const GameRewards r = rewards_of(s);
  double best = -1e9;
  for (std::size_t o = 0; o < kObjects; ++o) {
    const int d = distance(start, fixed_layout().objects[o]);
    const double reward = desired.contains(o) ? r.r_full : r.r_empty;
    best = std::max(best, s == Setting::Discounted ? std::pow(r.gamma, d) * reward : r.step * d + reward);
  }
  return best;
}

// The greedy action of an EVF at a state: argmax_a max_g Q̄(s, g, a) (thesis Theorem 4.2.1).
int greedy(const Evf& e, std::size_t s) {
  int best = 0;
  double v = -1e18;
  for (int a = 0; a < static_cast<int>(kActions); ++a)
    for (std::size_t g = 0; g < e.goals; ++g)
      if (e.q[(s * e.goals + g) * kActions + static_cast<std::size_t>(a)] > v + 1e-12) {
        v = e.q[(s * e.goals + g) * kActions + static_cast<std::size_t>(a)];
        best = a;
      }
  return best;
}

}  // namespace

TEST_CASE("the board has 58 free cells; layouts put seven things on seven free cells") {
  CHECK(free_cells().size() == 58);
  std::set<std::pair<int, int>> seen{{fixed_layout().player.row, fixed_layout().player.col}};
  for (const Cell c : fixed_layout().objects) {
    CHECK_FALSE(is_wall(c));
    seen.insert({c.row, c.col});
  }
  CHECK(seen.size() == 7);
  Rng rng(3), again(3);
  std::set<std::pair<int, int>> players;
  for (int i = 0; i < 200; ++i) {
    const Layout l = random_layout(rng);
    CHECK(l == random_layout(again));  // seeded
    std::set<std::pair<int, int>> cells{{l.player.row, l.player.col}};
    for (const Cell c : l.objects) cells.insert({c.row, c.col});
    CHECK(cells.size() == 7);
    for (const auto& [r, c] : cells) CHECK_FALSE(is_wall({r, c}));
    players.insert({l.player.row, l.player.col});
  }
  CHECK(players.size() > 40);  // the player goes all over the board
}

TEST_CASE("tasks are predicates over objects; Blue, Purple and Square generate all 64") {
  CHECK(desired_objects(parse_game_task("Blue")).members() == std::vector<std::size_t>{4, 5});
  CHECK(desired_objects(parse_game_task("Square")).members() == std::vector<std::size_t>{0, 2, 4});
  CHECK(desired_objects(parse_game_task("Blue & Square")).members() == std::vector<std::size_t>{4});
  CHECK(desired_objects(parse_game_task("!(Blue | Purple)")) == desired_objects(parse_game_task("Beige")));
  CHECK(desired_objects(parse_game_task("!Square")) == desired_objects(parse_game_task("Circle")));
  CHECK(desired_objects(parse_game_task("1")).count() == 6);
  CHECK(*parse_object("blue-circle") == 5);
  CHECK_FALSE(parse_object("red-square"));
  // every object has its own bits in the generators, so every subset is an expression of them
  std::set<unsigned> codes;
  for (std::size_t o = 0; o < kObjects; ++o) {
    unsigned code = 0;
    for (std::size_t i = 0; i < generator_names().size(); ++i)
      if (desired_objects(parse_game_task(generator_names()[i])).contains(o)) code |= 1U << i;
    codes.insert(code);
  }
  CHECK(codes.size() == kObjects);
}

TEST_CASE("pictures: walls, floor, objects and the player where they are; six distinct goal images") {
  ObjectMask all;
  all.fill(true);
  const Frame f = render_board(fixed_layout(), all, 84);
  CHECK(f.width == 84);
  CHECK(f.rgb.size() == 84u * 84u * 3u);
  auto centre = [&](const Frame& fr, Cell c, int ch) { return fr.at(static_cast<int>((c.col + 0.5) * 8.4), static_cast<int>((c.row + 0.5) * 8.4), ch); };
  CHECK(centre(f, {0, 0}, 0) == 120);                                        // wall grey
  CHECK(centre(f, {2, 2}, 0) == 24);                                         // floor
  CHECK(centre(f, fixed_layout().player, 0) == 250);                         // the player
  CHECK(centre(f, fixed_layout().objects[4], 2) == 235);                     // blue square: blue
  CHECK(centre(f, fixed_layout().objects[0], 0) == 150);                     // purple square: purple
  std::set<std::uint64_t> goals;
  for (std::size_t o = 0; o < kObjects; ++o) goals.insert(digest(render_goal(o, 84)));
  CHECK(goals.size() == kObjects);
  CHECK(render_board(fixed_layout(), all, 84) == f);  // deterministic
  // the cache: one observation per free cell of the player, all different
  const FrameCache cache(84);
  std::set<std::uint64_t> boards;
  for (const Cell c : free_cells()) boards.insert(digest(cache.board(c)));
  CHECK(boards.size() == 58);
  CHECK(render_board(fixed_layout(), all, 42).width == 42);  // other sizes on request
}

TEST_CASE("the dsp game: steps cost 0.1, PICKUP on an object ends with 2 or -0.1 and shows the goal image") {
  const GoalSet blue = desired_objects(parse_game_task("Blue"));
  GameEnv env(Setting::Dsp, blue);
  env.reset_to(fixed_layout());
  GameStep st = env.step(kPickup);  // not on an object: a step in place
  CHECK(st.reward == doctest::Approx(-0.1));
  CHECK_FALSE(st.terminated);
  CHECK(env.state().layout.player == fixed_layout().player);
  Layout on_blue = fixed_layout();
  on_blue.player = fixed_layout().objects[5];  // the blue circle's cell
  env.reset_to(on_blue);
  st = env.step(kPickup);
  CHECK(st.terminated);
  CHECK(st.reward == doctest::Approx(2.0));
  CHECK(env.state().collected == 5);
  CHECK(*st.observation == render_goal(5, 84));
  CHECK_THROWS_AS(env.step(0), std::logic_error);
  Layout on_beige = fixed_layout();
  on_beige.player = fixed_layout().objects[2];
  env.reset_to(on_beige);
  st = env.step(kPickup);
  CHECK(st.terminated);
  CHECK(st.reward == doctest::Approx(-0.1));
  // walls block; the episode is truncated at the step limit
  GameEnv limited(Setting::Dsp, blue, 84, 3);
  Layout corner = fixed_layout();
  corner.player = {1, 2};
  limited.reset_to(corner);
  CHECK(limited.step(0).observation == &limited.observation());
  CHECK(limited.state().layout.player == Cell{1, 2});  // UP into the outer wall
  limited.step(3);
  CHECK(limited.step(3).truncated);
  CHECK_THROWS_AS(GameEnv(Setting::Dsp, GoalSet(4)), std::invalid_argument);
}

TEST_CASE("the oracle's optimal values equal walking the shortest path to the best object, for all 64 tasks") {
  for (Setting s : {Setting::Dsp, Setting::Discounted}) {
    CAPTURE(setting_name(s));
    const GameOracle oracle(s);
    CHECK(oracle.domain().state_count() == 58);
    double worst = 0;
    for (const GoalSet& h : all_object_sets()) {
      const auto v = oracle.optimal_values(h);
      for (const Cell c : free_cells()) worst = std::max(worst, std::abs(v[oracle.state_of(c)] - optimal_by_paths(s, c, h)));
    }
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("playing the oracle's greedy policy in the game earns V* from every start") {
  for (Setting s : {Setting::Dsp, Setting::Discounted}) {
    const GameOracle oracle(s);
    for (const char* task : {"Blue", "Purple & Square", "Blue ^ Square", "!Circle", "1"}) {
      CAPTURE(task);
      const GoalSet h = desired_objects(parse_game_task(task));
      const Evf evf = oracle.evf(h);
      const auto v = oracle.optimal_values(h);
      GameEnv env(s, h);
      for (const Cell c : free_cells()) {
        Layout l = fixed_layout();
        l.player = c;
        env.reset_to(l);
        double ret = 0, discount = 1;
        for (bool done = false; !done;) {
          const GameStep st = env.step(greedy(evf, oracle.state_of(env.state().layout.player)));
          ret += discount * st.reward;
          discount *= rewards_of(s).gamma;
          done = st.terminated || st.truncated;
        }
        CHECK(env.state().collected >= 0);
        CHECK(h.contains(static_cast<std::size_t>(env.state().collected)));
        CHECK(ret == doctest::Approx(v[oracle.state_of(c)]).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("the relaxed game: objects are collected on entering; only a desired one ends; the oracle's return is reached") {
  Rng rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const Layout l = random_layout(rng);
    const GoalSet h = all_object_sets()[1 + static_cast<std::size_t>(rng.below(63))];
    const auto best = relaxed_optimal_return(l, h);
    REQUIRE(best);
    // follow a shortest path to the nearest desired object, one BFS step at a time
    GameEnv env(Setting::Relaxed, h);
    env.reset_to(l);
    std::size_t target = kObjects;
    int d_best = 1 << 30;
    for (std::size_t o : h.members())
      if (const int d = distance(l.player, l.objects[o]); d < d_best) {
        d_best = d;
        target = o;
      }
    double ret = 0;
    for (bool done = false; !done;) {
      const Cell at = env.state().layout.player;
      int action = 0;
      for (int a = 0; a < 4; ++a)
        if (distance(move_on_board(at, a), l.objects[target]) == distance(at, l.objects[target]) - 1) action = a;
      const GameStep st = env.step(action);
      ret += st.reward;
      done = st.terminated || st.truncated;
    }
    CHECK(ret == doctest::Approx(*best));
    CHECK(env.state().collected >= 0);
  }
  // no desired object: no optimum; the game's 4 actions have no PICKUP
  CHECK_FALSE(relaxed_optimal_return(fixed_layout(), GoalSet(kObjects)));
  GameEnv env(Setting::Relaxed, desired_objects(parse_game_task("Blue")));
  env.reset(5);
  CHECK_THROWS_AS(env.step(kPickup), std::out_of_range);
  // entering an undesired object removes it and the episode goes on
  Layout l = fixed_layout();
  l.player = {1, 2};  // next to the beige square at (1,1)
  env.reset_to(l);
  const GameStep st = env.step(3);
  CHECK_FALSE(st.terminated);
  CHECK_FALSE(env.state().present[2]);
  CHECK(st.reward == doctest::Approx(-0.1));
}

TEST_CASE("the board painter draws every layout as render_board does, bit for bit, as floats and as a frame") {
  Rng rng(11);
  for (int size : {10, 42, 84, 10}) {  // a small board after a large one: the scratch sums are reused
    const game::BoardPainter painter(size);
    std::vector<float> painted(static_cast<std::size_t>(3 * size * size));
    game::Frame frame;
    for (int i = 0; i < 60; ++i) {
      game::Layout layout = game::random_layout(rng);
      game::ObjectMask present;
      for (bool& p : present) p = rng.uniform() < 0.7;
      if (i % 3 == 0) layout.player = layout.objects[static_cast<std::size_t>(i / 3 % 6)];  // the player on an object
      painter.paint(layout, present, painted.data());
      const game::Frame drawn = game::render_board(layout, present, size);
      CHECK(painted == dqn::chw_of(drawn));
      painter.paint(layout, present, frame);
      CHECK(frame == drawn);
    }
  }
}
