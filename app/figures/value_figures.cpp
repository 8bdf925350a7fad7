// Value figures of EVFs composed zero-shot from the exact EVFs of L and T on Four Rooms.
#include "parts.hpp"
#include "scenarios.hpp"
#include "view_figures.hpp"

namespace ta::figures {

using render::CellGrid;
using render::Style;

render::Figure evf_of_l(TaskClass c) {
  const SolvedScenario fr("four-rooms", c);
  const render::EvfGridData data = render::evf_grid(fr.domain, fr.evf_of("L"));
  const double clip = c == TaskClass::Dsp ? fr.family.spec().rbar_min : render::kNoValue;
  return render::evf_figure(data, "L (" + std::string(class_name(c)) + ")", render::value_scale(render::grids_of(data), std::nullopt, clip));
}

render::Figure compose_six(TaskClass c) {
  const SolvedScenario fr("four-rooms", c);
  std::vector<render::Panel> panels;
  for (const auto& [expr, title] : std::vector<std::pair<std::string, std::string>>{
           {"L", "L"}, {"T", "T"}, {"L | T", "L ∨ T"}, {"L & T", "L ∧ T"}, {"!L", "¬L"}, {"L ^ T", "L ⊻ T"}}) {
    const render::PolicyData p = render::policy_of(fr.domain, fr.evf_of(expr));
    panels.push_back({title, p.values, p.action});
  }
  std::vector<const CellGrid*> grids;
  for (const auto& p : panels) grids.push_back(&p.grid);
  const render::Scale scale = render::scale_of(grids, render::ColorMap::Viridis);
  const std::string title = "Composed EVFs and their policies (" + std::string(class_name(c)) + ")";
  render::Figure f;
  f.width = 1400;
  f.height = 330;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) { render::draw_panel_row(dl, st, size, title, panels, scale, "value"); };
  return f;
}

render::Figure policy_of_xor() {
  const SolvedScenario fr("four-rooms", TaskClass::Dsp);
  const render::PolicyData p = render::policy_of(fr.domain, fr.evf_of("L ^ T"));
  return render::policy_figure(p, "L ⊻ T", render::scale_of({&p.values}, render::ColorMap::Viridis));
}

render::Figure action_values_of_l() {
  const SolvedScenario fr("four-rooms", TaskClass::Dsp);
  const render::ActionValueData data = render::action_values(fr.domain, fr.evf_of("L"));
  return render::actions_figure(data, "L", render::actions_scale(data, render::ColorMap::Viridis));
}

}  // namespace ta::figures
