#include "painter.hpp"

#include "gl_api.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace sappo::render {
namespace {

// Blending only for translucent colours: opaque ones are then written exactly.
void set_colour(const GlApi& gl, Rgba c) {
  gl.Color4ub(c.r, c.g, c.b, c.a);
  if (c.a == 255)
    gl.Disable(GL_BLEND);
  else
    gl.Enable(GL_BLEND);
}

}  // namespace

Painter::Painter(RenderTarget& target, int width, int height, int supersample)
    : target_(target), width_(width), height_(height), ss_(supersample) {
  if (!target_.bind(width * supersample, height * supersample, &error_)) return;
  if (!gl_.load(target_, &error_)) return;
  // Every state a drawing may change, set afresh: the context outlives the picture, and the
  // next one must not depend on what came before (a depth mask left off would keep the old
  // depth buffer through the clear below).
  for (const GLenum cap : {GL_DITHER, GL_CULL_FACE, GL_LIGHTING, GL_BLEND, GL_SCISSOR_TEST, GL_STENCIL_TEST,
                           GL_ALPHA_TEST, GL_TEXTURE_2D, GL_DEPTH_TEST}) {
    gl_.Disable(cap);  // dithering, in particular, would make flat colours vary with position
  }
  gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl_.DepthMask(GL_TRUE);
  gl_.StencilMask(0xFF);
  gl_.LineWidth(1.f);
  gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.DisableClientState(GL_COLOR_ARRAY);
  gl_.DisableClientState(GL_TEXTURE_COORD_ARRAY);
  gl_.EnableClientState(GL_VERTEX_ARRAY);
  gl_.ClearStencil(0);
  gl_.ClearDepth(1.0);
  gl_.Clear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  pixel_space();
}

Painter::~Painter() {
  if (!textures_.empty() && gl_.DeleteTextures)
    gl_.DeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
}

void Painter::clear(Rgba c) {
  gl_.ClearColor(c.r / 255.f, c.g / 255.f, c.b / 255.f, c.a / 255.f);
  gl_.Clear(GL_COLOR_BUFFER_BIT);
}

void Painter::pixel_space() {
  world_ = false;
  gl_.Viewport(0, 0, width_ * ss_, height_ * ss_);
  gl_.MatrixMode(GL_PROJECTION);
  gl_.LoadIdentity();
  gl_.Ortho(0.0, width_, height_, 0.0, -1.0, 1.0);
  gl_.MatrixMode(GL_MODELVIEW);
  gl_.LoadIdentity();
  set_depth(false, false);
}

void Painter::world_space(const Matrix4& clip_from_world) {
  world_ = true;
  gl_.Viewport(0, 0, width_ * ss_, height_ * ss_);
  gl_.MatrixMode(GL_PROJECTION);
  gl_.LoadMatrixd(clip_from_world.data());
  gl_.MatrixMode(GL_MODELVIEW);
  gl_.LoadIdentity();
  gl_.DepthFunc(GL_LEQUAL);
  set_depth(true, true);
}

void Painter::set_depth(bool test, bool write) {
  if (test)
    gl_.Enable(GL_DEPTH_TEST);
  else
    gl_.Disable(GL_DEPTH_TEST);
  gl_.DepthMask(write ? GL_TRUE : GL_FALSE);
}

void Painter::set_colour_write(bool on) {
  const GLboolean b = on ? GL_TRUE : GL_FALSE;
  gl_.ColorMask(b, b, b, b);
}

void Painter::clip(int x, int y, int w, int h) {
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Scissor(x * ss_, (height_ - y - h) * ss_, w * ss_, h * ss_);
}

void Painter::unclip() { gl_.Disable(GL_SCISSOR_TEST); }

void Painter::stencil_rings(const Rings& rings, double z) {
  // Front faces add one, back faces subtract one: the stencil holds the winding number.
  GLboolean depth_on = gl_.IsEnabled(GL_DEPTH_TEST);
  GLboolean colour[4];
  gl_.GetBooleanv(GL_COLOR_WRITEMASK, colour);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  GLboolean depth_write;
  gl_.GetBooleanv(GL_DEPTH_WRITEMASK, &depth_write);
  gl_.DepthMask(GL_FALSE);
  gl_.Enable(GL_STENCIL_TEST);
  gl_.StencilMask(0x7F);
  gl_.StencilFunc(GL_ALWAYS, 0, 0x7F);
  gl_.StencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
  gl_.StencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
  const auto zf = static_cast<float>(z);
  for (const auto& ring : rings) {
    if (ring.size() < 3) continue;
    scratch_.clear();
    for (const Vec2 p : ring) {
      scratch_.push_back(static_cast<float>(p.x));
      scratch_.push_back(static_cast<float>(p.y));
      scratch_.push_back(zf);
    }
    gl_.VertexPointer(3, GL_FLOAT, 0, scratch_.data());
    gl_.DrawArrays(GL_TRIANGLE_FAN, 0, static_cast<GLsizei>(ring.size()));
  }
  gl_.ColorMask(colour[0], colour[1], colour[2], colour[3]);
  gl_.DepthMask(depth_write);
  if (depth_on) gl_.Enable(GL_DEPTH_TEST);
}

