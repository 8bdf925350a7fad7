#pragma once
// The document the user works on, without any drawing: the map (and its edits), the reward
// settings, the base tasks, what training produced, the expression and its zero-shot result.
// The UI changes it through these calls; each change says what became stale.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "boolean_table.hpp"
#include "evf.hpp"
#include "jobs.hpp"
#include "task_expr.hpp"
#include "world.hpp"

namespace ta::app {

// A problem shown inline where it is: the message, and where in the input (1-based, 0: nowhere).
struct Problem {
  std::string message;
  int line = 0, column = 0;
  bool empty() const { return message.empty(); }
};

struct ExpressionState {
  std::string text;
  std::optional<TaskExpr> expr;  // the last expression that parsed
  Problem error;                 // of `text`, when it does not parse
};

enum class EditTool { None, Wall, Goal, AssignGoals };

class Session {
 public:
  Session();

  // --- the map and the settings
  // Replaces the map; base tasks become the map's named Boolean tasks (or the Boolean-table
  // generators when it has none). Returns false and sets map_problem() when it cannot be used.
  bool open_map_text(const std::string& text, const std::string& source);
  bool open_map_file(const std::string& path);
  bool open_shipped_map(const std::string& name);
  // The draft map's cell edits; base tasks keep their goals by cell.
  bool toggle_wall(Cell c);
  bool toggle_goal(Cell c);
  bool apply_settings(const WorldSettings& s);
  const Problem& map_problem() const { return map_problem_; }
  const std::shared_ptr<const World>& world() const { return world_; }
  const std::string& map_source() const { return map_source_; }
  std::string map_text() const;  // the current map with the base tasks as its task lines

  // --- base tasks
  const BaseTasks& bases() const { return bases_; }
  const TaskLattice& lattice() const { return *lattice_; }
  bool add_base_task(const std::string& name, std::string* problem);
  void remove_base_task(std::size_t i);
  void toggle_goal_of_base(std::size_t base, std::size_t goal);
  void use_generators();  // the minimal set: ceil(log2 |G|) tasks from the Boolean table
  std::uint64_t generation() const { return generation_; }  // changes whenever the bases or the world do

  // --- trained EVFs (from the worker, or loaded)
  // Accepts a snapshot when it belongs to the current world and bases; false otherwise.
  bool accept(std::shared_ptr<const TrainingSnapshot> s);
  const std::shared_ptr<const TrainingSnapshot>& trained() const { return trained_; }
  bool has_evfs() const { return trained_ != nullptr; }

  // --- the expression and its zero-shot result
  // Parses; on success it becomes the current expression (and joins the history at its top,
  // unless it was picked from there: the list does not move under the user's cursor).
  bool compose(const std::string& text, bool to_history = true);
  const ExpressionState& expression() const { return expr_; }
  const std::vector<std::string>& history() const { return history_; }
  // The composed EVF of the current expression with the current EVFs (nullptr without EVFs).
  const Evf* composed() const { return composed_ ? &*composed_ : nullptr; }
  std::optional<GoalSet> composed_goals() const;
  std::string composed_title() const;  // the expression in unicode
  std::uint64_t result_version() const { return result_version_; }

  // --- picking goals in the views: the goal set and its minimal expression
  GoalSet& picked() { return picked_; }
  const GoalSet& picked() const { return picked_; }
  std::string picked_expression(bool* expressible) const;

  EditTool tool = EditTool::None;
  std::size_t assign_base = 0;  // the base task AssignGoals edits

 private:
  bool set_world(GridMap map, const WorldSettings& s, const std::string& source, const std::vector<std::string>& names,
                 const std::vector<std::vector<Cell>>& cells);
  bool rebuild_from_draft();
  void bases_changed();
  void recompose();

  std::shared_ptr<const World> world_;
  WorldSettings settings_;
  std::string map_source_;
  Problem map_problem_;
  std::vector<char> draft_;  // the cells being edited (rows * cols)
  BaseTasks bases_;
  std::optional<TaskLattice> lattice_;
  std::uint64_t generation_ = 0;
  std::shared_ptr<const TrainingSnapshot> trained_;
  ExpressionState expr_;
  std::vector<std::string> history_;
  std::optional<Evf> composed_;
  std::uint64_t result_version_ = 0;
  GoalSet picked_;
};

}  // namespace ta::app
