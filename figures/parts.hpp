#pragma once
// The builders behind the canonical figures (canonical.cpp lists them with their names).
#include "figure.hpp"
#include "game/game_env.hpp"
#include "problem/task.hpp"

namespace ta::figures {

// task and reward figures (task_figures.cpp)
render::Figure four_rooms_layout();
render::Figure rewards_boolean();
render::Figure rewards_dense();
render::Figure avg_vs_min();
render::Figure rewards_boolean_xy();
// value figures of composed EVFs (value_figures.cpp)
render::Figure evf_of_l(TaskClass c);
render::Figure compose_six(TaskClass c);
render::Figure policy_of_xor();
render::Figure action_values_of_l();
render::Figure evf_compose_xy(TaskClass c);
render::Figure evf_compose_xy_boolean(TaskClass c);
render::Figure evf_xy(TaskClass c);
render::Figure rewards_dense_negations();  // Fig. 3.2  // the xy-plane's left task: EVF, action values, policy (Figs. 4.3, 4.4)
render::Figure compose_dense();
// lattice and counting figures (lattice_figures.cpp)
render::Figure boolean_table();
render::Figure hasse(bool evfs, TaskClass c = TaskClass::Dsp);
render::Figure hasse_neighbourhood();
render::Figure lattice_examples();
render::Figure solvable();
// learning experiments (experiment_figures.cpp)
render::Figure samples();
render::Figure forty_goals();
render::Figure relaxed();

// the object game, from the shipped networks (game_figures.cpp)
render::Figure game_board();
render::Figure game_evf(game::Setting s);
render::Figure game_tasks(game::Setting s, const std::vector<std::string>& tasks, const std::string& what);
render::Figure game_returns();
render::Figure game_learning();

// temporal tasks, beyond the thesis (temporal_figures.cpp)
render::Figure temporal_office();
render::Figure temporal_four_rooms();
render::Figure temporal_game_dsp();

}  // namespace ta::figures
