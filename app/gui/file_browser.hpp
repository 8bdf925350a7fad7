#pragma once
// A small modal file browser on std::filesystem: folders first, files filtered by extension,
// a name field for saving. Errors (unreadable folders) are shown in it, never thrown.
#include <functional>
#include <string>
#include <vector>

namespace ta::app {

class FileBrowser {
 public:
  enum class Mode { OpenFile, SaveFile, ChooseFolder };
  // Opens the dialog; on OK, done(path) runs (and may return an error to show).
  void open(const std::string& title, Mode mode, std::vector<std::string> extensions, std::function<std::string(const std::string&)> done,
            const std::string& name = "");
  // Call every frame.
  void draw();
  bool is_open() const { return open_; }
  // The folder shown (typed or entered), and what the dialog says of it.
  void go_to(const std::string& folder) {
    folder_ = folder;
    list();
  }
  const std::string& error() const { return error_; }
  const std::string& note() const { return note_; }

 private:
  void list();
  std::string title_;
  Mode mode_ = Mode::OpenFile;
  std::vector<std::string> extensions_;
  std::function<std::string(const std::string&)> done_;
  std::string folder_, name_, error_, note_;
  std::vector<std::pair<std::string, bool>> entries_;  // name, is folder
  bool open_ = false, popup_ = false;
};

}  // namespace ta::app
