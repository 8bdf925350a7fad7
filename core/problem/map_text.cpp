#include "problem/map_text.hpp"

#include <cstdio>

#include "problem/grid_map.hpp"
#include "support/utf8.hpp"

namespace ta {
namespace {

// A map is UTF-8 text: a control character (other than tab, CR, LF, FF, VT) or a malformed
// sequence means a binary file or a wrong encoding, named with its line and column.
void check_text(const std::string& text, const std::string& source) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size(); ++column) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t len = utf8_length(c);
    bool ok = len > 0 && i + len <= text.size() && !(c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') && c != 0x7F;
    for (std::size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    if (!ok) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      throw MapError(source, line, column, std::string("byte ") + hex + " is not text (a control character or not UTF-8): is this a map file?");
    }
    if (c == '\n') {
      ++line;
      column = 0;
    }
    i += len;
  }
}

}  // namespace

std::string checked_map_text(const std::string& given, const std::string& source) {
  // a byte-order mark (some editors write one) is not part of the first line
  const std::string text = given.rfind("\xEF\xBB\xBF", 0) == 0 ? given.substr(3) : given;
  check_text(text, source);
  if (const auto cr = text.find('\r'); cr != std::string::npos && (cr + 1 == text.size() || text[cr + 1] != '\n') && text.find('\n') == std::string::npos)
    throw MapError(source, 1, static_cast<int>(cr + 1), "the lines end in CR alone (old Mac line endings); save the file with LF or CRLF line endings");
  return text;
}

}  // namespace ta
