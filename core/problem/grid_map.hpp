#pragma once
// The map text format (assets/maps/*.map) and its parsed form. Cells are (row, col), row 0 on top.
//
//   ; comment                     name NAME
//   #######                       goals all            (every free cell is a goal)
//   #a...b#   '#' wall, '.' free, a letter names a goal cell (each letter once)
//   #######
//   task NAME = ITEM ...          a Boolean base task: ITEM is a goal letter, a cell "r,c",
//                                 "rows:R1-R2" or "cols:C1-C2" (every goal in those rows/cols)
//   dense NAME = ramp left|right|top|bottom     goal levels from 1 at that edge to 0 opposite
//   dense NAME = a=1 b=0.25 ...                 explicit levels in [0, 1] (unlisted goals 0)
//
// Goals are indexed in row-major order of their cells: this is the well order used everywhere.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ta {

struct Cell {
  int row = 0;
  int col = 0;
  bool operator==(const Cell&) const = default;
};

// A load error that names where the problem is: line and column are 1-based, 0 when not known.
class MapError : public std::runtime_error {
 public:
  MapError(std::string source, int line, int column, const std::string& what);
  const std::string& source() const { return source_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& reason() const { return reason_; }  // the message without where

 private:
  std::string source_;
  std::string reason_;
  int line_;
  int column_;
};

struct NamedTask {
  std::string name;
  bool dense = false;
  std::vector<double> levels;  // one per goal in [0, 1]; Boolean tasks use only 0 and 1
  int line = 0;
};

// What every map loader takes (a file, the app's editor, a model's stored map), refused up front
// with the limit named: the exact solver, the diameter's |S| breadth-first searches and the EVF
// tables stay within seconds and hundreds of MB.
inline constexpr std::size_t kMaxMapStates = 20'000;       // free cells (a 141 x 141 room)
// |S| x |G| x 5 of one EVF table (16 MB; a 25 x 25 room with every cell a goal): the app's views of
// such a map take seconds and under 1 GB each (10 M, a 37 x 37 one, took 15-45 s and 3 GB a view)
inline constexpr std::size_t kMaxEvfEntries = 2'000'000;
inline constexpr std::size_t kMaxMapTasks = 1'024;         // task and dense lines

struct GridMap {
  std::string name;
  int rows = 0;
  int cols = 0;
  std::vector<char> cells;          // rows * cols, '#', '.', or a goal letter
  bool goals_all = false;
  std::vector<Cell> goals;          // goal index -> cell, row-major order
  std::vector<char> goal_letters;   // goal index -> its letter, or 0 when unnamed
  std::vector<NamedTask> tasks;

  char at(int r, int c) const { return cells[static_cast<std::size_t>(r * cols + c)]; }
  bool is_wall(int r, int c) const { return r < 0 || c < 0 || r >= rows || c >= cols || at(r, c) == '#'; }
  // Index of the goal at a cell, or -1.
  int goal_at(Cell cell) const;
  // Index of the goal named by a letter, or -1.
  int goal_by_letter(char letter) const;
  // A short label for a goal: its letter, else "(r,c)".
  std::string goal_label(std::size_t goal) const;
  const NamedTask* find_task(const std::string& name) const;
};

// Parses map text; `source` names the file in error messages. Throws MapError.
GridMap parse_map(const std::string& text, const std::string& source);
GridMap load_map_file(const std::string& path);

// Writes a map back in the text format; parse_map(write_map(m)) gives m again.
std::string write_map(const GridMap& map);

// True for [A-Za-z_][A-Za-z0-9_]* that is not a keyword of the expression language.
bool is_valid_task_name(const std::string& name);

}  // namespace ta
