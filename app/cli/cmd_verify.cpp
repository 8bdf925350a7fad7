// verify: zero-shot composition of exact generator EVFs against directly solved EVFs.
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "evf/verify.hpp"

namespace ta::cli {

void register_verify(CLI::App& app, std::function<int()>& run) {
  struct Args {
    MapOptions map;
    std::string task_class = "dsp";
    bool json = false;
    std::uint64_t seed = 1;
    std::size_t sample = 256;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("verify",
      "compose the exact EVFs of the generators into every task they generate (all 2^|G| when |G| <= 10, "
      "else a seeded sample of 256 plus the bounds and generators), solve each task directly, and compare. "
      "Exit 0 iff max_abs_error <= 1e-9 and suboptimal_starts == 0.");
  args->map.add_to(*cmd, true);
  add_class_option(*cmd, args->task_class);
  cmd->add_flag("--json", args->json, "one line of JSON");
  cmd->add_option("--seed", args->seed, "seed of the task sample (maps with more than 10 goals)")->capture_default_str();
  cmd->add_option("--sample", args->sample, "number of sampled tasks (maps with more than 10 goals)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))->capture_default_str();
  cmd->callback([&run, args] {
    run = [args] {
      const GridMap map = args->map.load();
      VerifyOptions opt;
      opt.task_class = class_from(args->task_class);
      opt.seed = args->seed;
      opt.sample = args->sample;
      StderrProgress progress("verify: tasks checked");
      opt.progress = [&progress](std::size_t done, std::size_t total) { progress(done, total); };
      const VerifyReport r = verify_composition(map, opt);
      if (args->json) {
        nlohmann::ordered_json j;
        j["map"] = r.map;
        j["class"] = class_name(r.task_class);
        j["goals"] = r.goals;
        j["tasks"] = r.tasks;
        j["max_abs_error"] = r.max_abs_error;
        j["suboptimal_starts"] = r.suboptimal_starts;
        j["isomorphism_max_abs_error"] = r.isomorphism_max_abs_error;
        j["sampled"] = r.sampled;
        j["generators"] = r.generators;
        j["generators_from"] = r.generators_named ? "map" : "boolean-table";
        j["diameter"] = r.diameter;
        j["rbar_min"] = r.rbar_min;
        j["worst_task"] = r.worst_task;
        std::cout << j.dump() << "\n";
      } else {
        std::cout << "map " << r.map << " (" << r.goals << " goals), class " << class_name(r.task_class)
                  << ", diameter " << r.diameter << ", rbar_min " << r.rbar_min << "\n"
                  << "generators (" << (r.generators_named ? "the map's named tasks" : "from the Boolean table") << "):";
        for (const auto& g : r.generators) std::cout << " " << g;
        std::cout << "\n" << (r.sampled ? "sampled tasks: " : "all tasks: ") << r.tasks << "\n"
                  << "max |composed - direct| = " << r.max_abs_error << " (worst: " << r.worst_task << ")\n"
                  << "max |F(H) from Q_SUP/Q_INF - direct| = " << r.isomorphism_max_abs_error << "\n"
                  << "suboptimal (task, start) pairs: " << r.suboptimal_starts << "\n"
                  << (r.passed() ? "PASS" : "FAIL") << "\n";
      }
      return r.passed() ? kOk : kRuntimeFailure;
    };
  });
}

}  // namespace ta::cli
