#pragma once
// The object game's figure data (thesis Figs. 1.1, 4.6, 4.7, 5.12-5.15, 5.19, 5.20), made from a
// board map (game::board_map of a layout: the objects are its goals, lettered a-f by object) and
// per-cell values: the same CellGrids and EvfGridData the grid views draw.
#include <vector>

#include "figure_data.hpp"
#include "dqn/game_episode.hpp"
#include "panel_row.hpp"
#include "game/sprites.hpp"

namespace ta::render {

inline constexpr int kBoardCells = game::kBoardSize * game::kBoardSize;

// A row-major per-cell array (NaN: no value) as a grid of the board.
CellGrid board_values(const GridDomain& board, const std::vector<double>& per_cell);
// A per-state array of a board's domain as per-cell.
std::vector<double> per_cell_of(const GridDomain& board, const std::vector<double>& per_state);

// Per-goal values of one task over the board: the networks' (top row) and the exact (bottom),
// one panel per object and a seventh with the max over goals (no own goal).
EvfGridData game_evf_grid(const GridDomain& board, const std::vector<std::vector<double>>& learned, const std::vector<std::vector<double>>& exact);

// V̄(cell, o) per object of a fixed-layout table (the oracle's states, goals in object order).
std::vector<std::vector<double>> object_values(const GridDomain& board, const Evf& table);
// Of a relaxed view's table (dqn::RelaxedValues::learned or exact).
std::vector<std::vector<double>> object_values(const std::vector<double>& relaxed_q);
// max over objects, per cell
std::vector<double> max_over_objects(const std::vector<std::vector<double>>& per_object);
// The GPI action per cell of a relaxed table (max over goals, then over the 4 moves), -1 where none.
std::vector<int> relaxed_arrows(const std::vector<double>& relaxed_q);

// An episode as a path on the board.
Path path_of(const dqn::GameEpisode& e, Rgba color);

}  // namespace ta::render
