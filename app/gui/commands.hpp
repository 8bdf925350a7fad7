#pragma once
// What the panels and menus ask for. A panel reads its document's content and its own state
// while it draws and never changes the content or starts a job; its requests queue here and are
// applied after every panel has drawn, at one sync point (as MuJoCo's viewer does). One family:
// each command names what it acts on; App applies the window's own, the document the rest (a
// document ignores what is not of its kind).
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "game/game_env.hpp"
#include "learn/learning.hpp"
#include "map_editing.hpp"
#include "views.hpp"
#include "world.hpp"

namespace ta::app::cmd {

// --- learning the base tasks: a map's EVFs (by a learner) or one of the game's networks
struct Train { std::optional<LearnerKind> learner; bool paused = false; };  // nullopt: the learner chosen in Base tasks
struct TrainNetwork { std::string task; long steps; std::uint64_t seed; };
struct RestoreShipped { std::string task; };  // the game: the shipped network of a task back in the set
struct StepTraining {};  // one chunk while paused (or a paused start)
struct PauseTraining {};
struct ResumeTraining {};
struct CancelTraining {};
struct SetSpeed { int index; };
// --- the expression and what the views show
struct Compose { std::string text; bool to_history = true; std::string notice = ""; };
struct SelectView { View view; };
struct SelectGameView { GameView view; };
struct SetPicked { GoalSet goals; };           // goals picked on a map view
struct ToggleObject { std::size_t object; };   // an object of the game picked on its board
struct AddStart { Cell cell; };                // a trajectory start
struct ResetStarts {};
struct TogglePlay {};                          // the trajectories' Play / Pause (Space)
// --- a map's analyses
struct CheckLaws {};
struct RunExperiment { std::string name; int runs; };
struct CancelAnalysis {};
// --- the domain: a map and its edits, the game's setting and layout
struct OpenShipped { std::string name; };
struct ApplySettings { WorldSettings settings; };
struct SetTool { EditTool tool; std::size_t base = 0; };
struct AddTask { std::string name; };
struct RemoveTask { std::size_t index; };
struct UseGenerators {};
struct EditCell { Cell cell; bool drag; };  // what the current tool does to a cell of the map view
struct Undo {};
struct Redo {};
struct OpenGame { game::Setting setting; };
struct CloseGame {};
struct NewLayout {};
// --- the window
enum class Dialog { Open, SaveModels, LoadModels, Export, SaveMap, ExportEvf, ExportAnimation, LoadNetwork };
struct OpenDialog { Dialog dialog; };
struct ResetLayout {};
struct ShowHelp { bool shown; };
struct Present { bool on; };             // presentation mode (View > Present, F5; Esc leaves)
struct PresentStep { int delta; };       // a presenter's clicker: the next (+1) or previous (-1) step
struct Quit {};

}  // namespace ta::app::cmd

namespace ta::app {

using Command = std::variant<cmd::Train, cmd::TrainNetwork, cmd::RestoreShipped, cmd::StepTraining, cmd::PauseTraining, cmd::ResumeTraining, cmd::CancelTraining, cmd::SetSpeed,
                             cmd::Compose, cmd::SelectView, cmd::SelectGameView, cmd::SetPicked, cmd::ToggleObject, cmd::AddStart, cmd::ResetStarts, cmd::TogglePlay,
                             cmd::CheckLaws, cmd::RunExperiment, cmd::CancelAnalysis, cmd::OpenShipped, cmd::ApplySettings, cmd::SetTool, cmd::AddTask,
                             cmd::RemoveTask, cmd::UseGenerators, cmd::EditCell, cmd::Undo, cmd::Redo, cmd::OpenGame, cmd::CloseGame, cmd::NewLayout,
                             cmd::OpenDialog, cmd::ResetLayout, cmd::ShowHelp, cmd::Present, cmd::PresentStep, cmd::Quit>;

class Commands {
 public:
  void push(Command c) { queue_.push_back(std::move(c)); }
  std::vector<Command> take() { return std::exchange(queue_, {}); }

 private:
  std::vector<Command> queue_;
};

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace ta::app
