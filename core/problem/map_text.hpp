#pragma once
// What a map file must be before its lines are read: UTF-8 text with LF or CRLF line ends.
#include <string>

namespace ta {

// The text without a leading UTF-8 byte-order mark; throws MapError at the line and column of a
// control character (other than tab, CR, LF, FF, VT) or a malformed UTF-8 sequence (a binary file
// or another encoding), and for CR-only line ends.
std::string checked_map_text(const std::string& text, const std::string& source);

}  // namespace ta
