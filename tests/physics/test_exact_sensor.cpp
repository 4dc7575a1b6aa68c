// Box2dWorld's exact sector sensor and sight (SensorModel::Exact) on whole worlds:
// - random layouts against a brute-force reference computed here, in double, straight from
//   the WorldSpec (2001 rays per sector including both borders, plus the closed-form
//   candidates a sector minimum can sit on: a circle's or half-plane's nearest point, a
//   polygon's vertices and edge feet), and against the sampled model (Rays, K = 5 and
//   K = 64 on every other layout) built from the same spec: the exact reading is never
//   longer and always hits where a ray hits, and `what`/`id` name a body whose surface is
//   at that distance; some robots frozen;
// - sight against the all-pairs definition (range by centre distance, no obstacle or wall
//   on the segment, over every obstacle), segments grazing circles and box/polygon corners
//   on both sides, agents exactly at range, `sees` and `only_evader`;
// - double-precision state far from the origin (around (1e5, 1e5)): motion integrated in
//   double, two agents 0.5 apart, whole layouts against the reference to 1e-9;
// - frozen robots: still read as robots, never block sight.
//
// The reference's inner loops use a plain struct instead of Eigen: the sanitizer build is
// unoptimised.
#include "physics/box2d_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/convex_polygon.h"
#include "hunt/rng.h"

namespace hunt::physics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Exact reading against the double reference.
constexpr double kRefTol = 1e-4;
// Exact (double) against rays (Box2D float).
constexpr double kRayTol = 1e-5;
// Rays of the reference per sector, both borders included.
constexpr int kRefRays = 2001;
// Failures reported in full per test; the rest are only counted.
constexpr int kReport = 15;

// ---- Plain double geometry ----------------------------------------------------------------

