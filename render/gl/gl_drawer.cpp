#include "render/gl_module.h"

#include <GL/osmesa.h>  // GL/gl.h
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "render/gl/osmesa_context.h"
#include "render/gl_context.h"
#include "render/text.h"

namespace hunt::render {

namespace {

enum Type : int {
  kSolid = 0,
  kCircle = 1,
  kSegment = 2,
  kWedge = 3,
  kPolygon = 4,
  kGlyph = 5,
  kRect = 6
};

// One instanced quad: a parallelogram (origin, edge vectors ex, ey) plus the shape's
// parameters. Colours are premultiplied.
struct Inst {
  float q0[4];  // origin.xy, ex.xy
  float q1[4];  // ey.xy, type, 0
  float p0[4];
  float p1[4];
  float fill[4];
  float stroke[4];
  float misc[4];  // stroke width, polygon offset, polygon count, 0
};
static_assert(sizeof(Inst) == 7 * 16);
constexpr int kAttribs = 7;

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec4 a_q0;
layout(location = 1) in vec4 a_q1;
layout(location = 2) in vec4 a_p0;
layout(location = 3) in vec4 a_p1;
layout(location = 4) in vec4 a_fill;
layout(location = 5) in vec4 a_stroke;
layout(location = 6) in vec4 a_misc;
uniform vec2 u_size;
out vec2 v_px;
out vec2 v_c;
flat out vec4 v_p0;
flat out vec4 v_p1;
flat out vec4 v_fill;
flat out vec4 v_stroke;
flat out vec4 v_misc;
void main() {
  vec2 c = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  vec2 pos = a_q0.xy + c.x * a_q0.zw + c.y * a_q1.xy;
  v_px = pos;
  v_c = c;
  v_p0 = a_p0;
  v_p1 = a_p1;
  v_fill = a_fill;
  v_stroke = a_stroke;
  v_misc = a_misc;
  gl_Position = vec4(pos.x / u_size.x * 2.0 - 1.0, 1.0 - pos.y / u_size.y * 2.0, 0.0, 1.0);
}
)";

// Fragment shaders, one per primitive type (llvmpipe executes every branch of an if under a
// lane mask, so an "uber" shader would pay for all shapes on every fragment).
const char* kFragmentCommon = R"(#version 330 core
in vec2 v_px;
in vec2 v_c;
flat in vec4 v_p0;
flat in vec4 v_p1;
flat in vec4 v_fill;
flat in vec4 v_stroke;
flat in vec4 v_misc;
uniform sampler2D u_atlas;
uniform samplerBuffer u_poly;
out vec4 o_color;
float cover(float d) { return clamp(0.5 - d, 0.0, 1.0); }
// Coverage of a band of width w at distance dist from its centre line (thin bands fade).
float band(float dist, float w) { return clamp(min(w * 0.5 + 0.5 - dist, w), 0.0, 1.0); }
// Fill where d < 0, a stroke of width v_misc.x centred on d = 0; premultiplied.
vec4 shade(float d) {
  vec4 s = v_stroke * band(abs(d), v_misc.x);
  return s + v_fill * cover(d) * (1.0 - s.a);
}
)";

