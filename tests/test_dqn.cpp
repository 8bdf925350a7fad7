// Saved game networks, networks read as EVF tables, policies scored against the oracle, and the
// extended DQN learner's determinism and goal buffer; how much of a network is alive;
// the relaxed game's random and fixed-direction baselines; the relaxed all-move targets and near draws.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "dqn/dqn_eval.hpp"
#include "game/game_oracle.hpp"
#include "dqn/extended_dqn.hpp"
#include "io/network_file.hpp"
#include "dqn/network_probe.hpp"
#include "io/npz.hpp"
#include "game/objects.hpp"
#include "nn/threads.hpp"

using namespace ta;

namespace {

nn::Network<float> random_network(std::uint64_t seed) {
  nn::Network<float> net(nn::compact_architecture(5));
  Rng rng(seed);
  net.init(rng);
  return net;
}

std::string temp_path(const std::string& name) { return (std::filesystem::temp_directory_path() / ("taskalgebra-test-" + name)).string(); }

// Rewrites one entry of a saved network.
void rewrite(const std::string& path, const std::function<void(io::NpzArchive&)>& edit) {
  io::NpzArchive a = io::decode_npz(io::read_file(path));
  edit(a);
  io::write_file_atomically(path, io::encode_npz(a));
}

}  // namespace

TEST_CASE("a saved network loads back with the same architecture, weights, meta and outputs") {
  nn::Network<float> net = random_network(4);
  const std::string path = temp_path("net.npz");
  io::save_network(path, net, {"dsp", "Blue", "dqn", 4, 1234, {{1000, 0.5}, {2000, 1.0}}, 0.95, -2.0, "taskalgebra-cli dqn train --task Blue"});
  io::SavedNetwork back = io::load_network(path);
  CHECK(back.network.architecture() == net.architecture());
  CHECK(back.meta.task == "Blue");
  CHECK(back.meta.gamma == 0.95);
  CHECK(back.meta.wrong_goal_reward == -2.0);
  CHECK(back.meta.command == "taskalgebra-cli dqn train --task Blue");
  CHECK(back.meta.steps == 1234);
  CHECK(back.meta.log.size() == 2);
  CHECK(back.meta.goals == std::vector<bool>(6, true));
  io::NetworkMeta some{"relaxed", "Blue", "dqn", 4, 10, {}, 0.95, -2.0, ""};
  some.goals = {false, false, false, false, true, false};
  io::save_network(path, net, some);
  CHECK(io::load_network(path).meta.goals == some.goals);
  some.goals.assign(6, false);  // a training that never reached an object
  io::save_network(path, net, some);
  CHECK(io::load_network(path).meta.goals == some.goals);
  const auto a = net.parameters();
  const auto b = back.network.parameters();
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i]->value.data == b[i]->value.data);
  const dqn::GameInputs inputs(net.architecture().input[1]);
  const Evf x = dqn::network_evf(net, inputs), y = dqn::network_evf(back.network, inputs);
  CHECK(x.q == y.q);
  CHECK(x.states == 58);
  CHECK(x.goals == 6);
  std::filesystem::remove(path);
}

