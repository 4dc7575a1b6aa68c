// Backend 1: a DrawList rasterised with OpenGL (OSMesa's llvmpipe) into an RGBA image.
//
// Anti-aliasing is analytic, in the fragment shader, not MSAA (measured: ~1.5 ms for a typical
// 800×800 scene against ~7 ms with 4× MSAA): every primitive is one instanced quad carrying its
// signed-distance parameters — circles, capsule line segments, sector wedges, convex polygons
// (edge distances), glyphs (coverage from the FreeType atlas) — and the shader turns the
// distance into coverage over a one-pixel ramp. The list is drawn in order in as few instanced
// draws as the clip changes allow; filled paths (any shape, even-odd) go through the stencil
// buffer and are not edge-antialiased (draw an outline over them when it matters).
// Overlapping pieces of one semi-transparent polyline (its joints) blend twice.
//
// The GL code and OSMesa live in a module, libhunt_gl.so (render/gl/, render/gl_module.h),
// loaded on the first render(): a process that draws nothing with GL never loads OSMesa.
// One GL context per process (gl_context.h), created on the first render() and reused;
// rendering goes into a framebuffer object and is read back with glReadPixels as RGBA, rows
// bottom-up (Image::bottom_up; png_writer flips them for free).
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "render/draw_list.h"
#include "render/image.h"

namespace hunt::render {

class GlRenderer {
 public:
  // The process-wide renderer. Creating it does not touch GL; the first render() does.
  static GlRenderer& instance();
  ~GlRenderer();

  // Rasterises `list` into `out` (resized to the list's size; rows bottom-up). Serialised by a
  // mutex, so any thread may call it. Throws RenderError.
  void render(const DrawList& list, Image& out);
  // The context's renderer and GL version (creates the context).
  std::string description();

  // A bare baseline for the benchmark: clear, draw `triangles` solid triangles from a static
  // buffer (no blending, no text, no anti-aliasing) and read back into `out`.
  void bare_frame(int width, int height, int triangles, Image& out);

 private:
  GlRenderer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::mutex mu_;
};

// Convenience: render a list to a new image.
Image render_image(const DrawList& list);

}  // namespace hunt::render
