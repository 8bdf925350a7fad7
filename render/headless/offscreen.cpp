#include "offscreen.hpp"

#include <GL/osmesa.h>
#include <backends/imgui_impl_opengl2.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "frame.hpp"
#include "gl2_draw.hpp"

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
  style_.scale = scale;
  style_.font = load_figure_font(io, 17.0f * scale, font_path);
  ImGui_ImplOpenGL2_Init();
  enable_vertex_offsets(io);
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
  render_frame(imgui_, style_, width, height, draw, {ImGui_ImplOpenGL2_NewFrame, draw_gl2});
  Image img{width, height, buffer_};
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;  // opaque PNGs
  return img;
}

}  // namespace ta::render