TEST_CASE("a broken network file is refused with the problem named") {
  const std::string path = temp_path("broken.npz");
  auto expect_refused = [&](const std::function<void(io::NpzArchive&)>& edit, const std::string& words) {
    io::save_network(path, random_network(5), {"dsp", "Blue", "dqn", 5, 0, {}, {}, {}, {}});
    rewrite(path, edit);
    try {
      (void)io::load_network(path);
      FAIL("loaded a broken file: " << words);
    } catch (const io::NetworkFileError& e) {
      CHECK_MESSAGE(std::string(e.what()).find(words) != std::string::npos, std::string(e.what()));
    }
  };
  expect_refused([](io::NpzArchive& a) { a.erase("conv2.weight"); }, "no tensor 'conv2.weight'");
  expect_refused([](io::NpzArchive& a) { a["conv1.bias"] = io::NpyArray::f4({3}, {0, 0, 0}); }, "wrong shape");
  expect_refused([](io::NpzArchive& a) {
    std::vector<float> v = a["linear2.bias"].as_f4();
    v[0] = std::nanf("");
    a["linear2.bias"] = io::NpyArray::f4({v.size()}, v);
  }, "NaN");
  expect_refused([](io::NpzArchive& a) { a["extra"] = io::NpyArray::f4({1}, {1}); }, "unexpected entry 'extra'");
  expect_refused([](io::NpzArchive& a) { a["conv1.weight"] = io::NpyArray::f8({32, 6, 4, 4}, std::vector<double>(32 * 6 * 16)); }, "float32");
  expect_refused([](io::NpzArchive& a) {
    std::string m = a["meta"].as_unicode();
    m.replace(m.find("\"relu\""), 6, "\"tanh\"");
    a["meta"] = io::NpyArray::unicode(m);
  }, "unknown type 'tanh'");
  expect_refused([](io::NpzArchive& a) { a["meta"] = io::NpyArray::unicode("{\"format_version\": 9}"); }, "format_version");
  expect_refused([](io::NpzArchive& a) { a.erase("meta"); }, "no 'meta'");
  expect_refused([](io::NpzArchive& a) {  // a hostile architecture: refused before 4 G weights are allocated
    std::string m = a["meta"].as_unicode();
    const std::string small = "\"in\":1600,\"out\":256";
    m.replace(m.find(small), small.size(), "\"in\":65536,\"out\":65536");
    a["meta"] = io::NpyArray::unicode(m);
  }, "more than the limit of 50000000");
  auto meta_edit = [](std::string from, std::string to) {
    return [=](io::NpzArchive& a) {
      std::string m = a["meta"].as_unicode();
      m.replace(m.find(from), from.size(), to);
      a["meta"] = io::NpyArray::unicode(m);
    };
  };
  expect_refused(meta_edit("\"task\":\"Blue\"", "\"task\":\"Blue & Red\""), "the meta's task does not parse");
  expect_refused(meta_edit("\"setting\":\"dsp\"", "\"setting\":\"chess\""), "unknown setting 'chess'");
  expect_refused(meta_edit("\"learner\":\"dqn\"", "\"learner\":\"dqn\",\"values\":{\"gamma\":2,\"wrong_goal_reward\":-2}"), "gamma in (0, 1]");
  expect_refused(meta_edit("\"goals\":[\"purple-square\"", "\"goals\":[\"red-square\""), "not an object");
  expect_refused(meta_edit("\"goals\":[\"purple-square\"", "\"goals\":[\"blue-circle\""), "lists blue-circle twice");
  // layers that do not chain: refused with the layer named (this aborted with a double free in
  // GCC builds, whose aggregate initialiser destroyed a member twice when the network threw)
  expect_refused(meta_edit("\"in\":1600,\"out\":256", "\"in\":784,\"out\":256"), "meta 'architecture': layer 5 (linear linear1) does not take what the layer before gives, (1, 1600)");
  expect_refused(meta_edit("\"kernel\":4", "\"kernel\":64"), "smaller than the kernel");
  // nesting that would overflow nlohmann's recursive dump and copies, refused before it is built
  expect_refused(meta_edit("\"goals\":[", "\"deep\":" + std::string(100000, '[') + std::string(100000, ']') + ",\"goals\":["), "nested more than 16 deep");
  expect_refused(meta_edit("\"goals\":[\"purple-square\"", "\"goals\":[[[\"purple-square\"]]"), "'goals' holds a array, not an object");
  // a picture's cost bounded on load, before any tensor is read: a 1x1 convolution on a 1000 x 1000
  // input (60 MB of input, patches and outputs a picture), and one of 16 x 16 kernels to 4096 channels
  const std::string one_layer = "\"architecture\":[{\"name\":\"conv1\",\"type\":\"conv2d\",\"in\":6,\"out\":OUT,\"kernel\":K,\"stride\":K,\"padding\":0},{\"type\":\"flatten\"}]";
  auto architecture_edit = [&](const std::string& size, int out, int kernel) {
    return [=](io::NpzArchive& a) {
      std::string m = a["meta"].as_unicode();
      const std::string input = "\"height\":40,\"width\":40";
      m.replace(m.find(input), input.size(), "\"height\":" + size + ",\"width\":" + size);
      const std::size_t from = m.find("\"architecture\":["), to = m.find("]", m.find("linear4")) + 1;
      std::string layer = one_layer;
      layer.replace(layer.find("OUT"), 3, std::to_string(out));
      layer.replace(layer.find("K"), 1, std::to_string(kernel));
      layer.replace(layer.find("K"), 1, std::to_string(kernel));
      m.replace(from, to - from, layer);
      a["meta"] = io::NpyArray::unicode(m);
    };
  };
  expect_refused(architecture_edit("1000", 1, 1), "60 MB of activations a picture, more than the limit of 16 MB");
  expect_refused(architecture_edit("400", 4096, 16), "3933 M multiply-adds a picture, more than the limit of 100 M");
  std::filesystem::remove(path);
}