struct P {
  double x = 0.0, y = 0.0;
};
P of(const Vec2& v) { return {v.x(), v.y()}; }
P operator-(P a, P b) { return {a.x - b.x, a.y - b.y}; }
P operator+(P a, P b) { return {a.x + b.x, a.y + b.y}; }
P operator*(double s, P a) { return {s * a.x, s * a.y}; }
double dot(P a, P b) { return a.x * b.x + a.y * b.y; }
double crs(P a, P b) { return a.x * b.y - a.y * b.x; }
double len(P a) { return std::sqrt(dot(a, a)); }
double ang(P a) { return std::atan2(a.y, a.x); }
double wrap(double a) {  // to [-π, π)
  a = std::fmod(a + kPi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - kPi;
}

double dist_to_segment(P p, P a, P b) {
  const P e = b - a;
  const double ee = dot(e, e);
  double s = ee > 0.0 ? dot(p - a, e) / ee : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return len(p - (a + s * e));
}

bool inside_convex(P p, const std::vector<P>& v) {  // closed
  const size_t n = v.size();
  for (size_t k = 0; k < n; ++k)
    if (crs(v[(k + 1) % n] - v[k], p - v[k]) < 0.0) return false;
  return true;
}

// Signed distance to a convex CCW polygon's boundary (negative inside).
double polygon_sd(P p, const std::vector<P>& v) {
  double d = kInf;
  for (size_t k = 0; k < v.size(); ++k)
    d = std::min(d, dist_to_segment(p, v[k], v[(k + 1) % v.size()]));
  return inside_convex(p, v) ? -d : d;
}

// Closed segments a–b and c–d share a point.
int orient(P a, P b, P c) {
  const double v = crs(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}
bool on_box(P a, P b, P p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
bool segments_meet(P a, P b, P c, P d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && on_box(a, b, c)) return true;
  if (o2 == 0 && on_box(a, b, d)) return true;
  if (o3 == 0 && on_box(c, d, a)) return true;
  if (o4 == 0 && on_box(c, d, b)) return true;
  return false;
}

// ---- Worlds -------------------------------------------------------------------------------

AgentSpec agent_spec(int id, Role role, Vec2 p, double heading, double radius, double range) {
  AgentSpec a;
  a.id = id;
  a.role = role;
  a.pose = {p, heading};
  a.radius = radius;
  a.sensing_range = range;
  return a;
}

Obstacle circle_obstacle(Vec2 c, double r) {
  Obstacle o;
  o.kind = Obstacle::Kind::Circle;
  o.center = c;
  o.radius = r;
  return o;
}

// `with_points`: the loader's form (corners given); without, Box2dWorld derives them.
Obstacle box_obstacle(Vec2 c, Vec2 size, double angle, bool with_points) {
  Obstacle o;
  o.kind = Obstacle::Kind::Box;
  o.center = c;
  o.size = size;
  o.angle = angle;
  if (with_points) o.points = box_corners(c, size, angle);
  return o;
}

Obstacle polygon_obstacle(std::vector<Vec2> pts) {
  Obstacle o;
  o.kind = Obstacle::Kind::Polygon;
  o.points = std::move(pts);
  return o;
}

// The obstacle's outline as the test sees it: boxes through box_corners.
std::vector<P> outline(const Obstacle& o) {
  std::vector<P> v;
  const std::vector<Vec2> pts =
      o.kind == Obstacle::Kind::Box ? box_corners(o.center, o.size, o.angle) : o.points;
  for (const Vec2& p : pts) v.push_back(of(p));
  return v;
}

std::vector<AgentSpec> agents_of(const WorldSpec& s) {
  std::vector<AgentSpec> a = s.robots;
  a.push_back(s.evader);
  return a;
}

WorldSpec with_model(WorldSpec s, SensorModel m, int rays = 5) {
  s.sensor_model = m;
  s.rays_per_sector = rays;
  return s;
}

int rand_int(Rng& rng, int lo, int hi) {  // [lo, hi]
  return lo + static_cast<int>(rng.next_u64() % static_cast<uint64_t>(hi - lo + 1));
}

// A random convex CCW polygon with 3..8 vertices on a rotated ellipse round c.
std::vector<Vec2> random_polygon(Rng& rng, Vec2 c, double rmin, double rmax) {
  for (;;) {
    const int n = rand_int(rng, 3, 8);
    const double r = rng.uniform(rmin, rmax);
    const double ax = rng.uniform(0.5, 1.0);
    const double rot = rng.uniform(-kPi, kPi);
    const double base = rng.uniform(0.0, kTwoPi);
    std::vector<Vec2> pts;
    for (int k = 0; k < n; ++k) {
      const double a = base + (k + rng.uniform(-0.35, 0.35)) * kTwoPi / n;
      pts.push_back(c + rotate(Vec2(ax * r * std::cos(a), r * std::sin(a)), rot));
    }
    if (find_polygon_defect(pts).kind == PolygonDefect::Kind::None && signed_area(pts) > 0.0)
      return pts;
  }
}

struct LayoutOptions {
  // Some agents' centres in a wall band (on the bound or up to 1.5 beyond it, away from the
  // corners), which only sight tests use: every wall model then blocks their segments.
  bool wall_agents = false;
  // Some agents' ranges set exactly to the centre distance of another agent (or one ulp
  // less).
  bool exact_ranges = false;
};

// Bounds, 0–3 circles, 0–3 boxes, 0–2 polygons, 2–30 robots and an evader. Agent centres
// lie inside the bounds and outside every obstacle and other agent's disc, but discs may
// overlap walls, obstacles and each other by up to about half a radius.
WorldSpec random_layout(Rng& rng, const LayoutOptions& opt) {
  WorldSpec s;
  Bounds b;
  b.xmin = rng.uniform(-6.0, 6.0);
  b.ymin = rng.uniform(-6.0, 6.0);
  b.xmax = b.xmin + rng.uniform(5.0, 12.0);
  b.ymax = b.ymin + rng.uniform(5.0, 12.0);
  s.bounds = b;
  const auto in_bounds = [&](double margin) {
    return Vec2(rng.uniform(b.xmin - margin, b.xmax + margin),
                rng.uniform(b.ymin - margin, b.ymax + margin));
  };
  for (int k = rand_int(rng, 0, 3); k > 0; --k)
    s.obstacles.push_back(circle_obstacle(in_bounds(0.5), rng.uniform(0.15, 1.0)));
  for (int k = rand_int(rng, 0, 3); k > 0; --k)
    s.obstacles.push_back(box_obstacle(in_bounds(0.5),
                                       Vec2(rng.uniform(0.3, 2.0), rng.uniform(0.3, 2.0)),
                                       rng.uniform(-kPi, kPi), rng.uniform01() < 0.5));
  for (int k = rand_int(rng, 0, 2); k > 0; --k)
    s.obstacles.push_back(polygon_obstacle(random_polygon(rng, in_bounds(0.5), 0.3, 1.2)));
  // Shuffle so kinds come in any order of obstacle index.
  for (size_t k = s.obstacles.size(); k > 1; --k)
    std::swap(s.obstacles[k - 1], s.obstacles[static_cast<size_t>(rng.next_u64() % k)]);

  const int n_robots = rand_int(rng, 2, 30);
  std::vector<int> ids;
  for (int k = 0; k < n_robots; ++k) ids.push_back(10 + 3 * k);  // ids unlike indices
  for (size_t k = ids.size(); k > 1; --k)
    std::swap(ids[k - 1], ids[static_cast<size_t>(rng.next_u64() % k)]);

  std::vector<std::vector<P>> outlines;
  for (const Obstacle& o : s.obstacles) outlines.push_back(outline(o));
  std::vector<AgentSpec> placed;
  const auto place = [&](int id, Role role) -> bool {
    const double r = rng.uniform(0.12, 0.3);
    const double range = rng.uniform(1.0, 4.0);
    for (int attempt = 0; attempt < 300; ++attempt) {
      Vec2 p;
      if (opt.wall_agents && rng.uniform01() < 0.1) {
        const int side = rand_int(rng, 0, 3);
        const double beyond = rng.uniform01() < 0.2 ? 0.0 : rng.uniform(0.0, 1.5);
        const double along_x = rng.uniform(b.xmin + 0.5, b.xmax - 0.5);
        const double along_y = rng.uniform(b.ymin + 0.5, b.ymax - 0.5);
        p = side == 0   ? Vec2(along_x, b.ymin - beyond)
            : side == 1 ? Vec2(b.xmax + beyond, along_y)
            : side == 2 ? Vec2(along_x, b.ymax + beyond)
                        : Vec2(b.xmin - beyond, along_y);
      } else {
        p = Vec2(rng.uniform(b.xmin + 0.5 * r, b.xmax - 0.5 * r),
                 rng.uniform(b.ymin + 0.5 * r, b.ymax - 0.5 * r));
      }
      bool ok = true;
      for (size_t k = 0; k < s.obstacles.size() && ok; ++k) {
        const Obstacle& o = s.obstacles[k];
        const double sd = o.kind == Obstacle::Kind::Circle ? (p - o.center).norm() - o.radius
                                                           : polygon_sd(of(p), outlines[k]);
        ok = sd >= 0.5 * r;
      }
      for (const AgentSpec& q : placed) {
        const double d = (p - q.pose.p).norm();
        ok = ok && d >= std::max(0.85 * (r + q.radius), std::max(r, q.radius) + 0.02);
      }
      if (!ok) continue;
      placed.push_back(agent_spec(id, role, p, rng.uniform(-10.0, 10.0), r, range));
      return true;
    }
    return false;
  };
  for (int id : ids) place(id, Role::Robot);
  while (!place(0, Role::Evader)) {
  }
  s.evader = placed.back();
  placed.pop_back();
  s.robots = placed;

  if (opt.exact_ranges) {
    std::vector<AgentSpec*> all;
    for (auto& r : s.robots) all.push_back(&r);
    all.push_back(&s.evader);
    for (size_t i = 0; i < all.size(); ++i) {
      if (rng.uniform01() >= 0.3) continue;
      size_t j = static_cast<size_t>(rng.next_u64() % all.size());
      if (j == i) j = (j + 1) % all.size();
      double d = (all[j]->pose.p - all[i]->pose.p).norm();
      if (d > 6.0) continue;
      if (rng.uniform01() < 0.5) d = std::nextafter(d, 0.0);
      all[i]->sensing_range = d;
    }
  }
  return s;
}

// Robots to freeze (indices), about one in seven.
std::vector<int> pick_frozen(Rng& rng, const WorldSpec& s) {
  std::vector<int> f;
  for (size_t i = 0; i < s.robots.size(); ++i)
    if (rng.uniform01() < 0.15) f.push_back(static_cast<int>(i));
  return f;
}

// ---- Reference readings ----------------------------------------------------------------

// Every body of a world as the sensor should see it: agents (by agent index), obstacles,
// then the four walls as the half-planes beyond their inner faces.
struct Body {
  enum class Kind { Circle, Polygon, HalfPlane };
  Kind kind = Kind::Circle;
  HitKind what = HitKind::None;
  int id = -1;
  P c;
  double r = 0.0;    // circle
  std::vector<P> v;  // polygon, CCW
  P n;               // half-plane {x : n·x >= off}
  double off = 0.0;
};

struct Bodies {
  std::vector<Body> all;
  int n_agents = 0, n_obstacles = 0;
  std::map<int, int> robot_index;  // robot id -> agent index
  // The body a reading names, or -1.
  int named(HitKind what, int id) const {
    switch (what) {
      case HitKind::Robot: {
        const auto it = robot_index.find(id);
        return it == robot_index.end() ? -1 : it->second;
      }
      case HitKind::Evader:
        return id == 0 ? n_agents - 1 : -1;
      case HitKind::Obstacle:
        return id >= 0 && id < n_obstacles ? n_agents + id : -1;
      case HitKind::Wall:
        return id >= 0 && id < 4 ? n_agents + n_obstacles + id : -1;
      case HitKind::None:
        return -1;
    }
    return -1;
  }
};

Bodies bodies_of(const WorldSpec& s) {
  Bodies out;
  const std::vector<AgentSpec> agents = agents_of(s);
  out.n_agents = static_cast<int>(agents.size());
  out.n_obstacles = static_cast<int>(s.obstacles.size());
  for (size_t i = 0; i < agents.size(); ++i) {
    Body b;
    b.kind = Body::Kind::Circle;
    b.what = i + 1 == agents.size() ? HitKind::Evader : HitKind::Robot;
    b.id = i + 1 == agents.size() ? 0 : agents[i].id;
    if (b.what == HitKind::Robot) out.robot_index[b.id] = static_cast<int>(i);
    b.c = of(agents[i].pose.p);
    b.r = agents[i].radius;
    out.all.push_back(b);
  }
  for (size_t k = 0; k < s.obstacles.size(); ++k) {
    const Obstacle& o = s.obstacles[k];
    Body b;
    b.what = HitKind::Obstacle;
    b.id = static_cast<int>(k);
    if (o.kind == Obstacle::Kind::Circle) {
      b.kind = Body::Kind::Circle;
      b.c = of(o.center);
      b.r = o.radius;
    } else {
      b.kind = Body::Kind::Polygon;
      b.v = outline(o);
    }
    out.all.push_back(b);
  }
  if (s.bounds) {
    const Bounds& w = *s.bounds;
    const P normal[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
    const double off[4] = {-w.ymin, w.xmax, w.ymax, -w.xmin};
    for (int k = 0; k < 4; ++k) {
      Body b;
      b.kind = Body::Kind::HalfPlane;
      b.what = HitKind::Wall;
      b.id = k;
      b.n = normal[k];
      b.off = off[k];
      out.all.push_back(b);
    }
  }
  return out;
}

// Relative ray directions of one sector, from its lower border (k = 0) to its upper one.
const std::vector<P>& sector_rays() {
  static const std::vector<P> dirs = [] {
    std::vector<P> d;
    for (int k = 0; k < kRefRays; ++k) {
      const double a = kSectorWidth * k / (kRefRays - 1);
      d.push_back({std::cos(a), std::sin(a)});
    }
    return d;
  }();
  return dirs;
}

using Readings = std::array<double, kSectors>;  // kInf: nothing within range

// One body's reading in every sector of an agent at o (outside the body) with this
// heading: the nearest point of the body inside the closed sector, within range.
Readings body_readings(const Body& b, P o, double heading, double range) {
  Readings out;
  out.fill(kInf);
  // The directions in which the body lies: phi ± alpha.
  double phi = 0.0, alpha = 0.0, h = 0.0;
  std::vector<P> rel;  // polygon vertices relative to o
  switch (b.kind) {
    case Body::Kind::Circle: {
      const P v = b.c - o;
      const double dc = len(v);
      if (dc - b.r > range) return out;
      phi = ang(v);
      alpha = std::asin(std::min(1.0, b.r / dc));
      break;
    }
    case Body::Kind::Polygon: {
      if (polygon_sd(o, b.v) > range) return out;
      P m;
      for (const P& p : b.v) {
        rel.push_back(p - o);
        m = m + (p - o);
      }
      phi = ang(m);
      for (const P& p : rel) alpha = std::max(alpha, std::abs(wrap(ang(p) - phi)));
      break;
    }
    case Body::Kind::HalfPlane:
      h = b.off - dot(b.n, o);
      if (h > range) return out;
      phi = ang(b.n);
      alpha = std::acos(std::min(1.0, h / range));
      break;
  }
  const std::vector<P>& dirs = sector_rays();
  const double step = kSectorWidth / (kRefRays - 1);
  for (int t = 0; t < kSectors; ++t) {
    const double s0 = heading + sector_lo(t);
    // The rays within phi ± alpha, relative to the sector's centre direction. Past a
    // half-width of π/2 the interval's 2π alias could reach the sector too: take them all.
    int k_lo = 0, k_hi = kRefRays - 1;
    if (alpha <= kPi / 2) {
      const double rel_lo = wrap(phi - (s0 + kSectorWidth / 2)) - alpha - 1e-6;
      const double rel_hi = rel_lo + 2 * alpha + 2e-6;
      if (rel_hi < -kSectorWidth / 2 || rel_lo > kSectorWidth / 2) continue;
      k_lo = std::max(0, static_cast<int>(std::floor((rel_lo + kSectorWidth / 2) / step)) - 1);
      k_hi = std::min(kRefRays - 1,
                      static_cast<int>(std::ceil((rel_hi + kSectorWidth / 2) / step)) + 1);
    }
    const double c = std::cos(s0), s = std::sin(s0);
    const auto dir = [&](int k) {
      const P& d = dirs[static_cast<size_t>(k)];
      return P{c * d.x - s * d.y, s * d.x + c * d.y};
    };
    const P u0 = dir(0), u1 = dir(kRefRays - 1);
    const auto in_wedge = [&](P x) { return crs(u0, x) >= 0.0 && crs(x, u1) >= 0.0; };
    double best = kInf;
    // Dense rays (the borders are k = 0 and k = kRefRays − 1), in raw doubles: this is the
    // hot loop.
    const P* d = dirs.data();
    switch (b.kind) {
      case Body::Kind::Circle: {
        const double vx = b.c.x - o.x, vy = b.c.y - o.y;
        const double vv = vx * vx + vy * vy, rr = b.r * b.r;
        for (int k = k_lo; k <= k_hi; ++k) {
          const double ux = c * d[k].x - s * d[k].y, uy = s * d[k].x + c * d[k].y;
          const double bb = vx * ux + vy * uy;
          const double disc = rr - (vv - bb * bb);
          if (disc < 0.0 || bb <= 0.0) continue;
          const double t_hit = bb - std::sqrt(disc);
          if (t_hit >= 0.0 && t_hit < best) best = t_hit;
        }
        break;
      }
      case Body::Kind::Polygon: {
        const size_t m = rel.size();
        for (int k = k_lo; k <= k_hi; ++k) {
          const double ux = c * d[k].x - s * d[k].y, uy = s * d[k].x + c * d[k].y;
          for (size_t q = 0; q < m; ++q) {
            const double ax = rel[q].x, ay = rel[q].y;
            const double ex = rel[(q + 1) % m].x - ax, ey = rel[(q + 1) % m].y - ay;
            const double den = ux * ey - uy * ex;  // u × e
            if (den == 0.0) continue;
            const double t_hit = (ax * ey - ay * ex) / den;  // (a × e) / (u × e)
            const double sp = (ax * uy - ay * ux) / den;     // (a × u) / (u × e)
            if (t_hit >= 0.0 && sp >= 0.0 && sp <= 1.0 && t_hit < best) best = t_hit;
          }
        }
        break;
      }
      case Body::Kind::HalfPlane:
        for (int k = k_lo; k <= k_hi; ++k) {
          const double ux = c * d[k].x - s * d[k].y, uy = s * d[k].x + c * d[k].y;
          const double dn = b.n.x * ux + b.n.y * uy;
          if (dn > 0.0 && h / dn < best) best = h / dn;
        }
        break;
    }
    // Closed-form candidates inside the sector.
    switch (b.kind) {
      case Body::Kind::Circle: {
        const P v = b.c - o;
        if (in_wedge(v)) best = std::min(best, len(v) - b.r);
        break;
      }
      case Body::Kind::Polygon:
        for (size_t q = 0; q < rel.size(); ++q) {
          const P a = rel[q], e = rel[(q + 1) % rel.size()] - rel[q];
          if (in_wedge(a)) best = std::min(best, len(a));
          const double sp = -dot(a, e) / dot(e, e);
          if (sp > 0.0 && sp < 1.0 && in_wedge(a + sp * e)) best = std::min(best, len(a + sp * e));
        }
        break;
      case Body::Kind::HalfPlane:
        if (in_wedge(b.n)) best = std::min(best, h);
        break;
    }
    if (best <= range) out[static_cast<size_t>(t)] = best;
  }
  return out;
}

struct RefScan {
  Readings best;                  // over every body
  std::vector<Readings> by_body;  // indexed like Bodies::all (self: all kInf)
};

RefScan reference_scan(const Bodies& bodies, int self, P o, double heading, double range) {
  RefScan r;
  r.best.fill(kInf);
  r.by_body.resize(bodies.all.size());
  for (size_t k = 0; k < bodies.all.size(); ++k) {
    if (static_cast<int>(k) == self) {
      r.by_body[k].fill(kInf);
      continue;
    }
    r.by_body[k] = body_readings(bodies.all[k], o, heading, range);
    for (int t = 0; t < kSectors; ++t)
      r.best[static_cast<size_t>(t)] =
          std::min(r.best[static_cast<size_t>(t)], r.by_body[k][static_cast<size_t>(t)]);
  }
  return r;
}

std::string describe(const SectorReading& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "{hit=%d d=%.12g %s %d}", s.hit ? 1 : 0, s.distance,
                to_string(s.what), s.id);
  return buf;
}

std::string where(int layout, int agent, int t) {
  return "layout " + std::to_string(layout) + " agent " + std::to_string(agent) + " sector " +
         std::to_string(t);
}

// ---- Reference sight ---------------------------------------------------------------------

// Sight by the all-pairs definition, over every obstacle (no broad phase): `to` within
// `from`'s range by centre distance, and no obstacle or wall meeting the closed segment.
// Walls: an endpoint on or beyond a bound (layouts keep such centres within 1.5 of the
// face, inside the wall box, so any wall model blocks them); a segment between interior
// points never leaves the open rectangle.
class SightReference {
 public:
  explicit SightReference(const WorldSpec& s) : bounds_(s.bounds) {
    for (const AgentSpec& a : agents_of(s)) {
      pos_.push_back(a.pose.p);
      range_.push_back(a.sensing_range);
    }
    for (const Obstacle& o : s.obstacles) {
      Shape sh;
      sh.circle = o.kind == Obstacle::Kind::Circle;
      sh.c = of(o.center);
      sh.r = o.radius;
      if (!sh.circle) sh.v = outline(o);
      shapes_.push_back(std::move(sh));
    }
  }
  int size() const { return static_cast<int>(pos_.size()); }
  bool in_range(int i, int j) const {
    return (pos_[static_cast<size_t>(j)] - pos_[static_cast<size_t>(i)]).norm() <=
           range_[static_cast<size_t>(i)];
  }
  bool sees(int i, int j) const {
    return i != j && in_range(i, j) &&
           !blocked(of(pos_[static_cast<size_t>(i)]), of(pos_[static_cast<size_t>(j)]));
  }
  bool blocked(P a, P b) const {
    if (bounds_) {
      const Bounds& w = *bounds_;
      const auto interior = [&](P p) {
        return p.x > w.xmin && p.x < w.xmax && p.y > w.ymin && p.y < w.ymax;
      };
      if (!interior(a) || !interior(b)) return true;
    }
    for (const Shape& sh : shapes_) {
      if (sh.circle) {
        const P e = b - a;
        const double ee = dot(e, e);
        const double sp = ee > 0.0 ? std::clamp(dot(sh.c - a, e) / ee, 0.0, 1.0) : 0.0;
        const P q = a + sp * e - sh.c;
        if (dot(q, q) <= sh.r * sh.r) return true;
        continue;
      }
      if (inside_convex(a, sh.v) || inside_convex(b, sh.v)) return true;
      for (size_t k = 0; k < sh.v.size(); ++k)
        if (segments_meet(a, b, sh.v[k], sh.v[(k + 1) % sh.v.size()])) return true;
    }
    return false;
  }

 private:
  struct Shape {
    bool circle = true;
    P c;
    double r = 0.0;
    std::vector<P> v;
  };
  std::optional<Bounds> bounds_;
  std::vector<Vec2> pos_;
  std::vector<double> range_;
  std::vector<Shape> shapes_;
};

std::string list(const std::vector<int>& v) {
  std::string s = "{";
  for (int x : v) s += (s.size() > 1 ? "," : "") + std::to_string(x);
  return s + "}";
}

// Every ordered pair of the world against the reference: sense (both modes) and sees.
// Returns the number of mismatches (the first few reported).
int check_sight(const WorldSpec& s, const SightReference& ref, const Box2dWorld& w,
                const std::string& label, int& reported) {
  const std::vector<AgentSpec> agents = agents_of(s);
  const int n = static_cast<int>(agents.size());
  const int evader = n - 1;
  int fails = 0;
  const auto fail = [&](const std::string& msg) {
    ++fails;
    if (reported++ < kReport) ADD_FAILURE() << label << ": " << msg;
  };
  std::vector<std::vector<bool>> want(static_cast<size_t>(n),
                                      std::vector<bool>(static_cast<size_t>(n)));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      want[static_cast<size_t>(i)][static_cast<size_t>(j)] = ref.sees(i, j);
  SectorScan scan;
  std::vector<int> visible;
  for (int i = 0; i < n; ++i) {
    std::vector<int> expect;
    for (int j = 0; j < n; ++j)
      if (want[static_cast<size_t>(i)][static_cast<size_t>(j)]) expect.push_back(j);
    const double h = agents[static_cast<size_t>(i)].pose.heading;
    w.sense(i, h, false, scan, visible);
    if (visible != expect)
      fail("agent " + std::to_string(i) + " at (" +
           std::to_string(agents[static_cast<size_t>(i)].pose.p.x()) + ", " +
           std::to_string(agents[static_cast<size_t>(i)].pose.p.y()) + ") sees " + list(visible) +
           ", reference " + list(expect));
    w.sense(i, h, true, scan, visible);
    const bool ev = want[static_cast<size_t>(i)][static_cast<size_t>(evader)];
    const std::vector<int> expect_ev = ev ? std::vector<int>{evader} : std::vector<int>{};
    if (visible != expect_ev)
      fail("agent " + std::to_string(i) + " only_evader sees " + list(visible) + ", reference " +
           list(expect_ev));
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      if (w.sees(i, j) != want[static_cast<size_t>(i)][static_cast<size_t>(j)])
        fail("sees(" + std::to_string(i) + ", " + std::to_string(j) +
             ") = " + (w.sees(i, j) ? "true" : "false") + ", reference " +
             (want[static_cast<size_t>(i)][static_cast<size_t>(j)] ? "true" : "false"));
    }
  }
  return fails;
}

// ---- 1. Readings on random layouts ------------------------------------------------------

TEST(ExactSensorLayouts, MatchBruteForceReferenceAndBoundRays) {
  Rng rng(20240611, 1);
  constexpr int kLayouts = 300;
  int fails = 0, reported = 0;
  const auto fail = [&](const std::string& msg) {
    ++fails;
    if (reported++ < kReport) ADD_FAILURE() << msg;
  };
  double max_ref_err = 0.0;
  long sectors = 0, hits = 0, rays5_gap = 0;
  for (int layout = 0; layout < kLayouts; ++layout) {
    const WorldSpec spec = random_layout(rng, {});
    const std::vector<int> frozen = pick_frozen(rng, spec);
    Box2dWorld exact(with_model(spec, SensorModel::Exact));
    // The sampled model on the same spec: K = 5 always, K = 64 on every other layout.
    struct Sampled {
      const char* name;
      Box2dWorld world;
      SectorScan scan;
      std::vector<int> visible;
    };
    std::vector<Sampled> sampled;
    sampled.push_back({"rays5 ", Box2dWorld(with_model(spec, SensorModel::Rays, 5)), {}, {}});
    if (layout % 2 == 0)
      sampled.push_back({"rays64 ", Box2dWorld(with_model(spec, SensorModel::Rays, 64)), {}, {}});
    for (int f : frozen) {
      exact.freeze(f);
      for (Sampled& m : sampled) m.world.freeze(f);
    }
    const Bodies bodies = bodies_of(spec);
    const std::vector<AgentSpec> agents = agents_of(spec);
    ASSERT_EQ(exact.agent_count(), static_cast<int>(agents.size()));
    SectorScan se;
    std::vector<int> ve;
    for (int i = 0; i < static_cast<int>(agents.size()); ++i) {
      const AgentSpec& a = agents[static_cast<size_t>(i)];
      const double h = a.pose.heading;
      const double range = a.sensing_range;
      exact.sense(i, h, false, se, ve);
      for (Sampled& m : sampled) {
        m.world.sense(i, h, false, m.scan, m.visible);
        // Sight does not depend on the sensor model.
        if (m.visible != ve)
          fail("layout " + std::to_string(layout) + " agent " + std::to_string(i) +
               ": visible exact " + list(ve) + ", " + m.name + list(m.visible));
      }
      EXPECT_EQ(se.range, range);
      const RefScan ref = reference_scan(bodies, i, of(a.pose.p), h, range);
      for (int t = 0; t < kSectors; ++t) {
        ++sectors;
        const SectorReading& e = se.sectors[static_cast<size_t>(t)];
        const double want = ref.best[static_cast<size_t>(t)];
        const auto at = [&] { return where(layout, i, t); };
        // Against the reference.
        const bool want_hit = want <= range;
        if (e.hit != want_hit) {
          // Only a surface within the tolerance of the range may flip.
          const double edge = e.hit ? e.distance : want;
          if (!(std::abs(edge - range) <= kRefTol))
            fail(at() + ": exact " + describe(e) + ", reference " + std::to_string(want) +
                 " (range " + std::to_string(range) + ")");
        } else if (e.hit) {
          ++hits;
          const double err = std::abs(e.distance - want);
          max_ref_err = std::max(max_ref_err, err);
          if (!(err <= kRefTol)) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.12g", want);
            fail(at() + ": exact " + describe(e) + ", reference " + buf);
          }
          // The body named is really at that distance in this sector.
          const int body = bodies.named(e.what, e.id);
          if (body < 0 || body == i)
            fail(at() + ": exact names no other body: " + describe(e));
          else if (!(std::abs(ref.by_body[static_cast<size_t>(body)][static_cast<size_t>(t)] -
                              e.distance) <= kRefTol))
            fail(at() + ": exact " + describe(e) + " but that body reads " +
                 std::to_string(ref.by_body[static_cast<size_t>(body)][static_cast<size_t>(t)]) +
                 " here");
        } else if (e.distance != range || e.what != HitKind::None || e.id != -1) {
          fail(at() + ": no hit but " + describe(e));
        }
        // Against the sampled model: never longer; hits wherever a ray hits.
        for (const Sampled& m : sampled) {
          const SectorReading& r = m.scan.sectors[static_cast<size_t>(t)];
          const char* name = m.name;
          if (!(e.distance <= r.distance + kRayTol))
            fail(at() + ": exact " + describe(e) + " longer than " + name + describe(r));
          if (r.hit && !e.hit && !(r.distance >= range - kRayTol))
            fail(at() + ": " + name + describe(r) + " hits, exact " + describe(e) + " does not");
          if (r.hit && r.distance < range - kRayTol) {
            // The body the ray hit reaches into the sector at most that far away.
            const int body = bodies.named(r.what, r.id);
            if (body < 0 || body == i ||
                !(ref.by_body[static_cast<size_t>(body)][static_cast<size_t>(t)] <=
                  r.distance + kRayTol))
              fail(at() + ": " + name + describe(r) + " names a body not that close in the sector");
          }
        }
        if (sampled[0].scan.sectors[static_cast<size_t>(t)].distance > e.distance + 1e-3)
          ++rays5_gap;
      }
    }
  }
  EXPECT_EQ(fails, 0);
  // The layouts are not trivial: most sectors see something, and K = 5 often reads long.
  EXPECT_GT(hits, sectors / 3);
  EXPECT_GT(rays5_gap, sectors / 50);
  std::printf(
      "[ layouts ] %d layouts, %ld sectors, %ld hits; max |exact - reference| %.3g; "
      "rays-5 longer by > 1e-3 in %ld sectors\n",
      kLayouts, sectors, hits, max_ref_err, rays5_gap);
}

