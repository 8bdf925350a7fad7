#include "grid_map.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <queue>
#include <sstream>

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
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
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
    : std::runtime_error(describe(source, line, column, what)),
      source_(std::move(source)), reason_(what), line_(line), column_(column) {}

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

GridMap parse_map(const std::string& text, const std::string& source) {
  GridMap map;
  std::vector<std::string> grid;
  int grid_first_line = 0;
  bool grid_done = false;
  int name_line = 0, goals_all_line = 0;
  std::vector<PendingTask> pending;

  auto fail = [&](int line, int column, const std::string& what) -> MapError {
    return MapError(source, line, column, what);
  };

  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    // tolerate Windows line ends and trailing blanks
    while (!raw.empty() && (raw.back() == '\r' || raw.back() == ' ' || raw.back() == '\t')) raw.pop_back();
    if (raw.empty()) {
      if (!grid.empty()) grid_done = true;
      continue;
    }
    if (raw[0] == ';') continue;

    auto words = split_words(raw);
    const std::string& head = words[0].text;
    const bool directive = words.size() > 1 || head == "name" || head == "goals" || head == "task" || head == "dense";
    if (!directive && words[0].column == 1) {
      // a grid row
      if (grid_done) throw fail(line_no, 1, "a second grid block starts here; the grid must be one block of consecutive lines (first block at line " + std::to_string(grid_first_line) + ")");
      for (std::size_t c = 0; c < raw.size(); ++c)
        if (!is_grid_char(raw[c]))
          throw fail(line_no, static_cast<int>(c + 1), std::string("unexpected character '") + raw[c] + "' in a grid row; expected '#' (wall), '.' (free) or a goal letter a-z A-Z");
      if (grid.empty()) grid_first_line = line_no;
      else if (raw.size() != grid[0].size())
        throw fail(line_no, static_cast<int>(std::min(raw.size(), grid[0].size()) + 1),
                   "grid row has " + std::to_string(raw.size()) + " cells, expected " + std::to_string(grid[0].size()) + " as on line " + std::to_string(grid_first_line));
      grid.push_back(raw);
      continue;
    }
    if (!grid.empty()) grid_done = true;
    if (words[0].column != 1) throw fail(line_no, 1, "unexpected indentation; directives and grid rows start at column 1");

    if (head == "name") {
      if (name_line) throw fail(line_no, 1, "the map is named twice (first at line " + std::to_string(name_line) + ")");
      if (words.size() != 2) throw fail(line_no, words.size() < 2 ? static_cast<int>(raw.size() + 1) : words[2].column, "expected 'name NAME' with one word for the name");
      map.name = words[1].text;
      name_line = line_no;
    } else if (head == "goals") {
      if (words.size() != 2 || words[1].text != "all")
        throw fail(line_no, words.size() < 2 ? static_cast<int>(raw.size() + 1) : words[1].column, "expected 'goals all'");
      if (goals_all_line) throw fail(line_no, 1, "'goals all' given twice (first at line " + std::to_string(goals_all_line) + ")");
      map.goals_all = true;
      goals_all_line = line_no;
    } else if (head == "task" || head == "dense") {
      pending.push_back({head == "dense", line_no, words});
    } else {
      throw fail(line_no, 1, "unknown directive '" + head + "'; expected name, goals, task, dense, a comment (;) or a grid row");
    }
  }

  if (grid.empty()) throw fail(0, 0, "no grid: expected consecutive rows of '#', '.' and goal letters");
  map.rows = static_cast<int>(grid.size());
  map.cols = static_cast<int>(grid[0].size());
  if (map.name.empty()) {
    auto slash = source.find_last_of('/');
    std::string stem = slash == std::string::npos ? source : source.substr(slash + 1);
    auto dot = stem.rfind('.');
    map.name = dot == std::string::npos || dot == 0 ? stem : stem.substr(0, dot);
  }

  // cells and goals, row-major
  std::map<char, std::pair<int, int>> seen_letter;
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      char ch = grid[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      map.cells.push_back(ch);
      const int line = grid_first_line + r;
      if (is_letter(ch)) {
        auto [it, fresh] = seen_letter.emplace(ch, std::make_pair(line, c + 1));
        if (!fresh)
          throw fail(line, c + 1, std::string("goal letter '") + ch + "' appears twice (first at line " + std::to_string(it->second.first) + ", column " + std::to_string(it->second.second) + "); each letter names one goal");
      }
      if (is_letter(ch) || (map.goals_all && ch == '.')) {
        map.goals.push_back({r, c});
        map.goal_letters.push_back(is_letter(ch) ? ch : 0);
      }
    }
  }
  if (map.goals.empty()) throw fail(grid_first_line, 0, "the map has no goal: put a letter on a free cell, or add 'goals all'");

  // every free cell must be able to finish an episode: its region needs a goal
  {
    std::vector<int> region(map.cells.size(), -1);
    int regions = 0;
    for (int start = 0; start < static_cast<int>(map.cells.size()); ++start) {
      if (map.cells[static_cast<std::size_t>(start)] == '#' || region[static_cast<std::size_t>(start)] >= 0) continue;
      bool has_goal = false;
      std::queue<int> q;
      q.push(start);
      region[static_cast<std::size_t>(start)] = regions;
      while (!q.empty()) {
        int at = q.front();
        q.pop();
        int r = at / map.cols, c = at % map.cols;
        if (map.goal_at({r, c}) >= 0) has_goal = true;
        const int dr[] = {-1, 0, 1, 0}, dc[] = {0, 1, 0, -1};
        for (int k = 0; k < 4; ++k) {
          int nr = r + dr[k], nc = c + dc[k];
          if (map.is_wall(nr, nc)) continue;
          int n = nr * map.cols + nc;
          if (region[static_cast<std::size_t>(n)] < 0) {
            region[static_cast<std::size_t>(n)] = regions;
            q.push(n);
          }
        }
      }
      if (!has_goal)
        throw fail(grid_first_line + start / map.cols, start % map.cols + 1,
                   "this free cell is in a region with no goal, so an episode started there could never end; add a goal to the region or wall it off");
      ++regions;
    }
  }

  // tasks, now that goals are known
  const std::size_t n_goals = map.goals.size();
  for (const auto& p : pending) {
    const auto& w = p.words;
    const std::string kind = p.dense ? "dense" : "task";
    if (w.size() < 3 || w[2].text != "=")
      throw fail(p.line, w.size() < 3 ? (w.size() < 2 ? w[0].column + static_cast<int>(w[0].text.size()) + 1 : w[1].column + static_cast<int>(w[1].text.size()) + 1) : w[2].column,
                 "expected '" + kind + " NAME = ...' (with spaces around '=')");
    const std::string& name = w[1].text;
    if (!is_valid_task_name(name))
      throw fail(p.line, w[1].column, "'" + name + "' is not a valid task name: use letters, digits and '_', starting with a letter or '_', and not a keyword (or, and, not, xor, true, false, top, bottom)");
    if (const NamedTask* prev = map.find_task(name))
      throw fail(p.line, w[1].column, "task '" + name + "' is defined twice (first at line " + std::to_string(prev->line) + ")");
    NamedTask task{name, p.dense, std::vector<double>(n_goals, 0.0), p.line};

    if (p.dense && w.size() >= 4 && w[3].text == "ramp") {
      if (w.size() != 5) throw fail(p.line, w.size() < 5 ? w[3].column + 5 : w[5].column, "expected 'dense NAME = ramp left|right|top|bottom'");
      const std::string& dir = w[4].text;
      if (dir != "left" && dir != "right" && dir != "top" && dir != "bottom")
        throw fail(p.line, w[4].column, "unknown ramp direction '" + dir + "'; expected left, right, top or bottom");
      int rmin = map.rows, rmax = -1, cmin = map.cols, cmax = -1;
      for (auto g : map.goals) {
        rmin = std::min(rmin, g.row); rmax = std::max(rmax, g.row);
        cmin = std::min(cmin, g.col); cmax = std::max(cmax, g.col);
      }
      for (std::size_t g = 0; g < n_goals; ++g) {
        const auto cell = map.goals[g];
        auto frac = [](int v, int lo, int hi) { return hi == lo ? 1.0 : static_cast<double>(v - lo) / (hi - lo); };
        double f = dir == "left" ? 1.0 - frac(cell.col, cmin, cmax)
                 : dir == "right" ? frac(cell.col, cmin, cmax)
                 : dir == "top" ? 1.0 - frac(cell.row, rmin, rmax)
                 : frac(cell.row, rmin, rmax);
        task.levels[g] = f;
      }
      map.tasks.push_back(std::move(task));
      continue;
    }

    for (std::size_t i = 3; i < w.size(); ++i) {
      const std::string& item = w[i].text;
      const int col = w[i].column;
      std::string goal_part = item;
      double level = 1.0;
      if (p.dense) {
        auto eq = item.find('=');
        if (eq == std::string::npos || eq + 1 >= item.size())
          throw fail(p.line, col, "expected GOAL=LEVEL (e.g. a=0.5) or 'ramp DIRECTION' in a dense task");
        goal_part = item.substr(0, eq);
        const std::string value = item.substr(eq + 1);
        char* end = nullptr;
        level = std::strtod(value.c_str(), &end);
        if (end == value.c_str() || *end != '\0' || !std::isfinite(level) || level < 0.0 || level > 1.0)
          throw fail(p.line, col + static_cast<int>(eq) + 1, "level '" + value + "' is not a number in [0, 1]");
      }
      std::vector<std::size_t> hits;
      int lo = 0, hi = 0, r = 0, c = 0;
      if (goal_part.size() == 1 && is_letter(goal_part[0])) {
        int g = map.goal_by_letter(goal_part[0]);
        if (g < 0) throw fail(p.line, col, "unknown goal '" + goal_part + "': no cell of the grid has this letter");
        hits.push_back(static_cast<std::size_t>(g));
      } else if (goal_part.rfind("rows:", 0) == 0 || goal_part.rfind("cols:", 0) == 0) {
        const bool rows = goal_part[0] == 'r';
        if (!parse_range(goal_part.substr(5), lo, hi))
          throw fail(p.line, col + 5, "expected a range like " + std::string(rows ? "rows:1-3" : "cols:1-3"));
        for (std::size_t g = 0; g < n_goals; ++g) {
          int v = rows ? map.goals[g].row : map.goals[g].col;
          if (v >= lo && v <= hi) hits.push_back(g);
        }
        if (hits.empty()) throw fail(p.line, col, "'" + goal_part + "' contains no goal");
      } else if (auto comma = goal_part.find(','); comma != std::string::npos &&
                 parse_int(goal_part.substr(0, comma), r) && parse_int(goal_part.substr(comma + 1), c)) {
        int g = map.goal_at({r, c});
        if (g < 0) throw fail(p.line, col, "cell (" + std::to_string(r) + "," + std::to_string(c) + ") is not a goal");
        hits.push_back(static_cast<std::size_t>(g));
      } else {
        throw fail(p.line, col, "'" + goal_part + "' is not a goal: expected a goal letter, a cell 'r,c', 'rows:R1-R2' or 'cols:C1-C2'");
      }
      for (auto g : hits) task.levels[g] = level;
    }
    map.tasks.push_back(std::move(task));
  }
  return map;
}

GridMap load_map_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapError(path, 0, 0, "cannot open the map file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw MapError(path, 0, 0, "cannot read the map file");
  const std::string s = text.str();
  if (s.find('\0') != std::string::npos) throw MapError(path, 0, 0, "this is not a text map file (it contains NUL bytes)");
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
