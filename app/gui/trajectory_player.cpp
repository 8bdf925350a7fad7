#include "trajectory_player.hpp"

#include <imgui.h>

namespace ta::app {

void TrajectoryPlayer::toggle() {
  playing = !playing;
  if (playing && shown >= longest) shown = 0;
}

void TrajectoryPlayer::step() {
  playing = false;
  shown = shown >= longest ? 0 : shown + 1;
}

void TrajectoryPlayer::draw_controls(const UiContext& ui, Commands& out, const char* hint) {
  if (ImGui::Button(playing ? "Pause" : "Play")) toggle();
  ui.remember("play-button");
  ImGui::SameLine();
  if (ImGui::Button("Step")) step();
  ui.remember("step-button");
  ImGui::SameLine();
  if (ImGui::Button("Reset starts")) out.push(cmd::ResetStarts{});
  ui.remember("reset-starts");
  ImGui::SameLine();
  ImGui::TextDisabled("%s", hint);
  clock += ImGui::GetIO().DeltaTime;
  if (playing && clock > 0.15) {
    clock = 0;
    if (shown < longest) ++shown;
    else playing = false;
  }
}

}  // namespace ta::app
