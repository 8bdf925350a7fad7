#include "platform.hpp"

#include <atomic>

#include "gif.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "frame.hpp"
#include "layout_file.hpp"
#include "io/npz.hpp"

namespace ta::app {
namespace {

std::vector<std::string> g_dropped;
int g_events = 0;  // input events seen by the callbacks below (ImGui's backend chains to them)

void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
  ++g_events;
}

void count_events(GLFWwindow* w) {
  glfwSetCursorPosCallback(w, [](GLFWwindow*, double, double) { ++g_events; });
  glfwSetMouseButtonCallback(w, [](GLFWwindow*, int, int, int) { ++g_events; });
  glfwSetScrollCallback(w, [](GLFWwindow*, double, double) { ++g_events; });
  glfwSetKeyCallback(w, [](GLFWwindow*, int, int, int, int) { ++g_events; });
  glfwSetCharCallback(w, [](GLFWwindow*, unsigned) { ++g_events; });
  glfwSetWindowFocusCallback(w, [](GLFWwindow*, int) { ++g_events; });
  glfwSetCursorEnterCallback(w, [](GLFWwindow*, int) { ++g_events; });
  glfwSetFramebufferSizeCallback(w, [](GLFWwindow*, int, int) { ++g_events; });
  glfwSetWindowRefreshCallback(w, [](GLFWwindow*) { ++g_events; });
}

}  // namespace

std::string default_ini_path() {
  namespace fs = std::filesystem;
  fs::path base;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) base = x;
  else if (const char* h = std::getenv("HOME"); h && *h) base = fs::path(h) / ".config";
  else return "";
  std::error_code ec;
  fs::create_directories(base / "taskalgebra", ec);
  if (ec) return "";
  return (base / "taskalgebra" / "imgui.ini").string();
}

