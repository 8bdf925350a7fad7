#include "map_content.hpp"

#include <algorithm>
#include <utility>

#include "algebra/algebra.hpp"
#include "evf/evf_algebra.hpp"
#include "support/file_access.hpp"
#include "problem/map_catalog.hpp"
#include "temporal/formula.hpp"

namespace ta::app {
namespace {

std::vector<Cell> cells_of(const GridMap& m, const GoalSet& s) {
  std::vector<Cell> out;
  for (std::size_t g : s.members()) out.push_back(m.goals[g]);
  return out;
}

char next_free_letter(const std::vector<char>& cells) {
  for (char c = 'a'; c <= 'z'; ++c)
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) return c;
  for (char c = 'A'; c <= 'Z'; ++c)
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) return c;
  return 0;
}

}  // namespace

MapContent::MapContent() {
  open_shipped_map("four-rooms");
}

MapContent::UndoStep MapContent::undo_step() const { return {world_->map(), settings_, map_source_, edited_, bases_}; }

void MapContent::restore(const UndoStep& d) {
  std::vector<std::vector<Cell>> cells;
  for (const auto& set : d.bases.sets) cells.push_back(cells_of(d.map, set));
  if (set_world(d.map, d.settings, d.source, d.bases.names, cells)) edited_ = d.edited;
}

template <class Edit>
bool MapContent::undoable(Edit edit, bool marks_edited) {
  if (!world_) return edit();  // the first map: nothing to go back to
  UndoStep before = undo_step();
  if (!edit()) return false;
  undo_.push_back(std::move(before));
  if (undo_.size() > kUndoSteps) undo_.erase(undo_.begin());
  redo_.clear();
  if (marks_edited) edited_ = true;
  return true;
}

bool MapContent::travel(std::vector<UndoStep>& from, std::vector<UndoStep>& to) {
  if (from.empty()) return false;
  to.push_back(undo_step());
  const UndoStep d = std::move(from.back());
  from.pop_back();
  restore(d);
  return true;
}

bool MapContent::undo() { return travel(undo_, redo_); }
bool MapContent::redo() { return travel(redo_, undo_); }

std::optional<GridMap> MapContent::parsed(const std::string& text, const std::string& source) {
  try {
    return parse_map(text, source);
  } catch (const MapError& e) {
    map_problem_ = {shown_error(e), e.line(), e.column()};
    return std::nullopt;
  }
}

bool MapContent::open_map_text(const std::string& text, const std::string& source) {
  std::optional<GridMap> m = parsed(text, source);
  if (!m) return false;
  BaseTasks b = named_boolean_tasks(*m);
  if (b.sets.empty() || b.sets.size() > kMaxBaseTasks) b = generators_from_well_order(m->goals.size());  // as map_generators
  return open_parsed(std::move(*m), source, settings_, b, false);
}

bool MapContent::open_saved(const std::string& text, const std::string& source, const WorldSettings& s, const BaseTasks& b) {
  std::optional<GridMap> m = parsed(text, source);
  return m && open_parsed(std::move(*m), source, s, b, true);
}

bool MapContent::open_parsed(GridMap m, const std::string& source, const WorldSettings& s, const BaseTasks& b, bool keep_expression) {
  std::vector<std::vector<Cell>> cells;
  for (const auto& set : b.sets) cells.push_back(cells_of(m, set));
  // a new map starts from its first base task, not from the old map's expression (saved models
  // keep it when it reads over their tasks)
  const ExpressionState before = expr_;
  const bool opened = undoable(
      [&] {
        if (!keep_expression) expr_ = {};
        if (!set_world(std::move(m), s, source, b.names, cells)) return false;
        edited_ = false;
        return true;
      },
      false);
  if (!opened) expr_ = before;
  return opened;
}

bool MapContent::open_map_file(const std::string& path) {
  try {
    const GridMap m = load_map_file(path);
    return open_map_text(write_map(m), path);
  } catch (const MapError& e) {
    map_problem_ = {shown_error(e), e.line(), e.column()};
    return false;
  }
}

bool MapContent::open_shipped_map(const std::string& name) {
  try {
    return open_map_text(write_map(load_shipped_map(name)), name);
  } catch (const MapError& e) {
    map_problem_ = {shown_error(e), e.line(), e.column()};
    return false;
  }
}

