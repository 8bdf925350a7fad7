#include "io/npz.hpp"

#include <zlib.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "support/utf8.hpp"

namespace ta::io {

namespace {

void put16(std::vector<std::uint8_t>& b, std::uint32_t v) {
  b.push_back(static_cast<std::uint8_t>(v));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}
void put32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  put16(b, v & 0xFFFF);
  put16(b, v >> 16);
}
std::uint32_t get16(const std::vector<std::uint8_t>& b, std::size_t at) {
  if (at + 2 > b.size()) throw NpzError("truncated file");
  return static_cast<std::uint32_t>(b[at] | b[at + 1] << 8);
}
std::uint32_t get32(const std::vector<std::uint8_t>& b, std::size_t at) { return get16(b, at) | get16(b, at + 2) << 16; }

std::size_t element_size(const std::string& descr) {
  if (descr == "<f8" || descr == "<i8") return 8;
  if (descr == "|b1" || descr == "|u1") return 1;
  if (descr == "<f4") return 4;
  if (descr.rfind("<U", 0) == 0) {
    std::size_t n = 0;
    const char* end = descr.data() + descr.size();
    const auto r = std::from_chars(descr.data() + 2, end, n);
    if (r.ec == std::errc() && r.ptr == end && n > 0 && n <= (std::size_t{1} << 28)) return 4 * n;
  }
  throw NpzError("unsupported dtype '" + printable(descr) + "' (float64, float32, int64, bool, uint8 or a unicode string)");
}

}  // namespace

std::vector<std::uint8_t> encode_npy(const NpyArray& a) {
  std::ostringstream h;
  h << "{'descr': '" << a.descr << "', 'fortran_order': False, 'shape': (";
  for (std::size_t i = 0; i < a.shape.size(); ++i) h << a.shape[i] << (a.shape.size() == 1 || i + 1 < a.shape.size() ? "," : "") << (i + 1 < a.shape.size() ? " " : "");
  h << "), }";
  std::string header = h.str();
  // magic (6) + version (2) + length (2) + header + '\n' is a multiple of 64
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::vector<std::uint8_t> out{0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0};
  put16(out, static_cast<std::uint32_t>(header.size()));
  out.insert(out.end(), header.begin(), header.end());
  out.insert(out.end(), a.data.begin(), a.data.end());
  return out;
}

namespace {

NpyArray decode_npy(const std::vector<std::uint8_t>& b, const std::string& name) {
  if (b.size() < 10 || std::memcmp(b.data(), "\x93NUMPY", 6) != 0) throw NpzError("entry '" + name + "' is not a .npy array");
  std::size_t header_len = 0, at = 0;
  if (b[6] == 1) { header_len = get16(b, 8); at = 10; }
  else if (b[6] == 2 || b[6] == 3) { header_len = get32(b, 8); at = 12; }
  else throw NpzError("entry '" + name + "': unsupported .npy version");
  if (at + header_len > b.size()) throw NpzError("entry '" + name + "': truncated header");
  const std::string h(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + header_len));
  auto field = [&](const std::string& key) {
    auto p = h.find("'" + key + "':");
    if (p == std::string::npos) throw NpzError("entry '" + name + "': header lacks '" + key + "'");
    return p + key.size() + 3;
  };
  NpyArray a;
  std::size_t p = h.find('\'', field("descr"));
  std::size_t q = h.find('\'', p + 1);
  if (p == std::string::npos || q == std::string::npos) throw NpzError("entry '" + name + "': bad descr");
  a.descr = h.substr(p + 1, q - p - 1);
  if (h.find("False", field("fortran_order")) != h.find_first_not_of(' ', field("fortran_order")))
    throw NpzError("entry '" + name + "': Fortran order is not supported");
  p = h.find('(', field("shape"));
  q = h.find(')', p);
  if (p == std::string::npos || q == std::string::npos) throw NpzError("entry '" + name + "': bad shape");
  std::stringstream dims(h.substr(p + 1, q - p - 1));
  std::string dim;
  while (std::getline(dims, dim, ',')) {
    const auto first = dim.find_first_not_of(' '), last = dim.find_last_not_of(' ');
    if (first == std::string::npos) continue;
    std::size_t d = 0;
    const auto r = std::from_chars(dim.data() + first, dim.data() + last + 1, d);
    if (r.ec != std::errc() || r.ptr != dim.data() + last + 1) throw NpzError("entry '" + name + "': bad shape");
    a.shape.push_back(d);
  }
  // the shape's bytes, refused before they could overflow (the data's size bounds them)
  std::size_t bytes = element_size(a.descr);
  for (std::size_t d : a.shape)
    if (__builtin_mul_overflow(bytes, d, &bytes)) throw NpzError("entry '" + name + "': its shape is too large");
  if (b.size() - at - header_len != bytes)
    throw NpzError("entry '" + name + "' holds " + std::to_string(b.size() - at - header_len) + " data bytes, its shape needs " + std::to_string(bytes));
  a.data.assign(b.begin() + static_cast<std::ptrdiff_t>(at + header_len), b.end());
  return a;
}

}  // namespace

