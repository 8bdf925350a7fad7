#pragma once
// Writing figures as PNG through OSMesa, for `figures` and `render`.
#include <string>

#include "figure.hpp"
#include "offscreen.hpp"

namespace ta::cli {

std::string font_path();  // the shipped figure font
// A figure at its natural size times the renderer's scale, written atomically.
void write_png(render::OffscreenRenderer& r, const std::string& path, const render::Figure& f);

}  // namespace ta::cli
