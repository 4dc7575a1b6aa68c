// physics/sector_geometry against geometry computed independently here: hand-made layouts
// with analytic readings (each checked in several poses of the sensing agent), random
// layouts against K-ray sampling (the exact reading is never longer), against a dense
// sampling of each closed sector and against a closed-form candidate set, an apex hugging
// shapes at every heading, and the helpers (ray casts, sector_of, half_plane_distances,
// signed_distance, segment_meets) against analytic and brute-force answers.
//
// Everything here is in double; the reference geometry (ray casts, wedge tests, distances)
// is re-derived in this file rather than taken from the code under test. The reference's
// inner loops avoid Eigen, which is slow in the unoptimised sanitizer build.
#include "physics/sector_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "hunt/sensing.h"

namespace hunt::physics {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Hand-made layouts: the readings are closed forms, so only rounding separates them.
constexpr double kExactTol = 1e-12;

using Readings = std::array<double, kSectors>;

// ---------------------------------------------------------------------------------------
// Independent small geometry.

Vec2 dir(double a) { return Vec2(std::cos(a), std::sin(a)); }
double cr(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 rot(const Vec2& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

// A shape in the sensing agent's frame (apex at the origin, heading along +x).
struct Shape {
  bool is_circle = true;
  Vec2 c = Vec2::Zero();  // circle
  double r = 0.0;         // circle
  std::vector<Vec2> pts;  // polygon, CCW and convex
};

Shape circ(const Vec2& c, double r) {
  Shape s;
  s.c = c;
  s.r = r;
  return s;
}
Shape poly(std::vector<Vec2> p) {
  Shape s;
  s.is_circle = false;
  s.pts = std::move(p);
  return s;
}
// A box as 4 CCW corners.
Shape box(const Vec2& center, double hx, double hy, double angle) {
  const Vec2 local[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  std::vector<Vec2> p;
  for (const Vec2& q : local) p.push_back(center + rot(q, angle));
  return poly(std::move(p));
}

struct Pose {
  Vec2 apex;
  double heading;
};
Vec2 to_world(const Pose& p, const Vec2& local) { return p.apex + rot(local, p.heading); }

SensedShape place(const Shape& s, const Pose& p) {
  if (s.is_circle) return SensedShape::circle(to_world(p, s.c), s.r);
  std::vector<Vec2> w;
  for (const Vec2& q : s.pts) w.push_back(to_world(p, q));
  return SensedShape::polygon(std::move(w));
}

// One shape's readings spread over the nine sectors (kNoHit where it is not seen), checking
// that the list names each sector at most once and only values in [0, range].
Readings spread(const ShapeReadings& out, double range) {
  Readings r;
  r.fill(kNoHit);
  EXPECT_GE(out.count, 0);
  EXPECT_LE(out.count, kSectors);
  for (int k = 0; k < out.count && k < kSectors; ++k) {
    const int t = out.sector[static_cast<size_t>(k)];
    const double d = out.d[static_cast<size_t>(k)];
    EXPECT_TRUE(t >= 0 && t < kSectors) << "sector " << t;
    if (t < 0 || t >= kSectors) continue;
    EXPECT_TRUE(std::isinf(r[t])) << "sector " << t << " listed twice";
    EXPECT_TRUE(d >= 0.0 && d <= range) << "sector " << t << " reads " << d;
    r[t] = std::min(r[t], d);
  }
  return r;
}

// The exact reading of a set of shapes, sector by sector (kNoHit where nothing is seen).
Readings scan(const std::vector<Shape>& shapes, const Pose& pose, double range) {
  Readings best;
  best.fill(kNoHit);
  const SectorBorders borders = sector_borders(pose.heading);
  for (const Shape& s : shapes) {
    ShapeReadings out;
    sector_distances(pose.apex, borders, range, place(s, pose), out);
    const Readings one = spread(out, range);
    for (int t = 0; t < kSectors; ++t) best[t] = std::min(best[t], one[t]);
  }
  return best;
}

Readings none() {
  Readings r;
  r.fill(kInf);
  return r;
}

// The poses every hand-made layout is checked in: the layout is given in the agent's frame
// and moved with it, so the readings (and the sectors they fall in) must not change.
const std::vector<Pose>& poses() {
  static const std::vector<Pose> p = {{Vec2(0.0, 0.0), 0.0},
                                      {Vec2(2.3, -1.1), 37.0 * kDeg},
                                      {Vec2(-4.2, 6.5), -123.0 * kDeg},
                                      {Vec2(0.7, 0.4), 171.0 * kDeg},
                                      {Vec2(-3.0, -2.0), kPi}};
  return p;
}

void expect_layout(const std::string& name, const std::vector<Shape>& shapes, double range,
                   const Readings& expected) {
  for (const Pose& pose : poses()) {
    const Readings got = scan(shapes, pose, range);
    for (int t = 0; t < kSectors; ++t) {
      const std::string where = name + ", heading " + std::to_string(pose.heading / kDeg) +
                                "°, sector " + std::to_string(t);
      if (std::isinf(expected[t])) {
        EXPECT_TRUE(std::isinf(got[t])) << where << ": expected no reading, got " << got[t];
      } else {
        EXPECT_NEAR(got[t], expected[t], kExactTol) << where;
      }
    }
  }
}

// Min over directions theta in the sector [lo, lo + 40°] of h / cos(theta − alpha), the
// distance along theta to the line {x · dir(alpha) = h} (h > 0), where cos > 0; kInf if the
// sector never faces the line.
double halfplane_min(double alpha, double h, double lo) {
  const double a = std::remainder(alpha - lo, kTwoPi);
  double gap = 0.0;
  if (a < 0.0 || a > kSectorWidth)
    gap = std::min(std::abs(a), std::abs(std::remainder(alpha - lo - kSectorWidth, kTwoPi)));
  if (gap >= kPi / 2.0) return kInf;
  return h / std::cos(gap);
}

// ---------------------------------------------------------------------------------------
// 1. Hand-made layouts.

TEST(SectorGeometryLayouts, PostBetweenTheOldRaysReadsInItsSectorOnly) {
  // The old model sampled 5 rays per sector at sector_lo + (k + 0.5)·8°; a thin post 4° off
  // a ray, 1.5 away, slipped between two of them (1.5·sin 4° ≈ 0.105 > 0.03).
  const double d = 1.5, r = 0.03;
  for (int t = 0; t < kSectors; ++t) {
    for (int k = 0; k < 4; ++k) {
      const double a = sector_lo(t) + (k + 0.5) * 8.0 * kDeg + 4.0 * kDeg;
      const Shape post = circ(d * dir(a), r);
      Readings e = none();
      e[t] = d - r;
      expect_layout("post sector " + std::to_string(t) + " k " + std::to_string(k), {post}, 3.0, e);
      for (int j = 0; j < 5; ++j)
        EXPECT_TRUE(
            std::isinf(ray_to_circle(post.c, r, dir(sector_lo(t) + (j + 0.5) * 8.0 * kDeg))))
            << "old ray " << j << " of sector " << t << " should miss the post";
    }
  }
}

TEST(SectorGeometryLayouts, RobotStraddlingABorderReadsInBothSectors) {
  const double d = 1.0, r = 0.2;
  for (int b = 0; b < kSectors; ++b) {  // border b separates sector b − 1 and sector b
    const int below = (b + kSectors - 1) % kSectors, above = b;
    const double border = sector_lo(b);
    for (const double delta : {3.0 * kDeg, -5.0 * kDeg, 9.0 * kDeg}) {
      ASSERT_LT(d * std::sin(std::abs(delta)), r);  // the border ray cuts the robot
      const Shape robot = circ(d * dir(border + delta), r);
      // Along the border ray: the foot d·cos δ minus the half chord.
      const double on_border =
          d * std::cos(delta) - std::sqrt(r * r - std::pow(d * std::sin(delta), 2));
      Readings e = none();
      e[delta > 0 ? above : below] = d - r;  // the centre's direction is inside: nearest point
      e[delta > 0 ? below : above] = on_border;
      expect_layout(
          "robot at border " + std::to_string(b) + " delta " + std::to_string(delta / kDeg),
          {robot}, 3.0, e);
    }
    // Centred on the border: both sectors see the nearest point.
    Readings e = none();
    e[below] = e[above] = d - r;
    expect_layout("robot on border " + std::to_string(b), {circ(d * dir(border), r)}, 3.0, e);
  }
  // Close up, one robot covers three sectors: the middle one sees its nearest point, the two
  // neighbours the chord ends on their borders (±20° off the centre's direction).
  for (int t = 0; t < kSectors; ++t) {
    const double dc = 0.35;
    const double mid = sector_lo(t) + 20.0 * kDeg;
    const double side =
        dc * std::cos(20.0 * kDeg) - std::sqrt(r * r - std::pow(dc * std::sin(20.0 * kDeg), 2));
    Readings e = none();
    e[t] = dc - r;
    e[(t + 1) % kSectors] = e[(t + kSectors - 1) % kSectors] = side;
    expect_layout("close robot in sector " + std::to_string(t), {circ(dc * dir(mid), r)}, 3.0, e);
  }
}

// Where the ray from the origin along `theta` crosses the segment a–b: t along the ray, s
// along the segment (both from the 2×2 system t·u = a + s·(b − a)).
struct Crossing {
  double t, s;
};
Crossing ray_meets_segment(double theta, const Vec2& a, const Vec2& b) {
  const Vec2 u = dir(theta), e = b - a;
  const double den = cr(u, e);
  return {cr(a, e) / den, cr(a, u) / den};
}

TEST(SectorGeometryLayouts, BoxCornerInOneSectorEdgeInTheNext) {
  const double b20 = sector_hi(4);  // the border between sectors 4 and 5, +20°
  {
    // Nearest corner (1, 0.2) at 11.3° in sector 4; the left edge x = 1 runs up to 50.2°,
    // so sector 5 sees it from its lower border on: at (1, tan 20°).
    const Shape b = poly({{1.0, 0.2}, {2.0, 0.2}, {2.0, 1.2}, {1.0, 1.2}});
    Readings e = none();
    e[4] = std::hypot(1.0, 0.2);
    e[5] = 1.0 / std::cos(b20);
    expect_layout("axis box, corner", {b}, 3.0, e);
  }
  {
    // The face x = 1 towards the agent: its perpendicular foot (1, 0) is inside sector 4,
    // and the face runs on into sector 5 (top corner at 42°).
    const Shape b = poly({{1.0, -0.3}, {1.5, -0.3}, {1.5, 0.9}, {1.0, 0.9}});
    Readings e = none();
    e[4] = 1.0;
    e[5] = 1.0 / std::cos(b20);
    expect_layout("axis box, face", {b}, 3.0, e);
  }
  {
    // A box turned by 35°: its nearest corner (index 3, at 19.0°) is just inside sector 4,
    // and its top edge (corners 2–3) crosses the 20° border into sector 5.
    const Shape b = box(Vec2(1.6, 0.45), 0.35, 0.2, 35.0 * kDeg);
    const Vec2 c3 = b.pts[3], c2 = b.pts[2], c0 = b.pts[0];
    ASSERT_GT(std::atan2(c3.y(), c3.x()), sector_lo(4));
    ASSERT_LT(std::atan2(c3.y(), c3.x()), b20);
    // The corner is the box's nearest point: both edges leave it going away from the agent.
    ASSERT_GT((c2 - c3).dot(c3), 0.0);
    ASSERT_GT((c0 - c3).dot(c3), 0.0);
    for (const Vec2& p : b.pts) {
      ASSERT_GT(std::atan2(p.y(), p.x()), sector_lo(4));
      ASSERT_LT(std::atan2(p.y(), p.x()), sector_hi(5));
    }
    const Crossing x = ray_meets_segment(b20, c3, c2);
    ASSERT_GT(x.s, 0.0);
    ASSERT_LT(x.s, 1.0);
    Readings e = none();
    e[4] = c3.norm();
    e[5] = x.t;
    expect_layout("turned box", {b}, 3.0, e);
  }
}

TEST(SectorGeometryLayouts, WallReadsThePerpendicularAndItsBorderRays) {
  // A long wall 2 thick whose face y = 0.5 is 0.5 from the agent. Sector 6 ([60°, 100°])
  // faces it perpendicularly; elsewhere the nearest point is on the sector's border closest
  // to 90°, at 0.5 / cos(gap). Sector 8's upper border (180°) runs parallel to the face.
  const Shape wall = poly({{-20.0, 0.5}, {20.0, 0.5}, {20.0, 2.5}, {-20.0, 2.5}});
  const auto c = [](double deg) { return std::cos(deg * kDeg); };
  {
    Readings e = none();
    e[4] = 0.5 / c(70.0);
    e[5] = 0.5 / c(30.0);
    e[6] = 0.5;
    e[7] = 0.5 / c(10.0);
    e[8] = 0.5 / c(50.0);
    expect_layout("wall", {wall}, 3.0, e);
  }
  {
    // The same wall turned so that its normal lies on the 20° border: sectors 4 and 5 both
    // read 0.5; 80° off (sectors 2 and 7) still reads 0.5 / cos 80° ≈ 2.88 < 3.
    std::vector<Vec2> p;
    for (const Vec2& q : wall.pts) p.push_back(rot(q, -70.0 * kDeg));
    Readings e = none();
    e[4] = e[5] = 0.5;
    e[3] = e[6] = 0.5 / c(40.0);
    e[2] = e[7] = 0.5 / c(80.0);
    expect_layout("wall normal on a border", {poly(p)}, 3.0, e);
  }
  {
    // A corridor: a second wall 0.4 below. Every sector reads the nearer of the two walls.
    const Shape lower = poly({{-20.0, -2.4}, {20.0, -2.4}, {20.0, -0.4}, {-20.0, -0.4}});
    const Readings e = {0.4 / c(50.0), 0.4 / c(10.0), 0.4,           0.4 / c(30.0), 0.4 / c(70.0),
                        0.5 / c(30.0), 0.5,           0.5 / c(10.0), 0.5 / c(50.0)};
    expect_layout("corridor", {wall, lower}, 3.0, e);
    // The same numbers from the closed form, for every sector.
    for (int t = 0; t < kSectors; ++t)
      EXPECT_NEAR(e[t],
                  std::min(halfplane_min(kPi / 2, 0.5, sector_lo(t)),
                           halfplane_min(-kPi / 2, 0.4, sector_lo(t))),
                  1e-14);
  }
}

TEST(SectorGeometryLayouts, RangeCutsOffWhatLiesBeyond) {
  // A diamond whose near corner V is 2.9 away at 15°: its edges leave V at ±45° from the
  // radial direction, so the 20° border ray meets the upper edge at 2.9·sin 135°/sin 40°
  // (law of sines) ≈ 3.19, beyond the range.
  const double a = 15.0 * kDeg, h = 0.8;
  const auto diamond = [&](double dv) {
    const Vec2 cen = (dv + h) * dir(a);
    return poly({cen + h * dir(a + kPi), cen + h * dir(a - kPi / 2), cen + h * dir(a),
                 cen + h * dir(a + kPi / 2)});
  };
  const double edge_hit = 2.9 * std::sin(135.0 * kDeg) / std::sin(40.0 * kDeg);
  ASSERT_GT(edge_hit, 3.0);
  {
    Readings e = none();
    e[4] = 2.9;
    expect_layout("diamond, corner within range", {diamond(2.9)}, 3.0, e);
    e[5] = edge_hit;  // a longer range sees the edge in sector 5 too
    expect_layout("diamond, range 3.3", {diamond(2.9)}, 3.3, e);
  }
  expect_layout("diamond beyond range", {diamond(3.1)}, 3.0, none());
  {
    Readings e = none();
    e[4] = 3.1 - 0.15;
    expect_layout("post just within range", {circ(Vec2(3.1, 0.0), 0.15)}, 3.0, e);
  }
  expect_layout("post beyond range", {circ(Vec2(3.2, 0.0), 0.15)}, 3.0, none());
  // Exactly at the range still reads (the reading is "<= range"); only in the pose where
  // the distance is exactly 3 in double (3.25 − 0.25; a face x = 3 with its foot (3, 0)).
  for (const Shape& s :
       {circ(Vec2(3.25, 0.0), 0.25), poly({{3.0, -0.5}, {4.0, -0.5}, {4.0, 0.5}, {3.0, 0.5}})}) {
    const Readings got = scan({s}, poses()[0], 3.0);
    for (int t = 0; t < kSectors; ++t) {
      if (t == 4) {
        EXPECT_EQ(got[t], 3.0) << (s.is_circle ? "disc" : "box");
      } else {
        EXPECT_TRUE(std::isinf(got[t])) << "sector " << t;
      }
    }
  }
}

TEST(SectorGeometryLayouts, ApexInsideAShapeReadsTheBoundary) {
  {
    // Inside a disc: along direction u the boundary is at c·u + sqrt(r² − |c|² + (c·u)²),
    // which grows with the angle from −c; −c (at −153.4°) lies in sector 0, where the
    // reading is r − |c|; every other sector reads it on its border nearer to −c.
    const Vec2 c(0.1, 0.05);
    const double r = 0.5;
    const auto f = [&](double theta) {
      const double b = c.dot(dir(theta));
      return b + std::sqrt(r * r - c.squaredNorm() + b * b);
    };
    Readings e;
    for (int t = 0; t < kSectors; ++t) e[t] = std::min(f(sector_lo(t)), f(sector_hi(t)));
    e[0] = r - c.norm();
    expect_layout("inside a disc", {circ(c, r)}, 3.0, e);
    Readings centred;
    centred.fill(0.2);
    expect_layout("at a robot's centre", {circ(Vec2::Zero(), 0.2)}, 3.0, centred);
  }
  {
    // Inside the box [−0.3, 0.5] × [−0.4, 0.2]: the boundary along theta is the nearest of
    // the four side lines, so a sector reads min over sides of the half-plane closed form.
    const Shape b = poly({{-0.3, -0.4}, {0.5, -0.4}, {0.5, 0.2}, {-0.3, 0.2}});
    Readings e;
    for (int t = 0; t < kSectors; ++t) {
      const double lo = sector_lo(t);
      e[t] = std::min({halfplane_min(0.0, 0.5, lo), halfplane_min(kPi / 2, 0.2, lo),
                       halfplane_min(kPi, 0.3, lo), halfplane_min(-kPi / 2, 0.4, lo)});
    }
    EXPECT_DOUBLE_EQ(e[6], 0.2);  // [60°, 100°] faces the top side
    EXPECT_DOUBLE_EQ(e[4], 0.5);  // [−20°, 20°] faces the right side
    EXPECT_DOUBLE_EQ(e[0], 0.3);  // [180°, 220°] and [140°, 180°]: the left side's normal
    EXPECT_DOUBLE_EQ(e[8], 0.3);  // lies on their common border
    EXPECT_DOUBLE_EQ(e[2], 0.4);  // [−100°, −60°] faces the bottom side
    expect_layout("inside a box", {b}, 3.0, e);
  }
}

TEST(SectorGeometryLayouts, ApexCloseToTheEndOfALongBox) {
  // A box 30 × 2 whose face lies 0.1 from the agent, 1 from the face's end, turned by φ so
  // that its vertex mean (14, 1.1 before turning) lies 38° into sector 4, while the face's
  // near end is seen at 187.8°, in sector 0 — five sectors round from sector 4 the other
  // way. The face's normal points at 90° + φ; every sector facing the face reads
  // 0.1 / cos(gap to the normal) (each border hit lands on the face: checked by the x range).
  const double phi = 13.51 * kDeg;
  std::vector<Vec2> p;
  for (const Vec2& q : std::vector<Vec2>{{-1.0, 0.1}, {29.0, 0.1}, {29.0, 2.1}, {-1.0, 2.1}})
    p.push_back(rot(q, phi));
  const double normal = kPi / 2 + phi;
  Readings e = none();
  for (const int t : {4, 5, 6, 7, 8, 0}) e[t] = halfplane_min(normal, 0.1, sector_lo(t));
  EXPECT_DOUBLE_EQ(e[7], 0.1);  // [100°, 140°] holds the normal
  EXPECT_NEAR(e[8], 0.1 / std::cos(140.0 * kDeg - normal), 1e-15);  // ≈ 0.1244
  EXPECT_NEAR(e[0], 0.1 / std::cos(kPi - normal), 1e-15);           // ≈ 0.4281
  for (const int t : {4, 5, 8, 0}) {
    // Where the sector's border nearer to the normal meets the face: x (before turning)
    // within the face's [−1, 29].
    const double lo = sector_lo(t) - phi, hi = sector_hi(t) - phi;
    const double border = std::abs(std::remainder(lo - kPi / 2, kTwoPi)) <
                                  std::abs(std::remainder(hi - kPi / 2, kTwoPi))
                              ? lo
                              : hi;
    const double x = 0.1 / std::tan(border);
    ASSERT_GT(x, -1.0) << "sector " << t;
    ASSERT_LT(x, 29.0) << "sector " << t;
  }
  expect_layout("apex close to the end of a long box", {poly(p)}, 3.0, e);
}

// ---------------------------------------------------------------------------------------
// Reference readings for random layouts, all in coordinates relative to the apex.

struct Rand {
  std::mt19937_64 g;
  explicit Rand(std::uint64_t seed) : g(seed) {}
  double u01() { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
  double uni(double lo, double hi) { return lo + (hi - lo) * u01(); }
  int integer(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(g() % static_cast<std::uint64_t>(hi - lo + 1));
  }
};

// Convex hull, CCW, no collinear points (Andrew's monotone chain).
std::vector<Vec2> hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  const int n = static_cast<int>(p.size());
  std::vector<Vec2> h(2 * static_cast<size_t>(n));
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && cr(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (int i = n - 2, lo = k + 1; i >= 0; --i) {
    while (k >= lo && cr(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = p[i];
  }
  h.resize(static_cast<size_t>(std::max(0, k - 1)));
  return h;
}

bool is_ccw_convex(const std::vector<Vec2>& p) {
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i)
    if (cr(p[(i + 1) % n] - p[i], p[(i + 2) % n] - p[(i + 1) % n]) <= 0.0) return false;
  return n >= 3;
}

// A random shape relative to the apex: discs, boxes, long walls, hulls of random points and
// regular polygons with many vertices; some of them contain the apex.
Shape random_shape(Rand& rnd) {
  const double kind = rnd.u01();
  const Vec2 c = rnd.uni(0.0, 4.0) * dir(rnd.uni(-kPi, kPi));
  if (kind < 0.32) return circ(c, rnd.uni(0.02, 0.7));
  if (kind < 0.56) return box(c, rnd.uni(0.03, 1.0), rnd.uni(0.03, 1.0), rnd.uni(-kPi, kPi));
  if (kind < 0.66)
    return box(rnd.uni(0.0, 3.5) * dir(rnd.uni(-kPi, kPi)), rnd.uni(2.0, 15.0), rnd.uni(0.02, 1.0),
               rnd.uni(-kPi, kPi));
  if (kind < 0.94) {
    for (;;) {
      const double rad = rnd.uni(0.05, 1.2);
      const int m = rnd.integer(3, 12);
      std::vector<Vec2> p;
      for (int i = 0; i < m; ++i)
        p.push_back(c + rad * std::sqrt(rnd.u01()) * dir(rnd.uni(-kPi, kPi)));
      std::vector<Vec2> h = hull(p);
      if (h.size() >= 3 && is_ccw_convex(h)) return poly(std::move(h));
    }
  }
  const int m = rnd.integer(17, 40);  // more vertices than sector_distances keeps on its stack
  const double rad = rnd.uni(0.1, 1.0), phase = rnd.uni(0.0, kTwoPi);
  std::vector<Vec2> p;
  for (int i = 0; i < m; ++i) p.push_back(c + rad * dir(phase + kTwoPi * i / m));
  return poly(std::move(p));
}

// The reference's inner loops work on plain doubles: Eigen expressions cost a great deal in
// the unoptimised sanitizer build, and these loops run millions of times.
struct Flat {
  bool is_circle = true;
  double cx = 0.0, cy = 0.0, r = 0.0;   // circle
  std::vector<double> x, y;             // polygon, CCW
  double bx = 0.0, by = 0.0, br = 0.0;  // a disc holding the shape
};
Flat flat(const Shape& s) {
  Flat f;
  f.is_circle = s.is_circle;
  if (s.is_circle) {
    f.cx = f.bx = s.c.x();
    f.cy = f.by = s.c.y();
    f.r = f.br = s.r;
    return f;
  }
  for (const Vec2& p : s.pts) {
    f.x.push_back(p.x());
    f.y.push_back(p.y());
    f.bx += p.x() / static_cast<double>(s.pts.size());
    f.by += p.y() / static_cast<double>(s.pts.size());
  }
  for (const Vec2& p : s.pts) f.br = std::max(f.br, std::hypot(p.x() - f.bx, p.y() - f.by));
  f.br = f.br * (1.0 + 1e-12) + 1e-12;
  return f;
}

// First boundary point along the unit ray (ux, uy) from the origin (the exit when the origin
// is inside). Circle: the smaller non-negative root of |t·u − c|² = r². Polygon: the nearest
// crossing of the ray with any edge.
double my_ray(const Flat& f, double ux, double uy) {
  if (f.is_circle) {
    const double b = f.cx * ux + f.cy * uy;
    const double disc = b * b - (f.cx * f.cx + f.cy * f.cy - f.r * f.r);
    if (disc < 0.0) return kInf;
    const double s = std::sqrt(disc);
    if (b - s >= 0.0) return b - s;
    if (b + s >= 0.0) return b + s;
    return kInf;
  }
  double best = kInf;
  const size_t n = f.x.size();
  for (size_t k = 0; k < n; ++k) {
    const size_t k1 = k + 1 == n ? 0 : k + 1;
    const double ax = f.x[k], ay = f.y[k], ex = f.x[k1] - ax, ey = f.y[k1] - ay;
    const double den = ux * ey - uy * ex;
    if (den == 0.0) continue;  // parallel: a collinear edge is met at its ends by its neighbours
    const double t = (ax * ey - ay * ex) / den, sp = (ax * uy - ay * ux) / den;
    if (t >= 0.0 && sp >= -1e-12 && sp <= 1.0 + 1e-12) best = std::min(best, t);
  }
  return best;
}
double my_ray(const Shape& s, const Vec2& u) { return my_ray(flat(s), u.x(), u.y()); }

// Whether the ray certainly misses the shape: it misses the disc holding it.
bool ray_misses_bound(const Flat& f, double ux, double uy) {
  const double along = f.bx * ux + f.by * uy, n2 = f.bx * f.bx + f.by * f.by, r2 = f.br * f.br;
  if (n2 <= r2) return false;
  if (along <= 0.0) return true;
  return n2 - along * along > r2;
}

bool in_wedge(const Vec2& x, const Vec2& u0, const Vec2& u1) {
  return cr(u0, x) >= 0.0 && cr(x, u1) >= 0.0;
}

// Distance from the point c to the closed ray {t·u, t >= 0}.
double point_ray_distance(const Vec2& c, const Vec2& u) {
  const double t = std::max(0.0, c.dot(u));
  return (c - t * u).norm();
}
// Whether the disc holding the shape misses the closed wedge (then so does the shape).
bool bound_misses_wedge(const Flat& f, const Vec2& u0, const Vec2& u1) {
  const Vec2 c(f.bx, f.by);
  if (in_wedge(c, u0, u1)) return false;
  return std::min(point_ray_distance(c, u0), point_ray_distance(c, u1)) > f.br;
}

// The reading in closed form: the minimum of |x| over the shape's boundary inside the wedge
// is attained at one of finitely many candidates — where a border ray crosses the boundary,
// at the boundary's point nearest to the origin (a circle's c − r·ĉ, an edge's foot of the
// perpendicular) when it lies in the wedge, or at a vertex in the wedge. With the apex
// outside, the nearest point of shape ∩ wedge is on the boundary, so this is the reading
// either way.
double candidates_min(const Shape& s, const Vec2& u0, const Vec2& u1) {
  double best = kInf;
  const auto take = [&](const Vec2& x) {
    if (in_wedge(x, u0, u1)) best = std::min(best, x.norm());
  };
  if (s.is_circle) {
    const double dc = s.c.norm();
    take(s.c - s.r * s.c / dc);
    for (const Vec2& u : {u0, u1}) {
      const double b = s.c.dot(u), disc = b * b - (dc * dc - s.r * s.r);
      if (disc < 0.0) continue;
      for (const double t : {b - std::sqrt(disc), b + std::sqrt(disc)})
        if (t >= 0.0) best = std::min(best, t);
    }
    return best;
  }
  const size_t n = s.pts.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec2& a = s.pts[k];
    const Vec2 e = s.pts[(k + 1) % n] - a;
    take(a);
    const double sf = -a.dot(e) / e.squaredNorm();
    if (sf > 0.0 && sf < 1.0) take(a + sf * e);
    for (const Vec2& u : {u0, u1}) {
      const double den = cr(u, e);
      if (den == 0.0) continue;
      const double t = cr(a, e) / den, sp = cr(a, u) / den;
      if (t >= 0.0 && sp >= 0.0 && sp <= 1.0) best = std::min(best, t);
    }
  }
  return best;
}

// A reading (kNoHit or <= range) against a reference distance (any value, kInf for none).
::testing::AssertionResult reading_matches(double got, double ref, double range, double tol) {
  if (ref <= range - tol) {
    if (std::abs(got - ref) <= tol) return ::testing::AssertionSuccess();
  } else if (ref > range + tol) {
    if (std::isinf(got)) return ::testing::AssertionSuccess();
  } else if (std::isinf(got) || std::abs(got - ref) <= tol) {
    return ::testing::AssertionSuccess();  // at the range itself either answer is right
  }
  return ::testing::AssertionFailure()
         << "got " << got << ", reference " << ref << " (range " << range << ", tol " << tol << ")";
}

struct Layout {
  Vec2 apex;
  double heading;
  std::vector<Shape> rel;  // relative to the apex
  std::vector<SensedShape> world;
};

// The shape moved so that the apex (the origin) lies `gap` outside it, off a random point of
// its boundary: the apex hugs the shape, which then spans nearly 180° as seen from it.
Shape hug(Shape s, Rand& rnd, double gap) {
  if (s.is_circle) {
    s.c = (s.r + gap) * dir(rnd.uni(-kPi, kPi));
    return s;
  }
  const size_t n = s.pts.size(), k = static_cast<size_t>(rnd.integer(0, static_cast<int>(n) - 1));
  const Vec2 a = s.pts[k], e = s.pts[(k + 1) % n] - a;
  const Vec2 out = Vec2(e.y(), -e.x()).normalized();  // CCW: the outward normal
  const Vec2 shift = -(a + rnd.uni(0.0, 1.0) * e + gap * out);
  for (Vec2& p : s.pts) p += shift;
  return s;
}

Layout random_layout(Rand& rnd) {
  Layout l;
  l.apex = Vec2(rnd.uni(-10.0, 10.0), rnd.uni(-10.0, 10.0));
  l.heading = rnd.uni(-kPi, kPi);
  const int n = rnd.integer(3, 8);
  for (int i = 0; i < n; ++i) {
    Shape s = random_shape(rnd);
    if (rnd.u01() < 0.15) s = hug(std::move(s), rnd, std::pow(10.0, rnd.uni(-4.0, -0.5)));
    // Shapes are generated relative to the apex; the world shape is what the sensor gets, and
    // the reference uses world − apex (as sector_distances does).
    SensedShape w;
    if (s.is_circle) {
      w = SensedShape::circle(l.apex + s.c, s.r);
      s.c = w.center - l.apex;
    } else {
      std::vector<Vec2> p;
      for (const Vec2& q : s.pts) p.push_back(l.apex + q);
      w = SensedShape::polygon(p);
      for (size_t k = 0; k < p.size(); ++k) s.pts[k] = w.points[k] - l.apex;
    }
    l.rel.push_back(std::move(s));
    l.world.push_back(std::move(w));
  }
  return l;
}

// Unit direction of ray j of K in sector t (the old model's sampling), relative to heading.
Vec2 sampling_ray(double heading, int t, int j, int k_rays) {
  return dir(heading + sector_lo(t) + (j + 0.5) * kSectorWidth / k_rays);
}

// ---------------------------------------------------------------------------------------
// 2. Random layouts.

constexpr double kRange = 3.0;
constexpr int kLayouts = 360;
constexpr int kDenseEvery = 6;     // every 6th layout also gets the dense sampling
constexpr int kDenseRays = 20000;  // intervals per sector: 20,001 rays, both borders included

TEST(SectorGeometryRandom, ExactReadingAgainstSampledRaysAndClosedForm) {
  Rand rnd(0x5ec7042u);
  double worst_dense_gap = 0.0, worst_closed_form = 0.0;
  double worst_gap_without_vertices = 0.0, worst_circle_rays = 0.0;
  long dense_pairs = 0, hits = 0, inside = 0;
  // One broken case fails many checks: report the first few, count them all.
  long failures = 0;
  const auto check = [&](const ::testing::AssertionResult& ok, const char* what, int li, int t,
                         int i = -1, int k = 0) {
    if (ok) return;
    if (++failures > 12) return;
    ADD_FAILURE() << what << ": layout " << li << " sector " << t
                  << (i >= 0 ? " shape " + std::to_string(i) : std::string())
                  << (k > 0 ? " K=" + std::to_string(k) : std::string()) << ": " << ok.message();
  };
  const auto at_most = [](double got, double bound) -> ::testing::AssertionResult {
    if (got <= bound) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "reading " << got << " longer than " << bound;
  };
  for (int li = 0; li < kLayouts; ++li) {
    const Layout l = random_layout(rnd);
    const SectorBorders borders = sector_borders(l.heading);
    Readings exact;
    exact.fill(kNoHit);
    std::vector<Readings> per(l.world.size());
    std::vector<Flat> flats;
    for (const Shape& s : l.rel) flats.push_back(flat(s));
    for (size_t i = 0; i < l.world.size(); ++i) {
      ShapeReadings out;
      sector_distances(l.apex, borders, kRange, l.world[i], out);
      per[i] = spread(out, kRange);
      if (signed_distance(l.apex, l.world[i]) <= 0.0) ++inside;
      for (int t = 0; t < kSectors; ++t) {
        const double d = per[i][t];
        ASSERT_TRUE(std::isinf(d) || (d >= 0.0 && d <= kRange)) << "layout " << li << " d " << d;
        exact[t] = std::min(exact[t], d);
        if (!std::isinf(d)) ++hits;
      }
    }
    for (int t = 0; t < kSectors; ++t) {
      const Vec2 u0 = borders[t], u1 = borders[(t + 1) % kSectors];
      // Closed form, shape by shape.
      for (size_t i = 0; i < l.rel.size(); ++i) {
        const double ref = candidates_min(l.rel[i], u0, u1);
        check(reading_matches(per[i][t], ref, kRange, 1e-9), "closed form", li, t,
              static_cast<int>(i));
        if (ref <= kRange && !std::isinf(per[i][t]))
          worst_closed_form = std::max(worst_closed_form, std::abs(per[i][t] - ref));
      }
      // (a) Never longer than K sampled rays, per shape and for the whole scan.
      for (const int k_rays : {1, 5, 9, 45, 101}) {
        double scan_rays = kInf;
        for (int j = 0; j < k_rays; ++j) {
          const Vec2 u = sampling_ray(l.heading, t, j, k_rays);
          for (size_t i = 0; i < l.rel.size(); ++i) {
            const double h = my_ray(flats[i], u.x(), u.y());
            scan_rays = std::min(scan_rays, h);
            if (h <= kRange) {
              check(at_most(per[i][t], h + 1e-12), "rays", li, t, static_cast<int>(i), k_rays);
            }
          }
        }
        check(at_most(std::min(exact[t], kRange), std::min(scan_rays, kRange) + 1e-12),
              "rays, whole scan", li, t, -1, k_rays);
      }
    }
    if (li % kDenseEvery != 0) continue;
    // (b) Within 1e-6 of the minimum over a dense sampling of the closed sector: 20,001 rays
    // (both borders included) plus, for polygons, the vertices inside the sector — a
    // polygon's reading along rays has a kink (not a smooth minimum) at a vertex, so rays
    // alone approach a vertex minimum only to first order in the angle step.
    for (int t = 0; t < kSectors; ++t) {
      const Vec2 u0 = borders[t], u1 = borders[(t + 1) % kSectors];
      // The sector's rays, the two borders exactly as the sensor has them.
      std::vector<double> ux(kDenseRays + 1), uy(kDenseRays + 1);
      for (int j = 0; j <= kDenseRays; ++j) {
        const double a = l.heading + sector_lo(t) + kSectorWidth * j / kDenseRays;
        ux[j] = std::cos(a);
        uy[j] = std::sin(a);
      }
      ux[0] = u0.x();
      uy[0] = u0.y();
      ux[kDenseRays] = u1.x();
      uy[kDenseRays] = u1.y();
      double scan_dense = kInf;
      for (size_t i = 0; i < l.rel.size(); ++i) {
        const Shape& s = l.rel[i];
        const Flat& f = flats[i];
        double rays_min = kInf;
        if (!bound_misses_wedge(f, u0, u1) && std::hypot(f.bx, f.by) - f.br <= kRange) {
          ++dense_pairs;
          for (int j = 0; j <= kDenseRays; ++j) {
            if (ray_misses_bound(f, ux[j], uy[j])) continue;
            rays_min = std::min(rays_min, my_ray(f, ux[j], uy[j]));
          }
        }
        double sampled = rays_min;
        if (!s.is_circle)
          for (const Vec2& p : s.pts)
            if (in_wedge(p, u0, u1)) sampled = std::min(sampled, p.norm());
        const double got = per[i][t];
        // Every sample is a boundary point in the sector, so the reading is never longer...
        if (sampled <= kRange) {
          check(at_most(got, sampled + 1e-12), "dense", li, t, static_cast<int>(i));
        }
        // ... and the samples come within 1e-6 of it.
        check(reading_matches(got, sampled, kRange, 1e-6), "dense", li, t, static_cast<int>(i));
        if (sampled <= kRange && !std::isinf(got)) {
          worst_dense_gap = std::max(worst_dense_gap, sampled - got);
          if (rays_min <= kRange) {
            worst_gap_without_vertices = std::max(worst_gap_without_vertices, rays_min - got);
            if (s.is_circle) worst_circle_rays = std::max(worst_circle_rays, rays_min - got);
          }
        }
        scan_dense = std::min(scan_dense, sampled);
      }
      check(reading_matches(exact[t], scan_dense, kRange, 1e-6), "dense, whole scan", li, t);
    }
  }
  EXPECT_EQ(failures, 0) << "failed checks in all (the first 12 are reported above)";
  EXPECT_GT(hits, kLayouts * 3);  // the layouts do reach the sensor
  EXPECT_GT(inside, 10);          // and some put the apex inside a shape
  std::printf(
      "[ stats    ] %d layouts, %ld dense shape-sector pairs, %ld hits, %ld apex-inside;"
      " worst gap dense-exact %.3g (rays alone %.3g), worst closed-form diff %.3g\n",
      kLayouts, dense_pairs, hits, inside, worst_dense_gap, worst_gap_without_vertices,
      worst_closed_form);
  std::printf("[ stats    ] worst gap dense rays - exact over discs %.3g\n", worst_circle_rays);
}

// The wedge functions directly, for wedges of any width below π.
TEST(SectorGeometryRandom, WedgeFunctionsMatchClosedFormForAnyWidth) {
  Rand rnd(77);
  for (int i = 0; i < 4000; ++i) {
    const Shape s = random_shape(rnd);
    const double a0 = rnd.uni(-kPi, kPi), width = rnd.uni(1e-3, kPi - 1e-3);
    const Wedge w{dir(a0), dir(a0 + width)};
    const double ref = candidates_min(s, w.u0, w.u1);
    const double got = s.is_circle
                           ? circle_in_wedge(s.c, s.r, w)
                           : polygon_in_wedge(s.pts.data(), static_cast<int>(s.pts.size()), w);
    if (std::isinf(ref)) {
      EXPECT_TRUE(std::isinf(got)) << "case " << i << " got " << got;
    } else {
      EXPECT_NEAR(got, ref, 1e-9) << "case " << i << " width " << width;
    }
  }
}

// The library's ray casts against this file's.
TEST(SectorGeometryRandom, RayCastsMatchAnalyticIntersections) {
  Rand rnd(4242);
  int hit = 0;
  for (int i = 0; i < 20000; ++i) {
    const Shape s = random_shape(rnd);
    const Vec2 u = dir(rnd.uni(-kPi, kPi));
    const double ref = my_ray(s, u);
    const double got = s.is_circle
                           ? ray_to_circle(s.c, s.r, u)
                           : ray_to_polygon(s.pts.data(), static_cast<int>(s.pts.size()), u);
    if (std::isinf(ref)) {
      EXPECT_TRUE(std::isinf(got)) << "case " << i << " got " << got;
    } else {
      ++hit;
      EXPECT_NEAR(got, ref, 1e-9) << "case " << i;
    }
  }
  EXPECT_GT(hit, 2000);
  // Hand cases: the near chord end from outside, the exit from inside.
  EXPECT_NEAR(ray_to_circle(Vec2(2.0, 0.0), 0.5, Vec2(1.0, 0.0)), 1.5, 1e-15);
  EXPECT_NEAR(ray_to_circle(Vec2(0.1, 0.0), 0.5, Vec2(-1.0, 0.0)), 0.4, 1e-15);
  EXPECT_TRUE(std::isinf(ray_to_circle(Vec2(2.0, 0.0), 0.5, Vec2(-1.0, 0.0))));
  const std::vector<Vec2> sq = {{1.0, -1.0}, {3.0, -1.0}, {3.0, 1.0}, {1.0, 1.0}};
  EXPECT_NEAR(ray_to_polygon(sq.data(), 4, Vec2(1.0, 0.0)), 1.0, 1e-15);
  EXPECT_NEAR(ray_to_polygon(sq.data(), 4, dir(45.0 * kDeg)), std::sqrt(2.0), 1e-15);
  EXPECT_TRUE(std::isinf(ray_to_polygon(sq.data(), 4, Vec2(-1.0, 0.0))));
  const std::vector<Vec2> around = {{-1.0, -2.0}, {3.0, -2.0}, {3.0, 1.0}, {-1.0, 1.0}};
  EXPECT_NEAR(ray_to_polygon(around.data(), 4, Vec2(0.0, -1.0)), 2.0, 1e-15);
  EXPECT_NEAR(ray_to_polygon(around.data(), 4, Vec2(-1.0, 0.0)), 1.0, 1e-15);
}

// The apex hugging polygons (and discs), at many headings: every sector against the closed
// form. A polygon seen from close by spans nearly 180°, so its vertices can lie up to five
// sectors round from the sector of its centre, on either side.
TEST(SectorGeometryRandom, ApexHuggingAShapeAtEveryHeading) {
  Rand rnd(2024);
  std::vector<Shape> shapes = {poly({{-1.0, 0.1}, {29.0, 0.1}, {29.0, 2.1}, {-1.0, 2.1}})};
  for (int i = 0; i < 60; ++i) {
    Shape s = random_shape(rnd);
    shapes.push_back(hug(std::move(s), rnd, std::pow(10.0, rnd.uni(-4.0, -1.0))));
  }
  int failures = 0;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Pose pose{Vec2(0.0, 0.0), 0.0};
    const int steps = i == 0 ? 360 : 120;  // every 1° for the long box, 3° for the others
    for (int step = 0; step < steps; ++step) {
      const double heading = -kPi + kTwoPi * (step + 0.25) / steps;
      const SectorBorders borders = sector_borders(heading);
      ShapeReadings out;
      sector_distances(pose.apex, borders, 3.0, place(shapes[i], pose), out);
      const Readings got = spread(out, 3.0);
      for (int t = 0; t < kSectors; ++t) {
        const double ref = candidates_min(shapes[i], borders[t], borders[(t + 1) % kSectors]);
        const ::testing::AssertionResult ok = reading_matches(got[t], ref, 3.0, 1e-9);
        if (!ok && ++failures <= 10)
          ADD_FAILURE() << "shape " << i << (shapes[i].is_circle ? " (disc)" : " (polygon)")
                        << " heading " << heading / kDeg << "° sector " << t << ": "
                        << ok.message();
      }
    }
  }
  EXPECT_EQ(failures, 0) << "sector readings differing from the closed form";
}

TEST(SectorGeometryHelpers, SectorOfFollowsTheBorders) {
  Rand rnd(5);
  for (int i = 0; i < 20000; ++i) {
    const double heading = rnd.uni(-kPi, kPi), rel = rnd.uni(-kPi, kPi);
    const SectorBorders b = sector_borders(heading);
    const double pos = (rel + kPi) / kSectorWidth;  // sector t spans [t, t + 1)
    if (std::abs(pos - std::round(pos)) < 1e-9) continue;
    const int expected = static_cast<int>(std::floor(pos)) % kSectors;
    EXPECT_EQ(sector_of(rnd.uni(0.01, 10.0) * dir(heading + rel), b), expected)
        << "heading " << heading << " rel " << rel;
  }
  // On a border: the sector it opens (border t is the lower border of sector t).
  for (const double heading : {0.0, 37.0 * kDeg, -2.0, kPi}) {
    const SectorBorders b = sector_borders(heading);
    for (int t = 0; t < kSectors; ++t) {
      EXPECT_EQ(sector_of(b[t], b), t);
      EXPECT_NEAR(b[t].x(), std::cos(heading + sector_lo(t)), 1e-15);
      EXPECT_NEAR(b[t].y(), std::sin(heading + sector_lo(t)), 1e-15);
    }
  }
  // Sector 4 is centred on the heading.
  EXPECT_EQ(sector_of(dir(1.0), sector_borders(1.0)), 4);
}

TEST(SectorGeometryHelpers, HalfPlaneMatchesClosedFormAndABigBox) {
  Rand rnd(31);
  const double range = 3.0;
  int seen = 0;
  for (int i = 0; i < 3000; ++i) {
    const double alpha = rnd.uni(-kPi, kPi), heading = rnd.uni(-kPi, kPi);
    const Vec2 n = dir(alpha);
    const Vec2 apex(rnd.uni(-5.0, 5.0), rnd.uni(-5.0, 5.0));
    const double h = rnd.uni(-0.5, 3.5);  // the apex's distance to the plane (< 0: inside)
    const double c = n.dot(apex) + h;
    const SectorBorders b = sector_borders(heading);
    ShapeReadings out;
    half_plane_distances(apex, b, range, n, c, out);
    const Readings got = spread(out, range);
    if (h <= 0.0) {
      EXPECT_EQ(out.count, 0) << "apex inside the half-plane, case " << i;
      continue;
    }
    // A box 200 long, 4 deep standing for the half-plane (its other faces are out of range).
    const Vec2 foot = apex + h * n, along(-n.y(), n.x());
    const SensedShape wall =
        SensedShape::polygon({foot - 100.0 * along, foot - 100.0 * along + 4.0 * n,
                              foot + 100.0 * along + 4.0 * n, foot + 100.0 * along});
    ShapeReadings box_out;
    sector_distances(apex, b, range, wall, box_out);
    const Readings box_got = spread(box_out, range);
    for (int t = 0; t < kSectors; ++t) {
      const double ref = halfplane_min(alpha - heading, h, sector_lo(t));
      EXPECT_TRUE(reading_matches(got[t], ref, range, 1e-9)) << "case " << i << " sector " << t;
      EXPECT_TRUE(reading_matches(box_got[t], ref, range, 1e-9))
          << "box, case " << i << " sector " << t;
      if (!std::isinf(got[t])) ++seen;
    }
  }
  EXPECT_GT(seen, 3000);
}

// ---------------------------------------------------------------------------------------
// 3. signed_distance and segment_meets.

bool my_inside(const Flat& f, double px, double py) {
  if (f.is_circle) return std::hypot(px - f.cx, py - f.cy) <= f.r;
  const size_t n = f.x.size();
  for (size_t k = 0; k < n; ++k) {
    const size_t k1 = k + 1 == n ? 0 : k + 1;
    if ((f.x[k1] - f.x[k]) * (py - f.y[k]) - (f.y[k1] - f.y[k]) * (px - f.x[k]) < 0.0) return false;
  }
  return true;
}
// Distance to the boundary (the nearest point of the nearest edge), negative inside.
double my_signed(const Flat& f, double px, double py) {
  if (f.is_circle) return std::hypot(px - f.cx, py - f.cy) - f.r;
  double d = kInf;
  const size_t n = f.x.size();
  for (size_t k = 0; k < n; ++k) {
    const size_t k1 = k + 1 == n ? 0 : k + 1;
    const double ex = f.x[k1] - f.x[k], ey = f.y[k1] - f.y[k];
    const double wx = px - f.x[k], wy = py - f.y[k];
    const double t = std::clamp((wx * ex + wy * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    d = std::min(d, std::hypot(wx - t * ex, wy - t * ey));
  }
  return my_inside(f, px, py) ? -d : d;
}

SensedShape sensed(const Shape& s) {
  return s.is_circle ? SensedShape::circle(s.c, s.r) : SensedShape::polygon(s.pts);
}

TEST(SectorGeometryHelpers, SignedDistanceMatchesAnalyticAndDenseBoundary) {
  Rand rnd(99);
  int inside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Shape s = random_shape(rnd);
    const Flat f = flat(s);
    const Vec2 p = Vec2(f.bx, f.by) + rnd.uni(0.0, 2.0 * f.br + 0.5) * dir(rnd.uni(-kPi, kPi));
    const double got = signed_distance(p, sensed(s));
    EXPECT_NEAR(got, my_signed(f, p.x(), p.y()), 1e-12) << "case " << i;
    if (got < 0.0) ++inside;
    if (i % 10 == 0) {
      // Brute force: the nearest of dense boundary points (spacing h: error <= h/2).
      double dense = kInf, h = 0.0;
      const double px = p.x(), py = p.y();
      if (s.is_circle) {
        const int m = 4000;
        h = kTwoPi * s.r / m;
        for (int j = 0; j < m; ++j) {
          const double a = kTwoPi * j / m;
          dense = std::min(
              dense, std::hypot(f.cx + f.r * std::cos(a) - px, f.cy + f.r * std::sin(a) - py));
        }
      } else {
        const size_t n = f.x.size();
        for (size_t k = 0; k < n; ++k) {
          const size_t k1 = k + 1 == n ? 0 : k + 1;
          const double ex = f.x[k1] - f.x[k], ey = f.y[k1] - f.y[k];
          const int m = 400;
          h = std::max(h, std::hypot(ex, ey) / m);
          for (int j = 0; j <= m; ++j) {
            const double q = double(j) / m;
            dense = std::min(dense, std::hypot(f.x[k] + q * ex - px, f.y[k] + q * ey - py));
          }
        }
      }
      EXPECT_NEAR(std::abs(got), dense, h) << "case " << i;
      EXPECT_EQ(got < 0.0, my_inside(f, px, py) && std::abs(got) > 0.0) << "case " << i;
    }
  }
  EXPECT_GT(inside, 100);
  // Boxes in closed form: outside |max(|q| − half, 0)|, inside max(|q| − half) (q in the
  // box's frame).
  for (int i = 0; i < 2000; ++i) {
    const Vec2 c(rnd.uni(-5.0, 5.0), rnd.uni(-5.0, 5.0));
    const double hx = rnd.uni(0.05, 2.0), hy = rnd.uni(0.05, 2.0), a = rnd.uni(-kPi, kPi);
    const Vec2 p = c + rnd.uni(0.0, 4.0) * dir(rnd.uni(-kPi, kPi));
    const Vec2 q = rot(p - c, -a);
    const double qx = std::abs(q.x()) - hx, qy = std::abs(q.y()) - hy;
    const double ref = (qx > 0.0 || qy > 0.0) ? std::hypot(std::max(qx, 0.0), std::max(qy, 0.0))
                                              : std::max(qx, qy);
    EXPECT_NEAR(signed_distance(p, sensed(box(c, hx, hy, a))), ref, 1e-12) << "box " << i;
  }
}

TEST(SectorGeometryHelpers, SegmentMeetsMatchesDensePoints) {
  Rand rnd(123);
  int yes = 0, no = 0, undecided = 0;
  for (int i = 0; i < 5000; ++i) {
    const Shape s = random_shape(rnd);
    const Flat f = flat(s);
    const Vec2 bc(f.bx, f.by);
    const Vec2 a = bc + rnd.uni(0.0, 2.5 * f.br + 0.3) * dir(rnd.uni(-kPi, kPi));
    const Vec2 e = i % 50 == 0 ? a : bc + rnd.uni(0.0, 2.5 * f.br + 0.3) * dir(rnd.uni(-kPi, kPi));
    const bool got = segment_meets(a, e, sensed(s));
    // Dense points along the segment, spacing h: if the segment meets the shape at x, the
    // sample nearest x is within h/2 of it, so "every sample farther than h/2" means no.
    const int m = 1000;
    const double h = (e - a).norm() / m;
    bool some_inside = false;
    const double dx = e.x() - a.x(), dy = e.y() - a.y();
    for (int j = 0; j <= m && !some_inside; ++j)
      some_inside = my_inside(f, a.x() + (double(j) / m) * dx, a.y() + (double(j) / m) * dy);
    double nearest = kInf;
    for (int j = 0; j <= m && !some_inside; ++j)
      nearest = std::min(nearest,
                         my_signed(f, a.x() + (double(j) / m) * dx, a.y() + (double(j) / m) * dy));
    if (some_inside) {
      EXPECT_TRUE(got) << "case " << i << ": a sample point is inside";
      ++yes;
    } else if (nearest > 0.5 * h + 1e-12) {
      EXPECT_FALSE(got) << "case " << i << ": every sample is " << nearest << " away";
      ++no;
    } else {
      ++undecided;
    }
  }
  EXPECT_GT(yes, 1000);
  EXPECT_GT(no, 1000);
  EXPECT_LT(undecided, 60);  // the segment passes within h/2 of the shape without a sample inside
  // Hand cases.
  const SensedShape sq = SensedShape::polygon({{1.0, -1.0}, {3.0, -1.0}, {3.0, 1.0}, {1.0, 1.0}});
  EXPECT_TRUE(segment_meets(Vec2(0.0, 0.0), Vec2(1.5, 0.0), sq));   // enters
  EXPECT_TRUE(segment_meets(Vec2(2.0, 0.0), Vec2(2.5, 0.5), sq));   // wholly inside
  EXPECT_TRUE(segment_meets(Vec2(0.0, 3.0), Vec2(4.0, -3.0), sq));  // crosses through
  EXPECT_FALSE(segment_meets(Vec2(0.0, 0.0), Vec2(0.9, 0.0), sq));  // stops short
  EXPECT_FALSE(segment_meets(Vec2(0.0, 1.2), Vec2(4.0, 1.2), sq));  // passes above
  EXPECT_FALSE(segment_meets(Vec2(0.0, 2.5), Vec2(3.6, 1.1), sq));  // passes the corner (3, 1)
  const SensedShape disc = SensedShape::circle(Vec2(0.0, 0.0), 1.0);
  EXPECT_TRUE(segment_meets(Vec2(-2.0, 0.9), Vec2(2.0, 0.9), disc));
  EXPECT_FALSE(segment_meets(Vec2(-2.0, 1.1), Vec2(2.0, 1.1), disc));
  EXPECT_FALSE(segment_meets(Vec2(1.5, 0.0), Vec2(3.0, 0.0), disc));
  EXPECT_TRUE(segment_meets(Vec2(0.5, 0.0), Vec2(0.5, 0.0), disc));  // a point inside
}

}  // namespace
}  // namespace hunt::physics
