#pragma once
// A minimal .npz (a ZIP of .npy arrays) writer and reader, enough for numpy.load with
// allow_pickle=False: little-endian float64, int64, bool and unicode arrays of any shape.
// Entries are stored uncompressed; the reader also inflates deflated entries (np.savez_compressed).
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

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
NpzArchive decode_npz(const std::vector<std::uint8_t>& bytes);

// Writes to a temporary file next to `path`, then renames it: never a partial file.
void write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes);
std::vector<std::uint8_t> read_file(const std::string& path);

}  // namespace ta::io
