#include "physics/sector_geometry.h"

#include <algorithm>
#include <cmath>

#include "hunt/sensing.h"

namespace hunt::physics {
namespace {

constexpr int kN = kSectors;

// First t >= 0 along the unit ray u where the ray meets the disc (c, r); the exit when the
// apex is inside.
double ray_circle_t(const Vec2& c, double r, const Vec2& u, bool inside) {
  const double b = c.dot(u);
  const double disc = r * r - (c.squaredNorm() - b * b);
  if (disc < 0.0) return kNoHit;
  const double s = std::sqrt(disc);
  if (inside) return b + s;
  const double t = b - s;
  return (b > 0.0 && t >= 0.0) ? t : kNoHit;
}

// Parameter interval [lo, hi] of a + s·(b − a) inside a convex CCW polygon (Cyrus–Beck);
// empty when lo > hi.
void clip_to_polygon(const Vec2& a, const Vec2& d, const Vec2* v, int n, double& lo, double& hi) {
  for (int k = 0; k < n && lo <= hi; ++k) {
    const Vec2& p = v[k];
    const Vec2 e = v[(k + 1) % n] - p;
    // Inside the edge's half-plane: cross(e, x − p) >= 0.
    const double f0 = cross(e, a - p);
    const double df = cross(e, d);
    if (df == 0.0) {
      if (f0 < 0.0) hi = lo - 1.0;  // parallel and outside
      continue;
    }
    const double s = -f0 / df;
    if (df > 0.0)
      lo = std::max(lo, s);  // entering
    else
      hi = std::min(hi, s);  // leaving
  }
}

}  // namespace

SensedShape SensedShape::circle(const Vec2& c, double r) {
  SensedShape s;
  s.kind = Kind::Circle;
  s.center = c;
  s.radius = r;
  return s;
}

SensedShape SensedShape::polygon(std::vector<Vec2> ccw) {
  SensedShape s;
  s.kind = Kind::Polygon;
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : ccw) c += p;
  c /= static_cast<double>(ccw.size());
  double r = 0.0;
  for (const Vec2& p : ccw) r = std::max(r, (p - c).norm());
  s.center = c;  // the vertex mean lies inside a convex polygon
  s.radius = r;
  s.points = std::move(ccw);
  return s;
}

double circle_in_wedge(const Vec2& c, double r, const Wedge& w) {
  const double dc = c.norm();
  const bool inside = dc <= r;
  if (inside) {
    if (dc == 0.0) return r;
    if (w.contains(-c)) return r - dc;  // nearest boundary point is straight away from c
  } else if (w.contains(c)) {
    return dc - r;
  }
  // Otherwise the minimum over the disc ∩ wedge lies on a bounding ray (the distance to the
  // circle grows monotonically away from its nearest point).
  return std::min(ray_circle_t(c, r, w.u0, inside), ray_circle_t(c, r, w.u1, inside));
}

double polygon_in_wedge(const Vec2* v, int n, const Wedge& w) {
  double best = kNoHit;
  for (int k = 0; k < n; ++k) {
    const Vec2& a = v[k];
    const Vec2 e = v[(k + 1) % n] - a;
    // Clip the edge a + s·e, s ∈ [0, 1], to cross(u0, x) >= 0 and cross(x, u1) >= 0.
    double lo = 0.0, hi = 1.0;
    const double f[2] = {cross(w.u0, a), cross(a, w.u1)};
    const double df[2] = {cross(w.u0, e), cross(e, w.u1)};
    for (int h = 0; h < 2 && lo <= hi; ++h) {
      if (df[h] == 0.0) {
        if (f[h] < 0.0) hi = lo - 1.0;
        continue;
      }
      const double s = -f[h] / df[h];
      if (df[h] > 0.0)
        lo = std::max(lo, s);
      else
        hi = std::min(hi, s);
    }
    if (lo > hi) continue;
    const double ee = e.squaredNorm();
    const double s = ee > 0.0 ? std::clamp(-a.dot(e) / ee, lo, hi) : lo;
    best = std::min(best, (a + s * e).norm());
  }
  return best;
}

