#pragma once
// Numbers read from a file's JSON meta, checked before they are converted: nlohmann's get<int>
// truncates 4294967297 to 1, wraps -1 into an unsigned seed and converts 1e300 to an integer with
// undefined behaviour. Each reader throws std::runtime_error naming the field and its bounds.
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace ta::io {

// Nesting that a file's meta may have: the deepest the project writes is 4 (a network's
// architecture); deeper input would make nlohmann's recursive dump() and copies overflow the stack.
inline constexpr int kMaxMetaDepth = 16;

// A meta entry's JSON, its nesting checked (outside strings) before nlohmann builds it.
inline nlohmann::json parse_meta_json(const std::string& text) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxMetaDepth) throw std::runtime_error("the meta is nested more than " + std::to_string(kMaxMetaDepth) + " deep");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return nlohmann::json::parse(text);
}

inline const nlohmann::json& json_field(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw std::runtime_error(where + " lacks '" + key + "'");
  return j[key];
}

// An integer in [lo, hi] (a float such as 1e300 or 2.5 is refused).
inline std::int64_t json_integer(const nlohmann::json& j, const char* key, std::int64_t lo, std::int64_t hi, const std::string& where) {
  const nlohmann::json& v = json_field(j, key, where);
  const std::string bounds = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!v.is_number_integer()) throw std::runtime_error(where + ": '" + key + "' must be " + bounds);
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    throw std::runtime_error(where + ": '" + key + "' = " + v.dump() + " must be " + bounds);
  const std::int64_t x = v.get<std::int64_t>();
  if (x < lo || x > hi) throw std::runtime_error(where + ": '" + key + "' = " + v.dump() + " must be " + bounds);
  return x;
}

// A seed: an integer in [0, 2^64 - 1].
inline std::uint64_t json_seed(const nlohmann::json& j, const char* key, const std::string& where) {
  const nlohmann::json& v = json_field(j, key, where);
  if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<std::int64_t>() < 0))
    throw std::runtime_error(where + ": '" + key + "' must be an integer in [0, 18446744073709551615]");
  return v.get<std::uint64_t>();
}

// A finite number in [lo, hi].
inline double json_number(const nlohmann::json& j, const char* key, double lo, double hi, const std::string& where) {
  const nlohmann::json& v = json_field(j, key, where);
  const double x = v.is_number() ? v.get<double>() : NAN;
  if (!(x >= lo && x <= hi)) throw std::runtime_error(where + ": '" + key + "' must be a number in [" + nlohmann::json(lo).dump() + ", " + nlohmann::json(hi).dump() + "]");
  return x;
}

}  // namespace ta::io
