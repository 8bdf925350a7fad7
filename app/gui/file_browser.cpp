#include "file_browser.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace ta::app {

void FileBrowser::open(const std::string& title, Mode mode, std::vector<std::string> extensions, std::function<std::string(const std::string&)> done,
                       const std::string& name, const std::string& folder) {
  title_ = title;
  mode_ = mode;
  extensions_ = std::move(extensions);
  done_ = std::move(done);
  std::error_code ec;
  folder_ = folder.empty() ? fs::current_path(ec).string() : folder;
  new_folder_.clear();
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

bool FileBrowser::confirm() {
  const std::string path = mode_ == Mode::ChooseFolder ? (name_.empty() ? folder_ : (fs::path(folder_) / name_).string()) : (fs::path(folder_) / name_).string();
  if (mode_ != Mode::ChooseFolder && name_.empty()) {
    error_ = "choose a file name";
    return false;
  }
  error_ = done_ ? done_(path) : "";
  if (error_.empty()) open_ = false;  // the popup closes at its next draw
  return error_.empty();
}

void FileBrowser::make_folder() {
  if (new_folder_ == "." || new_folder_ == ".." || new_folder_.find('/') != std::string::npos) {
    error_ = "a folder name, without '/': " + new_folder_;
    return;
  }
  const fs::path p = fs::path(folder_) / new_folder_;
  std::error_code ec;
  if (fs::exists(p, ec)) {
    error_ = p.string() + " exists already";
    return;
  }
  if (!fs::create_directory(p, ec)) {
    error_ = "cannot create " + p.string() + ": " + (ec ? ec.message() : "refused");
    return;
  }
  folder_ = p.string();
  new_folder_.clear();
  list();
}

void FileBrowser::folder_rows() {
  ImGui::TextUnformatted("Folder:");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-80);
  if (ImGui::InputText("##folder", &folder_, ImGuiInputTextFlags_EnterReturnsTrue)) list();
  ImGui::SameLine();
  if (ImGui::Button("Up")) {
    folder_ = fs::path(folder_).parent_path().string();
    list();
  }
  // a new folder inside the one shown, entered at once
  ImGui::TextUnformatted("New folder:");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-80);
  const bool create = ImGui::InputText("##new-folder", &new_folder_, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Create") || create) && !new_folder_.empty()) make_folder();
}

void FileBrowser::draw() {
  if (!open_ && popup_) {  // closed between frames (confirm()): the popup closes with it
    if (ImGui::BeginPopupModal(title_.c_str())) {
      ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
    }
    popup_ = false;
    return;
  }
  if (!open_) return;
  if (!popup_) {
    ImGui::OpenPopup(title_.c_str());
    popup_ = true;
  }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowSize({vp->Size.x * 0.55f, vp->Size.y * 0.6f}, ImGuiCond_Appearing);
  ImGui::SetNextWindowPos({vp->Size.x * 0.5f, vp->Size.y * 0.5f}, ImGuiCond_Appearing, {0.5f, 0.5f});
  // an opaque dialog: the panels behind it do not show through
  ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];  // grey, so the white fields stand out
  bg.w = 1.0f;
  ImGui::PushStyleColor(ImGuiCol_PopupBg, bg);
  const bool shown = ImGui::BeginPopupModal(title_.c_str(), &open_);
  ImGui::PopStyleColor();
  if (!shown) {
    open_ = false;
    return;
  }
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    open_ = false;
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  folder_rows();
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
  if (ImGui::Button(ok) && confirm()) ImGui::CloseCurrentPopup();
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    open_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace ta::app
