#include "render/gl_backend.h"

#include <dlfcn.h>

#include <atomic>
#include <string>

#include "render/gl_context.h"
#include "render/gl_module.h"

namespace hunt::render {

namespace {

std::atomic<int> g_contexts{0};

// Where libhunt_render.so was loaded from: the GL module is installed beside it.
std::string own_directory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&own_directory), &info) == 0 || !info.dli_fname) return "";
  const std::string path = info.dli_fname;
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

}  // namespace

int gl_contexts_created() { return g_contexts.load(); }
void note_gl_context_created() { g_contexts.fetch_add(1); }

struct GlRenderer::Impl {
  std::unique_ptr<GlModule> module;

  GlModule& get() {
    if (module) return *module;
    const std::string path = own_directory() + kGlModuleFile;
    // RTLD_LOCAL: OSMesa's GL symbols stay the module's own. Never closed: GL keeps threads.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      throw RenderError("cannot load the GL renderer " + path + ": " + (why ? why : "?"));
    }
    using Create = GlModule* (*)();
    auto create = reinterpret_cast<Create>(dlsym(handle, kGlModuleEntry));
    if (!create) throw RenderError(path + " has no " + kGlModuleEntry);
    module.reset(create());
    return *module;
  }
};

GlRenderer::GlRenderer() : impl_(std::make_unique<Impl>()) {}
GlRenderer::~GlRenderer() = default;

GlRenderer& GlRenderer::instance() {
  static GlRenderer r;
  return r;
}

void GlRenderer::render(const DrawList& list, Image& out) {
  std::lock_guard<std::mutex> lock(mu_);
  impl_->get().render(list, out);
}

std::string GlRenderer::description() {
  std::lock_guard<std::mutex> lock(mu_);
  return impl_->get().description();
}

void GlRenderer::bare_frame(int width, int height, int triangles, Image& out) {
  std::lock_guard<std::mutex> lock(mu_);
  impl_->get().bare_frame(width, height, triangles, out);
}

Image render_image(const DrawList& list) {
  Image img;
  GlRenderer::instance().render(list, img);
  return img;
}

}  // namespace hunt::render
