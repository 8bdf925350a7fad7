#include "support/file_access.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "support/utf8.hpp"

namespace ta {

namespace {

std::string describe(const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return "is a directory, not a file";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device, not a regular file";
  if (S_ISSOCK(st.st_mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

// The temporary files of saves in progress, for the signal handler: fixed slots, no allocation.
// A slot is free, claimed (its path being written) or ready; the handler reads ready ones only.
constexpr std::size_t kSlots = 8, kPathBytes = 4096;
enum SlotState : int { kFree, kClaimed, kReady };
std::array<std::atomic<int>, kSlots> slot_state{};
std::array<std::array<char, kPathBytes>, kSlots> slot_path{};

extern "C" void remove_temporaries_and_reraise(int sig) {
  for (std::size_t i = 0; i < kSlots; ++i)
    if (slot_state[i].load() == kReady) ::unlink(slot_path[i].data());  // async-signal-safe
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// Installs the handler for SIGINT and SIGTERM unless the program handles them itself (asked at
// every save: a program may set its own handlers after the first).
void guard_signals() {
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction old{};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL && !(old.sa_flags & SA_SIGINFO)) {
      struct sigaction sa{};
      sa.sa_handler = remove_temporaries_and_reraise;
      sigemptyset(&sa.sa_mask);
      ::sigaction(sig, &sa, nullptr);
    }
  }
}

// SIGINT and SIGTERM held back (delivered when the scope ends) while a temporary file and its slot
// change together: a signal between mkstemp and the slot's registration would leave the file behind.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    ::pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t old_{};
};

// A registered temporary file: unlinked by the destructor unless it was renamed.
class Temporary {
 public:
  explicit Temporary(const std::string& path) : path_(path) {
    if (path.size() >= kPathBytes) return;
    for (std::size_t i = 0; i < kSlots; ++i) {
      int expected = kFree;
      if (slot_state[i].compare_exchange_strong(expected, kClaimed)) {
        std::memcpy(slot_path[i].data(), path.c_str(), path.size() + 1);
        slot_state[i].store(kReady);
        slot_ = static_cast<int>(i);
        return;
      }
    }
  }
  ~Temporary() {
    const SignalsHeld held;
    if (slot_ >= 0) slot_state[static_cast<std::size_t>(slot_)].store(kClaimed);  // no longer the handler's
    if (!renamed_) ::unlink(path_.c_str());
    if (slot_ >= 0) slot_state[static_cast<std::size_t>(slot_)].store(kFree);
  }
  void renamed() {
    renamed_ = true;
    if (slot_ >= 0) slot_state[static_cast<std::size_t>(slot_)].store(kClaimed);  // the path is the target's now
  }
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;

 private:
  std::string path_;
  int slot_ = -1;
  bool renamed_ = false;
};

FileError error(const std::string& path, const std::string& why) { return FileError(path, why); }

}  // namespace

namespace {

// The bytes of a regular file of at most `limit` bytes, into a string or a byte vector (one copy).
template <class Bytes>
Bytes read_regular_file(const std::string& path, std::size_t limit, const std::string& what) {
  if (path.empty()) throw FileError(path, "no " + what + " name given (an empty path)");
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) throw error(path, "cannot open the " + what + ": " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw error(path, describe(st));
  if (static_cast<std::uint64_t>(st.st_size) > limit)
    throw error(path, "the " + what + " is " + std::to_string(st.st_size) + " bytes, more than the limit of " + std::to_string(limit));
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw error(path, "cannot open the " + what + ": " + std::strerror(errno));
  struct stat opened{};
  if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {  // replaced between stat and open
    ::close(fd);
    throw error(path, "is not a regular file");
  }
  Bytes out;
  out.resize(static_cast<std::size_t>(opened.st_size));
  std::size_t have = 0;
  std::array<char, 65536> more{};  // what a file that grew while being read adds (no reallocation at its end)
  for (;;) {
    if (have > limit) break;
    const bool full = have == out.size();
    const ssize_t n = full ? ::read(fd, more.data(), more.size()) : ::read(fd, reinterpret_cast<char*>(out.data()) + have, out.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw error(path, "cannot read the " + what + ": " + std::strerror(e));
    }
    if (n == 0) break;
    if (full) out.insert(out.end(), more.begin(), more.begin() + n);
    have += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (have > limit) throw error(path, "the " + what + " is more than the limit of " + std::to_string(limit) + " bytes");
  out.resize(have);
  return out;
}

}  // namespace

std::string read_input_file(const std::string& path, std::size_t limit, const std::string& what) { return read_regular_file<std::string>(path, limit, what); }

std::vector<std::uint8_t> read_input_bytes(const std::string& path, std::size_t limit, const std::string& what) {
  return read_regular_file<std::vector<std::uint8_t>>(path, limit, what);
}

void check_output_path(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw FileError(path, "no output file name given (an empty path)");
  const fs::path target(path);
  if (!target.has_filename() || target.filename() == "." || target.filename() == "..") throw error(path, "is a directory, not a file name");
  // the temporary file beside it is named ".NAME.XXXXXX": 8 bytes more than the name
  if (const std::size_t n = target.filename().string().size(); n + 8 > NAME_MAX)
    throw error(printable(path), "its file name is " + std::to_string(n) + " bytes long, more than the " + std::to_string(NAME_MAX - 8) + " a saved file's name may have");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  struct stat st{};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) throw error(path, "its folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) throw error(path, "its folder " + dir.string() + " is not writable");
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw error(path, "is a directory, not a file");
    if (!S_ISREG(st.st_mode)) throw error(path, describe(st) + "; not replacing it");
    if ((st.st_mode & 0222) == 0 || ::access(path.c_str(), W_OK) != 0) throw error(path, "is read-only; not replacing it (make it writable or choose another name)");
  }
}

void write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  check_output_path(path);
  const std::filesystem::path target(path);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  struct stat st{};
  mode_t mode = 0666;
  bool keep_mode = false;
  if (::stat(path.c_str(), &st) == 0) {
    mode = st.st_mode & 07777;
    keep_mode = true;
  }
  guard_signals();
  std::string tmp = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  std::optional<SignalsHeld> held(std::in_place);
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw std::runtime_error(path + ": cannot create a temporary file beside it: " + std::strerror(errno));
  Temporary guard(tmp);
  held.reset();  // a signal that came meanwhile is delivered now, the file registered
  if (!keep_mode) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode &= ~mask;
  }
  ::fchmod(fd, mode);
  std::size_t done = 0;
  int failure = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failure = errno ? errno : EIO;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (!failure && ::fsync(fd) != 0) failure = errno;
  if (::close(fd) != 0 && !failure) failure = errno;
  if (failure) throw std::runtime_error(path + ": cannot write: " + std::strerror(failure));
  const SignalsHeld held_while_renaming;  // the handler must not unlink a path that is the target's now
  if (::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": cannot replace it: " + std::strerror(errno));
  guard.renamed();
}