Platform::Platform(const PlatformOptions& opt) : ini_path_(opt.ini_path) {
#if defined(__SANITIZE_ADDRESS__)
  // keep Mesa's DRI driver mapped after glfwTerminate, so LeakSanitizer can name (and the
  // suppressions match) what the driver keeps until exit
  dlopen("/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so", RTLD_NOW | RTLD_NODELETE);
#endif
  if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW (is there a display? try xvfb-run)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_VISIBLE, opt.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  window_ = glfwCreateWindow(opt.width, opt.height, "taskalgebra", nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw std::runtime_error("cannot open an OpenGL 3.3 window");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  glfwSetDropCallback(window_, on_drop);
  count_events(window_);  // before ImGui's backend, which calls these after its own
  float xs = 1, ys = 1;
  glfwGetWindowContentScale(window_, &xs, &ys);
  scale_ = std::max(0.5f, xs) * opt.ui_scale;

  IMGUI_CHECKVERSION();
  ui_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  // the layout is saved by save_layout() only, when the app says it fits the window
  io.IniFilename = nullptr;
  if (const LayoutText layout = read_layout_file(ini_path_, layout_notice_); !layout.text.empty()) ImGui::LoadIniSettingsFromMemory(layout.text.c_str(), layout.text.size());
  io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
  ImGui::StyleColorsLight();
  ImGui::GetStyle().ScaleAllSizes(scale_);
  font_ = render::load_figure_font(io, std::round(16.0f * scale_));
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330");
  // Space is the app's play key: navigation's "activate" goes to a key index no key reaches
  // (KeysDown has 512, GLFW's keys end at 348), so the focused item is pressed with Enter only
  io.KeyMap[ImGuiKey_Space] = IM_ARRAYSIZE(io.KeysDown) - 1;

  // the export context: its own font atlas and backend state, at scale 1
  export_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(export_);
  ImGui::GetIO().IniFilename = nullptr;
  export_font_ = render::load_figure_font(ImGui::GetIO(), 17.0f);
  ImGui_ImplOpenGL3_Init("#version 330");
  ImGui::SetCurrentContext(ui_);
}

Platform::~Platform() {
  ImGui::SetCurrentContext(export_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(export_);
  ImGui::SetCurrentContext(ui_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(ui_);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Platform::should_close() const { return glfwWindowShouldClose(window_); }

void Platform::wait_events(double seconds) { glfwWaitEventsTimeout(seconds); }

namespace {
std::atomic<bool> g_woken{false};  // a worker asked for a frame since the last take_wake
}  // namespace

void Platform::wake_from_any_thread() {
  g_woken = true;
  glfwPostEmptyEvent();  // GLFW: callable from any thread
}

bool Platform::take_wake() { return g_woken.exchange(false); }

int Platform::take_events() {
  const int n = g_events;
  g_events = 0;
  return n;
}

void Platform::set_size(int width, int height) {
  glfwSetWindowSize(window_, width, height);
  // wait (briefly) for the X server to apply it
  for (int i = 0; i < 200; ++i) {
    int w = 0, h = 0;
    glfwPollEvents();
    glfwGetWindowSize(window_, &w, &h);
    if (w == width && h == height) return;
    glfwWaitEventsTimeout(0.01);
  }
}

bool Platform::layout_save_due() const { return ImGui::GetIO().WantSaveIniSettings; }

void Platform::save_layout() {
  ImGui::GetIO().WantSaveIniSettings = false;
  if (ini_path_.empty()) return;
  std::size_t size = 0;
  const char* text = ImGui::SaveIniSettingsToMemory(&size);
  try {
    io::write_file_atomically(ini_path_, std::vector<std::uint8_t>(text, text + size));
  } catch (const std::exception&) {
    // a layout that cannot be written is not worth stopping for
  }
}

std::vector<std::string> Platform::take_dropped() {
  std::vector<std::string> out;
  out.swap(g_dropped);
  return out;
}

void Platform::frame(const std::function<void()>& ui, const std::function<void(ImGuiIO&)>& inject, render::Image* capture) {
  glfwPollEvents();
  ImGui::SetCurrentContext(ui_);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  if (inject) inject(ImGui::GetIO());
  ImGui::NewFrame();
  ImGui::PushFont(font_);
  ui();
  ImGui::PopFont();
  ImGui::Render();
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, w, h);
  glClearColor(0.94f, 0.94f, 0.95f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (capture) {
    std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    *capture = render::image_from_gl_rows(w, h, px);
  }
  glfwSwapBuffers(window_);
}

bool Platform::draw_offscreen(const ViewFigure& f, int w, int h, render::Image* out) {
  GLuint fbo = 0, rb = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  if (complete) {
    render::Style st;
    st.font = export_font_;
    const render::FrameBackend gl3{ImGui_ImplOpenGL3_NewFrame, [out](ImDrawData* data, int width, int height) {
                                     glViewport(0, 0, width, height);
                                     glClearColor(1, 1, 1, 1);
                                     glClear(GL_COLOR_BUFFER_BIT);
                                     ImGui_ImplOpenGL3_RenderDrawData(data);
                                     std::vector<std::uint8_t> px(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
                                     glPixelStorei(GL_PACK_ALIGNMENT, 1);
                                     glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
                                     *out = render::image_from_gl_rows(width, height, px);
                                   }};
    render::render_frame(export_, st, w, h, f.draw, gl3);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteRenderbuffers(1, &rb);
  glDeleteFramebuffers(1, &fbo);
  return complete;
}

bool Platform::export_png(const ViewFigure& f, const std::string& path, std::string* error) {
  render::Image img;
  if (!draw_offscreen(f, f.width, f.height, &img)) {
    *error = "the offscreen framebuffer is not available";
    return false;
  }
  try {
    io::write_file_atomically(path, render::encode_png(img));
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  return true;
}

bool Platform::export_gif(const std::vector<ViewFigure>& frames, int delay_cs, const std::string& path, std::string* error) {
  if (frames.empty()) {
    *error = "no frames to export";
    return false;
  }
  std::vector<render::Image> images;
  for (const ViewFigure& f : frames) {
    images.emplace_back();
    if (!draw_offscreen(f, frames[0].width, frames[0].height, &images.back())) {
      *error = "the offscreen framebuffer is not available";
      return false;
    }
  }
  try {
    io::write_file_atomically(path, render::encode_gif(images, delay_cs));
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  return true;
}

}  // namespace ta::app
