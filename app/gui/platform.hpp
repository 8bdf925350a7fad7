#pragma once
// The window the app lives in: GLFW, an OpenGL 3 context, ImGui's GLFW and OpenGL3 backends,
// the fonts at the monitor's content scale, screenshots of the window and PNG export of a
// figure through an offscreen framebuffer (a second ImGui context, so the UI is untouched).
#include <imgui.h>

#include <functional>
#include <string>
#include <vector>

#include "png.hpp"
#include "views.hpp"

struct GLFWwindow;

namespace ta::app {

struct PlatformOptions {
  int width = 1600, height = 1000;
  float ui_scale = 1.0f;     // multiplies the monitor's content scale
  std::string ini_path;      // empty: no imgui.ini (tests, screenshots)
  bool visible = true;
};

class Platform {
  // A figure drawn at its natural size into an offscreen framebuffer; false when there is none.
  bool draw_offscreen(const ViewFigure& f, int w, int h, render::Image* out);

 public:
  explicit Platform(const PlatformOptions& opt);
  ~Platform();
  Platform(const Platform&) = delete;
  Platform& operator=(const Platform&) = delete;

  float ui_scale() const { return scale_; }
  ImFont* font() const { return font_; }
  bool should_close() const;
  // One frame: events, inject (tests feed input here, after the backend's own), the UI, render, swap.
  void frame(const std::function<void()>& ui, const std::function<void(ImGuiIO&)>& inject = {}, render::Image* capture = nullptr);
  // Sleeps until an input event arrives or `seconds` pass (nothing to redraw meanwhile).
  void wait_events(double seconds);
  // Input events (keys, mouse, resize, focus, drops) since the last call.
  int take_events();
  // From any thread: something a worker did wants drawing; wait_events returns, take_wake says so.
  static void wake_from_any_thread();
  bool take_wake();
  // Resizes the window (tests); the next frames see the new size.
  void set_size(int width, int height);
  // Writes the window layout to the ini file (atomically); a no-op without one.
  void save_layout();
  bool layout_save_due() const;  // ImGui asks for a save (something moved a while ago)
  // What was wrong with the saved layout file, once ("" when it was usable or absent).
  const std::string& layout_notice() const { return layout_notice_; }
  // Files dropped on the window since the last call.
  std::vector<std::string> take_dropped();
  // The figure at its natural size into a PNG (atomically written).
  bool export_png(const ViewFigure& f, const std::string& path, std::string* error);
  // The figures as the frames of an animated GIF (all of the first one's size), written atomically.
  bool export_gif(const std::vector<ViewFigure>& frames, int delay_cs, const std::string& path, std::string* error);

 private:
  GLFWwindow* window_ = nullptr;
  ImGuiContext* ui_ = nullptr;
  ImGuiContext* export_ = nullptr;
  ImFont* font_ = nullptr;
  ImFont* export_font_ = nullptr;
  float scale_ = 1.0f;
  std::string ini_path_;
  std::string layout_notice_;
};

// $XDG_CONFIG_HOME/taskalgebra/imgui.ini (or ~/.config/...), its folder created.
std::string default_ini_path();

}  // namespace ta::app