std::string printable(const std::string& text, std::size_t max_chars, bool keep_newlines) {
  std::string out;
  std::size_t shown = 0;
  for (std::size_t i = 0; i < text.size(); ++shown) {
    if (shown == max_chars) return out + "...";
    const auto c = static_cast<unsigned char>(text[i]);
    char buf[16];
    if ((c < 0x20 && !(keep_newlines && c == '\n')) || c == 0x7F) {
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
      ++i;
      continue;
    }
    if (c < 0x80) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    // a UTF-8 sequence: decoded, and shown as \u{...} when it is invisible or malformed
    const std::size_t len = utf8_length(c);  // 2 to 4 here, 0 for a byte that cannot lead
    std::uint32_t cp = len == 2 ? c & 0x1F : len == 3 ? c & 0x0F : c & 0x07;
    bool ok = len > 0 && i + len <= text.size();
    for (std::size_t k = 1; ok && k < len; ++k) {
      const auto cc = static_cast<unsigned char>(text[i + k]);
      ok = (cc & 0xC0) == 0x80;
      cp = cp << 6 | (cc & 0x3F);
    }
    if (!ok) {
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
      ++i;
      continue;
    }
    // C1 controls, NBSP, soft hyphen, zero-width and direction marks, BOM
    const bool invisible = (cp >= 0x80 && cp <= 0xA0) || cp == 0xAD || (cp >= 0x200B && cp <= 0x200F) || (cp >= 0x202A && cp <= 0x202E) ||
                           (cp >= 0x2060 && cp <= 0x206F) || cp == 0xFEFF;
    if (invisible) {
      std::snprintf(buf, sizeof buf, "\\u{%X}", cp);
      out += buf;
    } else {
      out.append(text, i, len);
    }
    i += len;
  }
  return out;
}

}  // namespace ta
