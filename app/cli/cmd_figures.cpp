// figures: the canonical thesis figures, built by figures/ and written as PNG through OSMesa.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "canonical.hpp"
#include "support/asset_dir.hpp"
#include "io/npz.hpp"
#include "figure_output.hpp"
#include "offscreen.hpp"

namespace ta::cli {

std::string font_path() { return asset_dir() + "/fonts/DejaVuSans.ttf"; }

void write_png(render::OffscreenRenderer& r, const std::string& path, const render::Figure& f) {
  const float scale = r.style().scale;
  const render::Image img = r.render(static_cast<int>(static_cast<float>(f.width) * scale), static_cast<int>(static_cast<float>(f.height) * scale), f.draw);
  io::write_file_atomically(path, render::encode_png(img));
}

std::size_t render_all_figures_for_bench() {
  const auto& figures = figures::canonical_figures();
  render::OffscreenRenderer r(font_path(), 1.0f);
  std::size_t bytes = 0;
  for (const auto& c : figures) {
    const render::Figure f = c.build();
    bytes += render::encode_png(r.render(f.width, f.height, f.draw)).size();
  }
  return bytes > 0 ? figures.size() : 0;
}

void register_figures(CLI::App& app, std::function<int()>& run) {
  struct Args {
    std::string out;
    std::vector<std::string> only;
    float scale = 1.0f;
    bool list = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("figures", "render the canonical thesis figures to DIR/NAME.png (headless, OSMesa)");
  cmd->add_option("--out", args->out, "the output folder");
  cmd->add_option("--only", args->only, "render only these figures");
  cmd->add_option("--scale", args->scale, "size multiplier (fonts, lines and pixels)")->check(CLI::Range(0.5f, 4.0f))->capture_default_str();
  cmd->add_flag("--list", args->list, "list the figures with what they show");
  cmd->callback([&run, args] {
    run = [args] {
      const auto start = std::chrono::steady_clock::now();
      const auto& figures = figures::canonical_figures();
      if (args->list) {
        for (const auto& f : figures) std::cout << f.name << "\t" << f.caption << "\n";
        return kOk;
      }
      if (args->out.empty()) throw UsageError("figures needs --out DIR (or --list)");
      for (const auto& name : args->only) {
        if (!figures::find_canonical(name)) {
          std::string names;
          for (const auto& f : figures) names += (names.empty() ? "" : ", ") + f.name;
          throw UsageError("unknown figure '" + name + "'; figures: " + names);
        }
      }
      std::filesystem::create_directories(args->out);
      render::OffscreenRenderer r(font_path(), args->scale);
      int count = 0;
      for (const auto& c : figures) {
        if (!args->only.empty() && std::find(args->only.begin(), args->only.end(), c.name) == args->only.end()) continue;
        const std::string path = args->out + "/" + c.name + ".png";
        write_png(r, path, c.build());
        std::cerr << "wrote " << path << "\n";
        ++count;
      }
      std::cerr << count << " figures in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
      return kOk;
    };
  });
}

}  // namespace ta::cli