const char* const kFragmentBody[] = {
    // kSolid
    "void main() { o_color = v_fill; }\n",
    // kCircle: p0 = centre, radius
    "void main() { o_color = shade(length(v_px - v_p0.xy) - v_p0.z); }\n",
    // kSegment: p0 = a, b; p1.x = width (a capsule)
    R"(void main() {
  vec2 pa = v_px - v_p0.xy, ba = v_p0.zw - v_p0.xy;
  float h = clamp(dot(pa, ba) / max(dot(ba, ba), 1e-12), 0.0, 1.0);
  o_color = v_stroke * band(length(pa - ba * h), v_p1.x);
}
)",
    // kWedge: p0 = centre, r_inner, r_outer; p1 = outward normals of the two boundary rays
    // (y up); misc.y = 1 when the span is at most π (intersection), misc.z = 1 when it is
    // not a full turn.
    R"(void main() {
  vec2 q = vec2(v_px.x - v_p0.x, v_p0.y - v_px.y);
  float r = length(q);
  float d = max(r - v_p0.w, v_p0.z - r);
  float d0 = dot(q, v_p1.xy), d1 = dot(q, v_p1.zw);
  float da = v_misc.y > 0.5 ? max(d0, d1) : min(d0, d1);
  o_color = shade(v_misc.z > 0.5 ? max(d, da) : d);
}
)",
    // kPolygon: misc.y = first edge in u_poly, misc.z = edge count; edges are (vertex, normal)
    R"(void main() {
  int off = int(v_misc.y + 0.5), n = int(v_misc.z + 0.5);
  float d = -1e9;
  for (int i = 0; i < n; ++i) {
    vec4 e = texelFetch(u_poly, off + i);
    d = max(d, dot(e.zw, v_px - e.xy));
  }
  o_color = shade(d);
}
)",
    // kGlyph: p0 = atlas rectangle in texels
    R"(void main() {
  vec2 uv = mix(v_p0.xy, v_p0.zw, v_c) / vec2(textureSize(u_atlas, 0));
  o_color = v_fill * texture(u_atlas, uv).r;
}
)",
    // kRect: p0 = x0, y0, x1, y1 (axis-aligned; mitred corners like the polygon edges)
    R"(void main() {
  vec2 c = (v_p0.xy + v_p0.zw) * 0.5, h = (v_p0.zw - v_p0.xy) * 0.5;
  vec2 q = abs(v_px - c) - h;
  o_color = shade(max(q.x, q.y));
}
)",
};
constexpr int kTypes = 7;
// The instance types by the draw-list items they draw ($HUNT_RENDER_STATS): a path's cover
// quad, circles, polyline segments, wedges, polygons, text glyphs, axis-aligned rectangles.
constexpr const char* kTypeNames[kTypes] = {"path",    "circle", "polyline", "wedge",
                                            "polygon", "text",   "rect"};

const char* kPathVertex = R"(#version 330 core
layout(location = 0) in vec2 a_pos;
uniform vec2 u_size;
void main() {
  gl_Position = vec4(a_pos.x / u_size.x * 2.0 - 1.0, 1.0 - a_pos.y / u_size.y * 2.0, 0.0, 1.0);
}
)";

const char* kPathFragment = R"(#version 330 core
uniform vec4 u_color;
out vec4 o_color;
void main() { o_color = u_color; }
)";

GLuint compile(GLenum kind, const char* src) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw RenderError(std::string("GL shader: ") + log);
  }
  return s;
}

GLuint link(const char* vs, const char* fs) {
  const GLuint p = glCreateProgram();
  const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw RenderError(std::string("GL program: ") + log);
  }
  return p;
}

void premul(const Color& c, float out[4]) {
  out[0] = c.r * c.a;
  out[1] = c.g * c.a;
  out[2] = c.b * c.a;
  out[3] = c.a;
}

Inst blank(int type) {
  Inst i;
  std::memset(&i, 0, sizeof i);
  i.q1[2] = static_cast<float>(type);
  return i;
}

void set_quad(Inst& i, const Vec2& origin, const Vec2& ex, const Vec2& ey) {
  i.q0[0] = static_cast<float>(origin.x());
  i.q0[1] = static_cast<float>(origin.y());
  i.q0[2] = static_cast<float>(ex.x());
  i.q0[3] = static_cast<float>(ex.y());
  i.q1[0] = static_cast<float>(ey.x());
  i.q1[1] = static_cast<float>(ey.y());
}

void set_box(Inst& i, double x0, double y0, double x1, double y1) {
  set_quad(i, {x0, y0}, {x1 - x0, 0}, {0, y1 - y0});
}

// Effective clip rectangle in whole pixels.
struct IRect {
  int x0, y0, x1, y1;
};

struct Op {
  enum Kind { Draw, Clip, Path } kind = Draw;
  int first = 0, count = 0;  // Draw: instances; Path: the cover instance in `first`
  int type = kSolid;         // Draw: the primitive type of all its instances
  IRect clip{};              // Clip
  int path_first = 0;        // Path: first ring in rings_
  int path_rings = 0;
  Color color;
};

}  // namespace

