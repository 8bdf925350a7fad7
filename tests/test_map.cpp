#include <doctest/doctest.h>

#include <string>

#include "problem/domain.hpp"
#include "problem/grid_map.hpp"
#include "problem/map_catalog.hpp"

using namespace ta;

namespace {

// Parses and returns the error, failing the test when the text loads.
MapError error_of(const std::string& text) {
  try {
    parse_map(text, "t.map");
  } catch (const MapError& e) {
    return e;
  }
  FAIL("the map loaded but should not have:\n" << text);
  return MapError("", 0, 0, "");
}

const std::string kSmall = "name small\n#####\n#a.b#\n#####\n";

}  // namespace

TEST_CASE("four-rooms matches thesis Fig. 3.4 and the authors' layout") {
  const GridMap m = load_shipped_map("four-rooms");
  CHECK(m.name == "four-rooms");
  CHECK(m.rows == 13);
  CHECK(m.cols == 13);
  const GridDomain d(m);
  CHECK(d.state_count() == 104);
  REQUIRE(m.goals.size() == 4);
  CHECK(m.goals[0] == Cell{3, 3});
  CHECK(m.goals[1] == Cell{3, 9});
  CHECK(m.goals[2] == Cell{9, 3});
  CHECK(m.goals[3] == Cell{9, 9});
  for (Cell hallway : {Cell{2, 6}, Cell{6, 2}, Cell{7, 10}, Cell{10, 6}}) CHECK(d.state_at(hallway) >= 0);
  // the four hallway cells are the only free cells on the dividing walls
  CHECK(m.is_wall(6, 1));
  CHECK(m.is_wall(1, 6));
  CHECK_FALSE(m.is_wall(2, 6));
  REQUIRE(m.find_task("T"));
  REQUIRE(m.find_task("L"));
  CHECK(m.find_task("T")->levels == std::vector<double>{1, 1, 0, 0});
  CHECK(m.find_task("L")->levels == std::vector<double>{1, 0, 1, 0});
  // longest shortest path between two free cells; the reference uses the bound rows + cols - 4 = 22
  CHECK(d.diameter() == 20);
}

TEST_CASE("four-rooms-40 has the 40 goals of thesis Fig. 5.18 and 6 generators") {
  const GridMap m = load_shipped_map("four-rooms-40");
  REQUIRE(m.goals.size() == 40);
  int border = 0;
  for (Cell g : m.goals) border += (g.row == 1 || g.row == 11 || g.col == 1 || g.col == 11);
  CHECK(border == 36);
  for (Cell centre : {Cell{3, 3}, Cell{3, 9}, Cell{9, 3}, Cell{9, 9}}) CHECK(m.goal_at(centre) >= 0);
  CHECK(m.goal_at({1, 6}) < 0);
  CHECK(m.goal_at({11, 11}) >= 0);
  CHECK(m.goal_at({11, 6}) < 0);
  CHECK(m.tasks.size() == 6);
  // B0 is the most significant bit of the goal index
  for (std::size_t g = 0; g < 40; ++g)
    for (int j = 0; j < 6; ++j) CHECK(m.tasks[static_cast<std::size_t>(j)].levels[g] == static_cast<double>(g >> (5 - j) & 1U));
}

TEST_CASE("xy-plane: every free cell is a goal, Boolean and dense edge tasks") {
  const GridMap m = load_shipped_map("xy-plane");
  CHECK(m.goals_all);
  CHECK(m.goals.size() == 121);
  const NamedTask* left = m.find_task("Left");
  const NamedTask* dense = m.find_task("Left_dense");
  REQUIRE(left);
  REQUIRE(dense);
  CHECK_FALSE(left->dense);
  CHECK(dense->dense);
  const auto g_left = static_cast<std::size_t>(m.goal_at({5, 1}));
  const auto g_mid = static_cast<std::size_t>(m.goal_at({5, 6}));
  const auto g_right = static_cast<std::size_t>(m.goal_at({5, 11}));
  CHECK(left->levels[g_left] == 1.0);
  CHECK(left->levels[g_right] == 0.0);
  CHECK(dense->levels[g_left] == 1.0);
  CHECK(dense->levels[g_mid] == doctest::Approx(0.5));
  CHECK(dense->levels[g_right] == 0.0);
}

