#pragma once
// What the panels ask for. A panel reads the session and its own state while it draws and never
// changes the document or starts a job; its requests queue here and the app applies them after
// every panel has drawn, at one sync point (as MuJoCo's viewer does).
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "game_env.hpp"
#include "learning.hpp"
#include "session.hpp"
#include "views.hpp"
#include "world.hpp"

namespace ta::app::cmd {

struct Train { std::optional<LearnerKind> learner; bool paused = false; };  // nullopt: the learner chosen in Base tasks
struct StepTraining {};  // one chunk while paused (or a paused start)
struct PauseTraining {};
struct ResumeTraining {};
struct CancelTraining {};
struct SetSpeed { int index; };
struct Compose { std::string text; bool to_history = true; std::string notice = ""; };
struct SelectView { View view; };
struct CheckLaws {};
struct RunExperiment { std::string name; int runs; };
struct CancelAnalysis {};
struct OpenShipped { std::string name; };
struct ApplySettings { WorldSettings settings; };
struct SetTool { EditTool tool; std::size_t base = 0; };
struct AddTask { std::string name; };
struct RemoveTask { std::size_t index; };
struct UseGenerators {};
struct EditCell { Cell cell; bool drag; };  // what the current tool does to a cell of the map view
struct SetPicked { GoalSet goals; };
enum class Dialog { Open, SaveModels, LoadModels, Export, SaveMap, ExportEvf, ExportAnimation, LoadNetwork };
struct OpenDialog { Dialog dialog; };
struct Undo {};
struct Redo {};
struct ResetLayout {};
struct ShowHelp { bool shown; };
struct Quit {};
// the object game
struct OpenGame { game::Setting setting; };
struct CloseGame {};
struct GameCompose { std::string text; };
struct GameToggleObject { std::size_t object; };
struct GameNewLayout {};
struct GameAddStart { Cell cell; };
struct GameResetStarts {};
struct GameTrain { std::string task; long steps; std::uint64_t seed; };
enum class GameTraining { Pause, Resume, Cancel };
struct GameTrainingControl { GameTraining what; };

}  // namespace ta::app::cmd

namespace ta::app {

using Command = std::variant<cmd::Train, cmd::StepTraining, cmd::PauseTraining, cmd::ResumeTraining, cmd::CancelTraining, cmd::SetSpeed,
                             cmd::Compose, cmd::SelectView, cmd::CheckLaws, cmd::RunExperiment, cmd::CancelAnalysis, cmd::OpenShipped, cmd::ApplySettings,
                             cmd::SetTool, cmd::AddTask, cmd::RemoveTask, cmd::UseGenerators, cmd::EditCell, cmd::SetPicked, cmd::OpenDialog, cmd::Undo,
                             cmd::Redo, cmd::ResetLayout, cmd::ShowHelp, cmd::Quit, cmd::OpenGame, cmd::CloseGame, cmd::GameCompose,
                             cmd::GameToggleObject, cmd::GameNewLayout, cmd::GameAddStart, cmd::GameResetStarts, cmd::GameTrain, cmd::GameTrainingControl>;

class Commands {
 public:
  void push(Command c) { queue_.push_back(std::move(c)); }
  std::vector<Command> take() { return std::exchange(queue_, {}); }

 private:
  std::vector<Command> queue_;
};

}  // namespace ta::app
