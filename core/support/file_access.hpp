#pragma once
// Reading what the user names and writing what the user keeps, safely. Reads take regular files
// only (a FIFO, a device such as /dev/zero or a directory is refused before a byte is read) and
// at most a stated number of bytes. Writes go to a fresh temporary file beside the target (mkstemp:
// an unpredictable name opened with O_EXCL, so no planted link is followed), are flushed to disk
// and renamed over the target: a reader sees the old file or the new one, never a part. The
// temporary file is removed when the save fails or SIGINT or SIGTERM arrives during it; a SIGKILL
// can leave one `.NAME.XXXXXX` file behind, never a damaged target.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace ta {

// A refused path (exit 2): missing, not a regular file, too large, read-only. Failing disks and
// full file systems throw std::runtime_error.
class FileError : public std::invalid_argument {
 public:
  FileError(const std::string& path, const std::string& reason) : std::invalid_argument((path.empty() ? "''" : path) + ": " + reason), reason_(reason) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

inline constexpr std::size_t kMaxMapFileBytes = 16u << 20;     // 16 MiB of map text
inline constexpr std::size_t kMaxModelFileBytes = 1024u << 20;  // 1 GiB of .npz

// The file's bytes. Throws FileError "PATH: why" when the path is empty, missing, not a regular
// file, unreadable or longer than `limit` bytes (`what` names the kind, e.g. "map file").
std::string read_input_file(const std::string& path, std::size_t limit, const std::string& what);
std::vector<std::uint8_t> read_input_bytes(const std::string& path, std::size_t limit, const std::string& what);  // the same, as bytes

// What a write checks before it touches anything, for writers to call before long work: throws
// FileError for an empty path, a directory, a device, a read-only file, a missing or read-only
// folder, a file name too long for the file system.
void check_output_path(const std::string& path);

// Replaces `path` with `bytes` atomically (a symbolic link there is replaced by the file). Refuses (FileError) an empty path, a directory, a
// read-only target and a missing folder; the new file keeps an existing target's permissions.
void write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

// What a message may show of a user's text: control characters, escapes and invisible
// formatting characters become \xNN or \u{...}, and long text is cut at `max_chars` with "...".
// Every error message the CLI and the app show passes through it (newlines kept).
std::string printable(const std::string& text, std::size_t max_chars = 80, bool keep_newlines = false);
// The message of an error as shown to the user (an allocation failure says what it means).
inline std::string shown_error(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e))
    return "out of memory: this work needs more memory than the machine has free (docs/limits.md lists what is refused up front)";
  return printable(e.what(), 4000, true);
}

}  // namespace ta
