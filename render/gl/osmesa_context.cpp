#include "render/gl/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

namespace hunt::render {

namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    // OSMESA_RGBA (OSMESA_RGB draws wrong or black without an error); core 3.3
    // gives 4.5 core on llvmpipe. No depth/stencil here: the backend's FBO has its own.
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw RenderError("OSMesa: cannot create an OpenGL 3.3 core context");
    note_gl_context_created();
    // The default framebuffer is never drawn to (the backend uses an FBO): keep it tiny.
    buffer_.assign(kSide * kSide * 4, 0);
    make_current();
  }
  ~OsMesaContext() override {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }
  void make_current() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide))
      throw RenderError("OSMesa: cannot make the context current");
  }
  std::string description() const override {
    auto str = [](GLenum e) {
      const auto* s = reinterpret_cast<const char*>(glGetString(e));
      return std::string(s ? s : "?");
    };
    return "OSMesa — " + str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
  }

 private:
  static constexpr int kSide = 4;
  OSMesaContext ctx_ = nullptr;
  std::vector<uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace hunt::render
