// Value figures of EVFs composed zero-shot from the exact EVFs of L and T on Four Rooms.
#include "parts.hpp"
#include "experiments/scenarios.hpp"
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
  f.reflows = true;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) { render::draw_panel_row(dl, st, size, title, panels, scale, "value"); };
  return f;
}

render::Figure policy_of_xor() {
  const SolvedScenario fr("four-rooms", TaskClass::Dsp);
  const render::PolicyData p = render::policy_of(fr.domain, fr.evf_of("L ^ T"));
  return render::policy_figure(p, "L ⊻ T", render::scale_of({&p.values}, render::ColorMap::Viridis));
}

render::Figure evf_xy(TaskClass c) {
  const SolvedScenario xy("xy-plane", c);
  const Evf left = xy.evf_of("Left");
  render::EvfGridData evf = render::evf_grid(xy.domain, left);
  evf.legend = false;
  for (auto& p : evf.panels) p.label.clear();  // 121 goals: the panel's place says which
  const double clip = c == TaskClass::Dsp ? xy.family.spec().rbar_min : render::kNoValue;
  const render::Scale evf_scale = render::value_scale(render::grids_of(evf), std::nullopt, clip);
  const render::ActionValueData actions = render::action_values(xy.domain, left);
  const render::Scale q_scale = render::actions_scale(actions, render::ColorMap::Viridis);
  const render::PolicyData policy = render::policy_of(xy.domain, left);
  const std::string cls = class_name(c);
  render::Figure f;
  f.width = 2000;
  f.height = 700;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    render::draw_title(dl, st, size, "The EVF of going left on the xy-plane (" + cls + "): the EVF, the action values and the policy it gives");
    const float top = st.size(44), sub = st.size(st.text) * 1.6f, bar = st.size(100), pad = st.size(16);
    // three square panels, (a) with its colour bar, (b) and (c) sharing theirs
    const float side = std::floor(std::min(size.y - top - sub - st.size(12), (size.x - 2 * bar - 4 * pad) / 3));
    const float y = top + sub;
    float x = pad;
    auto subtitle = [&](float at, const std::string& s) { render::draw_text(dl, st, {at + side / 2, top}, st.text, render::kInk, s, 0.5f); };
    subtitle(x, "(a) V̄(s, g): one map per goal g, at g's place");
    render::draw_evf_grid(dl, st, {x, y}, {x + side, y + side}, evf, evf_scale);
    render::draw_colorbar(dl, st, {x + side + pad / 2, y}, {x + side + bar - pad / 2, y + side}, evf_scale, "V̄(s, g)");
    x += side + bar + pad;
    subtitle(x, "(b) Q(s, a) = max_g Q̄(s, g, a)");
    render::draw_action_values(dl, st, render::layout_grid({x, y}, {x + side, y + side}, actions.rows, actions.cols), actions, q_scale);
    x += side + pad;
    subtitle(x, "(c) V(s) and the greedy action");
    const render::GridLayout g = render::layout_grid({x, y}, {x + side, y + side}, policy.values.rows, policy.values.cols);
    render::draw_grid(dl, st, g, policy.values, q_scale);
    render::draw_policy(dl, st, g, policy.action, policy.values);
    render::draw_colorbar(dl, st, {x + side + pad / 2, y}, {x + side + bar - pad / 2, y + side}, q_scale, "Q(s, a), V(s)");
  };
  return f;
}

render::Figure action_values_of_l() {
  const SolvedScenario fr("four-rooms", TaskClass::Dsp);
  const render::ActionValueData data = render::action_values(fr.domain, fr.evf_of("L"));
  return render::actions_figure(data, "L", render::actions_scale(data, render::ColorMap::Viridis));
}

namespace {

// EVFs of expressions over the xy-plane's named tasks, each with its title, and their one scale.
struct EvfSet {
  std::vector<std::pair<std::string, render::EvfGridData>> evfs;
  render::Scale scale;
};
EvfSet xy_evfs(const SolvedScenario& xy, const std::vector<std::pair<std::string, std::string>>& exprs) {
  EvfSet out;
  std::vector<const CellGrid*> grids;
  for (const auto& [expr, title] : exprs) {
    render::EvfGridData data = render::evf_grid(xy.domain, xy.evf_of(expr));
    data.legend = false;
    for (auto& p : data.panels) p.label.clear();  // 121 goals: the panel's place says which
    out.evfs.emplace_back(title, std::move(data));
  }
  for (const auto& e : out.evfs)
    for (const auto& p : e.second.panels) grids.push_back(&p.values);
  out.scale = render::scale_of(grids, render::ColorMap::Viridis);
  return out;
}

}  // namespace