// ---- 2. Sight -------------------------------------------------------------------------------

TEST(ExactSensorSight, RandomLayoutsMatchAllPairsDefinition) {
  Rng rng(20240611, 2);
  constexpr int kLayouts = 300;
  int fails = 0, reported = 0;
  long pairs = 0, seen = 0, blocked_in_range = 0;
  for (int layout = 0; layout < kLayouts; ++layout) {
    const WorldSpec spec = random_layout(rng, {.wall_agents = true, .exact_ranges = true});
    Box2dWorld w(spec);  // Exact (the default)
    for (int f : pick_frozen(rng, spec)) w.freeze(f);
    const SightReference ref(spec);
    fails += check_sight(spec, ref, w, "layout " + std::to_string(layout), reported);
    for (int i = 0; i < ref.size(); ++i)
      for (int j = 0; j < ref.size(); ++j) {
        if (i == j) continue;
        ++pairs;
        if (ref.sees(i, j))
          ++seen;
        else if (ref.in_range(i, j))
          ++blocked_in_range;
      }
  }
  EXPECT_EQ(fails, 0);
  EXPECT_GT(seen, pairs / 20);
  EXPECT_GT(blocked_in_range, seen / 20);
  std::printf("[ sight ] %d layouts, %ld ordered pairs, %ld visible, %ld in range but blocked\n",
              kLayouts, pairs, seen, blocked_in_range);
}

