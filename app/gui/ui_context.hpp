#pragma once
// What a panel may read while it draws besides its document's content: the sizes the UI is drawn
// at, the notice and a registry of where items were drawn (for tests), filled in by App; and the
// map document's workers' states and results, filled in by it.
#include <imgui.h>

#include <map>
#include <memory>
#include <string>

#include "jobs.hpp"
#include "worker.hpp"

namespace ta::app {

struct TemporalSnapshot;

struct Rect {
  ImVec2 min, max;
  ImVec2 centre() const { return {(min.x + max.x) / 2, (min.y + max.y) / 2}; }
};

// Presentation mode's text, for a projector: this many times the window's own.
inline constexpr float kPresentTextScale = 1.5f;

struct UiContext {
  float ui_scale = 1.0f;
  bool presenting = false;  // presentation mode: the View panel alone fills the window
  ImFont* figure_font = nullptr;
  JobStatus training, analysis;
  bool training_parked = false;
  std::shared_ptr<const LawSnapshot> laws;
  std::uint64_t laws_version = 0;
  std::shared_ptr<const ExperimentSnapshot> experiment;
  std::uint64_t experiment_version = 0;
  std::shared_ptr<const TemporalSnapshot> temporal;  // the current temporal formula's judgement, when current
  std::uint64_t temporal_version = 0;
  std::string notice;
  std::map<std::string, Rect>* rects = nullptr;

  // The last item's rectangle, under a name the tests look up.
  void remember(const std::string& id) const { remember_rect(id, {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()}); }
  void remember_rect(const std::string& id, Rect r) const { (*rects)[id] = r; }
  bool analysis_running(const char* title) const { return analysis.active() && analysis.title == title; }
};

}  // namespace ta::app
