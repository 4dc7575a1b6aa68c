// What the GL module (libhunt_gl.so: render/gl/, OSMesa and the GL drawing code) gives
// GlRenderer. OSMesa brings LLVM, whose loading is most of a process's start-up (~50 ms), so
// libhunt_render does not link it: GlRenderer dlopens the module, from the directory
// libhunt_render itself was loaded from, the first time something is drawn with GL. A run,
// a batch or `import hunt` that draws nothing never loads it.
#pragma once

#include <string>

#include "render/draw_list.h"
#include "render/image.h"

namespace hunt::render {

class GlModule {
 public:
  virtual ~GlModule() = default;
  // As GlRenderer's (render/gl_backend.h), called with its mutex held.
  virtual void render(const DrawList& list, Image& out) = 0;
  virtual std::string description() = 0;
  virtual void bare_frame(int width, int height, int triangles, Image& out) = 0;
};

// The module's file name, and the C entry point it exports (returns a new GlModule).
inline constexpr const char* kGlModuleFile = "libhunt_gl.so";
inline constexpr const char* kGlModuleEntry = "hunt_gl_module_create";

}  // namespace hunt::render
