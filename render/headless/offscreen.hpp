#pragma once
// Headless rendering: an OSMesa context the program owns (compatibility profile, so ImGui's
// OpenGL2 backend works) and one ImGui context with the figure font; each figure is drawn by
// render_frame(), as the app's export draws it. Links libOSMesa, so only the headless
// executables may use it, never the GUI.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "draw.hpp"
#include "png.hpp"

namespace ta::render {

class OffscreenRenderer {
 public:
  // scale multiplies font and line sizes (fixed DPI: the output depends on nothing else)
  OffscreenRenderer(const std::string& font_path, float scale);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  const Style& style() const { return style_; }
  // Draws one frame of width x height pixels on a white background.
  Image render(int width, int height, const std::function<void(ImDrawList*, const Style&, ImVec2 size)>& draw);

 private:
  void* osmesa_ = nullptr;
  ImGuiContext* imgui_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  Style style_;
};

}  // namespace ta::render
