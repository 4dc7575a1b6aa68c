// The one small interface between the GL drawing code and whatever provides a GL context:
// OSMesa today (osmesa_context.cpp); a surfaceless-EGL implementation can be added beside it
// (Mesa 25.1 removed OSMesa) without touching gl_backend.cpp. The backend always renders into
// its own framebuffer object, so a context only has to be current, of OpenGL 3.3 core or later.
//
// One context per process, created lazily the first time something is rendered: a run that
// renders nothing never calls into OSMesa (gl_contexts_created() stays 0).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace hunt::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on the calling thread.
  virtual void make_current() = 0;
  // "OSMesa 22.3.6 — llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6"
  virtual std::string description() const = 0;
};

// A new OSMesa context (OSMESA_RGBA, core profile 3.3+). Throws RenderError.
std::unique_ptr<GlContext> create_osmesa_context();

// How many GL contexts this process has created (tests: rendering off creates none).
int gl_contexts_created();
void note_gl_context_created();  // for GlContext implementations

}  // namespace hunt::render