TEST_CASE("write_map round-trips every shipped map") {
  for (const auto& name : shipped_map_names()) {
    const GridMap m = load_shipped_map(name);
    const GridMap again = parse_map(write_map(m), name);
    CHECK(again.name == m.name);
    CHECK(again.cells == m.cells);
    CHECK(again.goals == m.goals);
    REQUIRE(again.tasks.size() == m.tasks.size());
    for (std::size_t i = 0; i < m.tasks.size(); ++i) {
      CHECK(again.tasks[i].name == m.tasks[i].name);
      CHECK(again.tasks[i].levels == m.tasks[i].levels);
    }
  }
}

TEST_CASE("map items: letters, cells, row and column ranges, dense levels") {
  const GridMap m = parse_map("#######\n#a...b#\n#.....#\n#c...d#\n#######\ntask A = a 3,5\ntask R = rows:1-1\ntask C = cols:1-1\ndense D = a=0.25 d=1\n", "x");
  CHECK(m.find_task("A")->levels == std::vector<double>{1, 0, 0, 1});
  CHECK(m.find_task("R")->levels == std::vector<double>{1, 1, 0, 0});
  CHECK(m.find_task("C")->levels == std::vector<double>{1, 0, 1, 0});
  CHECK(m.find_task("D")->levels == std::vector<double>{0.25, 0, 0, 1});
  CHECK(m.name == "x");  // no name line: the source's stem
}

