#pragma once
// A map document's content, without drawing or threads: the map (and its edits), the reward
// settings, the base tasks, what training produced, the expression and its zero-shot result,
// the trajectories' starts. The UI changes it through these calls; each says what became stale.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "algebra/task_lattice.hpp"
#include "evf/evf.hpp"
#include "jobs.hpp"
#include "algebra/task_expr.hpp"
#include "temporal/automaton.hpp"
#include "world.hpp"

namespace ta::app {

// A problem shown inline where it is: the message, and where in the input (1-based, 0: nowhere).
struct Problem {
  std::string message;
  int line = 0, column = 0;
  std::optional<Cell> cell;  // a refused map edit: the cell the problem is at
  Problem() = default;
  Problem(std::string m, int l = 0, int c = 0, std::optional<Cell> at = std::nullopt) : message(std::move(m)), line(l), column(c), cell(at) {}
  bool empty() const { return message.empty(); }
};

struct ExpressionState {
  std::string text;
  std::optional<TaskExpr> expr;  // the last Boolean expression that parsed
  Problem error;                 // of `text`, when it does not parse
  // text is a temporal formula (beyond the thesis, its section 6.1): its automaton over the
  // map's goals; the worker judges it on the EVFs (TemporalSnapshot)
  std::shared_ptr<const Automaton> automaton;
  bool temporal() const { return automaton != nullptr; }
};

class MapContent {
 public:
  MapContent();

  // --- the map and the settings
  // Replaces the map; base tasks become the map's named Boolean tasks (or the Boolean-table
  // generators when it has none). Returns false and sets map_problem() when it cannot be used.
  bool open_map_text(const std::string& text, const std::string& source);
  bool open_map_file(const std::string& path);
  // A saved model set's map with its settings and base tasks, as one undo step; the history and
  // the expression stay where they read over those tasks.
  bool open_saved(const std::string& text, const std::string& source, const WorldSettings& s, const BaseTasks& b);
  bool open_shipped_map(const std::string& name);
  // The draft map's cell edits; base tasks keep their goals by cell.
  bool toggle_wall(Cell c);
  bool toggle_goal(Cell c);
  bool apply_settings(const WorldSettings& s);
  const Problem& map_problem() const { return map_problem_; }
  const std::shared_ptr<const World>& world() const { return world_; }
  // Where the map came from (a shipped map's name or a file's path), "(edited)" after edits.
  std::string map_source() const { return edited_ ? map_source_ + " (edited)" : map_source_; }
  const std::string& map_origin() const { return map_source_; }
  bool edited() const { return edited_; }
  // The current map in the map format, with the base tasks as its task lines (and the map's
  // dense tasks): parse_map gives back this map and these tasks.
  std::string map_text() const;

  // --- undo and redo of map edits, base-task edits, settings and map switches
  bool undo();
  bool redo();
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }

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
  // Parses a Boolean expression or a temporal formula (compiled to its automaton); on success it
  // becomes the current expression (and joins the history at its top, unless it was picked from
  // there: the list does not move under the user's cursor).
  bool compose(const std::string& text, bool to_history = true);
  const ExpressionState& expression() const { return expr_; }
  const std::vector<std::string>& history() const { return history_; }
  // The composed EVF of the current expression with the current EVFs (nullptr without EVFs).
  const Evf* composed() const { return composed_ ? &*composed_ : nullptr; }
  std::optional<GoalSet> composed_goals() const;
  std::string composed_title() const;  // the expression (or formula) in unicode
  std::uint64_t result_version() const { return result_version_; }

  // --- picking goals in the views: the goal set and its minimal expression
  GoalSet& picked() { return picked_; }
  const GoalSet& picked() const { return picked_; }
  std::string picked_expression(bool* expressible) const;

  // --- the trajectories' starts (states): one near each corner of a new world, at most 4
  const std::vector<std::size_t>& starts() const { return starts_; }
  void add_start(std::size_t state);  // the first one added replaces the corners
  void reset_starts();

 private:
  std::optional<GridMap> parsed(const std::string& text, const std::string& source);  // or map_problem() says why
  bool open_parsed(GridMap m, const std::string& source, const WorldSettings& s, const BaseTasks& b, bool keep_expression);
  bool set_world(GridMap map, const WorldSettings& s, const std::string& source, const std::vector<std::string>& names,
                 const std::vector<std::vector<Cell>>& cells);
  bool rebuild_from_draft();
  std::string draft_text() const;  // the draft grid in the map format (through write_map)

  // Everything an undo step restores.
  struct UndoStep {
    GridMap map;
    WorldSettings settings;
    std::string source;
    bool edited = false;
    BaseTasks bases;
  };
  UndoStep undo_step() const;
  void restore(const UndoStep& d);
  // One step back or forth: the document now goes onto `to`, the one from `from` is restored.
  bool travel(std::vector<UndoStep>& from, std::vector<UndoStep>& to);
  // Runs an edit as one undo step: kept when it returns true, forgotten otherwise.
  template <class Edit>
  bool undoable(Edit edit, bool marks_edited);
  void bases_changed();
  bool parse_expression(const std::string& text);  // into expr_, or its error
  void recompose();

  std::shared_ptr<const World> world_;
  WorldSettings settings_;
  std::string map_source_;
  bool edited_ = false;
  Problem map_problem_;
  std::vector<UndoStep> undo_, redo_;
  static constexpr std::size_t kUndoSteps = 200;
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
  std::vector<std::size_t> starts_;
  bool corner_starts_ = true;
};

}  // namespace ta::app