std::size_t NpyArray::count() const {
  std::size_t n = 1;
  for (auto d : shape) n *= d;
  return n;
}

NpyArray NpyArray::f8(std::vector<std::size_t> shape, const std::vector<double>& v) {
  NpyArray a{"<f8", std::move(shape), std::vector<std::uint8_t>(v.size() * 8)};
  std::memcpy(a.data.data(), v.data(), a.data.size());  // x86-64 and aarch64 are little-endian
  return a;
}
NpyArray NpyArray::i8(std::vector<std::size_t> shape, const std::vector<std::int64_t>& v) {
  NpyArray a{"<i8", std::move(shape), std::vector<std::uint8_t>(v.size() * 8)};
  std::memcpy(a.data.data(), v.data(), a.data.size());
  return a;
}
NpyArray NpyArray::u1(std::vector<std::size_t> shape, std::vector<std::uint8_t> values) { return {"|u1", std::move(shape), std::move(values)}; }
NpyArray NpyArray::f4(std::vector<std::size_t> shape, const std::vector<float>& v) {
  NpyArray a{"<f4", std::move(shape), std::vector<std::uint8_t>(v.size() * 4)};
  std::memcpy(a.data.data(), v.data(), a.data.size());
  return a;
}
NpyArray NpyArray::b1(std::vector<std::size_t> shape, const std::vector<bool>& v) {
  NpyArray a{"|b1", std::move(shape), {}};
  for (bool x : v) a.data.push_back(x ? 1 : 0);
  return a;
}
NpyArray NpyArray::unicode(const std::string& s) {
  // UTF-8 to UTF-32LE code points
  std::vector<std::uint32_t> cps;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t lead = utf8_length(c);
    const int len = lead ? static_cast<int>(lead) : 4;
    std::uint32_t cp = len == 1 ? c : len == 2 ? c & 0x1F : len == 3 ? c & 0x0F : c & 0x07;
    for (int k = 1; k < len && i + static_cast<std::size_t>(k) < s.size(); ++k) cp = cp << 6 | (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0x3F);
    cps.push_back(cp);
    i += static_cast<std::size_t>(len);
  }
  std::string descr = "<U";
  descr += std::to_string(std::max<std::size_t>(1, cps.size()));
  NpyArray a{descr, {}, std::vector<std::uint8_t>(4 * std::max<std::size_t>(1, cps.size()), 0)};
  if (!cps.empty()) std::memcpy(a.data.data(), cps.data(), cps.size() * 4);  // "" has no code points (and no data())
  return a;
}

std::vector<double> NpyArray::as_f8() const {
  if (descr != "<f8") throw NpzError("expected float64 data, found dtype '" + descr + "'");
  std::vector<double> v(count());
  std::memcpy(v.data(), data.data(), v.size() * 8);
  return v;
}
std::vector<float> NpyArray::as_f4() const {
  if (descr != "<f4") throw NpzError("expected float32 data, found dtype '" + descr + "'");
  std::vector<float> v(count());
  std::memcpy(v.data(), data.data(), v.size() * 4);
  return v;
}
std::vector<std::int64_t> NpyArray::as_i8() const {
  if (descr != "<i8") throw NpzError("expected int64 data, found dtype '" + descr + "'");
  std::vector<std::int64_t> v(count());
  std::memcpy(v.data(), data.data(), v.size() * 8);
  return v;
}
std::string NpyArray::as_unicode() const {
  if (descr.rfind("<U", 0) != 0 || !shape.empty()) throw NpzError("expected a string, found dtype '" + descr + "'");
  std::string out;
  for (std::size_t i = 0; i + 4 <= data.size(); i += 4) {
    std::uint32_t cp;
    std::memcpy(&cp, &data[i], 4);
    if (cp == 0) break;
    if (cp < 0x80) out += static_cast<char>(cp);
    else if (cp < 0x800) { out += static_cast<char>(0xC0 | cp >> 6); out += static_cast<char>(0x80 | (cp & 0x3F)); }
    else if (cp < 0x10000) { out += static_cast<char>(0xE0 | cp >> 12); out += static_cast<char>(0x80 | (cp >> 6 & 0x3F)); out += static_cast<char>(0x80 | (cp & 0x3F)); }
    else { out += static_cast<char>(0xF0 | cp >> 18); out += static_cast<char>(0x80 | (cp >> 12 & 0x3F)); out += static_cast<char>(0x80 | (cp >> 6 & 0x3F)); out += static_cast<char>(0x80 | (cp & 0x3F)); }
  }
  return out;
}

