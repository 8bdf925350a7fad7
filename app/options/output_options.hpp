#pragma once
// Output options, in the CLI and the app alike: each file a command will write is checked when
// the command line is read (as every write checks it again), so a bad name is refused before
// minutes of work, never after them, and an empty name is an error, not "nothing written".
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "support/file_access.hpp"

namespace ta::options {

// A file to write: check_output_path's refusal as the option's error.
inline CLI::Validator output_file() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        try {
          check_output_path(path);
          return "";
        } catch (const FileError& e) {
          return e.what();
        }
      },
      "FILE");
}

// A file to write with a given extension (".png"): a name without one that names nothing yet
// gets it; any other name must end in it (x.npz is not turned into x.npz.png, nor /dev/full into
// /dev/full.png).
inline CLI::Validator output_file_ending(const std::string& extension) {
  return CLI::Validator(
      [extension](std::string& path) -> std::string {
        std::error_code ec;
        const std::filesystem::path p(path);
        if (!path.empty() && p.extension().empty() && !std::filesystem::exists(std::filesystem::symlink_status(p, ec))) path += extension;
        if (const std::string why = output_file()(path); !why.empty()) return why;
        if (std::filesystem::path(path).extension() != extension) return path + ": not a " + extension + " file name";
        return "";
      },
      "FILE" + extension);
}

}  // namespace ta::options
