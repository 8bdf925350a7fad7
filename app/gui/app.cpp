// The app's frame: the document's panels in their layout, and the sync point where the frame's
// commands apply.
#include "app.hpp"

#include <imgui_internal.h>

#include <algorithm>
#include <cmath>

namespace ta::app {

App::App(const AppOptions& opt, ImFont* figure_font)
    : documents_(open_documents(opt, notice_)), font_(figure_font), ui_scale_(opt.ui_scale), presenting_(opt.present), documents_folder_(opt.folder_memory) {
  if (!opt.startup_notice.empty() && notice_.empty()) notice_ = opt.startup_notice;
  if (opt.first_launch && notice_.empty())
    notice_ = "Welcome! Help > Tour explains the algebra in 7 steps; or type an expression in Compose, e.g. (T | L) & !(T & L).";
}

App::~App() {
  // the documents' jobs stop before the notice they write into goes away
  while (!documents_.empty()) documents_.pop_back();
}

std::optional<Rect> App::rect(const std::string& id) const {
  const auto it = rects_.find(id);
  if (it == rects_.end()) return std::nullopt;
  return it->second;
}

UiContext App::context() {
  UiContext ui;
  ui.ui_scale = ui_scale_;
  ui.presenting = presenting_;
  ui.figure_font = font_;
  ui.notice = notice_;
  ui.rects = &rects_;
  return ui;
}

void App::follow(Next next) {
  switch (next.step) {
    case Next::Step::Stay: return;
    case Next::Step::Replace: documents_.pop_back(); [[fallthrough]];
    case Next::Step::Open: documents_.push_back(std::move(next.document)); return;
    case Next::Step::Close:
      if (documents_.size() > 1) documents_.pop_back();
      return;
  }
}

void App::open_path(const std::string& path) {
  // the document shown opens what it can; else it closes and the one beneath tries
  while (!document().open(path) && documents_.size() > 1) documents_.pop_back();
}

void App::apply(const Command& command) {
  std::visit(Overloaded{
                 [&](const cmd::OpenDialog& c) { open_dialog(c.dialog); },
                 [&](const cmd::ResetLayout&) { reset_layout(); },
                 [&](const cmd::ShowHelp& c) { show_help_ = c.shown; },
                 [&](const cmd::Present& c) { presenting_ = c.on; },
                 [&](const cmd::Quit&) { quit_ = true; },
                 [&](const auto&) { follow(document().apply(command)); },
             },
             command);
}

namespace {
const char* const kPanels[] = {"Domain", "Base tasks", "Compose", "View"};
}

std::array<Rect, 4> App::default_layout(ImVec2 display) const {
  const float top = ImGui::GetFrameHeight();
  const float status_h = ImGui::GetFrameHeight() * 1.4f;
  const float left_w = std::floor(std::min(420.0f * ui_scale_, display.x * 0.4f));
  const float h = display.y - top - status_h;
  const float y1 = std::floor(top + h * 0.34f), y2 = std::floor(top + h * 0.68f), bottom = top + h;
  return {Rect{{0, top}, {left_w, y1}}, Rect{{0, y1}, {left_w, y2}}, Rect{{0, y2}, {left_w, bottom}}, Rect{{left_w, top}, {display.x, bottom}}};
}

bool App::layout_fits() const {
  const ImVec2 display = ImGui::GetMainViewport()->Size;
  const float top = ImGui::GetFrameHeight(), status_h = ImGui::GetFrameHeight() * 1.4f;
  std::vector<Rect> seen;
  for (const char* name : kPanels) {
    const ImGuiWindow* w = ImGui::FindWindowByName(name);
    if (!w) continue;
    const Rect r{w->Pos, {w->Pos.x + w->Size.x, w->Pos.y + w->Size.y}};
    // inside the window, between the menu bar and the status bar (a pixel of slack)
    if (r.min.x < -1 || r.min.y < top - 1 || r.max.x > display.x + 1 || r.max.y > display.y - status_h + 1) return false;
    for (const Rect& o : seen) {
      const float ox = std::min(r.max.x, o.max.x) - std::max(r.min.x, o.min.x), oy = std::min(r.max.y, o.max.y) - std::max(r.min.y, o.min.y);
      if (ox > 4 && oy > 4) return false;
    }
    seen.push_back(r);
  }
  return true;
}

void App::frame() {
  rects_.clear();  // what this frame draws
  document().poll();
  const ImVec2 display = ImGui::GetMainViewport()->Size;
  // panels re-fit the window whenever it changes size, and when a saved layout does not fit it
  if (frames_ > 0 && (display.x != last_display_.x || display.y != last_display_.y)) refit_ = true;
  if (frames_ == 1 && !layout_fits()) refit_ = true;
  last_display_ = display;
  ++frames_;
  Commands out;
  shortcuts(out);
  // a presenter's arrow keys step the Tour rather than move the keyboard focus: keyboard
  // navigation is off while presenting and as it was afterwards
  ImGuiIO& io = ImGui::GetIO();
  if (presenting_ && !nav_suspended_) {
    nav_was_on_ = io.ConfigFlags & ImGuiConfigFlags_NavEnableKeyboard;
    io.ConfigFlags &= ~ImGuiConfigFlags_NavEnableKeyboard;
  } else if (!presenting_ && nav_suspended_ && nav_was_on_) {
    io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
  }
  nav_suspended_ = presenting_;
  if (!presenting_) menu_bar(out);
  const auto layout = default_layout(display);
  const ImGuiCond cond = refit_ ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  const bool presenting = presenting_;  // as this frame's shortcuts left it, for every panel alike
  auto place = [&](int i) {
    if (presenting) return i == 3;  // the View panel places itself over the whole window
    const Rect& r = layout[static_cast<std::size_t>(i)];
    ImGui::SetNextWindowPos(r.min, cond);
    ImGui::SetNextWindowSize({r.max.x - r.min.x, r.max.y - r.min.y}, cond);
    if (refit_) ImGui::SetNextWindowCollapsed(false, cond);
    return true;
  };
  document().draw(context(), place, out);
  if (!presenting) refit_ = false;  // a refit asked for while presenting applies on leaving
  // the sync point: every panel has drawn from the same state; now their requests apply
  for (const Command& c : out.take()) apply(c);
  if (!presenting) status_bar();
  help_window();
  browser_.draw();
}

}  // namespace ta::app
