// PNG encoding with libpng into memory.
#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <string>
#include <vector>

#include "sappo/render/image.hpp"

namespace sappo::render {
namespace {

void append(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void flush(png_structp) {}

// libpng reports errors by longjmp, which skips destructors: this frame holds plain pointers
// only, everything with a destructor belongs to the caller.
bool write(png_structp png, png_infop info, int width, int height, png_bytepp rows, std::string* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, out, append, flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Fixed settings: maps are large flat areas, which the SUB and UP filters with a fast zlib
  // level compress almost as well as an exhaustive search, at a fraction of the time.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB | PNG_FILTER_UP);
  png_set_compression_level(png, 3);
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  return true;
}

}  // namespace

std::string encode_png(const Image& image) {
  std::string out;
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    rows[r] = const_cast<png_bytep>(image.rgb.data() + r * stride);
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return {};
  png_infop info = png_create_info_struct(png);
  const bool ok = info && write(png, info, image.width, image.height, rows.data(), &out);
  png_destroy_write_struct(&png, &info);
  return ok ? out : std::string();
}

}  // namespace sappo::render
