#include "problem/grid_map.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <queue>
#include <sstream>

#include "support/file_access.hpp"
#include "problem/map_text.hpp"

namespace ta {

namespace {

std::string describe(const std::string& source, int line, int column, const std::string& what) {
  std::ostringstream out;
  out << source;
  if (line > 0) out << ":" << line;
  if (column > 0) out << ":" << column;
  out << ": " << what;
  return out.str();
}

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_grid_char(char c) { return c == '#' || c == '.' || is_letter(c); }

struct Token {
  std::string text;
  int column;  // 1-based
};

std::vector<Token> split_words(const std::string& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;  // as is_blank
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    out.push_back({line.substr(i, j - i), static_cast<int>(i + 1)});
    i = j;
  }
  return out;
}

// A directive line remembered until the grid is known.
struct PendingTask {
  bool dense;
  int line;
  std::vector<Token> words;  // words[0] is the keyword
};

bool parse_int(const std::string& s, int& out) {
  if (s.empty() || s.size() > 6) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  out = std::stoi(s);
  return true;
}

bool parse_range(const std::string& s, int& lo, int& hi) {
  auto dash = s.find('-');
  if (dash == std::string::npos) {
    if (!parse_int(s, lo)) return false;
    hi = lo;
    return true;
  }
  return parse_int(s.substr(0, dash), lo) && parse_int(s.substr(dash + 1), hi) && lo <= hi;
}

const char* const kKeywords[] = {"or", "and", "not", "xor", "true", "false", "top", "bottom"};

}  // namespace

MapError::MapError(std::string source, int line, int column, const std::string& what)
    : std::runtime_error(printable(describe(source, line, column, what), 2000)),
      source_(std::move(source)), reason_(printable(what, 2000)), line_(line), column_(column) {}