TEST_CASE("the oracle's greedy policy scores optimal from every start; a fixed action does not") {
  const game::GameOracle oracle(game::Setting::Dsp);
  const GoalSet blue = game::desired_objects(game::parse_game_task("Blue"));
  const dqn::PolicyScore best = dqn::score_policy(oracle, blue, oracle.evf(blue).greedy_policy());
  CHECK(best.starts == 58);
  CHECK(best.optimal_fraction() == 1.0);
  CHECK(std::abs(best.mean_return_gap) < 1e-12);
  const dqn::PolicyScore up = dqn::score_policy(oracle, blue, std::vector<int>(58, 0));
  CHECK(up.optimal_starts == 0);
  CHECK(up.mean_return_gap > 1.0);
  const auto errors = dqn::evf_errors(oracle.evf(blue), oracle.evf(blue));
  CHECK(*std::max_element(errors.begin(), errors.end()) == 0.0);
}

TEST_CASE("extended DQN: the same seed gives the same weights bit for bit; the goal buffer holds the objects reached") {
  const GoalSet blue = game::desired_objects(game::parse_game_task("Blue"));
  dqn::DqnOptions opt;
  opt.learning_starts = 100;
  opt.target_every = 100;
  auto run = [&](std::uint64_t seed, int threads = 1) {
    opt.seed = seed;
    nn::set_threads(threads);
    auto l = std::make_unique<dqn::ExtendedDqn>(game::Setting::Dsp, blue, nn::compact_architecture(5), opt);
    l->step(400);
    nn::set_threads(1);
    return l;
  };
  const auto a = run(3), b = run(3), c = run(4), two = run(3, 2), two_again = run(3, 2);
  CHECK(a->progress().steps == 400);
  CHECK(a->progress().updates == 301);
  CHECK(a->progress().episodes > 0);
  const auto pa = a->network().parameters(), pb = b->network().parameters(), pc = c->network().parameters();
  bool same = true, differs = false;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    same = same && pa[i]->value.data == pb[i]->value.data;
    differs = differs || pa[i]->value.data != pc[i]->value.data;
  }
  CHECK(same);
  CHECK(differs);
  // two threads: deterministic too (the same weights from two runs)
  const auto p2 = two->network().parameters(), p2b = two_again->network().parameters();
  for (std::size_t i = 0; i < p2.size(); ++i) CHECK(p2[i]->value.data == p2b[i]->value.data);
  // a random walk of 400 steps picks up objects; the buffer has those and no others
  std::size_t seen = 0;
  for (bool s : a->goals_seen()) seen += s;
  CHECK(seen >= 1);
  CHECK(a->epsilon() < 1.0);
  CHECK_THROWS_AS(dqn::ExtendedDqn(game::Setting::Dsp, blue, nn::compact_architecture(4)), std::invalid_argument);  // 4 outputs, 5 actions
}

TEST_CASE("a minibatch whose activations would pass 2 GB is refused before any is allocated") {
  const nn::Network<float> thesis(nn::thesis_architecture(5));
  CHECK(dqn::minibatch_bytes(thesis, 4096) > dqn::kMaxMinibatchBytes);
  CHECK(dqn::minibatch_bytes(thesis, 32) < dqn::kMaxMinibatchBytes / 20);
  dqn::DqnOptions opt;
  opt.batch = 4096;
  CHECK_THROWS_WITH_AS(dqn::ExtendedDqn(game::Setting::Dsp, game::desired_objects(game::parse_game_task("Blue")), nn::thesis_architecture(5), opt), doctest::Contains("needs more memory than the limit"), std::invalid_argument);
}

