#include "text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <climits>
#include <cstddef>
#include <filesystem>
#include <fstream>

#include "sappo/geometry/io.hpp"
#include "sappo/geometry/limits.hpp"

namespace sappo::render {
namespace {

// Code points of a UTF-8 string; a malformed byte becomes U+FFFD.
std::vector<char32_t> decode_utf8(std::string_view s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    bool good = true;
    for (int k = 1; k <= extra; ++k) {
      const auto d = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      good = good && (d & 0xC0) == 0x80;
      cp = (cp << 6) | (d & 0x3F);
    }
    out.push_back(good ? cp : char32_t{0xFFFD});
    i += static_cast<std::size_t>(good ? extra + 1 : 1);
  }
  return out;
}

}  // namespace

struct Fonts::Impl {
  std::string dir;
  FT_Library library = nullptr;
  FT_Face regular = nullptr;
  FT_Face bold = nullptr;
  std::string regular_bytes;  // FreeType reads faces from memory we keep alive
  std::string bold_bytes;

  ~Impl() {
    if (regular) FT_Done_Face(regular);
    if (bold) FT_Done_Face(bold);
    if (library) FT_Done_FreeType(library);
  }

  FT_Face face(int px, bool want_bold) const {
    FT_Face f = want_bold ? bold : regular;
    FT_Set_Pixel_Sizes(f, 0, static_cast<FT_UInt>(px));
    return f;
  }

  // Lays the glyphs out on a pen line; calls `glyph(slot, pen_x)` with each rendered glyph.
  template <class F>
  int layout(std::string_view utf8, int px, bool want_bold, bool render, F&& glyph) const {
    FT_Face f = face(px, want_bold);
    const bool kerning = FT_HAS_KERNING(f);
    FT_UInt previous = 0;
    long pen = 0;  // 26.6 fixed point
    const FT_Int32 flags = FT_LOAD_TARGET_LIGHT | (render ? FT_LOAD_RENDER : FT_LOAD_DEFAULT);
    for (const char32_t cp : decode_utf8(utf8)) {
      const FT_UInt index = FT_Get_Char_Index(f, cp);
      if (kerning && previous && index) {
        FT_Vector delta;
        FT_Get_Kerning(f, previous, index, FT_KERNING_DEFAULT, &delta);
        pen += delta.x;
      }
      if (FT_Load_Glyph(f, index, flags) != 0) continue;
      glyph(f->glyph, static_cast<int>((pen + 32) >> 6));
      pen += f->glyph->advance.x;
      previous = index;
    }
    return static_cast<int>((pen + 32) >> 6);
  }
};

Fonts::Fonts(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Fonts::~Fonts() = default;

std::unique_ptr<Fonts> Fonts::load(const std::string& dir, std::string* error) {
  auto impl = std::make_unique<Impl>();
  impl->dir = dir;
  auto read = [&](const char* name, std::string* bytes) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    // --font-dir is the user's: the font is read as every input file is (a regular file only).
    auto text = geometry::read_input_file(path, geometry::limits::kMaxJsonFileBytes);
    if (text.ok()) *bytes = std::move(*text.value);
    if (!text.ok() || bytes->empty()) {
      *error = "font " + path + " cannot be read (install the Debian package fonts-dejavu-core)";
      if (!text.ok() && text.error->message.rfind("cannot be read", 0) != 0) *error += ": " + text.error->message;
      return false;
    }
    return true;
  };
  if (!read("DejaVuSans.ttf", &impl->regular_bytes) || !read("DejaVuSans-Bold.ttf", &impl->bold_bytes)) {
    return nullptr;
  }
  if (FT_Init_FreeType(&impl->library) != 0) {
    *error = "FreeType could not start";
    return nullptr;
  }
  auto open = [&](const std::string& bytes, FT_Face* face, const char* name) {
    if (FT_New_Memory_Face(impl->library, reinterpret_cast<const FT_Byte*>(bytes.data()),
                           static_cast<FT_Long>(bytes.size()), 0, face) != 0) {
      *error = "font " + (std::filesystem::path(dir) / name).string() + " is not a font FreeType reads";
      return false;
    }
    return true;
  };
  if (!open(impl->regular_bytes, &impl->regular, "DejaVuSans.ttf") ||
      !open(impl->bold_bytes, &impl->bold, "DejaVuSans-Bold.ttf")) {
    return nullptr;
  }
  return std::unique_ptr<Fonts>(new Fonts(std::move(impl)));
}

const std::string& Fonts::dir() const { return impl_->dir; }

int Fonts::width(std::string_view utf8, int px, bool bold) const {
  return impl_->layout(utf8, px, bold, false, [](FT_GlyphSlot, int) {});
}

int Fonts::height(int px, bool bold) const {
  FT_Face f = impl_->face(px, bold);
  return static_cast<int>((f->size->metrics.ascender + 63) >> 6) +
         static_cast<int>((-f->size->metrics.descender + 63) >> 6);
}

TextBitmap Fonts::render(std::string_view utf8, int px, bool bold) const {
  FT_Face f = impl_->face(px, bold);
  const int ascent = static_cast<int>((f->size->metrics.ascender + 63) >> 6);
  const int descent = static_cast<int>((-f->size->metrics.descender + 63) >> 6);
  // First pass: the horizontal extent, including glyphs that reach left of the pen.
  int left = 0, right = 0;
  const int advance = impl_->layout(utf8, px, bold, true, [&](FT_GlyphSlot g, int pen) {
    left = std::min(left, pen + g->bitmap_left);
    right = std::max(right, pen + g->bitmap_left + static_cast<int>(g->bitmap.width));
  });
  right = std::max(right, advance);
  TextBitmap out;
  out.width = right - left;
  out.height = ascent + descent;
  out.baseline = ascent;
  out.alpha.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height), 0);
  impl_->layout(utf8, px, bold, true, [&](FT_GlyphSlot g, int pen) {
    const FT_Bitmap& bm = g->bitmap;
    const int x0 = pen + g->bitmap_left - left;
    const int y0 = ascent - g->bitmap_top;
    for (int r = 0; r < static_cast<int>(bm.rows); ++r) {
      const int y = y0 + r;
      if (y < 0 || y >= out.height) continue;
      for (int c = 0; c < static_cast<int>(bm.width); ++c) {
        const int x = x0 + c;
        if (x < 0 || x >= out.width) continue;
        std::uint8_t& dst =
            out.alpha[static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x)];
        dst = std::max(dst, bm.buffer[r * bm.pitch + c]);
      }
    }
  });
  return out;
}

TextBitmap halo_of(const TextBitmap& text, int radius) {
  TextBitmap out;
  out.width = text.width + 2 * radius;
  out.height = text.height + 2 * radius;
  out.baseline = text.baseline + radius;
  out.alpha.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height), 0);
  for (int y = 0; y < text.height; ++y) {
    for (int x = 0; x < text.width; ++x) {
      const std::uint8_t a = text.alpha[static_cast<std::size_t>(y * text.width + x)];
      if (a == 0) continue;
      for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
          if (dx * dx + dy * dy > radius * radius + radius) continue;
          std::uint8_t& dst = out.alpha[static_cast<std::size_t>((y + radius + dy) * out.width + (x + radius + dx))];
          dst = std::max(dst, a);
        }
      }
    }
  }
  return out;
}

}  // namespace sappo::render