bool MapContent::set_world(GridMap map, const WorldSettings& s, const std::string& source, const std::vector<std::string>& names,
                        const std::vector<std::vector<Cell>>& cells) {
  std::shared_ptr<const World> w;
  try {
    w = make_world(std::move(map), s);
  } catch (const std::exception& e) {
    map_problem_ = {shown_error(e), 0, 0};
    return false;
  }
  world_ = w;
  settings_ = s;
  map_source_ = source;
  map_problem_ = {};
  draft_ = world_->map().cells;
  reset_starts();
  // base tasks keep their goals by cell; goals that are gone are dropped
  BaseTasks b;
  for (std::size_t i = 0; i < names.size(); ++i) {
    GoalSet set(world_->map().goals.size());
    for (Cell c : cells[i])
      if (const int g = world_->map().goal_at(c); g >= 0) set.insert(static_cast<std::size_t>(g));
    b.names.push_back(names[i]);
    b.sets.push_back(set);
  }
  bases_ = std::move(b);
  bases_changed();
  return true;
}

std::string MapContent::map_text() const {
  GridMap m = world_->map();
  // the map's dense tasks stay; its Boolean tasks are the base tasks now
  std::erase_if(m.tasks, [](const NamedTask& t) { return !t.dense; });
  for (std::size_t i = 0; i < bases_.names.size(); ++i) {
    if (bases_.sets[i].empty()) continue;  // a task line needs at least one goal
    NamedTask t;
    t.name = bases_.names[i];
    for (std::size_t g = 0; g < m.goals.size(); ++g) t.levels.push_back(bases_.sets[i].contains(g) ? 1.0 : 0.0);
    m.tasks.push_back(std::move(t));
  }
  return write_map(m);
}

std::string MapContent::draft_text() const {
  // the grid alone: the base tasks follow their goals by cell (set_world), so a goal removed from
  // the grid leaves the tasks that had it instead of making their lines wrong
  GridMap m = world_->map();
  m.cells = draft_;
  m.tasks.clear();
  return write_map(m);
}

bool MapContent::rebuild_from_draft() {
  const GridMap& old = world_->map();
  std::vector<std::vector<Cell>> cells;
  for (const auto& s : bases_.sets) cells.push_back(cells_of(old, s));
  const std::vector<std::string> names = bases_.names;
  GridMap m;
  try {
    m = parse_map(draft_text(), "edited map");
  } catch (const MapError& e) {
    // said of the cell on the Map view, not of a line of the text above
    const int first_row_line = 2 + (old.goals_all ? 1 : 0);
    const int row = e.line() - first_row_line, col = e.column() - 1;
    if (row >= 0 && row < old.rows && col >= 0 && col < old.cols) map_problem_ = {"cell (" + std::to_string(row) + ", " + std::to_string(col) + "): " + e.reason(), 0, 0, Cell{row, col}};
    else map_problem_ = {"the edit was refused: " + e.reason(), 0, 0};
    return false;
  }
  return set_world(std::move(m), settings_, map_source_, names, cells);
}

bool MapContent::toggle_wall(Cell c) {
  const GridMap& m = world_->map();
  if (c.row < 0 || c.col < 0 || c.row >= m.rows || c.col >= m.cols) return false;
  const auto i = static_cast<std::size_t>(c.row * m.cols + c.col);
  return undoable(
      [&] {
        const char before = draft_[i];
        draft_[i] = before == '#' ? '.' : '#';
        if (rebuild_from_draft()) return true;
        draft_[i] = before;  // the edit left the map unusable: undo it, keep the message
        return false;
      },
      true);
}

bool MapContent::toggle_goal(Cell c) {
  const GridMap& m = world_->map();
  if (c.row < 0 || c.col < 0 || c.row >= m.rows || c.col >= m.cols) return false;
  if (m.goals_all) {
    map_problem_ = {"every free cell of this map is a goal (goals all): edit walls instead", 0, 0};
    return false;
  }
  const auto i = static_cast<std::size_t>(c.row * m.cols + c.col);
  if (draft_[i] == '#') return false;
  return undoable(
      [&] {
        const char before = draft_[i];
        if (before == '.') {
          draft_[i] = next_free_letter(draft_);
          if (!draft_[i]) {
            draft_[i] = before;
            map_problem_ = {"at most 52 lettered goals (a-z, A-Z); use 'goals all' for more", 0, 0};
            return false;
          }
        } else {
          draft_[i] = '.';
        }
        if (rebuild_from_draft()) return true;
        draft_[i] = before;
        return false;
      },
      true);
}

