#pragma once
// What every subcommand shares: the map options, exit codes and error reporting.
#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "problem/grid_map.hpp"
#include "problem/task.hpp"

namespace ta {
enum class LearnerKind;  // learn/learning.hpp
}
namespace ta::io {
struct ModelSet;  // io/model_set.hpp
}

namespace ta::cli {

enum Exit : int { kOk = 0, kRuntimeFailure = 1, kUsage = 2 };

// An input or usage problem (exit 2) that is not a map or expression error.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Saved models that compose together (io::load_model_set); a file's problem is a UsageError.
io::ModelSet load_models(const std::vector<std::string>& files);

// Progress of long work on stderr: silent for its first 2 seconds, then a line at most every
// 5 seconds, "WHAT: DONE of TOTAL, S s".
class StderrProgress {
 public:
  explicit StderrProgress(std::string what);
  void operator()(std::size_t done, std::size_t total);

 private:
  std::string what_;
  std::chrono::steady_clock::time_point start_, last_;
};

// --map NAME | --map-file PATH, exactly one when required.
struct MapOptions {
  std::string name;
  std::string file;
  void add_to(CLI::App& cmd, bool required);
  bool given() const { return !name.empty() || !file.empty(); }
  GridMap load() const;
};

// --class dsp|discounted
void add_class_option(CLI::App& cmd, std::string& value);
TaskClass class_from(const std::string& value);

// --threads N for the networks: 1 to the machine's hardware threads (more would only wait on each
// other: 64 threads on 2 cores ran 50 steps in over a minute), refused with that bound named.
CLI::Option* add_threads_option(CLI::App& cmd, int& value, const std::string& help);

// Runs a subcommand body, turning exceptions into messages on stderr and exit codes.
int guarded(const std::function<int()>& body);

// Registrations, one per subcommand file.
// --learner's value as a learner kind; throws UsageError naming the learners.
LearnerKind learner_from(const std::string& value);

void register_verify(CLI::App& app, std::function<int()>& run);
void register_table(CLI::App& app, std::function<int()>& run);
void register_parse(CLI::App& app, std::function<int()>& run);
void register_bench(CLI::App& app, std::function<int()>& run);
void register_demo(CLI::App& app, std::function<int()>& run);
void register_experiment(CLI::App& app, std::function<int()>& run);
void register_learn(CLI::App& app, std::function<int()>& run);
void register_compose(CLI::App& app, std::function<int()>& run);
void register_figures(CLI::App& app, std::function<int()>& run);
void register_render(CLI::App& app, std::function<int()>& run);
void register_game(CLI::App& app, std::function<int()>& run);
void register_dqn(CLI::App& app, std::function<int()>& run);
void register_temporal(CLI::App& app, std::function<int()>& run);

}  // namespace ta::cli
