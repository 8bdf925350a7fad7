#pragma once
// Drawing the game's own pictures (the observation a network sees, a goal image) on an ImDrawList.
#include "draw.hpp"
#include "figure.hpp"
#include "panel_row.hpp"
#include "game/sprites.hpp"

namespace ta::render {

// The picture with its top-left corner at `origin`, each pixel a square of side `pixel`: one
// rectangle per run of equal pixels in a row (the sprites are flat, so a few thousand a board).
void draw_frame(ImDrawList* dl, ImVec2 origin, float pixel, const game::Frame& f);

// Paths drawn over the game's own picture (the board as the agent sees it), its 10 x 10 cells
// clickable: the object game's animated trajectories view ("trajectories").
Figure board_paths_figure(const std::string& title, const game::Frame& board, std::vector<Path> paths);

}  // namespace ta::render
