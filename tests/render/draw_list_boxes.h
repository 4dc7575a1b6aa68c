// Where a draw list's text and point markers land on the picture, as pixel boxes: what the
// figure tests use to show that no two labels overlap and that no label covers a data point,
// and to count the points a plot panel really draws (render/plot.h marks them).
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "render/draw_list.h"
#include "render/plot.h"
#include "render/text.h"

namespace render_test {

// The box the text's glyphs cover (their bitmaps, as layout places them, rotated about the
// anchor point like the backends rotate them).
inline hunt::render::Rect ink_box(const hunt::render::TextItem& t) {
  const hunt::render::TextLayout l = hunt::render::default_font().layout(t.text, t.style);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& g : l.glyphs) {
    if (g.w == 0 || g.h == 0) continue;
    x0 = std::min(x0, g.x), y0 = std::min(y0, g.y);
    x1 = std::max(x1, g.x + g.w), y1 = std::max(y1, g.y + g.h);
  }
  if (x0 > x1) return {t.pos.x(), t.pos.y(), t.pos.x(), t.pos.y()};  // only spaces
  const double c = std::cos(t.style.rotation), s = std::sin(t.style.rotation);
  hunt::render::Rect r{1e300, 1e300, -1e300, -1e300};
  for (const auto& [x, y] : {std::pair{x0, y0}, {x1, y0}, {x0, y1}, {x1, y1}}) {
    // Anticlockwise on screen with y down: (x, y) → (x c + y s, −x s + y c).
    const double px = t.pos.x() + x * c + y * s, py = t.pos.y() - x * s + y * c;
    r.x0 = std::min(r.x0, px), r.y0 = std::min(r.y0, py);
    r.x1 = std::max(r.x1, px), r.y1 = std::max(r.y1, py);
  }
  return r;
}

// Overlap with a positive area (boxes that only touch do not overlap).
inline bool overlap(const hunt::render::Rect& a, const hunt::render::Rect& b) {
  return std::min(a.x1, b.x1) - std::max(a.x0, b.x0) > 0.5 &&
         std::min(a.y1, b.y1) - std::max(a.y0, b.y0) > 0.5;
}

inline std::vector<std::pair<hunt::render::Rect, std::string>> text_boxes(
    const hunt::render::DrawList& d) {
  std::vector<std::pair<hunt::render::Rect, std::string>> out;
  for (const auto& item : d.items())
    if (const auto* t = std::get_if<hunt::render::TextItem>(&item))
      if (!t->text.empty()) out.emplace_back(ink_box(*t), t->text);
  return out;
}

// A plot's point markers, by layer (kMarkersLayer + the plot's title) and series index: the
// box of each (a circle or a polygon; a cross or plus marker is two lines).
struct MarkerBox {
  std::string layer;
  int series = -1;
  hunt::render::Rect box;
};
inline std::vector<MarkerBox> marker_boxes(const hunt::render::DrawList& d) {
  std::vector<MarkerBox> out;
  const auto& items = d.items();
  for (size_t i = 0; i < items.size(); ++i) {
    const hunt::render::DrawList::Mark m = d.mark_of(i);
    if (m.layer.rfind(hunt::render::kMarkersLayer, 0) != 0) continue;
    hunt::render::Rect r{1e300, 1e300, -1e300, -1e300};
    auto add = [&](const hunt::Vec2& p) {
      r.x0 = std::min(r.x0, p.x()), r.y0 = std::min(r.y0, p.y());
      r.x1 = std::max(r.x1, p.x()), r.y1 = std::max(r.y1, p.y());
    };
    if (const auto* c = std::get_if<hunt::render::CircleItem>(&items[i])) {
      add(c->c - hunt::Vec2(c->r, c->r));
      add(c->c + hunt::Vec2(c->r, c->r));
    } else if (const auto* p = std::get_if<hunt::render::PolygonItem>(&items[i])) {
      for (const auto& q : p->pts) add(q);
    } else {
      continue;
    }
    out.push_back({m.layer.substr(hunt::render::kMarkersLayer.size()), m.agent, r});
  }
  return out;
}

// Points drawn per panel (the plot's title) and series.
inline std::map<std::string, std::map<int, int>> points_per_panel(const hunt::render::DrawList& d) {
  std::map<std::string, std::map<int, int>> out;
  for (const auto& m : marker_boxes(d)) ++out[m.layer][m.series];
  return out;
}

}  // namespace render_test
