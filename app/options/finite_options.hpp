#pragma once
// Numeric options take plain numbers only, in the CLI and the app alike. CLI11's Range lets NaN
// through (every comparison with NaN is false) and an unbounded one lets inf; its integer reader
// wraps -1 and 2^64 to 18446744073709551615 and reads 1e20 as a float.
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace ta::options {

// Adds the checks to every option of `app` and of its subcommands whose value is a float or an
// integer; call it after every option is declared.
inline void require_plain_numbers(CLI::App& app) {
  static const CLI::Validator finite(
      [](std::string& text) -> std::string {
        double v = 0;
        if (CLI::detail::lexical_cast(text, v) && !std::isfinite(v)) return "a finite number is needed, got " + text;
        return "";
      },
      "FINITE");
  auto whole = [](bool is_unsigned) {
    return CLI::Validator(
        [is_unsigned](std::string& text) -> std::string {
          const char* end = text.data() + text.size();
          std::from_chars_result r{};
          if (is_unsigned) {
            std::uint64_t v = 0;
            r = text.starts_with('-') ? std::from_chars_result{text.data(), std::errc::invalid_argument} : std::from_chars(text.data(), end, v);
          } else {
            std::int64_t v = 0;
            r = std::from_chars(text.data(), end, v);
          }
          if (r.ec == std::errc::result_out_of_range) return "out of range: " + text;
          if (r.ec != std::errc() || r.ptr != end)
            return std::string(is_unsigned ? "a whole number from 0 to 18446744073709551615" : "a whole number") + " is needed, got " + text;
          return "";
        },
        "");
  };
  static const CLI::Validator natural = whole(true), integer = whole(false);
  for (CLI::Option* o : app.get_options()) {
    const std::string type = o->get_type_name();
    if (type.rfind("FLOAT", 0) == 0) o->check(finite);
    else if (type.rfind("UINT", 0) == 0) o->check(natural);
    else if (type.rfind("INT", 0) == 0) o->check(integer);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) require_plain_numbers(*sub);
}

}  // namespace ta::options