// A robot at a and the evader at b, nothing else but `obstacles`, no walls.
WorldSpec pair_world(Vec2 a, Vec2 b, double range_a, double range_b,
                     std::vector<Obstacle> obstacles) {
  WorldSpec s;
  s.robots = {agent_spec(7, Role::Robot, a, 0.3, 0.2, range_a)};
  s.evader = agent_spec(0, Role::Evader, b, -1.0, 0.2, range_b);
  s.obstacles = std::move(obstacles);
  return s;
}

// Whether both directions of the pair are (not) visible through sense, only_evader and sees,
// and the reference agrees with the construction.
void expect_pair(const WorldSpec& s, bool robot_sees, bool evader_sees, const std::string& label) {
  const SightReference ref(s);
  ASSERT_EQ(ref.sees(0, 1), robot_sees) << label << " (reference)";
  ASSERT_EQ(ref.sees(1, 0), evader_sees) << label << " (reference)";
  Box2dWorld w(s);
  SectorScan scan;
  std::vector<int> v;
  w.sense(0, 0.3, false, scan, v);
  EXPECT_EQ(v, robot_sees ? std::vector<int>{1} : std::vector<int>{}) << label;
  w.sense(0, 0.3, true, scan, v);
  EXPECT_EQ(v, robot_sees ? std::vector<int>{1} : std::vector<int>{}) << label << " only_evader";
  w.sense(1, -1.0, false, scan, v);
  EXPECT_EQ(v, evader_sees ? std::vector<int>{0} : std::vector<int>{}) << label;
  w.sense(1, -1.0, true, scan, v);
  EXPECT_TRUE(v.empty()) << label << " the evader's only_evader list";
  EXPECT_EQ(w.sees(0, 1), robot_sees) << label;
  EXPECT_EQ(w.sees(1, 0), evader_sees) << label;
}

