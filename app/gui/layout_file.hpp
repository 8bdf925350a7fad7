#pragma once
// The saved window layout (imgui.ini), filtered before Dear ImGui reads it. ImGui 1.86 trusts the
// file: "[Table][0x00000001,-100]" makes it allocate a negative column count and crash at every
// launch, and 300,000 sections take minutes to load (its lookups are linear). Only the sections and
// keys the app writes pass, rebuilt from values in range, in a file of bounded size.
#include <string>

namespace ta::app {

inline constexpr std::size_t kMaxLayoutBytes = 256u << 10;  // the app writes about 2 KB
inline constexpr int kMaxLayoutSections = 256;
inline constexpr int kMaxTableColumns = 64;

struct LayoutText {
  std::string text;    // what ImGui may read
  int dropped = 0;     // lines or sections left out
};

// The [Window] and [Table] sections of `ini`, each key checked and written back as ImGui writes it.
LayoutText filter_layout(const std::string& ini);

// The layout file at `path` filtered ("" when there is none); `notice` says once what was left
// out, or that the file was unusable and the default layout is used.
LayoutText read_layout_file(const std::string& path, std::string& notice);

}  // namespace ta::app
