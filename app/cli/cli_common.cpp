#include "cli_common.hpp"

#include <algorithm>
#include <iostream>
#include <thread>

#include "io/model_set.hpp"
#include "support/file_access.hpp"
#include "problem/map_catalog.hpp"
#include "algebra/task_expr.hpp"

namespace ta::cli {

void MapOptions::add_to(CLI::App& cmd, bool required) {
  auto* by_name = cmd.add_option("--map", name, "a shipped map: " + [] {
    std::string s;
    for (const auto& n : shipped_map_names()) s += (s.empty() ? "" : ", ") + n;
    return s;
  }());
  auto* by_file = cmd.add_option("--map-file", file, "a map file in the taskalgebra map format");
  by_name->excludes(by_file);
  by_file->excludes(by_name);
  if (required) {
    auto* group = cmd.add_option_group("map", "the map");
    group->add_option(by_name);
    group->add_option(by_file);
    group->require_option(1);
  }
}

GridMap MapOptions::load() const {
  if (!file.empty()) return load_map_file(file);
  return load_shipped_map(name);
}

CLI::Option* add_threads_option(CLI::App& cmd, int& value, const std::string& help) {
  const int most = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // the help names no number: the generated CLI reference is the same on every machine
  return cmd.add_option("--threads", value, help + "; at most the machine's hardware threads")
      ->check(CLI::Validator(
          [most](std::string& text) -> std::string {
            int n = 0;
            if (!CLI::detail::lexical_cast(text, n) || n < 1) return "--threads takes a whole number from 1";
            if (n > most)
              return text + " is more than this machine's " + std::to_string(most) + " hardware threads (more only wait on each other)";
            return "";
          },
          "1..hardware threads"));
}

void add_class_option(CLI::App& cmd, std::string& value) {
  cmd.add_option("--class", value, "task class: dsp (deterministic shortest path) or discounted")
      ->check(CLI::IsMember({"dsp", "discounted"}))
      ->capture_default_str();
}

TaskClass class_from(const std::string& value) {
  auto c = parse_class(value);
  if (!c) throw UsageError("unknown task class '" + value + "'; expected dsp or discounted");
  return *c;
}

StderrProgress::StderrProgress(std::string what) : what_(std::move(what)), start_(std::chrono::steady_clock::now()), last_(start_) {}

void StderrProgress::operator()(std::size_t done, std::size_t total) {
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(2) || (last_ != start_ && now - last_ < std::chrono::seconds(5))) return;
  last_ = now;
  std::cerr << what_ << ": " << done << " of " << total << ", " << static_cast<long>(std::chrono::duration<double>(now - start_).count()) << " s\n";
}

int guarded(const std::function<int()>& body) {
  auto report = [](const std::exception& e, int code) {
    std::cerr << "error: " << shown_error(e) << "\n";
    return code;
  };
  try {
    return body();
  } catch (const MapError& e) {
    return report(e, kUsage);
  } catch (const ExprError& e) {
    return report(e, kUsage);
  } catch (const UsageError& e) {
    return report(e, kUsage);
  } catch (const std::invalid_argument& e) {
    return report(e, kUsage);
  } catch (const std::exception& e) {
    return report(e, kRuntimeFailure);
  }
}

io::ModelSet load_models(const std::vector<std::string>& files) {
  try {
    return io::load_model_set(files);
  } catch (const io::ModelFileError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace ta::cli
