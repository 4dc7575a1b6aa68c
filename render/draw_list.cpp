#include "render/draw_list.h"

#include <algorithm>
#include <cmath>

namespace hunt::render {

Rect Rect::intersect(const Rect& o) const {
  Rect r{std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  if (r.x1 < r.x0) r.x1 = r.x0;
  if (r.y1 < r.y0) r.y1 = r.y0;
  return r;
}

View::View(double xmin, double ymin, double xmax, double ymax, const Rect& viewport)
    : xmin_(xmin), ymin_(ymin), xmax_(xmax), ymax_(ymax), viewport_(viewport) {
  const double w = std::max(xmax - xmin, 1e-12), h = std::max(ymax - ymin, 1e-12);
  s_ = std::min(viewport.width() / w, viewport.height() / h);
  const Vec2 vc = viewport.center();
  ox_ = vc.x() - s_ * (xmin + xmax) / 2;
  oy_ = vc.y() + s_ * (ymin + ymax) / 2;
}

Rect View::world_rect_px() const {
  const Vec2 a = to_px({xmin_, ymax_}), b = to_px({xmax_, ymin_});
  return {a.x(), a.y(), b.x(), b.y()};
}

namespace {

// Points on a circle, anticlockwise on screen starting at angle 0, closed (first == last).
std::vector<Vec2> circle_points(const Vec2& c, double r) {
  const int n = std::clamp(static_cast<int>(std::ceil(kTwoPi * r / 3.0)), 24, 720);
  std::vector<Vec2> pts;
  pts.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double a = kTwoPi * (i % n) / n;
    pts.emplace_back(c.x() + r * std::cos(a), c.y() - r * std::sin(a));
  }
  return pts;
}

}  // namespace

void DrawList::circle(const Vec2& c, double r, std::optional<Color> fill,
                      std::optional<Stroke> stroke) {
  if (stroke && !stroke->dash.empty()) {
    if (fill) items_.push_back(CircleItem{c, r, fill, std::nullopt, 0});
    items_.push_back(PolylineItem{circle_points(c, r), *stroke});
    return;
  }
  CircleItem it{c, r, fill, std::nullopt, 0};
  if (stroke) {
    it.stroke = stroke->color;
    it.stroke_width = stroke->width;
  }
  items_.push_back(std::move(it));
}

void DrawList::polygon(std::vector<Vec2> pts, std::optional<Color> fill,
                       std::optional<Stroke> stroke) {
  if (pts.size() < 3) return;
  if (stroke && !stroke->dash.empty()) {
    std::vector<Vec2> ring = pts;
    ring.push_back(pts.front());
    if (fill) items_.push_back(PolygonItem{std::move(pts), fill, std::nullopt, 0});
    items_.push_back(PolylineItem{std::move(ring), *stroke});
    return;
  }
  PolygonItem it{std::move(pts), fill, std::nullopt, 0};
  if (stroke) {
    it.stroke = stroke->color;
    it.stroke_width = stroke->width;
  }
  items_.push_back(std::move(it));
}

void DrawList::rect(const Rect& r, std::optional<Color> fill, std::optional<Stroke> stroke) {
  polygon({{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}}, fill, std::move(stroke));
}

void DrawList::polyline(std::vector<Vec2> pts, const Stroke& s, bool closed) {
  if (pts.size() < 2) return;
  if (closed) pts.push_back(pts.front());
  items_.push_back(PolylineItem{std::move(pts), s});
}

void DrawList::arrow(const Vec2& from, const Vec2& to, const Stroke& s, double head_length,
                     double head_width) {
  const Vec2 d = to - from;
  const double len = d.norm();
  if (len < 1e-9) return;
  const Vec2 u = d / len, n(-u.y(), u.x());
  const double hl = std::min(head_length, len);
  const Vec2 base = to - u * hl;
  // The shaft stops inside the head so its round cap does not poke out of the tip.
  polyline({from, to - u * (hl * 0.5)}, s);
  items_.push_back(PolygonItem{
      {to, base + n * (head_width / 2), base - n * (head_width / 2)}, s.color, std::nullopt, 0});
}

void DrawList::wedge(const Vec2& c, double r_inner, double r_outer, double a0, double a1,
                     std::optional<Color> fill, std::optional<Stroke> stroke) {
  if (a1 < a0) std::swap(a0, a1);
  if (a1 - a0 > kTwoPi) a1 = a0 + kTwoPi;
  WedgeItem it{c, std::max(0.0, r_inner), r_outer, a0, a1, fill, std::nullopt, 0};
  if (stroke) {
    it.stroke = stroke->color;
    it.stroke_width = stroke->width;
  }
  items_.push_back(std::move(it));
}

void DrawList::text(const Vec2& pos, std::string utf8, const TextStyle& style) {
  if (utf8.empty()) return;
  items_.push_back(TextItem{pos, std::move(utf8), style});
}

void DrawList::fill_path(std::vector<std::vector<Vec2>> rings, const Color& fill) {
  std::erase_if(rings, [](const auto& r) { return r.size() < 3; });
  if (rings.empty()) return;
  items_.push_back(PathItem{std::move(rings), fill});
}

void DrawList::append(const DrawList& other) {
  const size_t base = items_.size();
  for (const Mark& m : other.marks_) marks_.push_back({base + m.from, m.layer, m.agent});
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

void DrawList::mark(std::string layer, int agent) {
  if (!marks_.empty() && marks_.back().from == items_.size()) marks_.pop_back();  // empty range
  marks_.push_back({items_.size(), std::move(layer), agent});
}

DrawList::Mark DrawList::mark_of(size_t i) const {
  auto it = std::upper_bound(marks_.begin(), marks_.end(), i,
                             [](size_t v, const Mark& m) { return v < m.from; });
  if (it == marks_.begin()) return {};
  return *std::prev(it);
}

std::vector<std::vector<Vec2>> dash_polyline(const std::vector<Vec2>& pts,
                                             const std::vector<double>& dash_in) {
  std::vector<std::vector<Vec2>> out;
  std::vector<double> dash = dash_in;
  if (dash.size() % 2 == 1) dash.insert(dash.end(), dash_in.begin(), dash_in.end());
  double total = 0;
  for (double d : dash) total += std::max(0.0, d);
  if (dash.empty() || total <= 1e-9) {
    out.push_back(pts);
    return out;
  }
  size_t k = 0;                          // current pattern entry
  double left = std::max(0.0, dash[0]);  // length left in it
  bool on = true;
  std::vector<Vec2> cur{pts.front()};
  for (size_t i = 1; i < pts.size(); ++i) {
    Vec2 a = pts[i - 1];
    const Vec2 b = pts[i];
    double seg = (b - a).norm();
    while (seg > 0) {
      if (left >= seg) {
        left -= seg;
        if (on) cur.push_back(b);
        seg = 0;
      } else {
        const Vec2 p = a + (b - a) * (left / seg);
        if (on) {
          cur.push_back(p);
          out.push_back(std::move(cur));
          cur.clear();
        } else {
          cur = {p};
        }
        seg -= left;
        a = p;
        k = (k + 1) % dash.size();
        left = std::max(0.0, dash[k]);
        on = k % 2 == 0;
        if (on && cur.empty()) cur = {p};
      }
    }
  }
  if (on && cur.size() >= 2) out.push_back(std::move(cur));
  return out;
}

}  // namespace hunt::render
