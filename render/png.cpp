#include "png.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <stdexcept>

namespace ta::render {

Rgba Image::at(int x, int y) const {
  const auto i = static_cast<std::size_t>((y * width + x) * 4);
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

std::vector<std::uint8_t> encode_png(const Image& image) {
  std::vector<std::uint8_t> out;
  auto sink = [](void* ctx, void* data, int size) {
    auto* v = static_cast<std::vector<std::uint8_t>*>(ctx);
    v->insert(v->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
  };
  if (!stbi_write_png_to_func(sink, &out, image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw std::runtime_error("PNG encoding failed");
  return out;
}

Image decode_png(const std::vector<std::uint8_t>& png) {
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &n, 4);
  if (!px) throw std::runtime_error("not a PNG");
  Image img{w, h, std::vector<std::uint8_t>(px, px + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4)};
  stbi_image_free(px);
  return img;
}

Image image_from_gl_rows(int width, int height, const std::vector<std::uint8_t>& px) {
  Image img{width, height, std::vector<std::uint8_t>(px.size())};
  const auto row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(px.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(height - 1 - y)), row,
                img.rgba.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(y)));
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

}  // namespace ta::render
