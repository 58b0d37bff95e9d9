// Drawing primitives over a RenderTarget's GL context, supersampled for anti-aliasing.
//
// Everything is drawn `supersample` times larger than the output and box-filtered down in
// finish(): OSMesa has no multisampling, and a box filter of our own is deterministic. A pixel
// wholly inside one flat-coloured area keeps that colour exactly, which the pixel tests rely on.
//
// Polygons are filled with the stencil buffer ("stencil, then cover"): a triangle fan of every
// ring counts the winding number of each sample, then one quad paints the samples whose count is
// non-zero. That fills any polygon exactly, holes and touching vertices included, with no
// triangulation to go wrong. It costs two passes over the polygon's box, so large regions with
// thousands of vertices (the floor layers) come as textures instead (views.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gl_api.hpp"
#include "sappo/geometry/types.hpp"
#include "sappo/render/image.hpp"
#include "sappo/render/target.hpp"

namespace sappo::render {

using geometry::Vec2;

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(Rgba, Rgba) = default;
};
static_assert(sizeof(Rgba) == 4, "texels are uploaded as arrays of Rgba");

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

// A vertex of a coloured mesh.
struct Vertex {
  float x = 0.f, y = 0.f, z = 0.f;
  Rgba colour;
};

// Column-major 4 × 4, as GL takes it.
using Matrix4 = std::array<double, 16>;

using Rings = std::vector<std::vector<Vec2>>;

// A GL texture owned by the painter (released with it).
struct Texture {
  unsigned id = 0;
  int width = 0;
  int height = 0;
};

class Painter {
 public:
  Painter(RenderTarget& target, int width, int height, int supersample);
  ~Painter();
  Painter(const Painter&) = delete;
  Painter& operator=(const Painter&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  int width() const { return width_; }
  int height() const { return height_; }

  void clear(Rgba colour);

  // 2D in output pixels, x right, y down, no depth (the state after construction).
  void pixel_space();
  // 3D through a clip-from-world matrix, depth test and writes on.
  void world_space(const Matrix4& clip_from_world);
  void set_depth(bool test, bool write);
  void set_colour_write(bool on);
  // Restricts drawing to the output-pixel rectangle [x, x + w) × [y, y + h) until unclip().
  void clip(int x, int y, int w, int h);
  void unclip();

  // Fills the rings (non-zero winding) lying in the plane z of the current space.
  void fill(const Rings& rings, Rgba colour, double z = 0.0);
  // `texture` stretched over the rectangle [p0, p1] in the plane z (texel row 0 at p0.y),
  // blended by its alpha when `blend`.
  void image(const Texture& texture, Vec2 p0, Vec2 p1, double z = 0.0, bool blend = false);

  // Triangles (three vertices each), blended when `blend`.
  void triangles(std::span<const Vertex> vertices, bool blend = false);
  // Line segments (two vertices each) `width` output pixels wide, in the current space.
  void lines(std::span<const Vertex> vertices, double width, bool blend = false);
  // A polyline of the given width with square caps (2D).
  void stroke(std::span<const Vec2> points, double width, Rgba colour, bool closed = false);
  // RGBA8 texels; nearest-neighbour sampling, or bilinear when `linear`.
  Texture upload(int w, int h, std::span<const Rgba> texels, bool linear = false);

  // Reads the drawing back and box-filters it to the output size.
  Image finish();

 private:
  void stencil_rings(const Rings& rings, double z);
  void quad(Vec2 p0, Vec2 p1, double z, const Texture* texture);
  void vertices(unsigned mode, std::span<const Vertex> vertices, bool blend);  // a GL primitive mode

  RenderTarget& target_;
  GlApi gl_;
  int width_;
  int height_;
  int ss_;
  bool world_ = false;
  std::string error_;
  std::vector<float> scratch_;
  std::vector<unsigned> textures_;
};

// Rings of polygons through a point mapping (world → the painter's current space).
template <class Map>
Rings rings_of(const geometry::MultiPolygon& polygons, Map&& map) {
  Rings out;
  for (const auto& polygon : polygons) {
    auto add = [&](const geometry::Ring& ring) {
      std::vector<Vec2> r;
      r.reserve(ring.size());
      for (const Vec2 p : ring) r.push_back(map(p));
      out.push_back(std::move(r));
    };
    add(polygon.outer);
    for (const auto& hole : polygon.holes) add(hole);
  }
  return out;
}

}  // namespace sappo::render
