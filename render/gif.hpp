#pragma once
// Animated GIFs (giflib) of rendered frames, for slides: each frame quantised to its own
// 256-colour palette (giflib's median cut), looping forever.
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "png.hpp"

namespace ta::render {

class GifError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Frames of one size; delay between frames in hundredths of a second. Throws GifError.
std::vector<std::uint8_t> encode_gif(const std::vector<Image>& frames, int delay_cs);
// Every frame of a GIF as RGBA (opaque), for checks. Throws GifError.
std::vector<Image> decode_gif(const std::vector<std::uint8_t>& gif);

}  // namespace ta::render
