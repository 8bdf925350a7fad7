#include "documents_folder.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "support/file_access.hpp"

namespace fs = std::filesystem;

namespace ta::app {
namespace {

bool is_folder(const std::string& p) {
  std::error_code ec;
  return !p.empty() && fs::is_directory(p, ec);
}

std::string home_folder() {
  if (const char* h = std::getenv("HOME"); h && is_folder(h)) return h;
  std::error_code ec;
  return fs::temp_directory_path(ec).string();  // no home: still not the working directory
}

}  // namespace

DocumentsFolder::DocumentsFolder(std::string memory) : memory_(std::move(memory)) {
  std::string last;
  if (!memory_.empty()) {
    std::ifstream in(memory_);
    std::getline(in, last);  // one line; a folder that is gone or unreadable is ignored
  }
  folder_ = is_folder(last) ? last : home_folder();
}

void DocumentsFolder::used(const std::string& folder) {
  if (!is_folder(folder) || folder == folder_) return;
  folder_ = folder;
  if (memory_.empty()) return;
  try {
    const std::string line = folder_ + "\n";
    write_file_atomically(memory_, std::vector<std::uint8_t>(line.begin(), line.end()));
  } catch (const std::exception&) {
    // remembering is a convenience: a read-only config folder costs only the next launch's start
  }
}

}  // namespace ta::app
