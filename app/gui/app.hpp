#pragma once
// The desktop app's UI, one ImGui frame at a time: the window around a document (menus, status
// bar, help, file dialogs, the panels' layout) and the command queue. Each panel owns its state
// and draws from its document's content; what panels ask for is applied after they have all
// drawn, at one sync point (apply()). It draws only with ImGui and render/, so it runs the same
// in the window, in the tests and in the frame benchmark; the platform (GLFW + OpenGL) supplies
// the PNG export.
//
// The words, one per concept:
//   World     a grid map with its reward settings and the tasks over it (app/worker/world.hpp)
//   Scenario  a shipped map solved ahead of time, as the figure builders use it (core/experiments/scenarios.hpp)
//   Content   what a document holds, with no drawing and no threads (MapContent, GameContent)
//   Document  a content with its four panels, its workers' jobs and their snapshots (MapDocument,
//             GameDocument); the app shows one
//   Snapshot  an immutable copy handed between a worker and the UI (TrainingSnapshot, GameSnapshot)
//   View      a tab of the View panel (View, GameView) and the figure it draws (ViewFigure)
//   Panel     a window of the layout: Domain, Base tasks, Compose, View
#include <imgui.h>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app_options.hpp"
#include "commands.hpp"
#include "document.hpp"
#include "documents_folder.hpp"
#include "file_browser.hpp"
#include "ui_context.hpp"

namespace ta::app {

class App {
 public:
  // figure_font: the TTF font the figures are drawn with (loaded by the platform)
  App(const AppOptions& opt, ImFont* figure_font);
  ~App();

  // Builds the UI of one frame (between ImGui::NewFrame and ImGui::Render).
  void frame();
  // What is on screen is final: the document computes and waits for nothing.
  bool idle() const { return documents_.back()->idle(); }
  // Something on screen moves by itself (training, playing, an experiment): keep drawing.
  bool animating() const { return documents_.back()->animating(); }
  // The panels lie inside the window without overlapping: a layout worth saving.
  bool layout_fits() const;
  // Puts the panels back where a new window has them (View > Reset layout).
  void reset_layout() { refit_ = true; }
  bool quit_requested() const { return quit_; }
  // Presentation mode: the View panel alone, the whole window, text for a projector.
  bool presenting() const { return presenting_; }
  // Opens a dropped or chosen file: the document shown opens it, or else the one beneath.
  void open_path(const std::string& path);

  // Set by the platform: draws a figure into a PNG file; false with a message on failure.
  std::function<bool(const ViewFigure&, const std::string& path, std::string* error)> export_png;
  // Set by the platform: draws figures as the frames of an animated GIF.
  std::function<bool(const std::vector<ViewFigure>&, int delay_cs, const std::string& path, std::string* error)> export_gif;
  void export_view(const std::string& path);
  void export_animation(const std::string& path);  // the trajectories view animated (File > Export animation)
  // A file dialog (File menu, shortcuts, panel buttons); its action reports errors in it.
  void open_dialog(cmd::Dialog d);

  // The document shown, and as its kind (nullptr when it is another).
  Document& document() { return *documents_.back(); }
  template <class D>
  D* document_as() { return dynamic_cast<D*>(documents_.back().get()); }
  // For tests: where an item was drawn, the notice, the file dialog.
  std::optional<Rect> rect(const std::string& id) const;
  const std::string& notice() const { return notice_; }
  bool browsing() const { return browser_.is_open(); }
  FileBrowser& browser() { return browser_; }

 private:
  UiContext context();
  void apply(const Command& c);  // the sync point: one request
  void follow(Next next);        // the document stays, another opens over it, replaces it, or it closes
  void shortcuts(Commands& out);
  void menu_bar(Commands& out);
  void status_bar();
  void help_window();
  std::array<Rect, 4> default_layout(ImVec2 display) const;  // Domain, Base tasks, Compose, View

  std::string notice_;  // before the documents, which hold a reference to it
  std::vector<std::unique_ptr<Document>> documents_;  // the one shown last; never empty
  ImFont* font_;
  float ui_scale_;
  bool refit_ = false;
  long frames_ = 0;
  ImVec2 last_display_{0, 0};
  bool quit_ = false;
  bool show_help_ = false;
  bool presenting_ = false;
  bool nav_suspended_ = false, nav_was_on_ = false;  // keyboard navigation, off while presenting
  FileBrowser browser_;
  DocumentsFolder documents_folder_;
  std::map<std::string, Rect> rects_;
};

// The documents the options open, the one to show last (a map; the game over it with --game).
std::vector<std::unique_ptr<Document>> open_documents(const AppOptions& opt, std::string& notice);

}  // namespace ta::app
