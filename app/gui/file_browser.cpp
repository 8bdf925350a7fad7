#include "file_browser.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace ta::app {

void FileBrowser::open(const std::string& title, Mode mode, std::vector<std::string> extensions, std::function<std::string(const std::string&)> done,
                       const std::string& name) {
  title_ = title;
  mode_ = mode;
  extensions_ = std::move(extensions);
  done_ = std::move(done);
  std::error_code ec;
  if (folder_.empty()) folder_ = fs::current_path(ec).string();
  name_ = name;
  error_.clear();
  open_ = true;
  popup_ = false;
  list();
}

void FileBrowser::list() {
  entries_.clear();
  error_.clear();
  note_.clear();
  std::error_code ec;
  for (fs::directory_iterator it(folder_, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end; it.increment(ec)) {
    const auto& p = it->path();
    const bool dir = it->is_directory(ec);
    if (!dir && mode_ == Mode::ChooseFolder) continue;
    if (!dir && !extensions_.empty() && std::find(extensions_.begin(), extensions_.end(), p.extension().string()) == extensions_.end()) continue;
    if (p.filename().string().starts_with(".")) continue;
    entries_.emplace_back(p.filename().string(), dir);
  }
  // a folder to choose need not exist yet: saving creates it
  if (ec && mode_ == Mode::ChooseFolder && !fs::exists(folder_)) note_ = "a new folder: it is created when you choose it";
  else if (ec) error_ = "cannot read " + folder_ + ": " + ec.message();
  std::sort(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) { return a.second != b.second ? a.second : a.first < b.first; });
}

void FileBrowser::draw() {
  if (!open_) return;
  if (!popup_) {
    ImGui::OpenPopup(title_.c_str());
    popup_ = true;
  }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowSize({vp->Size.x * 0.55f, vp->Size.y * 0.6f}, ImGuiCond_Appearing);
  ImGui::SetNextWindowPos({vp->Size.x * 0.5f, vp->Size.y * 0.5f}, ImGuiCond_Appearing, {0.5f, 0.5f});
  if (!ImGui::BeginPopupModal(title_.c_str(), &open_)) {
    open_ = false;
    return;
  }
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    open_ = false;
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  ImGui::TextUnformatted("Folder:");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-80);
  if (ImGui::InputText("##folder", &folder_, ImGuiInputTextFlags_EnterReturnsTrue)) list();
  ImGui::SameLine();
  if (ImGui::Button("Up")) {
    folder_ = fs::path(folder_).parent_path().string();
    list();
  }
  const float footer = ImGui::GetFrameHeightWithSpacing() * (error_.empty() ? 2.2f : 3.2f);
  ImGui::BeginChild("entries", {0, -footer}, true);
  std::string enter;
  for (const auto& [name, dir] : entries_) {
    const std::string label = (dir ? "[dir] " : "      ") + name;
    if (ImGui::Selectable(label.c_str(), !dir && name == name_, ImGuiSelectableFlags_AllowDoubleClick)) {
      if (dir && ImGui::IsMouseDoubleClicked(0)) enter = name;
      else if (!dir) name_ = name;
      else if (mode_ == Mode::ChooseFolder) name_ = name;
    }
    if (!dir && ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(0)) name_ = name;
  }
  ImGui::EndChild();
  if (!enter.empty()) {
    folder_ = (fs::path(folder_) / enter).string();
    name_.clear();
    list();
  }
  if (mode_ != Mode::ChooseFolder) {
    ImGui::TextUnformatted(mode_ == Mode::SaveFile ? "Save as:" : "File:");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##name", &name_);
  }
  if (!error_.empty()) ImGui::TextColored({0.85f, 0.1f, 0.1f, 1}, "%s", error_.c_str());
  else if (!note_.empty()) ImGui::TextDisabled("%s", note_.c_str());
  const char* ok = mode_ == Mode::SaveFile ? "Save" : mode_ == Mode::ChooseFolder ? "Choose this folder" : "Open";
  if (ImGui::Button(ok)) {
    const std::string path = mode_ == Mode::ChooseFolder ? (name_.empty() ? folder_ : (fs::path(folder_) / name_).string()) : (fs::path(folder_) / name_).string();
    if (mode_ != Mode::ChooseFolder && name_.empty()) {
      error_ = "choose a file name";
    } else {
      error_ = done_ ? done_(path) : "";
      if (error_.empty()) {
        open_ = false;
        ImGui::CloseCurrentPopup();
      }
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    open_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace ta::app
