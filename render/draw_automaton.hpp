#pragma once
// A temporal task's automaton drawn as a diagram: states as circles (the initial one with an
// arrow in, accepting ones ringed green, rejecting ones red), each edge labelled with the minimal
// Boolean expression of the goals that take it, each state's skill beneath; the figures that put
// it beside a map whose paths take the colour of the automaton state they were walked in.
#include <string>
#include <vector>

#include "figure.hpp"
#include "panel_row.hpp"

namespace ta::render {

struct AutomatonEdge {
  std::size_t from = 0, to = 0;
  std::string label;  // the goals that take it (their minimal expression, unicode)
};
struct AutomatonData {
  std::size_t states = 0, initial = 0;
  std::vector<bool> accepting, rejecting;
  std::vector<AutomatonEdge> edges;  // self loops included
  std::vector<std::string> skills;   // per state: the skill followed there, "" for none
  std::vector<std::size_t> lit;      // the states an animation's agents stand in
};

// The colour of automaton state q: the paths walked in it and its circle share it.
Rgba automaton_state_color(const AutomatonData& data, std::size_t q);
void draw_automaton(ImDrawList* dl, const Style& st, ImVec2 min, ImVec2 max, const AutomatonData& data);

// The automaton alone ("automaton").
Figure automaton_figure(const AutomatonData& data, const std::string& title);
// A map panel (its paths in their automaton states' colours) beside the automaton, `notes` a
// line each under the map (returns against the oracle).
Figure temporal_figure(const std::string& name, const std::string& title, const Panel& map, const Scale& scale, const AutomatonData& automaton,
                       const std::vector<std::string>& notes);

}  // namespace ta::render