void Painter::quad(Vec2 p0, Vec2 p1, double z, const Texture* texture) {
  const auto zf = static_cast<float>(z);
  const float corners[] = {
      static_cast<float>(p0.x), static_cast<float>(p0.y), zf, static_cast<float>(p1.x), static_cast<float>(p0.y), zf,
      static_cast<float>(p1.x), static_cast<float>(p1.y), zf, static_cast<float>(p0.x), static_cast<float>(p1.y), zf};
  const float uv[] = {0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.f, 1.f};
  if (texture) {
    gl_.Enable(GL_TEXTURE_2D);
    gl_.BindTexture(GL_TEXTURE_2D, texture->id);
    gl_.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    gl_.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl_.TexCoordPointer(2, GL_FLOAT, 0, uv);
  }
  gl_.VertexPointer(3, GL_FLOAT, 0, corners);
  gl_.DrawArrays(GL_TRIANGLE_FAN, 0, 4);
  if (texture) {
    gl_.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    gl_.Disable(GL_TEXTURE_2D);
  }
}

void Painter::fill(const Rings& rings, Rgba colour, double z) {
  geometry::Box box = geometry::Box::none();
  for (const auto& ring : rings) {
    for (const Vec2 p : ring) box.extend(p);
  }
  if (box.empty()) return;
  stencil_rings(rings, z);
  // Paints where the winding number is non-zero and resets the stencil there (the box covers
  // every sample the rings touched), so the next fill starts from zero.
  gl_.StencilMask(0xFF);
  gl_.StencilFunc(GL_NOTEQUAL, 0, 0x7F);
  gl_.StencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  set_colour(gl_, colour);
  quad(box.min, box.max, z, nullptr);
  gl_.Disable(GL_STENCIL_TEST);
  gl_.Disable(GL_BLEND);
}

void Painter::image(const Texture& texture, Vec2 p0, Vec2 p1, double z, bool blend) {
  if (blend)
    gl_.Enable(GL_BLEND);
  else
    gl_.Disable(GL_BLEND);
  quad(p0, p1, z, &texture);
  gl_.Disable(GL_BLEND);
}

void Painter::vertices(unsigned mode, std::span<const Vertex> vertices, bool blend) {
  if (vertices.empty()) return;
  if (blend)
    gl_.Enable(GL_BLEND);
  else
    gl_.Disable(GL_BLEND);
  gl_.EnableClientState(GL_COLOR_ARRAY);
  gl_.VertexPointer(3, GL_FLOAT, sizeof(Vertex), &vertices[0].x);
  gl_.ColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &vertices[0].colour);
  gl_.DrawArrays(mode, 0, static_cast<GLsizei>(vertices.size()));
  gl_.DisableClientState(GL_COLOR_ARRAY);
  gl_.Disable(GL_BLEND);
}

void Painter::triangles(std::span<const Vertex> v, bool blend) { vertices(GL_TRIANGLES, v, blend); }

void Painter::lines(std::span<const Vertex> v, double width, bool blend) {
  gl_.LineWidth(static_cast<GLfloat>(width * ss_));
  vertices(GL_LINES, v, blend);
  gl_.LineWidth(1.f);
}

void Painter::stroke(std::span<const Vec2> points, double width, Rgba colour, bool closed) {
  if (points.size() < 2) return;
  std::vector<Vertex> quads;
  const double half = width / 2.0;
  auto segment = [&](Vec2 a, Vec2 b) {
    const double len = geometry::distance(a, b);
    if (len <= 0.0) return;
    const Vec2 d = (1.0 / len) * (b - a);
    const Vec2 n{-d.y, d.x};
    const Vec2 a0 = a - half * d, b0 = b + half * d;  // square caps close the joints
    const Vec2 c[4] = {a0 + half * n, b0 + half * n, b0 - half * n, a0 - half * n};
    for (int i : {0, 1, 2, 0, 2, 3}) {
      quads.push_back({static_cast<float>(c[i].x), static_cast<float>(c[i].y), 0.f, colour});
    }
  };
  for (std::size_t i = 0; i + 1 < points.size(); ++i) segment(points[i], points[i + 1]);
  if (closed) segment(points.back(), points.front());
  triangles(quads, colour.a != 255);
}

Texture Painter::upload(int w, int h, std::span<const Rgba> texels, bool linear) {
  GLuint id = 0;
  gl_.GenTextures(1, &id);
  textures_.push_back(id);
  gl_.BindTexture(GL_TEXTURE_2D, id);
  const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  return {id, w, h};
}

Image Painter::finish() {
  Image image;
  image.width = width_;
  image.height = height_;
  image.rgb.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3, 0);
  const auto pixels = target_.pixels();
  const std::size_t big_w = static_cast<std::size_t>(width_) * static_cast<std::size_t>(ss_);
  const std::size_t big_h = static_cast<std::size_t>(height_) * static_cast<std::size_t>(ss_);
  const auto ss = static_cast<std::size_t>(ss_);
  const std::uint32_t n = static_cast<std::uint32_t>(ss * ss), half = n / 2;
  std::vector<std::uint32_t> sums(static_cast<std::size_t>(width_) * 3);
  for (std::size_t row = 0; row < static_cast<std::size_t>(height_); ++row) {
    std::fill(sums.begin(), sums.end(), 0u);
    for (std::size_t k = 0; k < ss; ++k) {
      // GL rows run bottom up; output rows top down.
      const std::uint8_t* src = pixels.data() + (big_h - 1 - (row * ss + k)) * big_w * 4;
      for (std::size_t col = 0; col < static_cast<std::size_t>(width_); ++col) {
        std::uint32_t* s = &sums[col * 3];
        for (std::size_t j = 0; j < ss; ++j, src += 4) {
          s[0] += src[0];
          s[1] += src[1];
          s[2] += src[2];
        }
      }
    }
    std::uint8_t* dst = image.rgb.data() + row * static_cast<std::size_t>(width_) * 3;
    for (std::size_t i = 0; i < sums.size(); ++i) {
      dst[i] = static_cast<std::uint8_t>((sums[i] + half) / n);
    }
  }
  return image;
}

}  // namespace sappo::render
