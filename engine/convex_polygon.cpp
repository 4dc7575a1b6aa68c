#include "engine/convex_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hunt {

double signed_area(const std::vector<Vec2>& pts) {
  double twice = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) twice += cross(pts[i], pts[(i + 1) % pts.size()]);
  return 0.5 * twice;
}

std::vector<Vec2> counter_clockwise(std::vector<Vec2> pts) {
  if (signed_area(pts) < 0.0) std::reverse(pts.begin(), pts.end());
  return pts;
}

std::vector<Vec2> rounded_to_float(const std::vector<Vec2>& pts) {
  std::vector<Vec2> out;
  for (const auto& p : pts)
    out.emplace_back(static_cast<double>(static_cast<float>(p.x())),
                     static_cast<double>(static_cast<float>(p.y())));
  return out;
}

PolygonDefect find_polygon_defect(const std::vector<Vec2>& pts, double weld_distance,
                                  double line_tolerance) {
  const int n = static_cast<int>(pts.size());
  for (int j = 1; j < n; ++j)
    for (int i = 0; i < j; ++i)
      if ((pts[j] - pts[i]).norm() < weld_distance) return {PolygonDefect::Kind::Duplicate, j, i};

  // A vertex "on" an edge's line: relative tolerance, so only numerically exact
  // collinearity counts, whatever the polygon's scale.
  double extent = 1.0;
  for (const auto& p : pts) extent = std::max({extent, std::abs(p.x()), std::abs(p.y())});
  const double line_tol = line_tolerance >= 0.0 ? line_tolerance : 1e-9 * extent;

  // Seen from every edge, all other vertices of a strictly convex polygon lie strictly
  // on the inner side. Checking all pairs (n <= 8) also rejects stars and bow-ties,
  // whose turns can all have the same sign.
  const double winding = signed_area(pts) < 0.0 ? -1.0 : 1.0;
  for (int i = 0; i < n; ++i) {
    const Vec2& a = pts[i];
    const Vec2 edge = pts[(i + 1) % n] - a;
    for (int q = 0; q < n; ++q) {
      if (q == i || q == (i + 1) % n) continue;
      const double side = winding * cross(edge, pts[q] - a) / edge.norm();
      if (std::abs(side) <= line_tol) return {PolygonDefect::Kind::Collinear, q, i};
      if (side < 0.0) return {PolygonDefect::Kind::NotConvex, q, i};
    }
  }
  return {};
}

std::vector<Vec2> box_corners(const Vec2& center, const Vec2& size, double angle) {
  const double hx = 0.5 * size.x(), hy = 0.5 * size.y();
  const Vec2 local[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  std::vector<Vec2> out;
  for (const auto& l : local) out.push_back(center + rotate(l, angle));
  return out;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

bool disc_overlaps_convex(const Vec2& c, double r, const std::vector<Vec2>& ccw) {
  const size_t n = ccw.size();
  bool inside = n >= 3;
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = ccw[i];
    const Vec2& b = ccw[(i + 1) % n];
    if (cross(b - a, c - a) < 0.0) inside = false;
    nearest = std::min(nearest, distance_to_segment(c, a, b));
  }
  return inside || nearest < r;
}

}  // namespace hunt
