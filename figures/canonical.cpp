#include "canonical.hpp"

#include "parts.hpp"

namespace ta::figures {

render::Figure CanonicalFigure::build() const {
  render::Figure f = make();
  f.name = name;
  f.caption = caption;
  return f;
}

namespace {

// The thesis's figures of the maps (chapters 2-5).
std::vector<CanonicalFigure> map_figures() {
  return {
      {"lattice-examples", "Order theory in Hasse diagrams: a partial order and a well order, the join semi-lattice of the subsets of {a,b,c,d} with at least 2 elements, the meet semi-lattice of a 10-node tree and the lattice of the partitions of a 4-element set (thesis Figs. 2.2-2.5).",
       lattice_examples},
      {"four-rooms-layout", "The Four Rooms domain: walls, the four goals a-d (green) and the four hallways (blue) (thesis Fig. 3.4).", four_rooms_layout},
      {"rewards-boolean", "Goal rewards of the base tasks L and T and of L ∨ T, L ∧ T, ¬L and L ⊻ T in Four Rooms (thesis Fig. 3.5).", rewards_boolean},
      {"rewards-dense", "Dense goal rewards on the xy-plane: left, down, their join and meet, ¬left and the contradiction that is not the bottom task (thesis Fig. 3.1).",
       rewards_dense},
      {"rewards-dense-negations", "Dense goal rewards on the xy-plane: right and top as the negations of left and down, ¬(L ∨ D), L ⊻ D, and the disjunction and conjunction of left, right, down and top (thesis Fig. 3.2).",
       rewards_dense_negations},
      {"rewards-boolean-xy", "Boolean goal rewards on the xy-plane: left (L), down (D), L ∨ D, L ∧ D, ¬L (not the left wall, not the right one) and the contradiction (L ∧ ¬L) ∧ (D ∧ ¬D), which is the bottom task here (thesis Fig. 3.3).",
       rewards_boolean_xy},
      {"boolean-table", "The Boolean table: the goals' bits in the generators T and L, and the bits and minimal expression of all 16 tasks they generate (thesis Figs. 3.6a, 5.10a).",
       boolean_table},
      {"hasse-tasks", "The Hasse diagram of the Boolean task algebra: each node a task's goal rewards, its goal bits and its expression; edges are the cover relation (thesis Fig. 3.6b).",
       [] { return hasse(false); }},
      {"hasse-evfs", "The Hasse diagram of the 16 composed EVFs: each node the value max_g V̄ of a task composed from L and T, with its goal bits and expression (thesis Fig. 5.10b).",
       [] { return hasse(true); }},
      {"hasse-evfs-discounted", "The Hasse diagram of the 16 EVFs composed from L and T in the discounted class: each node the value max_g V̄ of a task, with its goal bits and expression (thesis Fig. 5.11b).",
       [] { return hasse(true, TaskClass::Discounted); }},
      {"avg-vs-min", "Averaging rewards is not conjunction: after three averages every goal is rewarded alike (top), while min keeps the meaning (bottom) (thesis Fig. 3.7).",
       avg_vs_min},
      {"evf-xy-dsp", "The EVF of going left on the xy-plane (shortest path): (a) one value map V̄(s, g) per goal g at g's place, (b) the action values max_g Q̄(s, g, a), (c) the value and the greedy action (thesis Fig. 4.3).",
       [] { return evf_xy(TaskClass::Dsp); }},
      {"evf-xy-discounted", "The EVF of going left on the xy-plane (discounted): (a) the per-goal value maps, (b) the action values, (c) the value and the greedy action (thesis Fig. 4.4).",
       [] { return evf_xy(TaskClass::Discounted); }},
      {"evf-dsp", "The EVF of L on Four Rooms (shortest path): one value map V̄(s, g) per goal g, drawn where g is; the white square is the panel's goal (Four Rooms' counterpart of thesis Fig. 4.3a).",
       [] { return evf_of_l(TaskClass::Dsp); }},
      {"evf-discounted", "The EVF of L on Four Rooms (discounted): one value map V̄(s, g) per goal g, drawn where g is; the white square is the panel's goal (Four Rooms' counterpart of thesis Fig. 4.4a).",
       [] { return evf_of_l(TaskClass::Discounted); }},
      {"action-values", "Action values Q(s, a) = max_g Q̄(s, g, a) of L on Four Rooms: four wedges per cell for UP RIGHT DOWN LEFT and a circle for STAY (Four Rooms' counterpart of thesis Fig. 4.3b).",
       action_values_of_l},
      {"policy", "Value and greedy policy of L ⊻ T on Four Rooms, composed from the EVFs of L and T (arrows; a dot for STAY): a composed task's policy as thesis Fig. 4.3c draws a base task's.", policy_of_xor},
      {"compose-dsp", "Zero-shot composition of the EVFs of L and T (dsp): values max_g V̄ and greedy actions of L, T, L ∨ T, L ∧ T, ¬L, L ⊻ T (thesis Fig. 5.8).",
       [] { return compose_six(TaskClass::Dsp); }},
      {"compose-discounted",
       "Zero-shot composition of the EVFs of L and T (discounted): values max_g V̄ and greedy actions of L, T, L ∨ T, L ∧ T, ¬L, L ⊻ T (thesis Fig. 5.9).",
       [] { return compose_six(TaskClass::Discounted); }},
      {"evf-compose-xy-dsp", "EVFs on the xy-plane (dsp, dense goal rewards): every small map is V̄(s, g) for the goal g at its place; left, down, their disjunction and conjunction, the negations (right, top), ¬(L ∨ D), L ⊻ D and the two bounds (thesis Figs. 5.1, 5.3).",
       [] { return evf_compose_xy(TaskClass::Dsp); }},
      {"evf-compose-xy-discounted", "EVFs on the xy-plane (discounted, dense goal rewards): left, down, their disjunction and conjunction, the negations (right, top), ¬(L ∨ D), L ⊻ D and the two bounds (thesis Figs. 5.2, 5.4).",
       [] { return evf_compose_xy(TaskClass::Discounted); }},
      {"evf-compose-xy-boolean", "Boolean EVFs on the xy-plane (dsp): left, down, L ∨ D, L ∧ D, ¬L and the bottom (L ∧ ¬L) ∧ (D ∧ ¬D), above their task rewards (thesis Fig. 5.6).",
       [] { return evf_compose_xy_boolean(TaskClass::Dsp); }},
      {"evf-compose-xy-boolean-discounted", "Boolean EVFs on the xy-plane (discounted): left, down, L ∨ D, L ∧ D, ¬L and the bottom, whose EVF is zero everywhere, above their task rewards (thesis Fig. 5.7).",
       [] { return evf_compose_xy_boolean(TaskClass::Discounted); }},
      {"compose-dense", "Composition with the dense internal reward of thesis 5.5.1 on Four Rooms: per-goal EVFs (top) and values max_g V̄ with greedy actions (bottom) of L, T, L ∨ T, L ∧ T, ¬L and L ⊻ T, from the base EVFs' exact optimum under that reward (thesis Fig. 5.16).",
       compose_dense},
      {"solvable", "Tasks solvable after learning n base tasks, on a log scale (Boolean 2^(2^n), disjunction 2^n - 1, no transfer n), and base tasks needed for |G| goals (thesis Fig. 5.5).",
       solvable},
  };
}

// The object game's, the experiments' and the figures beyond the thesis.
std::vector<CanonicalFigure> game_experiment_and_temporal_figures() {
  return {
      {"game-board", "The object-collection game as its agent sees it: the 10 x 10 board with the six objects and the player, rendered 84 x 84, and the six goal images (thesis Fig. 1.1).", game_board},
      {"game-evf-dsp", "The shipped Blue network's values V̄(s, g) = max_a Q̄(s, g, a) over the board for each goal object, and their max over goals (dsp), above the exact EVF under the network's rewards (thesis Fig. 4.6).",
       [] { return game_evf(game::Setting::Dsp); }},
      {"game-evf-discounted", "The same for the discounted game's Blue network (thesis Fig. 4.7).", [] { return game_evf(game::Setting::Discounted); }},
      {"game-base-dsp", "The shipped Blue and Square networks (dsp): value max_g V̄ with the GPI policy, greedy episodes played in the game from four starts, and the exact value (thesis Fig. 5.12).",
       [] { return game_tasks(game::Setting::Dsp, {"Blue", "Square"}, "Base networks"); }},
      {"game-compose-dsp", "Networks composed zero-shot (dsp): Blue ∨ Square, Blue ∧ Square and Blue ⊻ Square, with their greedy episodes and the exact values (thesis Fig. 5.13).",
       [] { return game_tasks(game::Setting::Dsp, {"Blue | Square", "Blue & Square", "Blue ^ Square"}, "Composed networks"); }},
      {"game-base-discounted", "The shipped Blue and Square networks (discounted): value, GPI policy, greedy episodes and the exact value (thesis Fig. 5.14).",
       [] { return game_tasks(game::Setting::Discounted, {"Blue", "Square"}, "Base networks"); }},
      {"game-compose-discounted", "Networks composed zero-shot (discounted): Blue ∨ Square, Blue ∧ Square and Blue ⊻ Square (thesis Fig. 5.15).",
       [] { return game_tasks(game::Setting::Discounted, {"Blue | Square", "Blue & Square", "Blue ^ Square"}, "Composed networks"); }},
      {"game-base-relaxed", "The shipped relaxed networks Purple, Blue and Square on one seeded random layout: value, GPI policy, the greedy episode from the layout's start and the exact value (thesis Fig. 5.19).",
       [] { return game_tasks(game::Setting::Relaxed, {"Purple", "Blue", "Square"}, "Base networks on a random layout"); }},
      {"game-compose-relaxed", "Relaxed networks composed zero-shot on the same layout: Blue ∨ Purple, Blue ∧ Square and Blue ⊻ Square (thesis Fig. 5.20).",
       [] { return game_tasks(game::Setting::Relaxed, {"Blue | Purple", "Blue & Square", "Blue ^ Square"}, "Composed networks on a random layout"); }},
      {"game-returns", "Beyond the thesis: all 64 tasks composed zero-shot from the shipped Blue, Purple and Square networks, each task's return gap to the oracle's optimum from every one of the 58 starts (box: quartiles, whiskers: smallest and largest gap; red: starts where the composed policy is not optimal), dsp above, discounted below.",
       game_returns},
      {"game-learning", "Beyond the thesis: each shipped network's training log (kept in its meta): the share of the 58 starts its greedy policy solves optimally (dsp, discounted) or its success rate on 200 seeded random layouts (relaxed), against environment steps.",
       game_learning},
      {"samples", "Cumulative environment steps to learn the 16 Four Rooms tasks to 1e-5 of the exact tables, mean ± sd of 10 seeded runs: EVFs cost more per task than standard value functions, the model-based learner far less (thesis Fig. 4.5).",
       samples},
      {"forty-goals", "Cumulative steps, mean ± sd of 3 runs, until all 2^40 tasks of the 40-goal map are solvable: 7 Boolean tables against 40 disjunctive ones, and the same 7 tables from one stream or by the model-based learner (thesis Fig. 5.18).",
       forty_goals},
      {"relaxed", "Returns of all 16 composed tasks from 100,000 random starts each, as the thesis under four relaxations (box: quartiles; white: median; green diamond: the optimal mean; red: failed episodes), and under slip (thesis Fig. 5.17).",
       relaxed},
      {"hasse-neighbourhood", "Beyond 5 goals the lattice is too large to draw (2^40 tasks here): the neighbourhood of the generator B0 of the 40-goal map, the tasks it covers (below) and those covering it (above).",
       hasse_neighbourhood},
      {"temporal-office", "Beyond the thesis (its section 6.1): the office world's coffee task, (coffee then office) ∧ never plant, solved zero-shot from the exact base EVFs: the oracle's value from each start, the planner's episodes from the four corners coloured by the automaton state they walk in, and the automaton with the skill machine's composed skill per state.",
       temporal_office},
      {"temporal-four-rooms", "Beyond the thesis: Four Rooms' goals b and c in either order, never a, F (T ∧ ¬L) ∧ F (L ∧ ¬T) ∧ G ¬(T ∧ L), solved zero-shot from the exact EVFs of T and L by the planner, beside its automaton.",
       temporal_four_rooms},
      {"temporal-game-dsp", "Beyond the thesis: its own example, collect a blue square, then a circle, never a beige object, on the game's board (dsp) from the shipped networks: the planner's episodes from four starts, the automaton, and the returns from all 58 starts against the exact product's oracle.",
       temporal_game_dsp},
  };
}

}  // namespace

const std::vector<CanonicalFigure>& canonical_figures() {
  static const std::vector<CanonicalFigure> all = [] {
    std::vector<CanonicalFigure> out = map_figures();
    for (auto& f : game_experiment_and_temporal_figures()) out.push_back(std::move(f));
    return out;
  }();
  return all;
}

const CanonicalFigure* find_canonical(const std::string& name) {
  for (const auto& f : canonical_figures())
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace ta::figures
