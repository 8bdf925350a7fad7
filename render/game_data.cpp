#include "game_data.hpp"

#include <cmath>



namespace ta::render {

CellGrid board_values(const GridDomain& board, const std::vector<double>& per_cell) {
  CellGrid g = empty_grid(board);
  for (std::size_t s = 0; s < board.state_count(); ++s) {
    const auto i = static_cast<std::size_t>(board.cell_of(s).row * g.cols + board.cell_of(s).col);
    g.value[i] = per_cell[i];
  }
  return g;
}

std::vector<double> per_cell_of(const GridDomain& board, const std::vector<double>& per_state) {
  std::vector<double> out(kBoardCells, kNoValue);
  for (std::size_t s = 0; s < board.state_count(); ++s) out[static_cast<std::size_t>(board.cell_of(s).row * game::kBoardSize + board.cell_of(s).col)] = per_state[s];
  return out;
}

std::vector<double> max_over_objects(const std::vector<std::vector<double>>& per_object) {
  std::vector<double> out(kBoardCells, kNoValue);
  for (const auto& v : per_object)
    for (std::size_t i = 0; i < out.size(); ++i)
      if (!std::isnan(v[i])) out[i] = std::isnan(out[i]) ? v[i] : std::max(out[i], v[i]);
  return out;
}

EvfGridData game_evf_grid(const GridDomain& board, const std::vector<std::vector<double>>& learned, const std::vector<std::vector<double>>& exact) {
  EvfGridData out{2, static_cast<int>(game::kObjects) + 1, {}};
  const std::vector<std::vector<double>>* rows[] = {&learned, &exact};
  for (int r = 0; r < 2; ++r) {
    for (std::size_t o = 0; o < game::kObjects; ++o)
      out.panels.push_back({r, static_cast<int>(o), game::object_name(o), {-1, -1}, board_values(board, (*rows[r])[o])});
    out.panels.push_back({r, static_cast<int>(game::kObjects), "max over goals", {-1, -1}, board_values(board, max_over_objects(*rows[r]))});
  }
  // each panel's own goal: its object's cell (the map's goals are lettered by object index)
  for (auto& p : out.panels)
    if (p.panel_col < static_cast<int>(game::kObjects))
      for (std::size_t g = 0; g < board.goal_count(); ++g)
        if (board.map().goal_letters[g] == static_cast<char>('a' + p.panel_col)) p.goal = board.map().goals[g];
  return out;
}

std::vector<std::vector<double>> object_values(const GridDomain& board, const Evf& table) {
  const std::vector<double> v = table.goal_values();
  std::vector<std::vector<double>> out;
  for (std::size_t o = 0; o < game::kObjects; ++o) {
    std::vector<double> per_state(board.state_count());
    for (std::size_t s = 0; s < per_state.size(); ++s) per_state[s] = v[s * game::kObjects + o];
    out.push_back(per_cell_of(board, per_state));
  }
  return out;
}

std::vector<std::vector<double>> object_values(const std::vector<double>& relaxed_q) {
  std::vector<std::vector<double>> out;
  for (std::size_t o = 0; o < game::kObjects; ++o) out.push_back(dqn::relaxed_goal_values(relaxed_q, o));
  return out;
}

std::vector<int> relaxed_arrows(const std::vector<double>& q) {
  constexpr std::size_t kA = 4;
  std::vector<int> out(kBoardCells, -1);
  for (std::size_t p = 0; p < out.size(); ++p) {
    double best = -INFINITY;
    for (std::size_t a = 0; a < kA; ++a)
      for (std::size_t g = 0; g < game::kObjects; ++g) {
        const double x = q[(p * game::kObjects + g) * kA + a];
        if (!std::isnan(x) && x > best) {
          best = x;
          out[p] = static_cast<int>(a);
        }
      }
  }
  return out;
}

Path path_of(const dqn::GameEpisode& e, Rgba color) { return {e.cells, e.collected >= 0, color}; }

}  // namespace ta::render
