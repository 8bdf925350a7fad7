#pragma once
// Where the file dialogs start: the folder last used (kept in a small file beside the layout,
// so the next launch starts there too), else the home folder; never the working directory,
// which is often the source tree.
#include <string>

namespace ta::app {

class DocumentsFolder {
 public:
  // memory: the file that keeps the last folder between launches ("": nothing is kept)
  explicit DocumentsFolder(std::string memory = "");
  const std::string& folder() const { return folder_; }
  // A dialog did its work in `folder`: the next one starts there.
  void used(const std::string& folder);

 private:
  std::string memory_, folder_;
};

}  // namespace ta::app
