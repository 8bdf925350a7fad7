#pragma once
// The app in a real window, driven as a user would: frames, clicks, keys, typed text and
// screenshots, shared by the app test files.
#include <algorithm>
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include <imgui_internal.h>

#include "app.hpp"
#include "game_document.hpp"
#include "map_document.hpp"
#include "io/evf_file.hpp"
#include "io/npz.hpp"
#include "learn/learning.hpp"
#include "problem/map_catalog.hpp"
#include "platform.hpp"

namespace ta::app::test {

// The document shown, as the kind a test expects.
inline MapDocument& map_doc(App& app) {
  MapDocument* d = app.document_as<MapDocument>();
  REQUIRE(d);
  return *d;
}
inline GameDocument* game_doc(App& app) { return app.document_as<GameDocument>(); }
inline GameContent* game_content(App& app) {
  GameDocument* g = game_doc(app);
  return g ? &g->content() : nullptr;
}

inline Platform& platform() {
  static Platform p(PlatformOptions{1600, 1000, 1.0f, "", true});
  return p;
}

// What the test's "user" is doing with mouse and keyboard; applied after the GLFW backend's
// own input in every frame, as a real device would hold it.
struct Input {
  ImVec2 mouse{-1, -1};
  bool down = false;
  bool ctrl = false, shift = false;
  int key = -1;
  std::string chars;
};
inline Input g_input;

inline void apply_input(ImGuiIO& io) {
  io.MousePos = g_input.mouse;
  io.MouseDown[0] = g_input.down;
  io.KeyCtrl = g_input.ctrl;
  io.KeyShift = g_input.shift;
  for (bool& k : io.KeysDown) k = false;
  if (g_input.key >= 0) io.KeysDown[g_input.key] = true;
  if (!g_input.chars.empty()) io.AddInputCharactersUTF8(g_input.chars.c_str());
  g_input.chars.clear();
}

// Runs frames until the app is idle (and at least n frames, at most `limit` of waiting), returning
// the last capture. `pause` between waiting frames leaves the cores to a worker (the sanitizer
// builds train networks several times slower, and every frame drawn competes with them).
inline render::Image run(App& app, int n = 3, std::chrono::seconds limit = std::chrono::seconds(60),
                         std::chrono::milliseconds pause = std::chrono::milliseconds(0)) {
  render::Image img;
  const auto end = std::chrono::steady_clock::now() + limit;
  bool waited = false;
  for (int i = 0; i < n || (!app.idle() && std::chrono::steady_clock::now() < end); ++i) {
    waited = i >= n;
    if (waited) std::this_thread::sleep_for(pause);
    platform().frame([&] { app.frame(); }, apply_input, &img);
  }
  if (waited) platform().frame([&] { app.frame(); }, apply_input, &img);  // the finished state drawn
  return img;
}

inline std::size_t distinct_colours(const render::Image& img) {
  std::set<std::uint32_t> seen;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4 * 7)
    seen.insert(static_cast<std::uint32_t>(img.rgba[i]) << 16 | static_cast<std::uint32_t>(img.rgba[i + 1]) << 8 | img.rgba[i + 2]);
  return seen.size();
}

// Exactly n frames, whatever runs on the workers.
inline render::Image frames(App& app, int n) {
  render::Image img;
  for (int i = 0; i < n; ++i) platform().frame([&] { app.frame(); }, apply_input, &img);
  return img;
}

// A left click at p: move there, press in one frame, release in the next (frames only, so a
// click during a long training does not wait for it).
inline void click(App& app, ImVec2 p) {
  g_input.mouse = p;
  frames(app, 1);
  g_input.down = true;
  frames(app, 1);
  g_input.down = false;
  frames(app, 1);
}

// A key held for one frame (GLFW key codes index KeysDown).
inline void press(App& app, int key, bool ctrl = false) {
  g_input.key = key;
  g_input.ctrl = ctrl;
  run(app, 1);
  g_input.key = -1;
  g_input.ctrl = false;
  run(app, 1);
}

inline void type(App& app, const std::string& text) {
  g_input.ctrl = true;  // Ctrl+A selects what is there, so typing replaces it
  g_input.key = 65;
  run(app, 1);
  g_input.ctrl = false;
  g_input.key = -1;
  run(app, 1);
  g_input.chars = text;
  run(app, 1);
}

// Clicks the node of the current Hasse diagram that composes `expression` (REQUIREs that it is there).
inline void click_hasse_node(App& app, const std::string& expression) {
  const ViewFigure& f = app.document().figure();
  const Rect r = *app.rect("figure");
  REQUIRE(f.hasse);
  const render::HasseLayout h = f.hasse(app.document().figure_style(), {r.max.x - r.min.x, r.max.y - r.min.y});
  const auto it = std::find(f.node_expressions.begin(), f.node_expressions.end(), expression);
  REQUIRE(it != f.node_expressions.end());
  const ImVec2 c = h.centre[static_cast<std::size_t>(it - f.node_expressions.begin())];
  click(app, {r.min.x + c.x, r.min.y + c.y});
}

// Where a cell of the current single-grid view is on screen.
inline ImVec2 cell_on_screen(App& app, Cell c) {
  const ViewFigure& f = app.document().figure();
  const Rect r = *app.rect("figure");
  const ImVec2 size{r.max.x - r.min.x, r.max.y - r.min.y};
  const render::Style st = app.document().figure_style();
  REQUIRE(f.grid);
  const render::GridLayout g = f.grid(st, size);
  const ImVec2 local = g.cell_centre(c.row, c.col);
  return {r.min.x + local.x, r.min.y + local.y};
}

// With TASKALGEBRA_SHOTS=DIR (scripts/app-screenshots), a state a test reached by clicking is
// kept as DIR/app-NAME.png for the docs.
inline void shot(const std::string& name, const render::Image& img) {
  if (const char* dir = std::getenv("TASKALGEBRA_SHOTS"); dir && *dir) io::write_file_atomically(std::string(dir) + "/app-" + name + ".png", render::encode_png(img));
}

inline render::Rgba pixel(const render::Image& img, ImVec2 p) { return img.at(static_cast<int>(p.x), static_cast<int>(p.y)); }

inline bool same(render::Rgba a, render::Rgba b, int tol = 2) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}


// The four panels' rectangles, as ImGui has them now.
inline Rect panel(const char* name) {
  const ImGuiWindow* w = ImGui::FindWindowByName(name);
  REQUIRE(w);
  return {w->Pos, {w->Pos.x + w->Size.x, w->Pos.y + w->Size.y}};
}

inline bool inside(const Rect& r, const Rect& outer) {
  return r.min.x >= outer.min.x - 1 && r.min.y >= outer.min.y - 1 && r.max.x <= outer.max.x + 1 && r.max.y <= outer.max.y + 1;
}

}  // namespace ta::app::test
