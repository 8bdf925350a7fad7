#include "compose_panel.hpp"

#include <imgui_stdlib.h>

#include "panel_widgets.hpp"
#include "temporal_views.hpp"

namespace ta::app {
namespace {

// The error under the field, with a caret under its column (columns count characters, not bytes).
void expression_error(const ExpressionState& e, ImVec2 input_min, const UiContext& ui) {
  const float pad = ImGui::GetStyle().FramePadding.x;
  std::size_t bytes = 0;
  for (int col = 1; col < e.error.column && bytes < e.text.size(); ++col) {
    ++bytes;
    while (bytes < e.text.size() && (static_cast<unsigned char>(e.text[bytes]) & 0xC0) == 0x80) ++bytes;
  }
  const float x = input_min.x + pad + ImGui::CalcTextSize(e.text.substr(0, bytes).c_str()).x;
  ImGui::SetCursorScreenPos({x - ImGui::CalcTextSize("^").x / 2, ImGui::GetCursorScreenPos().y});
  ImGui::TextColored(kErrorColour, "^");
  wrapped(kErrorColour, e.error.message);
  ui.remember("expr-error");
}

// Goals picked on a view: their minimal expression, or why there is none.
void picked_goals(const MapContent& s, Commands& out) {
  if (s.picked().empty()) {
    wrapped_disabled("Click goals on the Map view (no tool) to pick a goal set: Compose then shows its minimal expression.");
    return;
  }
  bool ok = false;
  const std::string ex = s.picked_expression(&ok);
  const GoalSet none(s.world()->domain.goal_count());
  ImGui::TextWrapped("picked %s", goal_list(s.world()->map(), s.picked()).c_str());
  if (ok) {
    ImGui::TextWrapped("minimal expression: %s", ex.c_str());
    if (ImGui::Button("Compose it")) {
      out.push(cmd::Compose{ex.substr(0, ex.find("   ("))});
      out.push(cmd::SetPicked{none});
    }
    ImGui::SameLine();
  } else {
    wrapped(kErrorColour, ex);
  }
  if (ImGui::Button("Clear picks")) out.push(cmd::SetPicked{none});
}

}  // namespace

void ComposePanel::draw(const MapContent& s, const UiContext& ui, Commands& out) {
  if (!ImGui::Begin("Compose")) {
    ImGui::End();
    return;
  }
  bool go = false;
  // the field takes what the Compose button leaves
  ImGui::SetNextItemWidth(-(ImGui::CalcTextSize("Compose").x + 2 * ImGui::GetStyle().FramePadding.x + ImGui::GetStyle().ItemSpacing.x));
  if (ImGui::InputText("##expr", &text, ImGuiInputTextFlags_EnterReturnsTrue)) go = true;
  ui.remember("expr-input");
  const ImVec2 input_min = ImGui::GetItemRectMin();
  ImGui::SameLine();
  if (ImGui::Button("Compose")) go = true;
  ui.remember("compose-button");
  if (go) out.push(cmd::Compose{text});
  const ExpressionState& e = s.expression();
  if (!e.error.empty() && e.text == text) expression_error(e, input_min, ui);
  else ImGui::TextDisabled("= %s", s.composed_title().c_str());
  // operator and name buttons insert at the end
  auto insert = [&](const std::string& piece) { text += (text.empty() || text.back() == '(' || piece == ")" ? "" : " ") + piece; };
  ButtonFlow ops;
  for (const char* op : {"|", "&", "!", "^", "(", ")", "1", "0"})
    if (ops.button(op)) insert(op);
  if (ops.button("clear")) text.clear();
  // the temporal words (beyond the thesis: a formula over events, judged in Trajectories and Automaton)
  ButtonFlow words;
  for (const char* word : {"then", "never", "eventually", "always", "until", "next"}) {
    if (words.button(word)) insert(word);
    ui.remember(std::string("word-") + word);
  }
  const auto& names = s.bases().names;
  ButtonFlow tasks;
  for (std::size_t i = 0; i < names.size() && i < 24; ++i)
    if (tasks.button(names[i].c_str())) insert(names[i]);
  wrapped_disabled("| or   & and   ! not   ^ xor   1 all goals   0 none;   A then B, never A, eventually, always, until, next: a temporal task (F1: syntax)");
  ImGui::Separator();
  picked_goals(s, out);
  ImGui::Separator();
  ImGui::TextUnformatted("History");
  ImGui::BeginChild("history", {0, 0}, false);
  for (const auto& h : s.history()) {
    // shown as the thesis writes it (∨ ∧ ¬ ⊻); the field gets the text as it is kept
    if (ImGui::Selectable((figures::with_symbols(h) + "##" + h).c_str(), h == s.expression().text)) {
      text = h;
      out.push(cmd::Compose{h, false});
    }
    ui.remember("history-" + h);
  }
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace ta::app
