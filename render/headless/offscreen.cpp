#include "offscreen.hpp"

#include <GL/osmesa.h>
#include <backends/imgui_impl_opengl2.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace ta::render {

OffscreenRenderer::OffscreenRenderer(const std::string& font_path, float scale) {
  if (!std::filesystem::exists(font_path)) throw std::runtime_error("font not found: " + font_path);
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
                         OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa could not create a context");
  osmesa_ = ctx;
  buffer_.assign(4 * 16 * 16, 0);
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16)) throw std::runtime_error("OSMesa could not make its context current");
  OSMesaPixelStore(OSMESA_Y_UP, 0);

  IMGUI_CHECKVERSION();
  imgui_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // output must not depend on a saved layout
  io.LogFilename = nullptr;
  ImFontGlyphRangesBuilder ranges;
  ranges.AddRanges(io.Fonts->GetGlyphRangesDefault());
  for (const char* s : {"∨∧¬⊻⊤⊥≤≥−×γ±…"}) ranges.AddText(s);
  static ImVector<ImWchar> built;
  built.clear();
  ranges.BuildRanges(&built);
  style_.scale = scale;
  style_.font = io.Fonts->AddFontFromFileTTF(font_path.c_str(), 17.0f * scale, nullptr, built.Data);
  if (!style_.font) throw std::runtime_error("cannot load the font " + font_path);
  ImGui_ImplOpenGL2_Init();
}

OffscreenRenderer::~OffscreenRenderer() {
  ImGui_ImplOpenGL2_Shutdown();
  ImGui::DestroyContext(imgui_);
  OSMesaDestroyContext(static_cast<OSMesaContext>(osmesa_));
}

Image OffscreenRenderer::render(int width, int height, const std::function<void(ImDrawList*, const Style&, ImVec2)>& draw) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) throw std::invalid_argument("bad image size");
  buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(osmesa_), buffer_.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("OSMesa could not bind the framebuffer");
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = {static_cast<float>(width), static_cast<float>(height)};
  io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL2_NewFrame();
  ImGui::NewFrame();
  ImGui::PushFont(style_.font);
  draw(ImGui::GetBackgroundDrawList(), style_, io.DisplaySize);
  ImGui::PopFont();
  ImGui::Render();
  glViewport(0, 0, width, height);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
  glFinish();
  Image img{width, height, buffer_};
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;  // opaque PNGs
  return img;
}

}  // namespace ta::render