bool is_valid_task_name(const std::string& name) {
  if (name.empty()) return false;
  if (!(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  for (const char* k : kKeywords)
    if (name == k) return false;
  return true;
}

int GridMap::goal_at(Cell cell) const {
  for (std::size_t g = 0; g < goals.size(); ++g)
    if (goals[g] == cell) return static_cast<int>(g);
  return -1;
}

int GridMap::goal_by_letter(char letter) const {
  for (std::size_t g = 0; g < goal_letters.size(); ++g)
    if (goal_letters[g] == letter) return static_cast<int>(g);
  return -1;
}

std::string GridMap::goal_label(std::size_t goal) const {
  if (goal_letters[goal] != 0) return std::string(1, goal_letters[goal]);
  std::string label = "(";
  label += std::to_string(goals[goal].row);
  label += ",";
  label += std::to_string(goals[goal].col);
  label += ")";
  return label;
}

const NamedTask* GridMap::find_task(const std::string& task_name) const {
  for (const auto& t : tasks)
    if (t.name == task_name) return &t;
  return nullptr;
}

namespace {

// One definition of blank for trimming and for splitting words: the C locale's isspace.
bool is_blank(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// What the line scan finds: the grid block, and the task lines kept until the goals are known.
struct ScannedLines {
  std::vector<std::string> grid;
  int grid_first_line = 0;
  std::vector<PendingTask> pending;
};

// Pass 1: every line is a comment, a grid row or a directive (name, goals, task, dense).
ScannedLines scan_lines(const std::string& given, const std::string& source, GridMap& map) {
  ScannedLines out;
  const std::string text = checked_map_text(given, source);
  bool grid_done = false;
  int name_line = 0, goals_all_line = 0;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    while (!raw.empty() && is_blank(raw.back())) raw.pop_back();  // Windows line ends, trailing blanks
    if (raw.empty() || split_words(raw).empty()) {
      if (!out.grid.empty()) grid_done = true;
      continue;
    }
    if (raw[0] == ';') continue;
    const auto words = split_words(raw);
    const std::string& head = words[0].text;
    if (words[0].column == 1 && (head[0] == '#' || head[0] == '.') && words.size() > 1) {
      const std::size_t blank = static_cast<std::size_t>(std::find_if(raw.begin(), raw.end(), is_blank) - raw.begin());
      throw MapError(source, line_no, static_cast<int>(blank + 1), std::string("a grid row holds a ") + (raw[blank] == '\t' ? "tab" : "blank") +
                                                                  " here; rows are '#', '.' and goal letters only, with nothing between them");
    }
    const bool directive = words.size() > 1 || head == "name" || head == "goals" || head == "task" || head == "dense";
    if (!directive && words[0].column == 1) {
      if (grid_done)
        throw MapError(source, line_no, 1, "a second grid block starts here; the grid must be one block of consecutive lines (first block at line " + std::to_string(out.grid_first_line) + ")");
      for (std::size_t c = 0; c < raw.size(); ++c)
        if (!is_grid_char(raw[c]))
          throw MapError(source, line_no, static_cast<int>(c + 1), std::string("unexpected character '") + raw[c] + "' in a grid row; expected '#' (wall), '.' (free) or a goal letter a-z A-Z");
      if (out.grid.empty()) out.grid_first_line = line_no;
      else if (raw.size() != out.grid[0].size())
        throw MapError(source, line_no, static_cast<int>(std::min(raw.size(), out.grid[0].size()) + 1),
                       "grid row has " + std::to_string(raw.size()) + " cells, expected " + std::to_string(out.grid[0].size()) + " as on line " + std::to_string(out.grid_first_line));
      out.grid.push_back(raw);
      continue;
    }
    if (!out.grid.empty()) grid_done = true;
    if (words[0].column != 1) throw MapError(source, line_no, 1, "unexpected indentation; directives and grid rows start at column 1");
    if (head == "name") {
      if (name_line) throw MapError(source, line_no, 1, "the map is named twice (first at line " + std::to_string(name_line) + ")");
      if (words.size() != 2) throw MapError(source, line_no, words.size() < 2 ? static_cast<int>(raw.size() + 1) : words[2].column, "expected 'name NAME' with one word for the name");
      map.name = words[1].text;
      name_line = line_no;
    } else if (head == "goals") {
      if (words.size() != 2 || words[1].text != "all")
        throw MapError(source, line_no, words.size() < 2 ? static_cast<int>(raw.size() + 1) : words[1].column, "expected 'goals all'");
      if (goals_all_line) throw MapError(source, line_no, 1, "'goals all' given twice (first at line " + std::to_string(goals_all_line) + ")");
      map.goals_all = true;
      goals_all_line = line_no;
    } else if (head == "task" || head == "dense") {
      if (out.pending.size() == kMaxMapTasks) throw MapError(source, line_no, 1, "more than " + std::to_string(kMaxMapTasks) + " task lines");
      out.pending.push_back({head == "dense", line_no, words});
    } else {
      throw MapError(source, line_no, 1, "unknown directive '" + head + "'; expected name, goals, task, dense, a comment (;) or a grid row");
    }
  }
  if (out.grid.empty()) throw MapError(source, 0, 0, "no grid: expected consecutive rows of '#', '.' and goal letters");
  return out;
}

// Pass 2: the cells and the goals, row-major; each letter names one goal.
void place_cells_and_goals(GridMap& map, const ScannedLines& scan, const std::string& source) {
  map.rows = static_cast<int>(scan.grid.size());
  map.cols = static_cast<int>(scan.grid[0].size());
  std::map<char, std::pair<int, int>> seen_letter;
  for (int r = 0; r < map.rows; ++r)
    for (int c = 0; c < map.cols; ++c) {
      const char ch = scan.grid[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      map.cells.push_back(ch);
      const int line = scan.grid_first_line + r;
      if (is_letter(ch)) {
        auto [it, fresh] = seen_letter.emplace(ch, std::make_pair(line, c + 1));
        if (!fresh)
          throw MapError(source, line, c + 1, std::string("goal letter '") + ch + "' appears twice (first at line " + std::to_string(it->second.first) + ", column " + std::to_string(it->second.second) + "); each letter names one goal");
      }
      if (is_letter(ch) || (map.goals_all && ch == '.')) {
        map.goals.push_back({r, c});
        map.goal_letters.push_back(is_letter(ch) ? ch : 0);
      }
    }
  if (map.goals.empty()) throw MapError(source, scan.grid_first_line, 0, "the map has no goal: put a letter on a free cell, or add 'goals all'");
  const auto states = static_cast<std::size_t>(std::count_if(map.cells.begin(), map.cells.end(), [](char ch) { return ch != '#'; }));
  if (states > kMaxMapStates)
    throw MapError(source, scan.grid_first_line, 0, "the map has " + std::to_string(states) + " free cells, more than the limit of " + std::to_string(kMaxMapStates));
  if (states * map.goals.size() * 5 > kMaxEvfEntries)
    throw MapError(source, scan.grid_first_line, 0, "the map has " + std::to_string(states) + " free cells and " + std::to_string(map.goals.size()) + " goals: an EVF table would hold " +
                                                        std::to_string(states * map.goals.size() * 5) + " values, more than the limit of " + std::to_string(kMaxEvfEntries) + " (fewer goals, or a smaller grid)");
}

// Pass 3: every free cell must be able to finish an episode, so its region needs a goal
// (one flood fill over the cells: linear in the grid's size).
void check_regions(const GridMap& map, int grid_first_line, const std::string& source) {
  std::vector<char> goal_cell(map.cells.size(), 0);
  for (const Cell g : map.goals) goal_cell[static_cast<std::size_t>(g.row * map.cols + g.col)] = 1;
  std::vector<char> seen(map.cells.size(), 0);
  for (int start = 0; start < static_cast<int>(map.cells.size()); ++start) {
    if (map.cells[static_cast<std::size_t>(start)] == '#' || seen[static_cast<std::size_t>(start)]) continue;
    bool has_goal = false;
    std::queue<int> q;
    q.push(start);
    seen[static_cast<std::size_t>(start)] = 1;
    while (!q.empty()) {
      const int at = q.front(), r = at / map.cols, c = at % map.cols;
      q.pop();
      has_goal = has_goal || goal_cell[static_cast<std::size_t>(at)];
      const int dr[] = {-1, 0, 1, 0}, dc[] = {0, 1, 0, -1};
      for (int k = 0; k < 4; ++k) {
        const int nr = r + dr[k], nc = c + dc[k], n = nr * map.cols + nc;
        if (map.is_wall(nr, nc) || seen[static_cast<std::size_t>(n)]) continue;
        seen[static_cast<std::size_t>(n)] = 1;
        q.push(n);
      }
    }
    if (!has_goal)
      throw MapError(source, grid_first_line + start / map.cols, start % map.cols + 1,
                     "this free cell is in a region with no goal, so an episode started there could never end; add a goal to the region or wall it off");
  }
}

// A dense task's levels rising linearly across the goals' extent towards one side.
std::vector<double> ramp_levels(const GridMap& map, const std::string& dir) {
  int rmin = map.rows, rmax = -1, cmin = map.cols, cmax = -1;
  for (auto g : map.goals) {
    rmin = std::min(rmin, g.row);
    rmax = std::max(rmax, g.row);
    cmin = std::min(cmin, g.col);
    cmax = std::max(cmax, g.col);
  }
  auto frac = [](int v, int lo, int hi) { return hi == lo ? 1.0 : static_cast<double>(v - lo) / (hi - lo); };
  std::vector<double> levels;
  for (const Cell cell : map.goals)
    levels.push_back(dir == "left" ? 1.0 - frac(cell.col, cmin, cmax) : dir == "right" ? frac(cell.col, cmin, cmax)
                     : dir == "top" ? 1.0 - frac(cell.row, rmin, rmax) : frac(cell.row, rmin, rmax));
  return levels;
}

// The goals one task item names: a letter, a cell 'r,c', or 'rows:R1-R2' / 'cols:C1-C2'.
std::vector<std::size_t> goals_of_item(const GridMap& map, const std::string& item, int line, int col, const std::string& source) {
  std::vector<std::size_t> hits;
  int lo = 0, hi = 0, r = 0, c = 0;
  if (item.size() == 1 && is_letter(item[0])) {
    const int g = map.goal_by_letter(item[0]);
    if (g < 0) throw MapError(source, line, col, "unknown goal '" + item + "': no cell of the grid has this letter");
    hits.push_back(static_cast<std::size_t>(g));
  } else if (item.rfind("rows:", 0) == 0 || item.rfind("cols:", 0) == 0) {
    const bool rows = item[0] == 'r';
    if (!parse_range(item.substr(5), lo, hi)) throw MapError(source, line, col + 5, "expected a range like " + std::string(rows ? "rows:1-3" : "cols:1-3"));
    for (std::size_t g = 0; g < map.goals.size(); ++g) {
      const int v = rows ? map.goals[g].row : map.goals[g].col;
      if (v >= lo && v <= hi) hits.push_back(g);
    }
    if (hits.empty()) throw MapError(source, line, col, "'" + item + "' contains no goal");
  } else if (auto comma = item.find(','); comma != std::string::npos && parse_int(item.substr(0, comma), r) && parse_int(item.substr(comma + 1), c)) {
    const int g = map.goal_at({r, c});
    if (g < 0) throw MapError(source, line, col, "cell (" + std::to_string(r) + "," + std::to_string(c) + ") is not a goal");
    hits.push_back(static_cast<std::size_t>(g));
  } else {
    throw MapError(source, line, col, "'" + item + "' is not a goal: expected a goal letter, a cell 'r,c', 'rows:R1-R2' or 'cols:C1-C2'");
  }
  return hits;
}

// Pass 4: one task line, now that the goals are known.
NamedTask parse_task(const GridMap& map, const PendingTask& p, const std::string& source) {
  const auto& w = p.words;
  const std::string kind = p.dense ? "dense" : "task";
  if (w.size() < 3 || w[2].text != "=")
    throw MapError(source, p.line, w.size() < 3 ? (w.size() < 2 ? w[0].column + static_cast<int>(w[0].text.size()) + 1 : w[1].column + static_cast<int>(w[1].text.size()) + 1) : w[2].column,
                   "expected '" + kind + " NAME = ...' (with spaces around '=')");
  const std::string& name = w[1].text;
  if (!is_valid_task_name(name))
    throw MapError(source, p.line, w[1].column, "'" + name + "' is not a valid task name: use letters, digits and '_', starting with a letter or '_', and not a keyword (or, and, not, xor, true, false, top, bottom)");
  NamedTask task{name, p.dense, std::vector<double>(map.goals.size(), 0.0), p.line};
  if (p.dense && w.size() >= 4 && w[3].text == "ramp") {
    if (w.size() != 5) throw MapError(source, p.line, w.size() < 5 ? w[3].column + 5 : w[5].column, "expected 'dense NAME = ramp left|right|top|bottom'");
    const std::string& dir = w[4].text;
    if (dir != "left" && dir != "right" && dir != "top" && dir != "bottom")
      throw MapError(source, p.line, w[4].column, "unknown ramp direction '" + dir + "'; expected left, right, top or bottom");
    task.levels = ramp_levels(map, dir);
    return task;
  }
  for (std::size_t i = 3; i < w.size(); ++i) {
    const std::string& item = w[i].text;
    std::string goal_part = item;
    double level = 1.0;
    if (p.dense) {
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq + 1 >= item.size())
        throw MapError(source, p.line, w[i].column, "expected GOAL=LEVEL (e.g. a=0.5) or 'ramp DIRECTION' in a dense task");
      goal_part = item.substr(0, eq);
      const std::string value = item.substr(eq + 1);
      char* end = nullptr;
      level = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0' || !std::isfinite(level) || level < 0.0 || level > 1.0)
        throw MapError(source, p.line, w[i].column + static_cast<int>(eq) + 1, "level '" + value + "' is not a number in [0, 1]");
    }
    for (auto g : goals_of_item(map, goal_part, p.line, w[i].column, source)) task.levels[g] = level;
  }
  return task;
}

// A map without a name line is named after its file.
std::string name_from_source(const std::string& source) {
  const auto slash = source.find_last_of('/');
  const std::string stem = slash == std::string::npos ? source : source.substr(slash + 1);
  const auto dot = stem.rfind('.');
  return dot == std::string::npos || dot == 0 ? stem : stem.substr(0, dot);
}

}  // namespace

GridMap parse_map(const std::string& text, const std::string& source) {
  GridMap map;
  const ScannedLines scan = scan_lines(text, source, map);
  if (map.name.empty()) map.name = name_from_source(source);
  place_cells_and_goals(map, scan, source);
  check_regions(map, scan.grid_first_line, source);
  std::map<std::string, int> defined;  // task name -> its line
  for (const auto& p : scan.pending) {
    NamedTask task = parse_task(map, p, source);
    if (const auto [it, fresh] = defined.emplace(task.name, p.line); !fresh)
      throw MapError(source, p.line, p.words[1].column, "task '" + task.name + "' is defined twice (first at line " + std::to_string(it->second) + ")");
    map.tasks.push_back(std::move(task));
  }
  return map;
}

GridMap load_map_file(const std::string& path) {
  std::string s;
  try {
    s = read_input_file(path, kMaxMapFileBytes, "map file");
  } catch (const FileError& e) {
    throw MapError(path, 0, 0, e.reason());
  }
  return parse_map(s, path);
}

std::string write_map(const GridMap& map) {
  std::ostringstream out;
  out << "name " << map.name << "\n";
  if (map.goals_all) out << "goals all\n";
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) out << map.at(r, c);
    out << "\n";
  }
  for (const auto& t : map.tasks) {
    out << (t.dense ? "dense " : "task ") << t.name << " =";
    for (std::size_t g = 0; g < t.levels.size(); ++g) {
      if (t.levels[g] == 0.0) continue;
      const std::string label = map.goal_letters[g] ? std::string(1, map.goal_letters[g])
                                                    : std::to_string(map.goals[g].row) + "," + std::to_string(map.goals[g].col);
      if (t.dense) {
        std::ostringstream v;
        v.precision(17);
        v << t.levels[g];
        out << " " << label << "=" << v.str();
      } else {
        out << " " << label;
      }
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace ta
