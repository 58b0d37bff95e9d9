// An 8-bit RGB picture and its PNG encoding.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sappo::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // rows top first, 3 bytes per pixel

  std::array<std::uint8_t, 3> at(int column, int row) const {
    const std::size_t i =
        (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(column)) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// PNG bytes, 8-bit RGB. No time, text or gamma chunks and fixed compression settings, so the
// same image always gives the same bytes (with the same zlib).
std::string encode_png(const Image& image);

}  // namespace sappo::render
