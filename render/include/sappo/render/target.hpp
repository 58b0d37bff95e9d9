// Where the maps are drawn: an off-screen GL context with a colour, depth and stencil buffer.
//
// The drawing code issues plain OpenGL (compatibility profile) and needs nothing else from the
// platform, so this interface is all a backend provides. OSMesa (Mesa's llvmpipe, no display,
// no GPU) is the one built here; an EGL surfaceless context with a framebuffer object would be
// a second implementation of these two functions, and no caller would change.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace sappo::render {

class RenderTarget {
 public:
  virtual ~RenderTarget() = default;

  // Makes the context current on this thread with an RGBA8 colour buffer of width × height
  // pixels, a 24-bit depth and an 8-bit stencil buffer. False, with a message, when the size is
  // beyond what the backend can draw or the context is lost.
  virtual bool bind(int width, int height, std::string* error) = 0;

  // The colour buffer once drawing has finished (the backend waits for the GL): RGBA8 rows,
  // bottom row first as GL reads them. Valid until the next bind().
  virtual std::span<const std::uint8_t> pixels() = 0;

  // Short description for logs and benchmarks, e.g. "OSMesa llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string describe() const = 0;
};

// An OSMesa context (software, deterministic). Null with a message when OSMesa cannot create
// one. Creating it costs a few hundred milliseconds (LLVM starts up): reuse it across maps.
std::unique_ptr<RenderTarget> make_osmesa_target(std::string* error);

}  // namespace sappo::render