double ray_to_circle(const Vec2& c, double r, const Vec2& u) {
  return ray_circle_t(c, r, u, c.norm() <= r);
}

double ray_to_polygon(const Vec2* v, int n, const Vec2& u) {
  double lo = 0.0, hi = kNoHit;
  clip_to_polygon(Vec2::Zero(), u, v, n, lo, hi);
  if (lo > hi) return kNoHit;
  if (lo > 0.0) return lo;
  return hi;  // the apex is inside: the exit point
}

double signed_distance(const Vec2& p, const SensedShape& s) {
  if (s.kind == SensedShape::Kind::Circle) return (p - s.center).norm() - s.radius;
  const int n = static_cast<int>(s.points.size());
  double inside = -kNoHit, outside = kNoHit;
  bool out = false;
  for (int k = 0; k < n; ++k) {
    const Vec2& a = s.points[k];
    const Vec2 e = s.points[(k + 1) % n] - a;
    const double len = e.norm();
    const Vec2 w = p - a;
    const double line = -cross(e, w) / len;  // CCW: outward normal is (e.y, −e.x)
    inside = std::max(inside, line);
    if (line > 0.0) out = true;
    const double t = std::clamp(w.dot(e) / (len * len), 0.0, 1.0);
    outside = std::min(outside, (w - t * e).norm());
  }
  return out ? outside : inside;
}

bool segment_meets(const Vec2& a, const Vec2& b, const SensedShape& s) {
  const Vec2 d = b - a;
  if (s.kind == SensedShape::Kind::Circle) {
    const double dd = d.squaredNorm();
    const double t = dd > 0.0 ? std::clamp((s.center - a).dot(d) / dd, 0.0, 1.0) : 0.0;
    return (a + t * d - s.center).norm() <= s.radius;
  }
  // Cheap rejection by the bounding disc first.
  {
    const double dd = d.squaredNorm();
    const double t = dd > 0.0 ? std::clamp((s.center - a).dot(d) / dd, 0.0, 1.0) : 0.0;
    if ((a + t * d - s.center).norm() > s.radius) return false;
  }
  double lo = 0.0, hi = 1.0;
  clip_to_polygon(a, d, s.points.data(), static_cast<int>(s.points.size()), lo, hi);
  return lo <= hi;
}

SectorBorders sector_borders(double heading) {
  // The nine relative borders once; one rotation per scan.
  static const SectorBorders rel = [] {
    SectorBorders r;
    for (int t = 0; t < kN; ++t) r[static_cast<size_t>(t)] = unit(sector_lo(t));
    return r;
  }();
  const double c = std::cos(heading), s = std::sin(heading);
  SectorBorders b;
  for (int t = 0; t < kN; ++t) {
    const Vec2& u = rel[static_cast<size_t>(t)];
    b[static_cast<size_t>(t)] = Vec2(c * u.x() - s * u.y(), s * u.x() + c * u.y());
  }
  return b;
}

int sector_of(const Vec2& v, const SectorBorders& b) {
  bool prev = cross(b[0], v) >= 0.0;
  for (int t = 0; t < kN; ++t) {
    const bool next = cross(b[static_cast<size_t>((t + 1) % kN)], v) >= 0.0;
    if (prev && !next) return t;
    prev = next;
  }
  return 0;  // v = 0: every sign is >= 0
}

