// Where the maps are drawn: an off-screen GL context with a colour, depth and stencil buffer.
//
// The drawing code issues plain OpenGL (compatibility profile) through the functions the target
// hands out, and needs nothing else from the platform, so this interface is all a backend
// provides. OSMesa (Mesa's llvmpipe on the CPU: no display, no GPU) is the one built here; an
// EGL surfaceless context with a framebuffer object would be a second implementation of these
// four functions (eglGetProcAddress for gl_function), and no caller would change.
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

  // A GL entry point by name ("glDrawArrays") for the bound context, or null.
  using GlFunction = void (*)();
  virtual GlFunction gl_function(const char* name) const = 0;

  // Short description for logs and benchmarks, e.g. "OSMesa llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string describe() const = 0;
};

// An OSMesa context (software, deterministic). libOSMesa is opened here, on first use, rather
// than linked: a program that never draws never loads it. Null with a message when the library
// is missing or cannot create a context. The first maps drawn in a context cost a few hundred
// milliseconds more than later ones (LLVM compiles its shaders): reuse it across maps.
std::unique_ptr<RenderTarget> make_osmesa_target(std::string* error);

}  // namespace sappo::render