TEST(ExactSensorSight, GrazingCirclesAndCornersOnBothSides) {
  Rng rng(20240611, 3);
  for (int it = 0; it < 60; ++it) {
    const Vec2 a(rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0));
    const Vec2 u = unit(rng.uniform(-kPi, kPi));
    const double length = rng.uniform(1.0, 3.5);
    const Vec2 b = a + length * u;
    const Vec2 p = a + rng.uniform(0.2, 0.8) * (b - a);  // where the obstacle grazes
    const Vec2 n = rng.sign() * Vec2(-u.y(), u.x());     // its side of the segment
    for (double delta : {1e-6, 1e-10}) {
      for (int side : {+1, -1}) {  // +1: passes outside by delta; −1: cuts in by delta
        const bool clear = side > 0;
        const std::string tag = " it " + std::to_string(it) + " delta " + std::to_string(delta) +
                                (clear ? " outside" : " cutting");
        // A circle whose distance to the segment is r ± delta.
        const double r = rng.uniform(0.1, 1.0);
        expect_pair(pair_world(a, b, 4.0, 4.0, {circle_obstacle(p + (r + side * delta) * n, r)}),
                    clear, clear, "circle" + tag);
        // A box whose nearest corner is delta from the segment (or delta past it).
        const Vec2 size(rng.uniform(0.2, 1.5), rng.uniform(0.2, 1.5));
        const double angle = rng.uniform(-kPi, kPi);
        const std::vector<Vec2> c0 = box_corners(Vec2::Zero(), size, angle);
        const Vec2 corner =
            *std::min_element(c0.begin(), c0.end(),
                              [&](const Vec2& x, const Vec2& y) { return x.dot(n) < y.dot(n); });
        const Vec2 centre = p + side * delta * n - corner;
        expect_pair(pair_world(a, b, 4.0, 4.0, {box_obstacle(centre, size, angle, it % 2 == 0)}),
                    clear, clear, "box" + tag);
        // A polygon's vertex the same way.
        std::vector<Vec2> poly = random_polygon(rng, Vec2::Zero(), 0.2, 1.0);
        const Vec2 vertex =
            *std::min_element(poly.begin(), poly.end(),
                              [&](const Vec2& x, const Vec2& y) { return x.dot(n) < y.dot(n); });
        const Vec2 shift = p + side * delta * n - vertex;
        for (Vec2& q : poly) q += shift;
        expect_pair(pair_world(a, b, 4.0, 4.0, {polygon_obstacle(poly)}), clear, clear,
                    "polygon" + tag);
      }
    }
  }
  // Exact tangency counts as meeting the (closed) segment.
  expect_pair(pair_world(Vec2(0, 0), Vec2(4, 0), 5.0, 5.0, {circle_obstacle(Vec2(2, 0.5), 0.5)}),
              false, false, "tangent circle");
  expect_pair(pair_world(Vec2(0, 0), Vec2(4, 0), 5.0, 5.0,
                         {box_obstacle(Vec2(2, 0.5), Vec2(1, 1), 0.0, true)}),
              false, false, "box edge on the segment");
  expect_pair(pair_world(Vec2(0, 0), Vec2(4, 0), 5.0, 5.0,
                         {box_obstacle(Vec2(2, 0.5 + 1e-12), Vec2(1, 1), 0.0, true)}),
              true, true, "box edge just off the segment");
  // A segment ending on an obstacle's surface is blocked.
  expect_pair(pair_world(Vec2(0, 0), Vec2(4, 0), 5.0, 5.0, {circle_obstacle(Vec2(4, 0.5), 0.5)}),
              false, false, "circle touching an endpoint");
}