// The GL renderer behind GlRenderer (render/gl_backend.h), in the module libhunt_gl.so.
struct GlDrawer final : GlModule {
  std::unique_ptr<GlContext> ctx;
  std::thread::id thread;
  GLuint prog[kTypes] = {};
  GLint u_size[kTypes] = {};
  GLuint path_prog = 0;
  GLint pu_size = -1, pu_color = -1;
  GLuint vao = 0, inst_vbo = 0, path_vao = 0, path_vbo = 0;
  GLuint poly_buf = 0, poly_tex = 0, atlas_tex = 0;
  GLuint fbo = 0, color_rb = 0, stencil_rb = 0;
  int fb_w = 0, fb_h = 0;
  uint64_t atlas_gen = ~0ull;
  int atlas_h = 0;
  // Bare baseline.
  GLuint bare_prog = 0, bare_vao = 0, bare_vbo = 0;
  int bare_tris = 0;

  // Per-frame scratch (kept to avoid reallocation).
  std::vector<Inst> inst;
  std::vector<float> poly;  // vec4 per polygon edge: vertex, outward normal
  std::vector<float> path_pts;
  std::vector<std::pair<int, int>> rings;  // (first vertex, count) into path_pts
  std::vector<Op> ops;

  void ensure_context() {
    if (!ctx) {
      ctx = create_osmesa_context();
      thread = std::this_thread::get_id();
      init_gl();
    } else if (thread != std::this_thread::get_id()) {
      ctx->make_current();
      thread = std::this_thread::get_id();
    }
  }

  void init_gl() {
    for (int t = 0; t < kTypes; ++t) {
      const std::string fs = std::string(kFragmentCommon) + kFragmentBody[t];
      prog[t] = link(kVertex, fs.c_str());
      u_size[t] = glGetUniformLocation(prog[t], "u_size");
      glUseProgram(prog[t]);
      glUniform1i(glGetUniformLocation(prog[t], "u_atlas"), 0);
      glUniform1i(glGetUniformLocation(prog[t], "u_poly"), 1);
    }
    glUseProgram(0);
    path_prog = link(kPathVertex, kPathFragment);
    pu_size = glGetUniformLocation(path_prog, "u_size");
    pu_color = glGetUniformLocation(path_prog, "u_color");

    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &inst_vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, inst_vbo);
    for (int a = 0; a < kAttribs; ++a) {
      glEnableVertexAttribArray(a);
      glVertexAttribDivisor(a, 1);
    }
    glGenVertexArrays(1, &path_vao);
    glGenBuffers(1, &path_vbo);
    glBindVertexArray(path_vao);
    glBindBuffer(GL_ARRAY_BUFFER, path_vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    glBindVertexArray(0);

    glGenBuffers(1, &poly_buf);
    glBindBuffer(GL_TEXTURE_BUFFER, poly_buf);
    glBufferData(GL_TEXTURE_BUFFER, 16 * sizeof(float), nullptr, GL_STREAM_DRAW);
    glGenTextures(1, &poly_tex);
    glBindTexture(GL_TEXTURE_BUFFER, poly_tex);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, poly_buf);

