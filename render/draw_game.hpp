#pragma once
// Drawing the game's own pictures (the observation a network sees, a goal image) on an ImDrawList.
#include "draw.hpp"
#include "sprites.hpp"

namespace ta::render {

// The picture with its top-left corner at `origin`, each pixel a square of side `pixel`: one
// rectangle per run of equal pixels in a row (the sprites are flat, so a few thousand a board).
void draw_frame(ImDrawList* dl, ImVec2 origin, float pixel, const game::Frame& f);

}  // namespace ta::render
