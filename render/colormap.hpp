#pragma once
// Colour maps for heatmaps: viridis (default), a red-blue diverging map for signed values, and
// YlOrRd (the thesis's). Anchor colours are matplotlib's, interpolated linearly in sRGB.
#include <cstdint>
#include <optional>
#include <string>

namespace ta::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
  std::uint32_t packed() const { return static_cast<std::uint32_t>(r) | static_cast<std::uint32_t>(g) << 8 | static_cast<std::uint32_t>(b) << 16 | static_cast<std::uint32_t>(a) << 24; }
};

enum class ColorMap { Viridis, Diverging, YlOrRd };
const char* colormap_name(ColorMap m);
std::optional<ColorMap> parse_colormap(const std::string& s);

// t in [0, 1] (clamped).
Rgba sample(ColorMap m, double t);

// Colours outside the data: walls, cells the agent cannot be in, values clipped at r̄_MIN.
inline constexpr Rgba kWall{30, 30, 34, 255};
inline constexpr Rgba kUnreachable{150, 150, 150, 255};
inline constexpr Rgba kClipped{90, 90, 100, 255};
inline constexpr Rgba kGoal{40, 170, 70, 255};
inline constexpr Rgba kBackground{255, 255, 255, 255};
inline constexpr Rgba kInk{20, 20, 24, 255};

}  // namespace ta::render
