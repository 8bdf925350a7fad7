#pragma once
// A minimal .npz (a ZIP of .npy arrays) writer and reader, enough for numpy.load with
// allow_pickle=False: little-endian float64, int64, bool and unicode arrays of any shape.
// Entries are stored uncompressed; the reader also inflates deflated entries (np.savez_compressed).
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/file_access.hpp"

namespace ta::io {

class NpzError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NpyArray {
  std::string descr;  // "<f8", "<i8", "|b1" or "<U<n>"
  std::vector<std::size_t> shape;
  std::vector<std::uint8_t> data;  // raw little-endian bytes

  std::size_t count() const;
  static NpyArray f8(std::vector<std::size_t> shape, const std::vector<double>& values);
  static NpyArray i8(std::vector<std::size_t> shape, const std::vector<std::int64_t>& values);
  static NpyArray b1(std::vector<std::size_t> shape, const std::vector<bool>& values);
  static NpyArray u1(std::vector<std::size_t> shape, std::vector<std::uint8_t> values);  // bytes, e.g. an image
  static NpyArray f4(std::vector<std::size_t> shape, const std::vector<float>& values);
  static NpyArray unicode(const std::string& utf8);  // a 0-d string array
  std::vector<double> as_f8() const;
  std::vector<float> as_f4() const;
  std::vector<std::int64_t> as_i8() const;
  std::string as_unicode() const;
};

using NpzArchive = std::map<std::string, NpyArray>;  // entry name without ".npy"

// One array as a .npy file's bytes (format 1.0, C order).
std::vector<std::uint8_t> encode_npy(const NpyArray& array);
std::vector<std::uint8_t> encode_npz(const NpzArchive& arrays);
// Every member, at most kMaxModelFileBytes once inflated in all; a repeated name is refused.
NpzArchive decode_npz(const std::vector<std::uint8_t>& bytes);
// Only the members named in `limits`, each refused when it declares more bytes than its limit;
// the others are skipped without being inflated.
using NpzLimits = std::map<std::string, std::size_t>;
NpzArchive decode_npz(const std::vector<std::uint8_t>& bytes, const NpzLimits& limits);
// The members' names (without ".npy"), in the archive's order.
std::vector<std::string> npz_members(const std::vector<std::uint8_t>& bytes);
// The same from a file, reading only its ZIP directory (at most 16 MiB of it), not the members:
// telling a network from a model costs no read of a gigabyte. Throws NpzError.
std::vector<std::string> npz_file_members(const std::string& path);
// The bytes of a .npy member holding `count` values of `element` bytes: the data and at most a
// 64 KiB header.
inline std::size_t npy_bytes(std::size_t count, std::size_t element) { return count * element + 65'536 + 12; }

using ta::write_file_atomically;
// A model or network file's bytes (a regular file of at most kMaxModelFileBytes; FileError otherwise).
std::vector<std::uint8_t> read_file(const std::string& path);

}  // namespace ta::io
