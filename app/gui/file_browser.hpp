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
  // Opens the dialog in `folder` (the working directory when empty); on OK, done(path) runs (and
  // may return an error to show).
  void open(const std::string& title, Mode mode, std::vector<std::string> extensions, std::function<std::string(const std::string&)> done,
            const std::string& name = "", const std::string& folder = "");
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
  const std::string& folder() const { return folder_; }
  // What OK (Save, Open, Choose) does: runs the action; true when it succeeded and the dialog closes.
  bool confirm();
  // The "new folder" field: creates it inside the folder shown and shows it.
  void create_folder(const std::string& name) {
    new_folder_ = name;
    make_folder();
  }

 private:
  void list();
  void make_folder();  // new_folder_ inside folder_, then shown
  void folder_rows();  // the folder field with Up, and the new-folder field
  std::string title_;
  Mode mode_ = Mode::OpenFile;
  std::vector<std::string> extensions_;
  std::function<std::string(const std::string&)> done_;
  std::string folder_, name_, error_, note_, new_folder_;
  std::vector<std::pair<std::string, bool>> entries_;  // name, is folder
  bool open_ = false, popup_ = false;
};

}  // namespace ta::app
