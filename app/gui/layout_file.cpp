#include "layout_file.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "support/file_access.hpp"

namespace ta::app {
namespace {

// A whole number in [lo, hi] read from the front of `s` (advanced past it).
std::optional<long> number(std::string_view& s, long lo, long hi) {
  std::size_t i = s.starts_with('-') ? 1 : 0;
  const std::size_t digits = i;
  while (i < s.size() && i < 12 && s[i] >= '0' && s[i] <= '9') ++i;
  if (i == digits) return std::nullopt;
  const long v = std::stol(std::string(s.substr(0, i)));
  s.remove_prefix(i);
  if (v < lo || v > hi) return std::nullopt;
  return v;
}

// "KEY=x,y" with both in [lo, hi].
std::optional<std::string> pair(std::string_view line, std::string_view key, long lo, long hi) {
  if (!line.starts_with(key)) return std::nullopt;
  line.remove_prefix(key.size());
  const auto x = number(line, lo, hi);
  if (!x || !line.starts_with(',')) return std::nullopt;
  line.remove_prefix(1);
  const auto y = number(line, lo, hi);
  if (!y || !line.empty()) return std::nullopt;
  return std::string(key) + std::to_string(*x) + "," + std::to_string(*y);
}

std::optional<std::string> window_line(std::string_view line) {
  if (auto p = pair(line, "Pos=", -100000, 100000)) return p;
  if (auto s = pair(line, "Size=", 1, 100000)) return s;
  if (line == "Collapsed=0" || line == "Collapsed=1") return std::string(line);
  return std::nullopt;
}

// "Column N  UserID=0x... Width=W / Weight=F  Visible=V Order=O Sort=Sv", each part optional but
// in ImGui's order and range; rebuilt as ImGui 1.86 writes it.
std::optional<std::string> column_line(std::string_view line, int columns) {
  if (line.starts_with("RefScale=")) {
    float f = 0;
    char end = 0;
    char text[48];
    if (std::sscanf(std::string(line).c_str(), "RefScale=%f%c", &f, &end) != 1 || !(f > 0 && f <= 100)) return std::nullopt;
    std::snprintf(text, sizeof text, "RefScale=%g", static_cast<double>(f));
    return std::string(text);
  }
  if (!line.starts_with("Column ")) return std::nullopt;
  line.remove_prefix(7);
  const auto n = number(line, 0, columns - 1);
  if (!n) return std::nullopt;
  char out[160];
  std::snprintf(out, sizeof out, "Column %-2ld", *n);
  std::string rebuilt = out;
  std::istringstream parts{std::string(line)};
  for (std::string part; parts >> part;) {
    unsigned id = 0;
    int v = 0;
    float f = 0;
    char c = 0, extra = 0;
    // ImGui 1.86 writes "UserID=%08X" and reads "UserID=0x%08X": both pass as they came
    const bool hex = part.starts_with("UserID=0x");
    if (std::sscanf(part.c_str(), hex ? "UserID=0x%8X%c" : "UserID=%8X%c", &id, &extra) == 1) std::snprintf(out, sizeof out, hex ? " UserID=0x%08X" : " UserID=%08X", id);
    else if (std::sscanf(part.c_str(), "Width=%d%c", &v, &extra) == 1 && v >= 0 && v <= 100000) std::snprintf(out, sizeof out, " Width=%d", v);
    else if (std::sscanf(part.c_str(), "Weight=%f%c", &f, &extra) == 1 && f >= 0 && f <= 1000) std::snprintf(out, sizeof out, " Weight=%.4f", f);
    else if (std::sscanf(part.c_str(), "Visible=%d%c", &v, &extra) == 1 && (v == 0 || v == 1)) std::snprintf(out, sizeof out, " Visible=%d", v);
    else if (std::sscanf(part.c_str(), "Order=%d%c", &v, &extra) == 1 && v >= 0 && v < columns) std::snprintf(out, sizeof out, " Order=%d", v);
    else if (std::sscanf(part.c_str(), "Sort=%d%c%c", &v, &c, &extra) == 2 && v >= 0 && v < columns && (c == 'v' || c == '^')) std::snprintf(out, sizeof out, " Sort=%d%c", v, c);
    else if (part == "/") continue;
    else return std::nullopt;
    rebuilt += out;
  }
  return rebuilt;
}

// The table header's "0xID,COLUMNS" with 1 <= COLUMNS <= kMaxTableColumns.
std::optional<int> table_columns(const std::string& name) {
  unsigned id = 0;
  int columns = 0;
  char extra = 0;
  if (std::sscanf(name.c_str(), "0x%8X,%d%c", &id, &columns, &extra) != 2 || columns < 1 || columns > kMaxTableColumns) return std::nullopt;
  return columns;
}

bool printable_name(const std::string& name) {
  if (name.empty() || name.size() > 200) return false;
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == ']') return false;
  return true;
}

}  // namespace

LayoutText filter_layout(const std::string& ini) {
  LayoutText out;
  enum class Section { None, Window, Table } section = Section::None;
  int columns = 0, sections = 0;
  std::istringstream lines(ini);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line.front() == '[') {
      section = Section::None;
      const std::size_t close = line.find("][");
      const std::string kind = close == std::string::npos ? "" : line.substr(1, close - 1);
      const std::string name = close == std::string::npos || line.back() != ']' ? "" : line.substr(close + 2, line.size() - close - 3);
      const std::optional<int> table = kind == "Table" ? table_columns(name) : std::nullopt;
      if (sections < kMaxLayoutSections && ((kind == "Window" && printable_name(name)) || table)) {
        section = table ? Section::Table : Section::Window;
        columns = table.value_or(0);
        ++sections;
        out.text += (out.text.empty() ? "" : "\n") + line + "\n";
      } else {
        ++out.dropped;
      }
      continue;
    }
    const std::optional<std::string> kept = section == Section::Window ? window_line(line) : section == Section::Table ? column_line(line, columns) : std::nullopt;
    if (kept) out.text += *kept + "\n";
    else if (section != Section::None) ++out.dropped;  // a dropped section's lines count once, with it
  }
  if (!out.text.empty()) out.text += "\n";  // the blank line ImGui ends each section with
  return out;
}

LayoutText read_layout_file(const std::string& path, std::string& notice) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(path, ec)) return {};
  try {
    LayoutText t = filter_layout(read_input_file(path, kMaxLayoutBytes, "layout file"));
    if (t.dropped)
      notice = "The saved window layout " + printable(path) + " had " + std::to_string(t.dropped) +
               " entries the app does not write or with values out of range; they were left out (the layout is saved again as you move a panel).";
    return t;
  } catch (const FileError& e) {
    notice = "The saved window layout is unusable (" + printable(e.what(), 200) + "); the app starts with its default layout and saves a new one.";
    return {};
  }
}

}  // namespace ta::app