render::Figure evf_compose_xy(TaskClass c) {
  const SolvedScenario xy("xy-plane", c);
  const EvfSet set = xy_evfs(xy, {{"Left_dense", "Q̄L"},
                                  {"Down_dense", "Q̄D"},
                                  {"Left_dense | Down_dense", "Q̄L ∨ Q̄D"},
                                  {"Left_dense & Down_dense", "Q̄L ∧ Q̄D"},
                                  {"!Left_dense", "¬Q̄L (right)"},
                                  {"!Down_dense", "¬Q̄D (top)"},
                                  {"!(Left_dense | Down_dense)", "¬(Q̄L ∨ Q̄D)"},
                                  {"Left_dense ^ Down_dense", "Q̄L ⊻ Q̄D"},
                                  {"(Left_dense | !Left_dense) | (Down_dense | !Down_dense)", "(Q̄L ∨ ¬Q̄L) ∨ (Q̄D ∨ ¬Q̄D)"},
                                  {"(Left_dense & !Left_dense) & (Down_dense & !Down_dense)", "(Q̄L ∧ ¬Q̄L) ∧ (Q̄D ∧ ¬Q̄D)"}});
  return render::evf_set_figure("", "EVFs of left (L) and down (D) on the xy-plane and their compositions (" + std::string(class_name(c)) + ", dense goal rewards)",
                                set.evfs, set.scale, 5, 2000, 900);
}

render::Figure evf_compose_xy_boolean(TaskClass c) {
  const SolvedScenario xy("xy-plane", c);
  const std::vector<std::pair<std::string, std::string>> exprs{
      {"Left", "L"}, {"Down", "D"}, {"Left | Down", "L ∨ D"}, {"Left & Down", "L ∧ D"}, {"!Left", "¬L"}, {"(Left & !Left) & (Down & !Down)", "(L ∧ ¬L) ∧ (D ∧ ¬D)"}};
  const EvfSet set = xy_evfs(xy, exprs);
  std::vector<render::Panel> rewards;
  for (const auto& [expr, title] : exprs) rewards.push_back({title, render::goal_rewards(xy.domain, xy.task_of(expr)), {}});
  std::vector<const CellGrid*> grids;
  for (const auto& p : rewards) grids.push_back(&p.grid);
  const render::Scale reward_scale = render::scale_of(grids, render::ColorMap::Viridis);
  render::Figure f;
  f.width = 1900;
  f.height = 1260;
  f.colors = set.scale;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    const float split = size.y * 0.72f;
    render::draw_title(dl, st, size, "Boolean EVFs of left (L) and down (D) on the xy-plane and their compositions (" + std::string(class_name(c)) + ")");
    render::draw_evf_set(dl, st, {st.size(12), st.size(40)}, {size.x - st.size(120), split}, set.evfs, set.scale, 3);
    render::draw_colorbar(dl, st, {size.x - st.size(100), st.size(44)}, {size.x - st.size(8), split}, set.scale, "V̄(s, g)");
    render::draw_panel_row(dl, st, {size.x, size.y - split}, "Their task rewards", rewards, reward_scale, "goal reward", {0, split});
  };
  return f;
}

render::Figure compose_dense() {
  const SolvedScenario fr("four-rooms", TaskClass::Dsp, 0.0, true);
  std::vector<std::pair<std::string, render::EvfGridData>> evfs;
  std::vector<render::Panel> panels;
  for (const auto& [expr, title] : std::vector<std::pair<std::string, std::string>>{
           {"L", "L"}, {"T", "T"}, {"L | T", "L ∨ T"}, {"L & T", "L ∧ T"}, {"!L", "¬L"}, {"L ^ T", "L ⊻ T"}}) {
    const Evf evf = fr.evf_of(expr);
    render::EvfGridData data = render::evf_grid(fr.domain, evf);
    data.legend = false;
    evfs.emplace_back(title, std::move(data));
    const render::PolicyData p = render::policy_of(fr.domain, evf);
    panels.push_back({title, p.values, p.action});
  }
  std::vector<const CellGrid*> grids, values;
  for (const auto& e : evfs)
    for (const auto& p : e.second.panels) grids.push_back(&p.values);
  for (const auto& p : panels) values.push_back(&p.grid);
  const render::Scale evf_scale = render::scale_of(grids, render::ColorMap::Viridis, fr.family.spec().rbar_min);
  const render::Scale value_scale = render::scale_of(values, render::ColorMap::Viridis);
  render::Figure f;
  f.width = 1500;
  f.height = 640;
  f.draw = [=](ImDrawList* dl, const Style& st, ImVec2 size) {
    const float split = size.y * 0.5f;
    render::draw_title(dl, st, size, "Composed EVFs learned with the dense internal reward (Four Rooms, DSP)");
    render::draw_evf_set(dl, st, {st.size(12), st.size(40)}, {size.x - st.size(120), split}, evfs, evf_scale, 6);
    render::draw_colorbar(dl, st, {size.x - st.size(100), st.size(44)}, {size.x - st.size(8), split}, evf_scale, "V̄(s, g)");
    render::draw_panel_row(dl, st, {size.x, size.y - split}, "Values max_g V̄ and greedy actions", panels, value_scale, "value", {0, split});
  };
  return f;
}

}  // namespace ta::figures
