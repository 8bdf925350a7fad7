#include "gif.hpp"

#include <gif_lib.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>

namespace ta::render {
namespace {

struct Sink {
  std::vector<std::uint8_t>* bytes;
};
int write_bytes(GifFileType* gif, const GifByteType* data, int n) {
  auto* sink = static_cast<Sink*>(gif->UserData);
  sink->bytes->insert(sink->bytes->end(), data, data + n);
  return n;
}

struct Source {
  const std::vector<std::uint8_t>* bytes;
  std::size_t at = 0;
};
int read_bytes(GifFileType* gif, GifByteType* data, int n) {
  auto* src = static_cast<Source*>(gif->UserData);
  const std::size_t k = std::min(static_cast<std::size_t>(std::max(n, 0)), src->bytes->size() - src->at);
  if (k > 0) std::memcpy(data, src->bytes->data() + src->at, k);  // an empty input has no data() to copy from
  src->at += k;
  return static_cast<int>(k);
}

void check(int status, GifFileType* gif, const char* what) {
  if (status != GIF_OK) throw GifError(std::string("GIF ") + what + ": " + (GifErrorString(gif ? gif->Error : 0) ? GifErrorString(gif ? gif->Error : 0) : "failed"));
}

// One frame quantised to at most 256 colours: indices and palette.
struct Quantised {
  std::vector<GifByteType> index;
  std::vector<GifColorType> palette;
};
Quantised quantise(const Image& img) {
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  std::vector<GifByteType> r(n), g(n), b(n);
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = img.rgba[4 * i];
    g[i] = img.rgba[4 * i + 1];
    b[i] = img.rgba[4 * i + 2];
  }
  Quantised q{std::vector<GifByteType>(n), std::vector<GifColorType>(256)};
  int size = 256;
  if (GifQuantizeBuffer(static_cast<unsigned>(img.width), static_cast<unsigned>(img.height), &size, r.data(), g.data(), b.data(), q.index.data(), q.palette.data()) != GIF_OK)
    throw GifError("GIF: could not quantise a frame");
  return q;
}

}  // namespace

std::vector<std::uint8_t> encode_gif(const std::vector<Image>& frames, int delay_cs) {
  if (frames.empty()) throw GifError("GIF: no frames");
  for (const Image& f : frames)
    if (f.width != frames[0].width || f.height != frames[0].height || f.width <= 0 || f.height <= 0) throw GifError("GIF: frames differ in size");
  std::vector<std::uint8_t> out;
  Sink sink{&out};
  int err = 0;
  GifFileType* gif = EGifOpen(&sink, write_bytes, &err);
  if (!gif) throw GifError(std::string("GIF: ") + GifErrorString(err));
  std::unique_ptr<GifFileType, void (*)(GifFileType*)> guard(gif, [](GifFileType* g) { EGifCloseFile(g, nullptr); });
  EGifSetGifVersion(gif, true);
  check(EGifPutScreenDesc(gif, frames[0].width, frames[0].height, 8, 0, nullptr), gif, "screen");
  // loop forever (the NETSCAPE2.0 application extension)
  const GifByteType app[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'}, loop[] = {1, 0, 0};
  check(EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE), gif, "extension");
  check(EGifPutExtensionBlock(gif, sizeof app, app), gif, "extension");
  check(EGifPutExtensionBlock(gif, sizeof loop, loop), gif, "extension");
  check(EGifPutExtensionTrailer(gif), gif, "extension");
  for (const Image& f : frames) {
    Quantised q = quantise(f);
    GraphicsControlBlock gcb{DISPOSE_DO_NOT, false, delay_cs, NO_TRANSPARENT_COLOR};
    GifByteType ext[4];
    const auto len = EGifGCBToExtension(&gcb, ext);
    check(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(len), ext), gif, "frame delay");
    ColorMapObject* map = GifMakeMapObject(256, q.palette.data());
    if (!map) throw GifError("GIF: out of memory");
    const int status = EGifPutImageDesc(gif, 0, 0, f.width, f.height, false, map);
    GifFreeMapObject(map);
    check(status, gif, "frame");
    for (int y = 0; y < f.height; ++y) check(EGifPutLine(gif, q.index.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(f.width), f.width), gif, "pixels");
  }
  guard.release();
  if (EGifCloseFile(gif, &err) != GIF_OK) throw GifError(std::string("GIF: ") + GifErrorString(err));
  return out;
}

std::vector<Image> decode_gif(const std::vector<std::uint8_t>& bytes) {
  Source src{&bytes};
  int err = 0;
  GifFileType* gif = DGifOpen(&src, read_bytes, &err);
  if (!gif) throw GifError(std::string("GIF: ") + GifErrorString(err));
  std::unique_ptr<GifFileType, void (*)(GifFileType*)> guard(gif, [](GifFileType* g) { DGifCloseFile(g, nullptr); });
  check(DGifSlurp(gif), gif, "decode");
  std::vector<Image> out;
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& s = gif->SavedImages[i];
    const ColorMapObject* map = s.ImageDesc.ColorMap ? s.ImageDesc.ColorMap : gif->SColorMap;
    if (!map || s.ImageDesc.Left != 0 || s.ImageDesc.Top != 0 || s.ImageDesc.Width != gif->SWidth || s.ImageDesc.Height != gif->SHeight)
      throw GifError("GIF: only full frames with a colour map are read");
    Image img{gif->SWidth, gif->SHeight, std::vector<std::uint8_t>(static_cast<std::size_t>(gif->SWidth) * static_cast<std::size_t>(gif->SHeight) * 4)};
    for (std::size_t p = 0; p < img.rgba.size() / 4; ++p) {
      const int k = s.RasterBits[p];
      if (k >= map->ColorCount) throw GifError("GIF: a pixel outside its colour map");
      const GifColorType c = map->Colors[k];
      img.rgba[4 * p] = c.Red;
      img.rgba[4 * p + 1] = c.Green;
      img.rgba[4 * p + 2] = c.Blue;
      img.rgba[4 * p + 3] = 255;
    }
    out.push_back(std::move(img));
  }
  return out;
}

}  // namespace ta::render
