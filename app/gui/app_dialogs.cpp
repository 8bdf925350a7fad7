// The app's file dialogs and exports: each File menu entry opens the browser with its title,
// mode and extensions; the chosen path goes to the window's own export or to the document.
#include <algorithm>
#include <filesystem>

#include "app.hpp"

namespace fs = std::filesystem;

namespace ta::app {
namespace {

struct DialogSpec {
  cmd::Dialog dialog;
  const char* title;
  FileBrowser::Mode mode;
  const char* extension;  // the files listed, added to a name typed without it ("": folders)
};

constexpr DialogSpec kDialogs[] = {
    {cmd::Dialog::Open, "Open a map or models", FileBrowser::Mode::OpenFile, ""},
    {cmd::Dialog::SaveModels, "Save the base EVFs to a folder", FileBrowser::Mode::ChooseFolder, ""},
    {cmd::Dialog::LoadModels, "Load saved EVFs (.npz)", FileBrowser::Mode::OpenFile, ".npz"},
    {cmd::Dialog::Export, "Export the view as PNG", FileBrowser::Mode::SaveFile, ".png"},
    {cmd::Dialog::ExportAnimation, "Export the trajectories as an animated GIF", FileBrowser::Mode::SaveFile, ".gif"},
    {cmd::Dialog::SaveMap, "Save the map as .map", FileBrowser::Mode::SaveFile, ".map"},
    {cmd::Dialog::LoadNetwork, "Load a network of the object game (.npz, from dqn train)", FileBrowser::Mode::OpenFile, ".npz"},
    {cmd::Dialog::ExportEvf, "Export the composed EVF", FileBrowser::Mode::SaveFile, ".npz"},
};

}  // namespace

void App::open_dialog(cmd::Dialog d) {
  if (!document().offers(d)) return;
  const DialogSpec& spec = *std::find_if(std::begin(kDialogs), std::end(kDialogs), [&](const DialogSpec& s) { return s.dialog == d; });
  const std::string ext = spec.extension;
  std::vector<std::string> listed = d == cmd::Dialog::Open ? std::vector<std::string>{".map", ".npz"} : ext.empty() ? std::vector<std::string>{} : std::vector<std::string>{ext};
  std::string name = document().suggested_name(d);
  if (d == cmd::Dialog::Export) name = document().figure().name + ".png";
  if (d == cmd::Dialog::ExportAnimation) name = "trajectories.gif";
  // each dialog's action reports its error in the dialog, so the user can pick again
  auto action = [this, d, ext, mode = spec.mode](const std::string& chosen) {
    const std::string p = mode == FileBrowser::Mode::SaveFile && fs::path(chosen).extension() != ext ? chosen + ext : chosen;
    if (d == cmd::Dialog::Open) open_path(p);
    else if (d == cmd::Dialog::Export) export_view(p);
    else if (d == cmd::Dialog::ExportAnimation) export_animation(p);
    else document().file_action(d, p);
    if (notice_.starts_with("error")) return notice_;
    documents_folder_.used(fs::path(p).parent_path().string());  // the next dialog starts here
    return std::string();
  };
  browser_.open(spec.title, spec.mode, listed, action, name, documents_folder_.folder());
}

void App::export_view(const std::string& path) {
  std::string error;
  if (!export_png) notice_ = "error: this build cannot export PNG";
  else if (export_png(document().figure(), path, &error)) notice_ = "exported " + path;
  else notice_ = "error: " + error;
}

void App::export_animation(const std::string& path) {
  const std::vector<ViewFigure> frames = document().animation_frames();
  std::string error;
  if (frames.empty()) notice_ = "error: the animation is of the Trajectories view: open it first";
  else if (!export_gif) notice_ = "error: this build cannot export GIF";
  else if (export_gif(frames, 25, path, &error)) notice_ = "exported " + path + " (" + std::to_string(frames.size()) + " frames)";
  else notice_ = "error: " + error;
}

}  // namespace ta::app
