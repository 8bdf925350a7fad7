#include <doctest/doctest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "support/file_access.hpp"

using namespace ta;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / (std::string("taskalgebra-") + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string refusal_of_read(const std::string& path, std::size_t limit = 1000) {
  try {
    read_input_file(path, limit, "map file");
  } catch (const FileError& e) {
    return e.what();
  }
  FAIL("read " << path);
  return "";
}

std::string refusal_of_write(const std::string& path) {
  try {
    write_file_atomically(path, {1, 2, 3});
  } catch (const FileError& e) {
    return e.what();
  }
  FAIL("wrote " << path);
  return "";
}

}  // namespace

TEST_CASE("reads take regular files of a stated size only") {
  const fs::path d = fresh_dir("read");
  std::ofstream(d / "small.map") << "0123456789";
  CHECK(read_input_file((d / "small.map").string(), 10, "map file") == "0123456789");
  CHECK(refusal_of_read((d / "small.map").string(), 9).find("the map file is 10 bytes, more than the limit of 9") != std::string::npos);
  CHECK(refusal_of_read("/dev/zero").find("/dev/zero: is a device, not a regular file") != std::string::npos);
  CHECK(refusal_of_read(d.string()).find("is a directory") != std::string::npos);
  CHECK(refusal_of_read((d / "missing.map").string()).find("cannot open the map file: No such file or directory") != std::string::npos);
  CHECK(refusal_of_read("").find("no map file name given") != std::string::npos);
  REQUIRE(::mkfifo((d / "pipe").c_str(), 0600) == 0);  // would block a reader forever
  CHECK(refusal_of_read((d / "pipe").string()).find("is a FIFO") != std::string::npos);
  fs::remove_all(d);
}

TEST_CASE("atomic writes refuse what they must not replace, keep permissions and follow no planted link") {
  const fs::path d = fresh_dir("write");
  CHECK(refusal_of_write("").find("no output file name given") != std::string::npos);
  CHECK(refusal_of_write(d.string()).find("is a directory") != std::string::npos);
  CHECK(refusal_of_write("/").find("is a directory") != std::string::npos);
  CHECK(refusal_of_write((d / "no-such-folder" / "x.npz").string()).find("does not exist") != std::string::npos);
  CHECK(refusal_of_write("/dev/null").find("not a regular file") != std::string::npos);
  CHECK(refusal_of_write((d / std::string(300, 'n')).string()).find("its file name is 300 bytes long, more than the 247") != std::string::npos);
  // writers check before their work with the same function, so the two refuse alike
  CHECK_THROWS_WITH_AS(check_output_path(d.string()), doctest::Contains("is a directory"), FileError);
  CHECK_NOTHROW(check_output_path((d / "new.npz").string()));
  CHECK_FALSE(fs::exists(d / "new.npz"));
  const fs::path ro = d / "read-only.npz";
  std::ofstream(ro) << "kept";
  fs::permissions(ro, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  CHECK(refusal_of_write(ro.string()).find("is read-only") != std::string::npos);
  std::ifstream in(ro);
  std::string kept;
  in >> kept;
  CHECK(kept == "kept");
  // an existing target's mode survives its replacement
  const fs::path own = d / "private.npz";
  std::ofstream(own) << "old";
  fs::permissions(own, fs::perms::owner_read | fs::perms::owner_write);
  write_file_atomically(own.string(), {'n', 'e', 'w'});
  CHECK(fs::status(own).permissions() == (fs::perms::owner_read | fs::perms::owner_write));
  CHECK(fs::file_size(own) == 3);
  // the old predictable temporary names lead nowhere now
  const fs::path victim = d / "victim.txt";
  std::ofstream(victim) << "victim";
  fs::create_symlink(victim, d / (".model.npz.tmp" + std::to_string(::getpid())));
  write_file_atomically((d / "model.npz").string(), {1, 2, 3});
  CHECK(fs::file_size(victim) == 6);
  CHECK(fs::is_regular_file(fs::symlink_status(d / "model.npz")));
  fs::remove_all(d);
}

TEST_CASE("SIGTERM during a save removes its temporary file and leaves the target as it was") {
  const fs::path d = fresh_dir("signal");
  const fs::path target = d / "big.npz";
  constexpr std::size_t kBytes = std::size_t{1} << 28;
  int ready[2];
  REQUIRE(::pipe(ready) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::signal(SIGTERM, SIG_DFL);  // as in the CLI (doctest's crash reporter handles it in the tests)
    const std::vector<std::uint8_t> bytes(kBytes, 7);  // long enough to be caught mid-write
    (void)!::write(ready[1], "x", 1);
    write_file_atomically(target.string(), bytes);
    ::_exit(0);
  }
  char c;
  REQUIRE(::read(ready[0], &c, 1) == 1);
  // wait for the temporary file to appear, then stop the save
  bool seen = false;
  for (int i = 0; i < 2000 && !seen; ++i) {
    for (const auto& e : fs::directory_iterator(d)) seen = seen || e.path().filename().string().rfind(".big.npz.", 0) == 0;
    if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  CHECK(seen);
  if (WIFSIGNALED(status)) {  // caught during the save (else it had finished)
    CHECK(WTERMSIG(status) == SIGTERM);
    // the target is absent, or whole when the signal came in the instant after the rename
    CHECK((!fs::exists(target) || fs::file_size(target) == kBytes));
  }
  std::size_t left = 0;
  for (const auto& e : fs::directory_iterator(d)) left += e.path().filename().string().rfind(".big.npz.", 0) == 0;
  CHECK(left == 0);
  ::close(ready[0]);
  ::close(ready[1]);
  fs::remove_all(d);
}

TEST_CASE("messages show user text escaped and cut") {
  CHECK(printable("plain name") == "plain name");
  CHECK(printable("a\x1b[31mred") == "a\\x1B[31mred");
  CHECK(printable("tab\there") == "tab\\x09here");
  CHECK(printable("rlm\u200Fnbsp\u00A0bom\uFEFF") == "rlm\\u{200F}nbsp\\u{A0}bom\\u{FEFF}");
  CHECK(printable("∨ stays") == "∨ stays");
  CHECK(printable("\xff\xfe") == "\\xFF\\xFE");
  CHECK(printable(std::string(100, 'x'), 10) == std::string(10, 'x') + "...");
}