TEST_CASE("hidden_activity: the share of the last hidden layer's units on; none when its biases shut them") {
  nn::Network<float> net = random_network(3);
  const dqn::GameInputs inputs(net.architecture().input.at(1));
  const double fresh = dqn::hidden_activity(net, inputs, game::Setting::Dsp);
  CHECK(fresh > 0.2);  // He initialisation, zero biases: about half on
  CHECK(fresh < 0.8);
  CHECK(dqn::hidden_activity(net, inputs, game::Setting::Relaxed) > 0.2);
  auto params = net.parameters();
  for (float& b : params[params.size() - 3]->value.data) b = -1e6f;  // linear1's biases: every unit off
  CHECK(dqn::hidden_activity(net, inputs, game::Setting::Dsp) == 0.0);
  nn::Tensor<float> two = inputs.batch(2);
  inputs.write(two, 0, 7, 1);
  inputs.write(two, 1, 30, 4);
  const auto q = net.forward(two).data;
  CHECK(q == net.forward(inputs.batch(2)).data);  // the output is the last bias, whatever the input
}

TEST_CASE("relaxed baselines: a random walk and a fixed direction succeed as an independent simulation found") {
  // 20,000 episodes of a separate simulation of the rules gave: random Blue 47.7%, SUP 85.1%;
  // always UP Blue 9.2%, SUP 24.7% (the level of the relaxed networks that learned nothing)
  const GoalSet blue = game::desired_objects(game::parse_game_task("Blue")), sup(game::kObjects, true);
  Rng rng(99);
  const dqn::BatchPolicy random = [&rng](const std::vector<game::GameState>& s) {
    std::vector<int> a(s.size());
    for (int& x : a) x = static_cast<int>(rng.below(4));
    return a;
  };
  const dqn::BatchPolicy up = [](const std::vector<game::GameState>& s) { return std::vector<int>(s.size(), 0); };
  CHECK(dqn::play_relaxed(blue, random, 2000, 7).success_rate() == doctest::Approx(0.477).epsilon(0.035 / 0.477));
  CHECK(dqn::play_relaxed(sup, random, 2000, 8).success_rate() == doctest::Approx(0.851).epsilon(0.025 / 0.851));
  CHECK(dqn::play_relaxed(blue, up, 2000, 9).success_rate() == doctest::Approx(0.092).epsilon(0.02 / 0.092));
  CHECK(dqn::play_relaxed(sup, up, 2000, 10).success_rate() == doctest::Approx(0.247).epsilon(0.03 / 0.247));
}

TEST_CASE("relaxed_outcomes: the exact EVF satisfies the Bellman equation through them, on every move of random boards") {
  // Q*(s, g, a) = the move's ending reward, or r + γ max_b Q*(s', g, b) on the board it leads to
  // (an undesired object collected on the way): the one-step model the all-move targets use
  Rng rng(17);
  for (const char* task : {"Blue", "Square", "Purple | Circle", "1"}) {
    const GoalSet desired = game::desired_objects(game::parse_game_task(task));
    const RewardSpec values = dqn::ExtendedDqn(game::Setting::Relaxed, desired, nn::compact_architecture(4)).value_spec();
    int endings = 0, collections = 0;
    for (int k = 0; k < 30; ++k) {
      dqn::BoardState s{game::random_layout(rng), {}, -1};
      s.present.fill(true);
      if (k % 3 == 0) s.present[rng.below(game::kObjects)] = false;  // a board with an object already taken
      if (game::object_on(s.layout, s.present, s.layout.player) >= 0) continue;
      const std::vector<double> q = game::relaxed_evf(s.layout, s.present, desired, values);
      const std::size_t p = static_cast<std::size_t>(s.layout.player.row * game::kBoardSize + s.layout.player.col);
      for (std::size_t g = 0; g < game::kObjects; ++g) {
        const std::vector<dqn::MoveOutcome> moves = dqn::relaxed_outcomes(s, g, desired, values);
        REQUIRE(moves.size() == 4);
        for (std::size_t a = 0; a < 4; ++a) {
          const dqn::MoveOutcome& m = moves[a];
          const double exact = q[(p * game::kObjects + g) * 4 + a];
          if (!std::isnan(m.ending)) {
            ++endings;
            CHECK(exact == doctest::Approx(m.ending).epsilon(1e-6));
            continue;
          }
          collections += m.next.present != s.present;
          const std::vector<double> qn = game::relaxed_evf(m.next.layout, m.next.present, desired, values);
          const std::size_t pn = static_cast<std::size_t>(m.next.layout.player.row * game::kBoardSize + m.next.layout.player.col);
          double best = -INFINITY;
          for (std::size_t b = 0; b < 4; ++b) best = std::max(best, qn[(pn * game::kObjects + g) * 4 + b]);
          CHECK(exact == doctest::Approx(values.step_reward + values.gamma * best).epsilon(1e-9));
        }
      }
    }
    CHECK(endings > 0);
    if (std::string(task) != "1") CHECK(collections > 0);
  }
}