TEST_CASE("every map error names its line and column") {
  struct Case {
    std::string text;
    int line, column;
    std::string words;
  };
  const Case cases[] = {
      {"name a\n#####\n#a.$#\n#####\n", 3, 4, "unexpected character '$'"},
      {"#####\n#a.b#\n####\n", 3, 5, "grid row has 4 cells, expected 5"},
      {"#####\n#a.a#\n#####\n", 2, 4, "goal letter 'a' appears twice"},
      {"#####\n#...#\n#####\n", 1, 0, "no goal"},
      {"#######\n#a.#..#\n#######\n", 2, 5, "region with no goal"},
      {kSmall + "frobnicate now\n", 5, 1, "unknown directive 'frobnicate'"},
      {kSmall + "name again\n", 5, 1, "named twice"},
      {kSmall + "goals some\n", 5, 7, "expected 'goals all'"},
      {kSmall + "task X a\n", 5, 8, "expected 'task NAME = ...'"},
      {kSmall + "task 9x = a\n", 5, 6, "not a valid task name"},
      {kSmall + "task not = a\n", 5, 6, "not a valid task name"},
      {kSmall + "task X = a\ntask X = b\n", 6, 6, "defined twice"},
      {kSmall + "task X = z\n", 5, 10, "unknown goal 'z'"},
      {kSmall + "task X = rows:3-1\n", 5, 15, "expected a range"},
      {kSmall + "task X = rows:7-9\n", 5, 10, "contains no goal"},
      {kSmall + "task X = 1,2\n", 5, 10, "is not a goal"},
      {kSmall + "task X = ab\n", 5, 10, "'ab' is not a goal"},
      {kSmall + "dense X = a=1.5\n", 5, 13, "not a number in [0, 1]"},
      {kSmall + "dense X = a\n", 5, 11, "expected GOAL=LEVEL"},
      {kSmall + "dense X = ramp up\n", 5, 16, "unknown ramp direction"},
      {kSmall + "\n#####\n", 6, 1, "second grid block"},
      {"; only a comment\nname x\n", 0, 0, "no grid"},
      {kSmall + "  task X = a\n", 5, 1, "indentation"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    const MapError e = error_of(c.text);
    CHECK(e.line() == c.line);
    CHECK(e.column() == c.column);
    CHECK(std::string(e.what()).find(c.words) != std::string::npos);
    CHECK(std::string(e.what()).rfind("t.map", 0) == 0);
  }
}

TEST_CASE("files: missing, binary, unknown shipped name") {
  CHECK_THROWS_WITH_AS(load_map_file("/nonexistent/x.map"), doctest::Contains("cannot open"), MapError);
  CHECK_THROWS_WITH_AS(parse_map(std::string("#a#\0", 4), "bin"), doctest::Contains(""), MapError);
  CHECK_THROWS_WITH_AS(load_shipped_map("five-rooms"), doctest::Contains("shipped maps: four-rooms"), MapError);
}

TEST_CASE("domain dynamics: walls block, STAY terminates only on goals") {
  const GridDomain d(load_shipped_map("four-rooms"));
  const auto s = static_cast<std::size_t>(d.state_at({1, 1}));
  CHECK(d.move(s, kUp) == s);
  CHECK(d.move(s, kLeft) == s);
  CHECK(d.cell_of(d.move(s, kRight)) == Cell{1, 2});
  CHECK(d.cell_of(d.move(s, kDown)) == Cell{2, 1});
  CHECK_FALSE(d.is_terminal(s, kStay));
  const auto g = d.goal_state(0);
  CHECK(d.is_terminal(g, kStay));
  CHECK_FALSE(d.is_terminal(g, kUp));
  CHECK(d.distance_to_goal(g, 0) == 0);
  CHECK(d.distance_to_goal(s, 0) == std::abs(d.cell_of(g).row - 1) + std::abs(d.cell_of(g).col - 1));  // the goal's room: no wall between
  CHECK_THROWS_AS(GridDomain(load_shipped_map("four-rooms"), 1.5), std::invalid_argument);
}

TEST_CASE("maps beyond the stated sizes, and what editors and binary files do, are refused by name") {
  auto refusal = [](const std::string& text) {
    try {
      parse_map(text, "m.map");
    } catch (const MapError& e) {
      return std::string(e.what());
    }
    FAIL("loaded: " << text.substr(0, 40));
    return std::string();
  };
  auto room = [](int side, bool all) {
    std::string t = all ? "goals all\n" : "";
    t += std::string(static_cast<std::size_t>(side) + 2, '#') + "\n";
    for (int r = 0; r < side; ++r) t += "#" + std::string(static_cast<std::size_t>(side), r == 0 ? 'a' : '.').replace(1, static_cast<std::size_t>(side) - 1, static_cast<std::size_t>(side) - 1, '.') + "#\n";
    return t + std::string(static_cast<std::size_t>(side) + 2, '#') + "\n";
  };
  CHECK(parse_map(room(141, false), "m.map").goals.size() == 1);  // 19,881 free cells
  CHECK(refusal(room(142, false)).find("the map has 20164 free cells, more than the limit of 20000") != std::string::npos);
  CHECK(refusal(room(60, true)).find("an EVF table would hold") != std::string::npos);
  CHECK(refusal("#####\n#a.\t#\n#####\n").find("m.map:2:4: a grid row holds a tab") != std::string::npos);
  CHECK(refusal("#####\r#a..#\r#####\r").find("CR alone") != std::string::npos);
  CHECK(parse_map("\xEF\xBB\xBF#####\n#a..#\n#####\n", "m.map").goals.size() == 1);  // a BOM is skipped
  CHECK(refusal("#####\n#a\x01.#\n#####\n").find("m.map:2:3: byte 0x01 is not text") != std::string::npos);
  CHECK(refusal("name \x1b[31mred\n#####\n#a..#\n#####\n").find("byte 0x1B") != std::string::npos);
  std::string tasks = "#####\n#a..#\n#####\n";
  for (int i = 0; i <= 1024; ++i) tasks += "task T" + std::to_string(i) + " = a\n";
  CHECK(refusal(tasks).find("more than 1024 task lines") != std::string::npos);
}