bool MapContent::apply_settings(const WorldSettings& s) {
  const std::string problem = settings_problem(s);
  if (!problem.empty()) {
    map_problem_ = {problem, 0, 0};
    return false;
  }
  std::vector<std::vector<Cell>> cells;
  for (const auto& set : bases_.sets) cells.push_back(cells_of(world_->map(), set));
  const bool edited = edited_;
  return undoable(
      [&] {
        if (!set_world(world_->map(), s, map_source_, std::vector<std::string>(bases_.names), cells)) return false;
        edited_ = edited;
        return true;
      },
      false);
}

bool MapContent::add_base_task(const std::string& name, std::string* problem) {
  if (!is_valid_task_name(name)) {
    *problem = "'" + name + "' is not a task name (letters, digits, _; not a keyword)";
    return false;
  }
  if (std::find(bases_.names.begin(), bases_.names.end(), name) != bases_.names.end()) {
    *problem = "there is already a base task " + name;
    return false;
  }
  return undoable(
      [&] {
        bases_.names.push_back(name);
        bases_.sets.emplace_back(world_->domain.goal_count());
        bases_changed();
        return true;
      },
      true);
}

void MapContent::remove_base_task(std::size_t i) {
  if (i >= bases_.names.size()) return;
  undoable(
      [&] {
        bases_.names.erase(bases_.names.begin() + static_cast<std::ptrdiff_t>(i));
        bases_.sets.erase(bases_.sets.begin() + static_cast<std::ptrdiff_t>(i));
        bases_changed();
        return true;
      },
      true);
}

void MapContent::toggle_goal_of_base(std::size_t base, std::size_t goal) {
  if (base >= bases_.sets.size() || goal >= world_->domain.goal_count()) return;
  undoable(
      [&] {
        GoalSet& s = bases_.sets[base];
        s.contains(goal) ? s.erase(goal) : s.insert(goal);
        bases_changed();
        return true;
      },
      true);
}

void MapContent::use_generators() {
  undoable(
      [&] {
        bases_ = generators_from_well_order(world_->domain.goal_count());
        bases_changed();
        return true;
      },
      true);
}

void MapContent::bases_changed() {
  ++generation_;
  lattice_.emplace(world_->domain.goal_count(), bases_);
  // the history keeps what still reads over these base tasks (another map's names go)
  std::erase_if(history_, [&](const std::string& h) {
    try {
      (void)parse_formula(h, bases_.names);  // Boolean expressions and temporal formulas alike
      return false;
    } catch (const ExprError&) {
      return true;
    }
  });
  trained_.reset();
  picked_ = GoalSet(world_->domain.goal_count());
  // the expression may name tasks that are gone: parse it again
  const std::string text = expr_.text.empty() ? (bases_.names.empty() ? "1" : bases_.names[0]) : expr_.text;
  expr_.expr.reset();
  if (!compose(text) && !bases_.names.empty()) {
    const std::string failed = expr_.text;
    const Problem why = expr_.error;
    compose(bases_.names[0]);
    expr_.text = failed;
    expr_.error = why;
  }
  recompose();
}

bool MapContent::accept(std::shared_ptr<const TrainingSnapshot> s) {
  if (!s || s->world != world_ || s->generation != generation_) return false;
  trained_ = std::move(s);
  recompose();
  return true;
}

void MapContent::add_start(std::size_t state) {
  if (state >= world_->domain.state_count()) return;
  if (std::exchange(corner_starts_, false)) starts_.clear();
  if (starts_.size() >= 4) starts_.erase(starts_.begin());  // the oldest makes room
  starts_.push_back(state);
}

void MapContent::reset_starts() {
  starts_ = world_->domain.corner_starts();
  corner_starts_ = true;
}

}  // namespace ta::app
