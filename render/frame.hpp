#pragma once
// One figure frame, the same for the window's export and the headless renderer: the figure's
// draw call on the background draw list of its own ImGui context, with the figure font. The
// backend (OpenGL 3 in the app, OpenGL 2 on OSMesa) clears the page and rasterises.
#include <imgui.h>

#include <functional>
#include <string>

#include "draw.hpp"

namespace ta::render {

// The shipped font (assets/fonts/DejaVuSans.ttf, or font_path) with every symbol the
// expressions and figures use, at px pixels; throws when it cannot be loaded.
ImFont* load_figure_font(ImGuiIO& io, float px, const std::string& font_path = "");

struct FrameBackend {
  std::function<void()> new_frame;                   // the backend's NewFrame
  std::function<void(ImDrawData*, int w, int h)> draw;  // clear to white and rasterise
};
// Draws `draw` at width x height pixels in ctx (made current for the frame, then restored).
void render_frame(ImGuiContext* ctx, const Style& st, int width, int height, const DrawFn& draw, const FrameBackend& backend);

}  // namespace ta::render
