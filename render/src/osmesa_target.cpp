// The OSMesa backend: Mesa renders into memory we own, with llvmpipe on the CPU.
#include <GL/osmesa.h>

#include <cstddef>
#include <string>
#include <vector>

#include "sappo/render/target.hpp"

namespace sappo::render {
namespace {

class OsmesaTarget final : public RenderTarget {
 public:
  explicit OsmesaTarget(OSMesaContext context) : context_(context) {}
  ~OsmesaTarget() override { OSMesaDestroyContext(context_); }
  OsmesaTarget(const OsmesaTarget&) = delete;
  OsmesaTarget& operator=(const OsmesaTarget&) = delete;

  bool bind(int width, int height, std::string* error) override {
    GLint max_width = 0, max_height = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
    if (width < 1 || height < 1 || width > max_width || height > max_height) {
      *error = "a drawing of " + std::to_string(width) + " x " + std::to_string(height) +
               " pixels is beyond OSMesa's " + std::to_string(max_width) + " x " +
               std::to_string(max_height);
      return false;
    }
    // The drawing clears what it uses; keeping the buffer of the last size saves a reallocation.
    buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      *error = "OSMesa could not bind a " + std::to_string(width) + " x " +
               std::to_string(height) + " buffer";
      return false;
    }
    return true;
  }

  std::span<const std::uint8_t> pixels() override {
    glFinish();  // llvmpipe draws on its own threads until here
    return buffer_;
  }

  std::string describe() const override {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string("OSMesa ") + (renderer ? renderer : "(no context bound)");
  }

 private:
  OSMesaContext context_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<RenderTarget> make_osmesa_target(std::string* error) {
  // Compatibility profile: the drawing code uses client-side arrays and the fixed pipeline.
  const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_STENCIL_BITS, 8,           OSMESA_PROFILE,    OSMESA_COMPAT_PROFILE,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) {
    *error = "OSMesa could not create a GL context (is libosmesa6 installed?)";
    return nullptr;
  }
  return std::make_unique<OsmesaTarget>(context);
}

}  // namespace sappo::render