std::vector<std::uint8_t> encode_npz(const NpzArchive& arrays) {
  std::vector<std::uint8_t> out, central;
  std::uint32_t entries = 0;
  for (const auto& [name, array] : arrays) {
    const std::string file = name + ".npy";
    const auto body = encode_npy(array);
    if (body.size() >= 0xFFFFFFFFULL) throw NpzError("array '" + name + "' is too large for a ZIP entry");
    const auto crc = static_cast<std::uint32_t>(crc32(0L, body.data(), static_cast<uInt>(body.size())));
    const auto offset = static_cast<std::uint32_t>(out.size());
    const auto size = static_cast<std::uint32_t>(body.size());
    // local file header, method 0 (stored), fixed date 1980-01-01 so output is reproducible
    put32(out, 0x04034b50); put16(out, 20); put16(out, 0); put16(out, 0); put16(out, 0); put16(out, 0x21);
    put32(out, crc); put32(out, size); put32(out, size); put16(out, static_cast<std::uint32_t>(file.size())); put16(out, 0);
    out.insert(out.end(), file.begin(), file.end());
    out.insert(out.end(), body.begin(), body.end());
    put32(central, 0x02014b50); put16(central, 20); put16(central, 20); put16(central, 0); put16(central, 0); put16(central, 0);
    put16(central, 0x21); put32(central, crc); put32(central, size); put32(central, size);
    put16(central, static_cast<std::uint32_t>(file.size())); put16(central, 0); put16(central, 0); put16(central, 0); put16(central, 0);
    put32(central, 0); put32(central, offset);
    central.insert(central.end(), file.begin(), file.end());
    ++entries;
  }
  const auto central_offset = static_cast<std::uint32_t>(out.size());
  out.insert(out.end(), central.begin(), central.end());
  put32(out, 0x06054b50); put16(out, 0); put16(out, 0); put16(out, entries); put16(out, entries);
  put32(out, static_cast<std::uint32_t>(central.size())); put32(out, central_offset); put16(out, 0);
  return out;
}

namespace {

struct Member {
  std::string name;  // without ".npy"
  std::uint32_t method, crc, packed, size, local;
};

// Where the end-of-central-directory record starts, searched from the end (a comment of up to
// 64 KiB may follow it).
std::size_t end_record(const std::vector<std::uint8_t>& b) {
  if (b.size() < 22) throw NpzError("not an .npz file (too short to be a ZIP archive)");
  for (std::size_t i = b.size() - 22 + 1; i-- > 0 && b.size() - i <= 22 + 0xFFFF;)
    if (get32(b, i) == 0x06054b50) return i;
  throw NpzError("not an .npz file (no ZIP directory; truncated?)");
}

// The ZIP directory: every member once (a repeated name is refused, not "the last one wins").
// `b` holds the file from byte `base` on (the whole file: 0; its tail, for the names alone).
std::vector<Member> directory(const std::vector<std::uint8_t>& b, std::size_t base = 0) {
  const std::size_t eocd = end_record(b);
  const std::uint32_t entries = get16(b, eocd + 10);
  if (get32(b, eocd + 16) < base) throw NpzError("corrupt ZIP directory");
  std::size_t at = get32(b, eocd + 16) - base;
  std::vector<Member> out;
  std::set<std::string> names;
  for (std::uint32_t e = 0; e < entries; ++e) {
    if (get32(b, at) != 0x02014b50) throw NpzError("corrupt ZIP directory");
    Member m{"", get16(b, at + 10), get32(b, at + 16), get32(b, at + 20), get32(b, at + 24), get32(b, at + 42)};
    const std::uint32_t name_len = get16(b, at + 28), extra = get16(b, at + 30), comment = get16(b, at + 32);
    if (at + 46 + name_len > b.size()) throw NpzError("truncated file");
    m.name.assign(b.begin() + static_cast<std::ptrdiff_t>(at + 46), b.begin() + static_cast<std::ptrdiff_t>(at + 46 + name_len));
    at += 46 + name_len + extra + comment;
    if (m.name.size() > 4 && m.name.compare(m.name.size() - 4, 4, ".npy") == 0) m.name.resize(m.name.size() - 4);
    if (m.name.empty()) throw NpzError("an entry has no name");
    if (!names.insert(m.name).second) throw NpzError("entry '" + printable(m.name) + "' appears twice");
    out.push_back(std::move(m));
  }
  return out;
}

NpyArray inflate_member(const std::vector<std::uint8_t>& b, const Member& m) {
  const std::string shown = printable(m.name);
  if (get32(b, m.local) != 0x04034b50) throw NpzError("corrupt ZIP entry '" + shown + "'");
  const std::size_t start = std::size_t{m.local} + 30 + get16(b, m.local + 26) + get16(b, m.local + 28);
  if (start + m.packed > b.size()) throw NpzError("entry '" + shown + "' is truncated");
  std::vector<std::uint8_t> body;
  if (m.method == 0) {
    if (m.packed != m.size) throw NpzError("entry '" + shown + "' is stored with two different sizes");
    body.assign(b.begin() + static_cast<std::ptrdiff_t>(start), b.begin() + static_cast<std::ptrdiff_t>(start + m.packed));
  } else if (m.method == 8) {
    body.resize(m.size);
    z_stream z{};
    if (inflateInit2(&z, -MAX_WBITS) != Z_OK) throw NpzError("zlib failed to start");
    z.next_in = const_cast<Bytef*>(b.data() + start);
    z.avail_in = m.packed;
    z.next_out = body.data();
    z.avail_out = m.size;
    const int rc = inflate(&z, Z_FINISH);
    inflateEnd(&z);
    if (rc != Z_STREAM_END || z.total_out != m.size) throw NpzError("entry '" + shown + "' does not inflate to its declared size");
  } else {
    throw NpzError("entry '" + shown + "' uses an unsupported ZIP compression method");
  }
  if (static_cast<std::uint32_t>(crc32(0L, body.data(), static_cast<uInt>(body.size()))) != m.crc)
    throw NpzError("entry '" + shown + "' fails its CRC check (the file is damaged)");
  return decode_npy(body, shown);
}

}  // namespace