    glGenTextures(1, &atlas_tex);
    glBindTexture(GL_TEXTURE_2D, atlas_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    const uint8_t zero = 0;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, 1, 1, 0, GL_RED, GL_UNSIGNED_BYTE, &zero);

    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &color_rb);
    glGenRenderbuffers(1, &stencil_rb);
    if (glGetError() != GL_NO_ERROR) throw RenderError("GL: initialisation failed");
  }

  void ensure_fbo(int w, int h) {
    if (w == fb_w && h == fb_h) return;
    glBindRenderbuffer(GL_RENDERBUFFER, color_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, stencil_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              stencil_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("GL: framebuffer " + std::to_string(w) + "x" + std::to_string(h) +
                        " incomplete");
    fb_w = w;
    fb_h = h;
  }

  void upload_atlas(Font& font) {
    std::lock_guard<std::mutex> lock(font.mutex());
    const GlyphAtlas& a = font.atlas();
    if (a.generation == atlas_gen) return;
    glBindTexture(GL_TEXTURE_2D, atlas_tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, a.width, a.height, 0, GL_RED, GL_UNSIGNED_BYTE,
                 a.pixels.data());
    atlas_gen = a.generation;
    atlas_h = a.height;
  }

  // ---- building instances ----
  void add_circle(const CircleItem& c) {
    Inst i = blank(kCircle);
    const double m = (c.stroke ? c.stroke_width / 2 : 0.0) + 1.0;
    set_box(i, c.c.x() - c.r - m, c.c.y() - c.r - m, c.c.x() + c.r + m, c.c.y() + c.r + m);
    i.p0[0] = static_cast<float>(c.c.x());
    i.p0[1] = static_cast<float>(c.c.y());
    i.p0[2] = static_cast<float>(c.r);
    if (c.fill) premul(*c.fill, i.fill);
    if (c.stroke) premul(*c.stroke, i.stroke);
    i.misc[0] = static_cast<float>(c.stroke ? c.stroke_width : 0.0);
    inst.push_back(i);
  }

  void add_segment(const Vec2& a, const Vec2& b, const Color& color, double width) {
    const double m = width / 2 + 1.0;
    Vec2 d = b - a;
    const double len = d.norm();
    const Vec2 u = len > 1e-9 ? Vec2(d / len) : Vec2(1, 0);
    const Vec2 n(-u.y(), u.x());
    Inst i = blank(kSegment);
    set_quad(i, a - u * m - n * m, u * (len + 2 * m), n * (2 * m));
    i.p0[0] = static_cast<float>(a.x());
    i.p0[1] = static_cast<float>(a.y());
    i.p0[2] = static_cast<float>(b.x());
    i.p0[3] = static_cast<float>(b.y());
    i.p1[0] = static_cast<float>(width);
    premul(color, i.stroke);
    inst.push_back(i);
  }

  void add_polyline(const PolylineItem& pl) {
    if (pl.stroke.width <= 0 || pl.stroke.color.a <= 0) return;
    auto emit = [&](const std::vector<Vec2>& pts) {
      if (pts.size() == 2 || pts.size() == 1) {
        add_segment(pts.front(), pts.back(), pl.stroke.color, pl.stroke.width);
        return;
      }
      for (size_t k = 1; k < pts.size(); ++k)
        add_segment(pts[k - 1], pts[k], pl.stroke.color, pl.stroke.width);
    };
    if (pl.stroke.dash.empty())
      emit(pl.pts);
    else
      for (const auto& d : dash_polyline(pl.pts, pl.stroke.dash)) emit(d);
  }

  void add_polygon(const PolygonItem& pg) {
    const auto& v = pg.pts;
    const size_t n = v.size();
    if (n == 4) {  // an axis-aligned rectangle has a cheaper shader
      const bool a = v[0].y() == v[1].y() && v[1].x() == v[2].x() && v[2].y() == v[3].y() &&
                     v[3].x() == v[0].x();
      const bool b = v[0].x() == v[1].x() && v[1].y() == v[2].y() && v[2].x() == v[3].x() &&
                     v[3].y() == v[0].y();
      if (a || b) {
        const double x0 = std::min(v[0].x(), v[2].x()), x1 = std::max(v[0].x(), v[2].x());
        const double y0 = std::min(v[0].y(), v[2].y()), y1 = std::max(v[0].y(), v[2].y());
        if (x1 - x0 < 1e-12 || y1 - y0 < 1e-12) return;
        if (!pg.fill && pg.stroke && pg.stroke_width > 0) {
          // An outline only: four filled bands (square corners), not a quad over the inside.
          const double h = pg.stroke_width / 2;
          auto band = [&](double a0, double b0, double a1, double b1) {
            Inst i = blank(kRect);
            set_box(i, a0 - 1.0, b0 - 1.0, a1 + 1.0, b1 + 1.0);
            i.p0[0] = static_cast<float>(a0);
            i.p0[1] = static_cast<float>(b0);
            i.p0[2] = static_cast<float>(a1);
            i.p0[3] = static_cast<float>(b1);
            premul(*pg.stroke, i.fill);
            inst.push_back(i);
          };
          band(x0 - h, y0 - h, x1 + h, y0 + h);
          band(x0 - h, y1 - h, x1 + h, y1 + h);
          band(x0 - h, y0 + h, x0 + h, y1 - h);
          band(x1 - h, y0 + h, x1 + h, y1 - h);
          return;
        }
        Inst i = blank(kRect);
        const double m = (pg.stroke ? pg.stroke_width / 2 : 0.0) + 1.0;
        set_box(i, x0 - m, y0 - m, x1 + m, y1 + m);
        i.p0[0] = static_cast<float>(x0);
        i.p0[1] = static_cast<float>(y0);
        i.p0[2] = static_cast<float>(x1);
        i.p0[3] = static_cast<float>(y1);
        if (pg.fill) premul(*pg.fill, i.fill);
        if (pg.stroke) premul(*pg.stroke, i.stroke);
        i.misc[0] = static_cast<float>(pg.stroke ? pg.stroke_width : 0.0);
        inst.push_back(i);
        return;
      }
    }
    double area = 0;
    for (size_t k = 0; k < n; ++k) area += cross(v[k], v[(k + 1) % n]);
    if (std::abs(area) < 1e-12) return;
    const int off = static_cast<int>(poly.size() / 4);
    int count = 0;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (size_t k = 0; k < n; ++k) {
      const Vec2 e = v[(k + 1) % n] - v[k];
      const double len = e.norm();
      x0 = std::min(x0, v[k].x());
      y0 = std::min(y0, v[k].y());
      x1 = std::max(x1, v[k].x());
      y1 = std::max(y1, v[k].y());
      if (len < 1e-9) continue;
      Vec2 nrm(e.y() / len, -e.x() / len);
      if (area < 0) nrm = -nrm;
      poly.insert(poly.end(), {static_cast<float>(v[k].x()), static_cast<float>(v[k].y()),
                               static_cast<float>(nrm.x()), static_cast<float>(nrm.y())});
      ++count;
    }
    Inst i = blank(kPolygon);
    const double m = (pg.stroke ? pg.stroke_width * 2 : 0.0) + 1.0;
    set_box(i, x0 - m, y0 - m, x1 + m, y1 + m);
    if (pg.fill) premul(*pg.fill, i.fill);
    if (pg.stroke) premul(*pg.stroke, i.stroke);
    i.misc[0] = static_cast<float>(pg.stroke ? pg.stroke_width : 0.0);
    i.misc[1] = static_cast<float>(off);
    i.misc[2] = static_cast<float>(count);
    inst.push_back(i);
  }

  void add_wedge(const WedgeItem& w) {
    // Bounding box: the centre (or inner arc ends), the arc ends and the axis extremes inside.
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    auto take = [&](double a, double r) {
      const double x = w.c.x() + r * std::cos(a), y = w.c.y() - r * std::sin(a);
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    };
    take(w.a0, w.r_outer);
    take(w.a1, w.r_outer);
    take(w.a0, w.r_inner);
    take(w.a1, w.r_inner);
    for (int k = -8; k <= 8; ++k) {
      const double a = k * kPi / 2;
      if (a > w.a0 && a < w.a1) take(a, w.r_outer);
    }
    const double m = (w.stroke ? w.stroke_width * 2 : 0.0) + 1.0;
    Inst i = blank(kWedge);
    set_box(i, x0 - m, y0 - m, x1 + m, y1 + m);
    i.p0[0] = static_cast<float>(w.c.x());
    i.p0[1] = static_cast<float>(w.c.y());
    i.p0[2] = static_cast<float>(w.r_inner);
    i.p0[3] = static_cast<float>(w.r_outer);
    // Outward normals (y up) of the rays at a0 (inside is to its left) and a1 (to its right).
    i.p1[0] = static_cast<float>(std::sin(w.a0));
    i.p1[1] = static_cast<float>(-std::cos(w.a0));
    i.p1[2] = static_cast<float>(-std::sin(w.a1));
    i.p1[3] = static_cast<float>(std::cos(w.a1));
    i.misc[1] = w.a1 - w.a0 <= kPi ? 1.0f : 0.0f;
    i.misc[2] = w.a1 - w.a0 < kTwoPi - 1e-9 ? 1.0f : 0.0f;
    if (w.fill) premul(*w.fill, i.fill);
    if (w.stroke) premul(*w.stroke, i.stroke);
    i.misc[0] = static_cast<float>(w.stroke ? w.stroke_width : 0.0);
    inst.push_back(i);
  }

  void add_text(const TextItem& t, Font& font) {
    const TextLayout lay = font.layout(t.text, t.style);
    const double rot = t.style.rotation;
    const bool upright = std::abs(rot) < 1e-9;
    // Upright text is snapped to whole pixels so glyph bitmaps land texel for pixel.
    const Vec2 base =
        upright ? Vec2(std::round(t.pos.x() + lay.x_start), std::round(t.pos.y() + lay.baseline_dy))
                : t.pos;
    const double cs = std::cos(rot), sn = std::sin(rot);
    // Local frame (x along the baseline, y down) → screen, rotated anticlockwise on screen.
    const Vec2 ex(cs, -sn), ey(sn, cs);
    for (const PlacedGlyph& g : lay.glyphs) {
      Inst i = blank(kGlyph);
      if (upright) {
        set_box(i, base.x() + g.x, base.y() + g.y, base.x() + g.x + g.w, base.y() + g.y + g.h);
      } else {
        const double lx = lay.x_start + g.x, ly = lay.baseline_dy + g.y;
        set_quad(i, base + ex * lx + ey * ly, ex * g.w, ey * g.h);
      }
      i.p0[0] = static_cast<float>(g.u);
      i.p0[1] = static_cast<float>(g.v);
      i.p0[2] = static_cast<float>(g.u + g.w);
      i.p0[3] = static_cast<float>(g.v + g.h);
      premul(t.style.color, i.fill);
      inst.push_back(i);
    }
  }

  void build(const DrawList& list, Font* font_or_null) {
    inst.clear();
    poly.clear();
    path_pts.clear();
    rings.clear();
    ops.clear();
    const IRect full{0, 0, list.width(), list.height()};
    std::vector<IRect> clips{full};
    // Instances are appended by type; a change of type starts a new draw (in list order).
    auto flush_types = [&](size_t from) {
      for (size_t k = from; k < inst.size(); ++k) {
        const int t = static_cast<int>(inst[k].q1[2] + 0.5f);
        if (ops.empty() || ops.back().kind != Op::Draw || ops.back().type != t) {
          Op o;
          o.kind = Op::Draw;
          o.type = t;
          o.first = static_cast<int>(k);
          ops.push_back(o);
        }
        ++ops.back().count;
      }
    };
    auto clip_op = [&](const IRect& r) {
      Op o;
      o.kind = Op::Clip;
      o.clip = r;
      ops.push_back(o);
    };
    for (const Item& item : list.items()) {
      const size_t before = inst.size();
      if (const auto* c = std::get_if<CircleItem>(&item)) {
        add_circle(*c);
      } else if (const auto* pg = std::get_if<PolygonItem>(&item)) {
        add_polygon(*pg);
      } else if (const auto* pl = std::get_if<PolylineItem>(&item)) {
        add_polyline(*pl);
      } else if (const auto* w = std::get_if<WedgeItem>(&item)) {
        add_wedge(*w);
      } else if (const auto* t = std::get_if<TextItem>(&item)) {
        add_text(*t, font_or_null ? *font_or_null : default_font());
      } else if (const auto* p = std::get_if<PathItem>(&item)) {
        Op o;
        o.kind = Op::Path;
        o.path_first = static_cast<int>(rings.size());
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        for (const auto& ring : p->rings) {
          rings.emplace_back(static_cast<int>(path_pts.size() / 2), static_cast<int>(ring.size()));
          for (const Vec2& v : ring) {
            path_pts.push_back(static_cast<float>(v.x()));
            path_pts.push_back(static_cast<float>(v.y()));
            x0 = std::min(x0, v.x());
            y0 = std::min(y0, v.y());
            x1 = std::max(x1, v.x());
            y1 = std::max(y1, v.y());
          }
        }
        o.path_rings = static_cast<int>(p->rings.size());
        Inst cover = blank(kSolid);
        set_box(cover, x0 - 1, y0 - 1, x1 + 1, y1 + 1);
        premul(p->fill, cover.fill);
        o.first = static_cast<int>(inst.size());
        o.count = 1;
        inst.push_back(cover);
        ops.push_back(o);
        continue;
      } else if (const auto* cp = std::get_if<ClipPush>(&item)) {
        const IRect& cur = clips.back();
        IRect r{
            static_cast<int>(std::lround(cp->rect.x0)), static_cast<int>(std::lround(cp->rect.y0)),
            static_cast<int>(std::lround(cp->rect.x1)), static_cast<int>(std::lround(cp->rect.y1))};
        r.x0 = std::clamp(r.x0, cur.x0, cur.x1);
        r.x1 = std::clamp(r.x1, r.x0, cur.x1);
        r.y0 = std::clamp(r.y0, cur.y0, cur.y1);
        r.y1 = std::clamp(r.y1, r.y0, cur.y1);
        clips.push_back(r);
        clip_op(r);
        continue;
      } else if (std::holds_alternative<ClipPop>(item)) {
        if (clips.size() > 1) clips.pop_back();
        clip_op(clips.back());
        continue;
      }
      flush_types(before);
    }
  }

  void bind_instances(int first) {
    glBindBuffer(GL_ARRAY_BUFFER, inst_vbo);
    const auto base = static_cast<uintptr_t>(first) * sizeof(Inst);
    for (int a = 0; a < kAttribs; ++a)
      glVertexAttribPointer(a, 4, GL_FLOAT, GL_FALSE, sizeof(Inst),
                            reinterpret_cast<const void*>(base + static_cast<uintptr_t>(a) * 16));
  }

  void draw(const DrawList& list, Image& out) {
    const int w = list.width(), h = list.height();
    if (w <= 0 || h <= 0) throw RenderError("render: empty picture size");
    ensure_fbo(w, h);
    Font* font = nullptr;
    for (const Item& it : list.items())
      if (std::holds_alternative<TextItem>(it)) {
        font = &default_font();
        break;
      }
    build(list, font);
    if (font) upload_atlas(*font);
    if (std::getenv("HUNT_RENDER_STATS")) {
      double area[kTypes] = {};
      int count[kTypes] = {};
      for (const Inst& i : inst) {
        const int t = static_cast<int>(i.q1[2] + 0.5f);
        area[t] += std::abs(i.q0[2] * i.q1[1] - i.q0[3] * i.q1[0]);
        ++count[t];
      }
      int draws = 0;
      for (const Op& o : ops) draws += o.kind != Op::Clip;
      std::fprintf(stderr, "render %dx%d: %zu instances, %d draws;", w, h, inst.size(), draws);
      for (int t = 0; t < kTypes; ++t)
        std::fprintf(stderr, " %s=%d (%.0f kpx)", kTypeNames[t], count[t], area[t] / 1000);
      std::fprintf(stderr, "\n");
    }

    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, w, h);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const Color& bg = list.background();
    glClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

    glBindBuffer(GL_ARRAY_BUFFER, inst_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(inst.size() * sizeof(Inst)), nullptr,
                 GL_STREAM_DRAW);
    if (!inst.empty())
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(inst.size() * sizeof(Inst)),
                      inst.data());
    if (poly.empty()) poly.assign(4, 0.0f);
    glBindBuffer(GL_TEXTURE_BUFFER, poly_buf);
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(poly.size() * sizeof(float)),
                 poly.data(), GL_STREAM_DRAW);
    if (!path_pts.empty()) {
      glBindBuffer(GL_ARRAY_BUFFER, path_vbo);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(path_pts.size() * sizeof(float)),
                   path_pts.data(), GL_STREAM_DRAW);
    }

    for (int t = 0; t < kTypes; ++t) {
      glUseProgram(prog[t]);
      glUniform2f(u_size[t], static_cast<float>(w), static_cast<float>(h));
    }
    int current = -1;
    auto use = [&](int t) {
      if (t != current) glUseProgram(prog[t]);
      current = t;
    };
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, atlas_tex);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_BUFFER, poly_tex);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(vao);

    for (const Op& op : ops) {
      if (op.kind == Op::Clip) {
        const IRect& r = op.clip;
        if (r.x0 == 0 && r.y0 == 0 && r.x1 == w && r.y1 == h) {
          glDisable(GL_SCISSOR_TEST);
        } else {
          glEnable(GL_SCISSOR_TEST);
          glScissor(r.x0, h - r.y1, r.x1 - r.x0, r.y1 - r.y0);
        }
      } else if (op.kind == Op::Draw) {
        if (op.count <= 0) continue;
        use(op.type);
        bind_instances(op.first);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, op.count);
      } else {
        // Even-odd fill: toggle the stencil with a fan per ring, then cover where it is set.
        glEnable(GL_STENCIL_TEST);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glStencilFunc(GL_ALWAYS, 0, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
        glUseProgram(path_prog);
        current = -1;
        glUniform2f(pu_size, static_cast<float>(w), static_cast<float>(h));
        glBindVertexArray(path_vao);
        for (int r = op.path_first; r < op.path_first + op.path_rings; ++r)
          glDrawArrays(GL_TRIANGLE_FAN, rings[r].first, rings[r].second);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glStencilFunc(GL_NOTEQUAL, 0, 0xff);
        glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
        use(kSolid);
        glBindVertexArray(vao);
        bind_instances(op.first);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, 1);
        glDisable(GL_STENCIL_TEST);
      }
    }
    glBindVertexArray(0);

    out.bottom_up = true;
    out.resize(w, h);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR)
      throw RenderError("GL error " + std::to_string(err) + " while rendering");
  }

  void bare(int w, int h, int tris, Image& img) {
    if (!bare_prog) {
      bare_prog = link(kPathVertex, kPathFragment);
      glGenVertexArrays(1, &bare_vao);
      glGenBuffers(1, &bare_vbo);
    }
    ensure_fbo(w, h);
    if (tris != bare_tris) {
      std::vector<float> v;
      v.reserve(static_cast<size_t>(tris) * 6);
      for (int t = 0; t < tris; ++t) {
        const double cx = (t * 37 % 97) / 97.0 * w, cy = (t * 59 % 89) / 89.0 * h;
        const double r = 4 + t % 9;
        for (int k = 0; k < 3; ++k) {
          v.push_back(static_cast<float>(cx + r * std::cos(k * kTwoPi / 3)));
          v.push_back(static_cast<float>(cy + r * std::sin(k * kTwoPi / 3)));
        }
      }
      glBindVertexArray(bare_vao);
      glBindBuffer(GL_ARRAY_BUFFER, bare_vbo);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(),
                   GL_STATIC_DRAW);
      glEnableVertexAttribArray(0);
      glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
      bare_tris = tris;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, w, h);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(bare_prog);
    glUniform2f(glGetUniformLocation(bare_prog, "u_size"), static_cast<float>(w),
                static_cast<float>(h));
    glUniform4f(glGetUniformLocation(bare_prog, "u_color"), 0.2f, 0.4f, 0.8f, 1.0f);
    glBindVertexArray(bare_vao);
    glDrawArrays(GL_TRIANGLES, 0, tris * 3);
    glBindVertexArray(0);
    img.bottom_up = true;
    img.resize(w, h);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  }

  void render(const DrawList& list, Image& out) override {
    ensure_context();
    draw(list, out);
  }
  std::string description() override {
    ensure_context();
    return ctx->description();
  }
  void bare_frame(int width, int height, int triangles, Image& out) override {
    ensure_context();
    bare(width, height, triangles, out);
  }
};

}  // namespace hunt::render

// The module's one entry point (render/gl_module.h): GlRenderer calls it once, after dlopen.
extern "C" hunt::render::GlModule* hunt_gl_module_create() { return new hunt::render::GlDrawer(); }