TEST_CASE("near draws: the near ring holds transitions that start next to an object an episode ended at; all-move training runs") {
  const GoalSet blue = game::desired_objects(game::parse_game_task("Blue"));
  dqn::DqnOptions o = dqn::DqnOptions::cpu(game::Setting::Relaxed);
  o.epsilon_end = 1, o.learning_starts = 200, o.train_every = 8, o.batch = 8, o.near_share = 0.5, o.terminal_share = 0, o.all_moves = true;
  dqn::ExtendedDqn learner(game::Setting::Relaxed, blue, nn::compact_architecture(4), o);
  learner.step(2000);
  CHECK(learner.progress().updates == (2000 - 200) / 8 + 1);
  CHECK(!learner.progress().diverged);
  REQUIRE(!learner.near_replay().items.empty());
  for (const dqn::Transition& t : learner.near_replay().items) {
    REQUIRE(t.near_goal >= 0);
    const std::size_t g = static_cast<std::size_t>(t.near_goal);
    CHECK(blue.contains(g));  // only desired objects end an episode
    CHECK(t.now.present[g]);
    const Cell c = t.now.layout.objects[g], p = t.now.layout.player;
    CHECK(std::abs(c.row - p.row) + std::abs(c.col - p.col) == 1);
  }
  // without near_share the ring stays empty; the default path is untouched
  o.near_share = 0, o.all_moves = false;
  dqn::ExtendedDqn plain(game::Setting::Relaxed, blue, nn::compact_architecture(4), o);
  plain.step(500);
  CHECK(plain.near_replay().items.empty());
  // refused: all-move targets outside the relaxed game or with n-step returns; shares over 1
  dqn::DqnOptions bad = o;
  bad.all_moves = true;
  CHECK_THROWS_AS(dqn::ExtendedDqn(game::Setting::Dsp, blue, nn::compact_architecture(5), bad), std::invalid_argument);
  bad.n_step = 3;
  CHECK_THROWS_AS(dqn::ExtendedDqn(game::Setting::Relaxed, blue, nn::compact_architecture(4), bad), std::invalid_argument);
  bad = o;
  bad.near_share = 0.8, bad.terminal_share = 0.25;
  CHECK_THROWS_AS(dqn::ExtendedDqn(game::Setting::Relaxed, blue, nn::compact_architecture(4), bad), std::invalid_argument);
}

TEST_CASE("the replay ring keeps the last `capacity` transitions, overwriting the oldest first") {
  dqn::Ring ring;
  auto with_action = [](int a) {
    dqn::Transition t{};
    t.action = static_cast<std::uint8_t>(a);
    return t;
  };
  for (int a = 0; a < 5; ++a) ring.add(with_action(a), 3);
  REQUIRE(ring.items.size() == 3);
  // 0, 1, 2 filled it; 3 and 4 replaced 0 and 1
  CHECK(ring.items[0].action == 3);
  CHECK(ring.items[1].action == 4);
  CHECK(ring.items[2].action == 2);
  CHECK(ring.next == 2);
}
