// The OSMesa backend: Mesa renders into memory we own, with llvmpipe on the CPU.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstddef>
#include <string>
#include <vector>

#include "sappo/render/target.hpp"

namespace sappo::render {
namespace {

// libOSMesa's entry points, opened once per process and never closed (unloading LLVM while
// its threads may linger is not safe).
struct OsmesaLibrary {
  decltype(&OSMesaCreateContextAttribs) create = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetIntegerv) get_integer = nullptr;
  decltype(&OSMesaGetProcAddress) proc_address = nullptr;
  std::string error;
};

const OsmesaLibrary& library() {
  static const OsmesaLibrary lib = [] {
    OsmesaLibrary l;
    void* handle = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
      if ((handle = ::dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    }
    if (!handle) {
      l.error = "cannot open libOSMesa.so.8 (install the Debian package libosmesa6)";
      return l;
    }
    auto symbol = [&](auto& f, const char* name) {
      f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(::dlsym(handle, name));
      if (!f && l.error.empty()) l.error = std::string("libOSMesa has no ") + name;
    };
    symbol(l.create, "OSMesaCreateContextAttribs");
    symbol(l.destroy, "OSMesaDestroyContext");
    symbol(l.make_current, "OSMesaMakeCurrent");
    symbol(l.get_integer, "OSMesaGetIntegerv");
    symbol(l.proc_address, "OSMesaGetProcAddress");
    return l;
  }();
  return lib;
}

class OsmesaTarget final : public RenderTarget {
 public:
  explicit OsmesaTarget(OSMesaContext context) : context_(context) {
    finish_ = reinterpret_cast<void (*)()>(library().proc_address("glFinish"));
    get_string_ = reinterpret_cast<const GLubyte* (*)(GLenum)>(library().proc_address("glGetString"));
  }
  ~OsmesaTarget() override { library().destroy(context_); }
  OsmesaTarget(const OsmesaTarget&) = delete;
  OsmesaTarget& operator=(const OsmesaTarget&) = delete;

  bool bind(int width, int height, std::string* error) override {
    GLint max_width = 0, max_height = 0;
    library().get_integer(OSMESA_MAX_WIDTH, &max_width);
    library().get_integer(OSMESA_MAX_HEIGHT, &max_height);
    if (width < 1 || height < 1 || width > max_width || height > max_height) {
      *error = "a drawing of " + std::to_string(width) + " x " + std::to_string(height) +
               " pixels is beyond OSMesa's " + std::to_string(max_width) + " x " + std::to_string(max_height);
      return false;
    }
    // The drawing clears what it uses; keeping the buffer of the last size saves a reallocation.
    buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    if (!library().make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      *error = "OSMesa could not bind a " + std::to_string(width) + " x " + std::to_string(height) + " buffer";
      return false;
    }
    return true;
  }

  std::span<const std::uint8_t> pixels() override {
    finish_();  // llvmpipe draws on its own threads until here
    return buffer_;
  }

  GlFunction gl_function(const char* name) const override { return library().proc_address(name); }

  std::string describe() const override {
    const auto* renderer = reinterpret_cast<const char*>(get_string_(GL_RENDERER));
    return std::string("OSMesa ") + (renderer ? renderer : "(no context bound)");
  }

 private:
  OSMesaContext context_;
  std::vector<std::uint8_t> buffer_;
  void (*finish_)() = nullptr;
  const GLubyte* (*get_string_)(GLenum) = nullptr;
};

}  // namespace

std::unique_ptr<RenderTarget> make_osmesa_target(std::string* error) {
  const OsmesaLibrary& lib = library();
  if (!lib.error.empty()) {
    *error = lib.error;
    return nullptr;
  }
  // Compatibility profile: the drawing code uses client-side arrays and the fixed pipeline.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  OSMesaContext context = lib.create(attributes, nullptr);
  if (!context) {
    *error = "OSMesa could not create a GL context";
    return nullptr;
  }
  return std::make_unique<OsmesaTarget>(context);
}

}  // namespace sappo::render
