// game: the object-collection game's pictures, as the networks see them.
#include <iostream>

#include "output_options.hpp"
#include "game/board.hpp"
#include "cli_common.hpp"
#include "game_args.hpp"
#include "game/game_env.hpp"
#include "io/npz.hpp"
#include "game/sprites.hpp"

namespace ta::cli {
namespace {

struct ObserveArgs {
  std::string setting = "dsp", state, goal, out;
  std::uint64_t seed = 1;
  int size = 84;
};

// The picture: the board with the player at --state (the fixed layout, or relaxed's seeded
// random one), or --goal's goal image.
game::Frame observation(const ObserveArgs& a) {
  const auto setting = setting_from(a.setting);
  if (!a.goal.empty()) {
    const auto object = game::parse_object(a.goal);
    if (!object) throw UsageError("unknown object '" + a.goal + "'; objects: " + game::object_names());
    return game::render_goal(*object, a.size);
  }
  Rng rng(a.seed);
  game::Layout layout = setting == game::Setting::Relaxed ? game::random_layout(rng) : game::fixed_layout();
  layout.player = parse_cell(a.state);
  game::ObjectMask all;
  all.fill(true);
  return game::render_board(layout, all, a.size);
}

}  // namespace

void register_game(CLI::App& app, std::function<int()>& run) {
  auto* game = app.add_subcommand("game", "the object-collection game (thesis 4.4.2): its observations and goal images");
  game->require_subcommand(1);
  auto args = std::make_shared<ObserveArgs>();
  auto* observe = game->add_subcommand("observe", "an observation as a uint8 H x W x 3 .npy (numpy's image layout)");
  observe->add_option("--setting", args->setting, "dsp, discounted or relaxed")->capture_default_str();
  auto* state = observe->add_option("--state", args->state, "the player's cell 'row,col' on the board (the fixed layout; relaxed: --seed's random layout)");
  auto* goal = observe->add_option("--goal", args->goal, "an object's goal image: " + game::object_names());
  state->excludes(goal);
  observe->add_option("--seed", args->seed, "relaxed: the seed of the random layout")->capture_default_str();
  observe->add_option("--size", args->size, "image width and height in pixels")->check(CLI::Range(10, 1024))->capture_default_str();
  observe->add_option("--out", args->out, "the .npy file to write")->required()->check(options::output_file());
  observe->callback([&run, args] {
    run = [args] {
      if (args->state.empty() == args->goal.empty()) throw UsageError("game observe needs --state R,C or --goal OBJECT");
      const game::Frame f = observation(*args);
      const auto h = static_cast<std::size_t>(f.height), w = static_cast<std::size_t>(f.width);
      io::write_file_atomically(args->out, io::encode_npy(io::NpyArray::u1({h, w, 3}, f.rgb)));
      std::cerr << "wrote " << args->out << " (" << h << " x " << w << " x 3, uint8)\n";
      return kOk;
    };
  });
}

}  // namespace ta::cli
