#pragma once
// The object-collection game's six objects, {square, circle} x {purple, beige, blue} (thesis
// 4.4.2), and its tasks: predicates over objects named Blue, Purple, Beige, Square, Circle, which
// the one expression language combines (every Boolean expression of them is a task). The six
// objects are the game's goals, in this order, in every layout.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "support/goal_set.hpp"
#include "algebra/task_expr.hpp"

namespace ta::game {

inline constexpr std::size_t kObjects = 6;
enum class Colour { Purple, Beige, Blue };
enum class Shape { Square, Circle };

// Object i: colour i / 2, shape i % 2 (purple-square, purple-circle, beige-square, ...).
inline Colour colour_of(std::size_t object) { return static_cast<Colour>(object / 2); }
inline Shape shape_of(std::size_t object) { return static_cast<Shape>(object % 2); }
const std::string& object_name(std::size_t object);  // e.g. "blue-circle"
std::optional<std::size_t> parse_object(const std::string& name);
std::string object_names();  // "purple-square, purple-circle, ..." for messages

// The predicate tasks, by name: Blue, Purple, Beige, Square, Circle (expressions also have 1 = SUP
// and 0 = INF). Blue, Purple and Square separate all six objects: they generate all 64 tasks.
const std::vector<std::string>& predicate_names();
const std::vector<GoalSet>& predicate_goals();  // the objects each predicate desires
const std::vector<std::string>& generator_names();  // Blue, Purple, Square

// An expression over the predicate names, and the objects it desires.
TaskExpr parse_game_task(const std::string& text);
GoalSet desired_objects(const TaskExpr& expr);

}  // namespace ta::game