void sector_distances(const Vec2& apex, const SectorBorders& b, double range, const SensedShape& s,
                      ShapeReadings& out) {
  out.count = 0;
  const auto border = [&](int t) -> const Vec2& {
    return b[static_cast<size_t>(((t % kN) + kN) % kN)];
  };
  const auto wrap = [](int t) { return ((t % kN) + kN) % kN; };
  // A cheap reject by the bounding disc, for every shape.
  const Vec2 c = s.center - apex;
  const double dc = c.norm();
  if (dc - s.radius > range) return;

  if (s.kind == SensedShape::Kind::Circle) {
    const double r = s.radius;
    if (dc <= r) {  // the apex inside: every sector sees the boundary
      for (int t = 0; t < kN; ++t) {
        const double d = circle_in_wedge(c, r, Wedge{border(t), border(t + 1)});
        if (d <= range) out.add(t, d);
      }
      return;
    }
    // Outside: the centre's sector reads |c| − r; the sectors on either side read the
    // first hit on the border crossed to reach them (the distance to the circle grows
    // monotonically away from the centre's direction), for as long as the circle still
    // meets that border.
    const int tc = sector_of(c, b);
    out.add(tc, dc - r);
    for (int k = 0; k < kN - 1; ++k) {  // downwards: border tc − k bounds sector tc − k − 1
      const double d = ray_circle_t(c, r, border(tc - k), false);
      if (!(d <= range)) break;
      out.add(wrap(tc - k - 1), d);
    }
    for (int k = 1; k < kN; ++k) {  // upwards: border tc + k bounds sector tc + k
      const double d = ray_circle_t(c, r, border(tc + k), false);
      if (!(d <= range)) break;
      if (out.count == kN) break;
      const int t = wrap(tc + k);
      bool dup = false;  // a circle hugging the apex can wrap round to sectors already read
      for (int q = 0; q < out.count; ++q) dup = dup || out.sector[static_cast<size_t>(q)] == t;
      if (dup) break;
      out.add(t, d);
    }
    return;
  }

  // Polygon, in coordinates relative to the apex.
  const int n = static_cast<int>(s.points.size());
  Vec2 v[16];
  std::vector<Vec2> big;
  Vec2* rel = v;
  if (n > 16) {
    big.resize(static_cast<size_t>(n));
    rel = big.data();
  }
  for (int k = 0; k < n; ++k) rel[k] = s.points[static_cast<size_t>(k)] - apex;
  const double sd = signed_distance(apex, s);
  if (sd > range) return;
  const auto try_sector = [&](int t) {
    const double d = polygon_in_wedge(rel, n, Wedge{border(t), border(t + 1)});
    if (d <= range) out.add(t, d);
  };
  if (sd <= 0.0) {
    for (int t = 0; t < kN; ++t) try_sector(t);
    return;
  }
  // The apex outside: the polygon spans less than π as seen from it, round the direction
  // of its inner point `center`. Its vertices' angles about that direction bound the
  // sectors to try (with a little slack, so an edge on a border is tried on both sides).
  constexpr double kSlack = 1e-9;
  const Vec2 ru = c / dc;
  double lo = 0.0, hi = 0.0;
  for (int k = 0; k < n; ++k) {
    const double a = std::atan2(cross(ru, rel[k]), ru.dot(rel[k]));
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  const double mid = std::atan2(cross(b[0], c), b[0].dot(c));  // from border 0
  const auto sector_at = [&](double a) {
    return wrap(static_cast<int>(std::floor((mid + a) / kSectorWidth)));
  };
  const int t0 = sector_at(lo - kSlack), t1 = sector_at(hi + kSlack);
  for (int t = t0;; t = wrap(t + 1)) {
    try_sector(t);
    if (t == t1) break;
  }
}

void half_plane_distances(const Vec2& apex, const SectorBorders& b, double range, const Vec2& n,
                          double c, ShapeReadings& out) {
  out.count = 0;
  const double h = c - n.dot(apex);  // the apex's distance to the plane
  if (!(h > 0.0) || h > range) return;
  const double need = h / range;  // a direction reaches the plane within range iff n·u >= need
  double prev = n.dot(b[0]);
  for (int t = 0; t < kN; ++t) {
    const Vec2& u1 = b[static_cast<size_t>((t + 1) % kN)];
    const double next = n.dot(u1);
    const Wedge w{b[static_cast<size_t>(t)], u1};
    // The largest n·u over the wedge: 1 when n is inside it, else the better border.
    const double best = w.contains(n) ? 1.0 : std::max(prev, next);
    prev = next;
    if (best < need || !(best > 0.0)) continue;
    out.add(t, std::min(range, h / best));
  }
}

}  // namespace hunt::physics
