// GlContext on OSMesa (Mesa's offscreen GL, llvmpipe). See gl_context.h.
#pragma once

#include "render/gl_context.h"

namespace hunt::render {

// Declared in gl_context.h: std::unique_ptr<GlContext> create_osmesa_context();

}  // namespace hunt::render
