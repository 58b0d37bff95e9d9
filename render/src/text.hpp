// Text as real glyphs: FreeType rasterises DejaVu Sans (fonts-dejavu-core) into coverage
// bitmaps, which the painter draws at whole output pixels so that the hinted glyphs stay crisp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sappo::render {

// One line of text, rows top first; `baseline` is the row the letters stand on.
struct TextBitmap {
  int width = 0;
  int height = 0;
  int baseline = 0;
  std::vector<std::uint8_t> alpha;
};

class Fonts {
 public:
  // Reads DejaVuSans.ttf and DejaVuSans-Bold.ttf from `dir`; null with a message naming the
  // file when either is missing or unreadable.
  static std::unique_ptr<Fonts> load(const std::string& dir, std::string* error);
  ~Fonts();
  Fonts(const Fonts&) = delete;
  Fonts& operator=(const Fonts&) = delete;

  const std::string& dir() const;
  // `px` pixels per em. The box is the font's full line (ascender to descender), so that texts
  // of one size line up whatever letters they hold.
  TextBitmap render(std::string_view utf8, int px, bool bold) const;
  int width(std::string_view utf8, int px, bool bold) const;
  int height(int px, bool bold) const;  // of every bitmap render() makes at this size

 private:
  struct Impl;
  explicit Fonts(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The bitmap grown by `radius` pixels on every side with its coverage spread over a disc of
// that radius: drawn in a light colour under the text it keeps letters legible on any floor.
TextBitmap halo_of(const TextBitmap& text, int radius);

}  // namespace sappo::render
