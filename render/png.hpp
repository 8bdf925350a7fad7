#pragma once
// RGBA images and their PNG encoding (stb_image_write / stb_image), shared by the headless
// renderer and the desktop app's export and screenshots.
#include <cstdint>
#include <vector>

#include "colormap.hpp"

namespace ta::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // rows top first
  Rgba at(int x, int y) const;
};

std::vector<std::uint8_t> encode_png(const Image& image);
Image decode_png(const std::vector<std::uint8_t>& png);
// OpenGL reads rows bottom first: flips them and makes every pixel opaque.
Image image_from_gl_rows(int width, int height, const std::vector<std::uint8_t>& rgba_bottom_first);

}  // namespace ta::render