TEST(ExactSensorSight, AgentsExactlyAtRange) {
  // Representable distances: exactly at range is in range; one ulp short is not.
  expect_pair(pair_world(Vec2(1, 1), Vec2(4, 1), 3.0, 3.0, {}), true, true, "3 apart, range 3");
  expect_pair(pair_world(Vec2(1, 1), Vec2(4, 1), std::nextafter(3.0, 0.0), 3.0, {}), false, true,
              "3 apart, robot range one ulp short");
  expect_pair(pair_world(Vec2(0, 0), Vec2(3, 4), 5.0, std::nextafter(5.0, 0.0), {}), true, false,
              "3-4-5, evader range one ulp short");
  Rng rng(20240611, 4);
  for (int it = 0; it < 200; ++it) {
    const double scale = it % 2 == 0 ? 10.0 : 1e5;
    const Vec2 a(rng.uniform(-scale, scale), rng.uniform(-scale, scale));
    const Vec2 b = a + rng.uniform(0.5, 4.0) * unit(rng.uniform(-kPi, kPi));
    const double d = (b - a).norm();
    const std::string tag = " it " + std::to_string(it);
    expect_pair(pair_world(a, b, d, std::nextafter(d, 0.0), {}), true, false, "at range" + tag);
    expect_pair(pair_world(a, b, std::nextafter(d, 0.0), std::nextafter(d, kInf), {}), false, true,
                "ulp" + tag);
  }
}

