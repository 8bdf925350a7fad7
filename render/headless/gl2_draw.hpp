#pragma once
// ImGui's draw data on an OpenGL 2 (OSMesa) context with vertex offsets, so a figure of more
// than 65,536 vertices (a 100x100 room, a 130-goal EVF) draws with 16-bit indices: Debian's
// OpenGL2 backend lacks them. The backend still owns the font texture.
#include <imgui.h>

namespace ta::render {

// Tells ImGui this renderer honours ImDrawCmd::VtxOffset (call once, after the backend's Init).
void enable_vertex_offsets(ImGuiIO& io);
// Clears to white and draws everything in draw_data at width x height pixels.
void draw_gl2(ImDrawData* draw_data, int width, int height);

}  // namespace ta::render
