#include "colormap.hpp"

#include <algorithm>
#include <cmath>

namespace ta::render {

namespace {

struct Anchor {
  double r, g, b;
};

// matplotlib viridis at t = 0, 1/8, ..., 1
constexpr Anchor kViridis[] = {{68, 1, 84},    {71, 45, 123},  {59, 82, 139},  {44, 114, 142}, {33, 145, 140},
                               {40, 174, 128}, {94, 201, 98},  {173, 220, 48}, {253, 231, 37}};
// matplotlib RdBu reversed: blue for low, white in the middle, red for high
constexpr Anchor kDiverging[] = {{5, 48, 97},     {33, 102, 172},  {67, 147, 195},  {146, 197, 222}, {247, 247, 247},
                                 {244, 165, 130}, {214, 96, 77},   {178, 24, 43},   {103, 0, 31}};
// matplotlib YlOrRd
constexpr Anchor kYlOrRd[] = {{255, 255, 204}, {255, 237, 160}, {254, 217, 118}, {254, 178, 76}, {253, 141, 60},
                              {252, 78, 42},    {227, 26, 28},   {189, 0, 38},    {128, 0, 38}};

template <std::size_t N>
Rgba interpolate(const Anchor (&a)[N], double t) {
  t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
  const double x = t * static_cast<double>(N - 1);
  const auto i = std::min(static_cast<std::size_t>(x), N - 2);
  const double f = x - static_cast<double>(i);
  auto mix = [&](double p, double q) { return static_cast<std::uint8_t>(std::lround(p + f * (q - p))); };
  return {mix(a[i].r, a[i + 1].r), mix(a[i].g, a[i + 1].g), mix(a[i].b, a[i + 1].b), 255};
}

}  // namespace

const char* colormap_name(ColorMap m) {
  switch (m) {
    case ColorMap::Viridis: return "viridis";
    case ColorMap::Diverging: return "diverging";
    case ColorMap::YlOrRd: return "ylorrd";
  }
  return "?";
}

std::optional<ColorMap> parse_colormap(const std::string& s) {
  for (auto m : {ColorMap::Viridis, ColorMap::Diverging, ColorMap::YlOrRd})
    if (s == colormap_name(m)) return m;
  return std::nullopt;
}

Rgba sample(ColorMap m, double t) {
  switch (m) {
    case ColorMap::Viridis: return interpolate(kViridis, t);
    case ColorMap::Diverging: return interpolate(kDiverging, t);
    case ColorMap::YlOrRd: return interpolate(kYlOrRd, t);
  }
  return {};
}

}  // namespace ta::render