// ---- 3. Double-precision state ----------------------------------------------------------

TEST(ExactSensorDouble, FarFromOriginMotionIsIntegratedInDouble) {
  WorldSpec s;
  std::vector<Vec2> pos;
  std::vector<double> dir;
  Rng rng(20240611, 5);
  for (int k = 0; k < 9; ++k) {
    const Vec2 p(1e5 + 100.0 * (k % 3 - 1) + rng.uniform(-1, 1),
                 1e5 + 100.0 * (k / 3 - 1) + rng.uniform(-1, 1));
    s.robots.push_back(agent_spec(k + 1, Role::Robot, p, 0.0, 0.2, 3.0));
    pos.push_back(p);
    dir.push_back(rng.uniform(-kPi, kPi));
  }
  const Vec2 ev(1e5 + 0.123456789, 1e5 + 250.0);
  s.evader = agent_spec(0, Role::Evader, ev, 0.0, 0.2, 3.0);
  pos.push_back(ev);
  dir.push_back(0.7);
  Box2dWorld w(s);
  for (int step = 0; step < 300; ++step) {
    for (int k = 0; k < w.agent_count(); ++k) {
      const double a =
          dir[static_cast<size_t>(k)] + 0.01 * step * (k % 2 == 0 ? 1 : -1);  // some turn
      const Vec2 v = 0.1 * unit(a);
      w.set_velocity(k, v);
      pos[static_cast<size_t>(k)] += v * 1.0;
    }
    w.step(1.0);
    ASSERT_EQ(w.contacts_begun_last_step(), 0);
    for (int k = 0; k < w.agent_count(); ++k) {
      ASSERT_NEAR(w.position(k).x(), pos[static_cast<size_t>(k)].x(), 1e-9)
          << "agent " << k << " step " << step;
      ASSERT_NEAR(w.position(k).y(), pos[static_cast<size_t>(k)].y(), 1e-9)
          << "agent " << k << " step " << step;
    }
  }
}

TEST(ExactSensorDouble, AgentsHalfAUnitApartFarFromOrigin) {
  for (double heading : {0.0, 0.3, 2.0, -2.7}) {
    const Vec2 a(1e5 + 0.123456789, 1e5 - 0.987654321);
    const Vec2 b = a + 0.5 * unit(heading);  // straight ahead: sector 4's centre
    WorldSpec s;
    s.robots = {agent_spec(4, Role::Robot, a, heading, 0.2, 3.0),
                agent_spec(9, Role::Robot, b, heading, 0.15, 3.0)};
    s.evader = agent_spec(0, Role::Evader, Vec2(1e5 + 50.0, 1e5 + 50.0), 0.0, 0.2, 3.0);
    Box2dWorld w(s);
    Vec2 pa = a, pb = b;
    for (int step = 0; step <= 100; ++step) {
      if (step > 0) {  // both move alike, 0.1 per step
        const Vec2 v = 0.1 * unit(heading + 1.0);
        w.set_velocity(0, v);
        w.set_velocity(1, v);
        pa += v;
        pb += v;
        w.step(1.0);
        ASSERT_EQ(w.position(0), pa);
        ASSERT_EQ(w.position(1), pb);
      }
      const double d = (pb - pa).norm();
      ASSERT_NEAR(d, 0.5, 1e-8);
      const std::string tag =
          "heading " + std::to_string(heading) + " step " + std::to_string(step);
      const SectorScan sa = w.scan(0, heading);
      EXPECT_TRUE(sa.sectors[4].hit) << tag;
      EXPECT_EQ(sa.sectors[4].what, HitKind::Robot) << tag;
      EXPECT_EQ(sa.sectors[4].id, 9) << tag;
      EXPECT_NEAR(sa.sectors[4].distance, d - 0.15, 1e-9) << tag;
      EXPECT_NEAR(sa.sectors[4].distance, 0.35, 1e-8) << tag;
      // Behind b: a's centre, straight back (sector 0/8 border of b's scan).
      const SectorScan sb = w.scan(1, heading + kPi);
      EXPECT_EQ(sb.sectors[4].id, 4) << tag;
      EXPECT_NEAR(sb.sectors[4].distance, d - 0.2, 1e-9) << tag;
      EXPECT_NEAR(w.min_clearance(), d - 0.35, 1e-9) << tag;
      EXPECT_TRUE(w.sees(0, 1)) << tag;
    }
  }
}

