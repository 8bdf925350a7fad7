// The app's frame around the panels: keyboard shortcuts, the menu bar, the status bar and help.
#include "app.hpp"

namespace ta::app {

void App::shortcuts(Commands& out) {
  const ImGuiIO& io = ImGui::GetIO();
  if (browser_.is_open()) return;  // the dialog takes its own keys (Esc closes it)
  if (io.KeyCtrl && ImGui::IsKeyPressed('O', false)) out.push(cmd::OpenDialog{cmd::Dialog::Open});
  if (io.KeyCtrl && ImGui::IsKeyPressed('S', false) && document().offers(cmd::Dialog::SaveModels)) out.push(cmd::OpenDialog{cmd::Dialog::SaveModels});
  if (io.KeyCtrl && ImGui::IsKeyPressed('E', false)) out.push(cmd::OpenDialog{cmd::Dialog::Export});
  // undo and redo of the document; a text field keeps Ctrl+Z for its own text
  if (io.KeyCtrl && !io.WantTextInput && ImGui::IsKeyPressed('Z', false)) io.KeyShift ? out.push(cmd::Redo{}) : out.push(cmd::Undo{});
  if (io.KeyCtrl && !io.WantTextInput && ImGui::IsKeyPressed('Y', false)) out.push(cmd::Redo{});
  // Space plays whatever has focus, except a text field (GLFW_KEY_SPACE; not a navigation key)
  if (ImGui::IsKeyPressed(32, false) && !io.WantTextInput) out.push(cmd::TogglePlay{});
  // Esc closes the help first, then leaves presentation
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    if (show_help_) out.push(cmd::ShowHelp{false});
    else if (presenting_) out.push(cmd::Present{false});
  }
  // 1.86 has no ImGuiKey for F1 and F5: KeysDown is indexed by GLFW's key codes (GLFW_KEY_F1 = 290, F5 = 294)
  if (ImGui::IsKeyPressed(290, false)) out.push(cmd::ShowHelp{!show_help_});
  if (ImGui::IsKeyPressed(294, false)) out.push(cmd::Present{!presenting_});
  if (!presenting_) return;
  // a presenter's clicker sends PageDown and PageUp; the arrow keys do the same
  for (ImGuiKey_ k : {ImGuiKey_PageDown, ImGuiKey_RightArrow, ImGuiKey_DownArrow})
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(k))) out.push(cmd::PresentStep{+1});
  for (ImGuiKey_ k : {ImGuiKey_PageUp, ImGuiKey_LeftArrow, ImGuiKey_UpArrow})
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(k))) out.push(cmd::PresentStep{-1});
}

void App::menu_bar(Commands& out) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open map or models...", "Ctrl+O")) out.push(cmd::OpenDialog{cmd::Dialog::Open});
    const Document& doc = document();
    if (ImGui::MenuItem("Save base EVFs...", "Ctrl+S", false, doc.offers(cmd::Dialog::SaveModels))) out.push(cmd::OpenDialog{cmd::Dialog::SaveModels});
    if (ImGui::MenuItem("Export view as PNG...", "Ctrl+E")) out.push(cmd::OpenDialog{cmd::Dialog::Export});
    if (ImGui::MenuItem("Export animation (GIF)...", nullptr, false, doc.offers(cmd::Dialog::ExportAnimation))) out.push(cmd::OpenDialog{cmd::Dialog::ExportAnimation});
    if (ImGui::MenuItem("Save map as .map...", nullptr, false, doc.offers(cmd::Dialog::SaveMap))) out.push(cmd::OpenDialog{cmd::Dialog::SaveMap});
    if (ImGui::MenuItem("Export composed EVF as .npz...", nullptr, false, doc.offers(cmd::Dialog::ExportEvf))) out.push(cmd::OpenDialog{cmd::Dialog::ExportEvf});
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) out.push(cmd::Quit{});
    ImGui::EndMenu();
  }
  const bool edit_open = ImGui::BeginMenu("Edit");
  rects_["menu-edit"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (edit_open) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, document().can_undo())) out.push(cmd::Undo{});
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, document().can_redo())) out.push(cmd::Redo{});
    ImGui::EndMenu();
  }
  const bool view_open = ImGui::BeginMenu("View");
  rects_["menu-view"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (view_open) {
    if (ImGui::MenuItem("Present", "F5")) out.push(cmd::Present{true});
    rects_["menu-present"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
    if (ImGui::MenuItem("Reset layout")) out.push(cmd::ResetLayout{});
    ImGui::Separator();
    document().view_menu(out);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Shortcuts and syntax", "F1")) out.push(cmd::ShowHelp{true});
    if (ImGui::MenuItem("Tour")) out.push(cmd::SelectView{View::Tour});
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void App::status_bar() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = ImGui::GetFrameHeight() * 1.4f;
  ImGui::SetNextWindowPos({0, vp->Size.y - h});
  ImGui::SetNextWindowSize({vp->Size.x, h});
  ImGui::Begin("##status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::TextUnformatted(document().status().c_str());
  if (!notice_.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(notice_.starts_with("error") ? ImVec4{0.85f, 0.1f, 0.1f, 1} : ImVec4{0.1f, 0.45f, 0.1f, 1}, "  |  %s", notice_.c_str());
  }
  ImGui::End();
}

void App::help_window() {
  if (!show_help_) return;
  ImGui::SetNextWindowSize({560 * ui_scale_, 460 * ui_scale_}, ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Help", &show_help_)) {
    rects_["help-window"] = {ImGui::GetWindowPos(), {ImGui::GetWindowPos().x + ImGui::GetWindowSize().x, ImGui::GetWindowPos().y + ImGui::GetWindowSize().y}};
    ImGui::TextWrapped(
        "Shortcuts\n"
        "  Ctrl+O  open a map (.map) or saved models (.npz)\n"
        "  Ctrl+S  save the base EVFs (one .npz per task) to a folder\n"
        "  Ctrl+E  export the current view as PNG\n"
        "  Ctrl+Z  undo a map, base-task or settings edit (Ctrl+Shift+Z or Ctrl+Y: redo)\n"
        "  Esc     close a dialog or this help; leave presentation\n"
        "  Space   play / pause trajectories\n"
        "  F1      this help\n"
        "  F5      present (View > Present): the view alone, the whole window, text for a projector\n"
        "Presenting\n"
        "  PageDown, Right, Down   the Tour's next step (the game: the next view)\n"
        "  PageUp, Left, Up        the previous one\n"
        "  Esc                     back to the panels\n"
        "Drop a .map or .npz file on the window to open it.\n\n"
        "Expressions over the base task names\n"
        "  or:  |  ||  or  ∨      and: &  &&  and  ∧\n"
        "  not: !  ~  not  ¬      xor: ^  xor  ⊻\n"
        "  1 (⊤, every goal)  0 (⊥, no goal)\n"
        "  precedence ! > & > ^ > |, left to right; parentheses group.\n\n"
        "Temporal tasks (beyond the thesis): formulas over events, an event being the end of a base task at a goal\n"
        "  A then B      eventually A, then eventually B (chains: A then B then C)\n"
        "  never A       no event satisfies A       eventually A, F A     always A, G A\n"
        "  next A, X A   the next event             A until B, A U B\n"
        "  e.g. (coffee then office) & never plant on the office map; see Trajectories and Automaton.\n\n"
        "The map view: pick a tool in Domain (walls, goals) or in Base tasks (assign goals), then click or drag on the grid. "
        "With no tool, clicking goals picks a goal set; Compose shows its minimal expression.");
  }
  ImGui::End();
}

}  // namespace ta::app
