// A draw list: the primitives one picture is made of, in PIXEL coordinates with the origin at
// the TOP-LEFT corner, x to the right and y DOWN (like PNG rows and SVG). Builders (scene.h,
// plot.h, the figures) only append; backends (gl_backend.h → PNG, svg_backend.h → SVG) only
// consume, so both always show the same picture.
//
// Angles (wedges, text rotation) are radians ANTICLOCKWISE ON SCREEN from +x, i.e. the usual
// mathematical convention of a y-up world: View (below) maps world angles unchanged.
//
// Primitives: circles (fill and/or stroke), convex polygons (fill and/or stroke), polylines
// (width, dash pattern, round caps and joins), sector wedges (annular when r_inner > 0), text
// (UTF-8, left/centre/right anchors, size in px, rotation, optional sub/superscript markup — see
// text.h), filled paths (any shape with holes, even-odd rule), and a clip rectangle stack.
// Arrows and dashed circles are composed here from those primitives at append time, so the
// backends never see them and cannot disagree about them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "hunt/geometry.h"

namespace hunt::render {

// Straight (not premultiplied) RGBA, components in [0, 1].
struct Color {
  float r = 0, g = 0, b = 0, a = 1;
  static Color rgb(uint32_t hex, float alpha = 1.0f) {
    return {((hex >> 16) & 0xff) / 255.0f, ((hex >> 8) & 0xff) / 255.0f, (hex & 0xff) / 255.0f,
            alpha};
  }
  Color with_alpha(float alpha) const { return {r, g, b, alpha}; }
  // Mixes toward `o` by t in [0, 1].
  Color mix(const Color& o, float t) const {
    return {r + (o.r - r) * t, g + (o.g - g) * t, b + (o.b - b) * t, a + (o.a - a) * t};
  }
  bool operator==(const Color&) const = default;
};

namespace colors {
inline const Color white = Color::rgb(0xffffff);
inline const Color black = Color::rgb(0x000000);
inline const Color transparent = {0, 0, 0, 0};
}  // namespace colors

// A pixel rectangle [x0, x1) × [y0, y1), y down.
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  Vec2 center() const { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
  Rect inset(double d) const { return {x0 + d, y0 + d, x1 - d, y1 - d}; }
  Rect intersect(const Rect& o) const;
  bool operator==(const Rect&) const = default;
};

// Maps a world (or figure-data) rectangle, y up, into a pixel viewport with one uniform scale,
// centred in the viewport (the world keeps its aspect ratio).
class View {
 public:
  View() = default;
  View(double xmin, double ymin, double xmax, double ymax, const Rect& viewport);
  Vec2 to_px(const Vec2& w) const { return {ox_ + s_ * w.x(), oy_ - s_ * w.y()}; }
  Vec2 to_world(const Vec2& px) const { return {(px.x() - ox_) / s_, (oy_ - px.y()) / s_}; }
  double len(double world_length) const { return s_ * world_length; }
  double scale() const { return s_; }  // pixels per world unit
  // World angles need no mapping (anticlockwise convention on both sides); kept for clarity.
  double angle(double world_angle) const { return world_angle; }
  const Rect& viewport() const { return viewport_; }
  // The pixel rectangle the world rectangle occupies (inside the viewport).
  Rect world_rect_px() const;