// A layout moved by `d`, every shape recomputed from its moved description.
WorldSpec shifted(WorldSpec s, const Vec2& d) {
  if (s.bounds)
    s.bounds = Bounds{s.bounds->xmin + d.x(), s.bounds->ymin + d.y(), s.bounds->xmax + d.x(),
                      s.bounds->ymax + d.y()};
  for (Obstacle& o : s.obstacles) {
    o.center += d;
    if (o.kind == Obstacle::Kind::Box) {
      if (!o.points.empty()) o.points = box_corners(o.center, o.size, o.angle);
    } else {
      for (Vec2& p : o.points) p += d;
    }
  }
  for (AgentSpec& a : s.robots) a.pose.p += d;
  s.evader.pose.p += d;
  return s;
}

TEST(ExactSensorDouble, FarFromOriginLayoutsMatchReferenceTo1e9) {
  // Box2D's float grid is ~0.008 at 1e5; the exact readings and sight stay in double.
  Rng rng(20240611, 6);
  int fails = 0, reported = 0;
  double max_err = 0.0;
  for (int layout = 0; layout < 40; ++layout) {
    const WorldSpec spec = shifted(random_layout(rng, {}),
                                   Vec2(1e5 + rng.uniform(-50, 50), 1e5 + rng.uniform(-50, 50)));
    Box2dWorld w(spec);
    fails += check_sight(spec, SightReference(spec), w, "far layout " + std::to_string(layout),
                         reported);
    const Bodies bodies = bodies_of(spec);
    const std::vector<AgentSpec> agents = agents_of(spec);
    SectorScan scan;
    std::vector<int> visible;
    for (int i = 0; i < w.agent_count(); ++i) {
      const AgentSpec& a = agents[static_cast<size_t>(i)];
      ASSERT_EQ(w.position(i), a.pose.p);
      w.sense(i, a.pose.heading, false, scan, visible);
      const RefScan ref = reference_scan(bodies, i, of(a.pose.p), a.pose.heading, a.sensing_range);
      for (int t = 0; t < kSectors; ++t) {
        const SectorReading& e = scan.sectors[static_cast<size_t>(t)];
        const double want = ref.best[static_cast<size_t>(t)];
        const bool ok_hit = e.hit == (want <= a.sensing_range);
        const double err = e.hit && ok_hit ? std::abs(e.distance - want) : 0.0;
        max_err = std::max(max_err, err);
        const int body = e.hit ? bodies.named(e.what, e.id) : -1;
        const bool ok_body =
            !e.hit || (body >= 0 && body != i &&
                       std::abs(ref.by_body[static_cast<size_t>(body)][static_cast<size_t>(t)] -
                                e.distance) <= 1e-9);
        if (!ok_hit || !(err <= 1e-9) || !ok_body) {
          ++fails;
          if (reported++ < kReport) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.15g", want);
            ADD_FAILURE() << where(layout, i, t) << ": exact " << describe(e) << ", reference "
                          << buf;
          }
        }
      }
    }
  }
  EXPECT_EQ(fails, 0);
  std::printf("[ far layouts ] max |exact - reference| %.3g\n", max_err);
}

// ---- 4. Frozen robots ---------------------------------------------------------------------

TEST(ExactSensorFrozen, FrozenRobotIsReadAsRobotAndDoesNotBlockSight) {
  // a (id 3) — frozen f (id 5) — evader, on one line; another robot c (id 8) behind f too.
  WorldSpec s;
  s.robots = {agent_spec(3, Role::Robot, Vec2(0.0, 0.0), 0.0, 0.2, 4.0),
              agent_spec(5, Role::Robot, Vec2(1.5, 0.0), 0.0, 0.25, 3.0),
              agent_spec(8, Role::Robot, Vec2(3.0, 0.35), 0.0, 0.2, 4.0)};
  s.evader = agent_spec(0, Role::Evader, Vec2(3.0, -0.3), kPi, 0.2, 4.0);
  for (SensorModel m : {SensorModel::Exact, SensorModel::Rays}) {
    Box2dWorld w(with_model(s, m, 5));
    w.freeze(1);
    const std::string tag = m == SensorModel::Exact ? "exact" : "rays";
    for (int step = 0; step <= 5; ++step) {
      if (step > 0) {
        w.set_velocity(0, Vec2(0.1, 0.0));
        w.set_velocity(1, Vec2(-0.3, 0.4));  // ignored: frozen
        w.step(1.0);
      }
      ASSERT_EQ(w.position(1), Vec2(1.5, 0.0)) << tag;
      const double ax = 0.1 * step;
      SectorScan scan;
      std::vector<int> v;
      w.sense(0, 0.0, false, scan, v);
      EXPECT_EQ(scan.sectors[4].what, HitKind::Robot) << tag << " step " << step;
      EXPECT_EQ(scan.sectors[4].id, 5) << tag << " step " << step;
      EXPECT_NEAR(scan.sectors[4].distance, 1.5 - ax - 0.25, 1e-5) << tag << " step " << step;
      EXPECT_EQ(v, (std::vector<int>{1, 2, 3})) << tag << " step " << step;
      w.sense(0, 0.0, true, scan, v);
      EXPECT_EQ(v, std::vector<int>{3}) << tag;
      EXPECT_TRUE(w.sees(0, 3)) << tag;
      EXPECT_TRUE(w.sees(0, 2)) << tag;
      // The evader sees through the frozen robot too, and reads it.
      w.sense(3, kPi, false, scan, v);
      EXPECT_EQ(v, (std::vector<int>{0, 1, 2})) << tag;
      EXPECT_EQ(scan.sectors[4].what, HitKind::Robot) << tag;
      EXPECT_EQ(scan.sectors[4].id, 5) << tag;
      EXPECT_TRUE(w.sees(3, 0)) << tag;
      // The frozen robot still senses.
      w.sense(1, 0.0, false, scan, v);
      EXPECT_EQ(v, (std::vector<int>{0, 2, 3})) << tag;
      EXPECT_EQ(scan.sectors[0].id, 3) << tag;  // a, straight behind (sector 0/8 border)
    }
  }
}

}  // namespace
}  // namespace hunt::physics
