#include "game/objects.hpp"

#include "algebra/algebra.hpp"

namespace ta::game {
namespace {

GoalSet objects_where(bool (*keep)(std::size_t)) {
  GoalSet s(kObjects);
  for (std::size_t o = 0; o < kObjects; ++o)
    if (keep(o)) s.insert(o);
  return s;
}

}  // namespace

const std::string& object_name(std::size_t object) {
  static const std::array<std::string, kObjects> names = {"purple-square", "purple-circle", "beige-square", "beige-circle", "blue-square", "blue-circle"};
  return names.at(object);
}

std::optional<std::size_t> parse_object(const std::string& name) {
  for (std::size_t o = 0; o < kObjects; ++o)
    if (object_name(o) == name) return o;
  return std::nullopt;
}

std::string object_names() {
  std::string out;
  for (std::size_t o = 0; o < kObjects; ++o) out += (o ? ", " : "") + object_name(o);
  return out;
}

const std::vector<std::string>& predicate_names() {
  static const std::vector<std::string> names = {"Blue", "Purple", "Beige", "Square", "Circle"};
  return names;
}

const std::vector<GoalSet>& predicate_goals() {
  static const std::vector<GoalSet> goals = {
      objects_where([](std::size_t o) { return colour_of(o) == Colour::Blue; }),
      objects_where([](std::size_t o) { return colour_of(o) == Colour::Purple; }),
      objects_where([](std::size_t o) { return colour_of(o) == Colour::Beige; }),
      objects_where([](std::size_t o) { return shape_of(o) == Shape::Square; }),
      objects_where([](std::size_t o) { return shape_of(o) == Shape::Circle; }),
  };
  return goals;
}

const std::vector<std::string>& generator_names() {
  static const std::vector<std::string> names = {"Blue", "Purple", "Square"};
  return names;
}

TaskExpr parse_game_task(const std::string& text) { return parse_expr(text, predicate_names()); }

GoalSet desired_objects(const TaskExpr& expr) { return evaluate(expr, GoalSetAlgebra{kObjects, &predicate_goals()}); }

}  // namespace ta::game