 private:
  double s_ = 1, ox_ = 0, oy_ = 0;
  double xmin_ = 0, ymin_ = 0, xmax_ = 1, ymax_ = 1;
  Rect viewport_;
};

struct Stroke {
  Color color = colors::black;
  double width = 1.0;        // px
  std::vector<double> dash;  // on/off lengths in px; empty: solid
  Stroke() = default;
  Stroke(const Color& c, double w = 1.0, std::vector<double> d = {})
      : color(c), width(w), dash(std::move(d)) {}
};

enum class Anchor { Left, Center, Right };
// Vertical placement of the text relative to the given point: its baseline, the top or middle
// of capital letters, or the bottom of descenders.
enum class VAlign { Baseline, Top, Middle, Bottom };

struct TextStyle {
  double size = 13.0;  // px (the em size)
  Anchor anchor = Anchor::Left;
  VAlign valign = VAlign::Baseline;
  double rotation = 0.0;  // radians anticlockwise on screen, about the anchor point
  Color color = colors::black;
  bool bold = false;
  bool markup = true;  // interpret `_x`, `_{xy}`, `^x`, `^{xy}` (see text.h)
};

// ---- the primitives as stored ----
struct CircleItem {
  Vec2 c;
  double r = 0;
  std::optional<Color> fill;
  std::optional<Color> stroke;
  double stroke_width = 0;
};
struct PolygonItem {  // convex; either winding
  std::vector<Vec2> pts;
  std::optional<Color> fill;
  std::optional<Color> stroke;
  double stroke_width = 0;
};
struct PolylineItem {
  std::vector<Vec2> pts;
  Stroke stroke;
};
struct WedgeItem {
  Vec2 c;
  double r_inner = 0, r_outer = 0;
  double a0 = 0, a1 = 0;  // a0 < a1, a1 − a0 ≤ 2π; anticlockwise from a0 to a1
  std::optional<Color> fill;
  std::optional<Color> stroke;
  double stroke_width = 0;
};
struct TextItem {
  Vec2 pos;
  std::string text;
  TextStyle style;
};
struct PathItem {  // even-odd fill of closed rings (any shape, holes allowed)
  std::vector<std::vector<Vec2>> rings;
  Color fill;
};
struct ClipPush {
  Rect rect;  // intersected with the current clip; backends round it to whole pixels
};
struct ClipPop {};

using Item = std::variant<CircleItem, PolygonItem, PolylineItem, WedgeItem, TextItem, PathItem,
                          ClipPush, ClipPop>;

class DrawList {
 public:
  DrawList() = default;
  DrawList(int width, int height, Color background = colors::white)
      : width_(width), height_(height), background_(background) {}

  int width() const { return width_; }
  int height() const { return height_; }
  const Color& background() const { return background_; }
  const std::vector<Item>& items() const { return items_; }
  size_t size() const { return items_.size(); }

  void circle(const Vec2& c, double r, std::optional<Color> fill,
              std::optional<Stroke> stroke = {});
  void fill_circle(const Vec2& c, double r, const Color& fill) { circle(c, r, fill); }
  void stroke_circle(const Vec2& c, double r, const Stroke& s) { circle(c, r, std::nullopt, s); }
  // Convex polygon (either winding). A dashed stroke is emitted as a closed polyline.
  void polygon(std::vector<Vec2> pts, std::optional<Color> fill, std::optional<Stroke> stroke = {});
  void rect(const Rect& r, std::optional<Color> fill, std::optional<Stroke> stroke = {});
  void polyline(std::vector<Vec2> pts, const Stroke& s, bool closed = false);
  void line(const Vec2& a, const Vec2& b, const Stroke& s) { polyline({a, b}, s); }
  // A shaft from `from` to `to` ending in a filled triangular head at `to` (head sizes in px).
  void arrow(const Vec2& from, const Vec2& to, const Stroke& s, double head_length = 8.0,
             double head_width = 6.0);
  // A sector from angle a0 to a1 (anticlockwise); r_inner > 0 makes it annular.
  void wedge(const Vec2& c, double r_inner, double r_outer, double a0, double a1,
             std::optional<Color> fill, std::optional<Stroke> stroke = {});
  void text(const Vec2& pos, std::string utf8, const TextStyle& style);
  void fill_path(std::vector<std::vector<Vec2>> rings, const Color& fill);
  void push_clip(const Rect& r) { items_.push_back(ClipPush{r}); }
  void pop_clip() { items_.push_back(ClipPop{}); }

  // Appends another list's items (its size and background are ignored) and its marks.
  void append(const DrawList& other);

  // Labels for what the items are, for a consumer that shows parts of a picture separately
  // (`hunt view` redraws the agents each step but the walls once, and toggles overlays). The
  // items appended after mark(layer, agent) belong to that layer (and agent index, -1 for
  // none) until the next mark; items before the first mark have layer "". The drawing
  // backends ignore marks, so marking never changes a picture.
  struct Mark {
    size_t from = 0;  // index of the first item of the range
    std::string layer;
    int agent = -1;
  };
  void mark(std::string layer, int agent = -1);
  const std::vector<Mark>& marks() const { return marks_; }
  // The mark covering item i (a default Mark when none does).
  Mark mark_of(size_t i) const;

 private:
  int width_ = 0, height_ = 0;
  Color background_ = colors::white;
  std::vector<Item> items_;
  std::vector<Mark> marks_;  // ascending `from`
};

// Splits a polyline into its dashes (SVG semantics: the pattern starts at the first point and
// runs on across vertices; an odd-length pattern is repeated twice).
std::vector<std::vector<Vec2>> dash_polyline(const std::vector<Vec2>& pts,
                                             const std::vector<double>& dash);

}  // namespace hunt::render
