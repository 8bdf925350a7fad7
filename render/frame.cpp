#include "frame.hpp"

#include <stdexcept>

#include "support/asset_dir.hpp"

namespace ta::render {

ImFont* load_figure_font(ImGuiIO& io, float px, const std::string& font_path) {
  // built once: the atlas keeps a pointer to the ranges until it is built
  static const ImVector<ImWchar> ranges = [&io] {
    ImVector<ImWchar> r;
    ImFontGlyphRangesBuilder b;
    b.AddRanges(io.Fonts->GetGlyphRangesDefault());
    b.AddText("∨∧¬⊻⊤⊥≤≥−×γ±…∅̄→²½✓·");
    b.BuildRanges(&r);
    return r;
  }();
  const std::string path = font_path.empty() ? asset_dir() + "/fonts/DejaVuSans.ttf" : font_path;
  ImFont* f = io.Fonts->AddFontFromFileTTF(path.c_str(), px, nullptr, ranges.Data);
  if (!f) throw std::runtime_error("cannot load the font " + path);
  return f;
}

void render_frame(ImGuiContext* ctx, const Style& st, int width, int height, const DrawFn& draw, const FrameBackend& backend) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(ctx);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = {static_cast<float>(width), static_cast<float>(height)};
  io.DisplayFramebufferScale = {1, 1};
  io.DeltaTime = 1.0f / 60.0f;
  backend.new_frame();
  ImGui::NewFrame();
  ImGui::PushFont(st.font);
  draw(ImGui::GetBackgroundDrawList(), st, io.DisplaySize);
  ImGui::PopFont();
  ImGui::Render();
  backend.draw(ImGui::GetDrawData(), width, height);
  ImGui::SetCurrentContext(previous);
}

}  // namespace ta::render