std::vector<std::string> npz_members(const std::vector<std::uint8_t>& bytes) {
  std::vector<std::string> out;
  for (const Member& m : directory(bytes)) out.push_back(m.name);
  return out;
}

std::vector<std::string> npz_file_members(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw NpzError("not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxModelFileBytes) throw NpzError("not a model or network file (more than " + std::to_string(kMaxModelFileBytes) + " bytes)");
  std::ifstream in(path, std::ios::binary);
  auto read_from = [&](std::uintmax_t from) {
    std::vector<std::uint8_t> b(static_cast<std::size_t>(size - from));
    in.seekg(static_cast<std::streamoff>(from));
    in.read(reinterpret_cast<char*>(b.data()), static_cast<std::streamsize>(b.size()));
    if (!in) throw NpzError("cannot read the file");
    return b;
  };
  // the end record lies in the last 64 KiB (22 bytes and a comment); the directory just before it
  const std::uintmax_t tail_start = size > 22 + 0xFFFF ? size - 22 - 0xFFFF : 0;
  std::vector<std::uint8_t> tail = read_from(tail_start);
  const std::uintmax_t directory_start = get32(tail, end_record(tail) + 16);
  if (directory_start > size || size - directory_start > (16u << 20)) throw NpzError("corrupt ZIP directory");
  if (directory_start < tail_start) tail = read_from(directory_start);
  std::vector<std::string> out;
  for (const Member& m : directory(tail, static_cast<std::size_t>(std::min(directory_start, tail_start)))) out.push_back(m.name);
  return out;
}

NpzArchive decode_npz(const std::vector<std::uint8_t>& bytes, const NpzLimits& limits) {
  NpzArchive out;
  for (const Member& m : directory(bytes)) {
    const auto it = limits.find(m.name);
    if (it == limits.end()) continue;  // not used: not inflated
    if (m.size > it->second)
      throw NpzError("entry '" + m.name + "' declares " + std::to_string(m.size) + " bytes, more than the " + std::to_string(it->second) + " it can need");
    out.emplace(m.name, inflate_member(bytes, m));
  }
  return out;
}

NpzArchive decode_npz(const std::vector<std::uint8_t>& bytes) {
  NpzArchive out;
  std::size_t total = 0;
  for (const Member& m : directory(bytes)) {
    total += m.size;
    if (total > kMaxModelFileBytes) throw NpzError("the entries declare more than " + std::to_string(kMaxModelFileBytes) + " bytes in all");
    out.emplace(m.name, inflate_member(bytes, m));
  }
  return out;
}

std::vector<std::uint8_t> read_file(const std::string& path) {
  // a regular file that is no ZIP archive is refused from its last 64 KiB, before a gigabyte is read
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) <= kMaxModelFileBytes) try {
      (void)npz_file_members(path);
    } catch (const NpzError& e) {
      throw FileError(path, e.what());
    }
  return read_input_bytes(path, kMaxModelFileBytes, "file");
}

}  // namespace ta::io
