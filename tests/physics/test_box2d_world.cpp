// Box2dWorld against analytic geometry: sector readings, sight, contacts, clearance, freeze,
// teleport, a long random episode and determinism. Worlds are built in code.
#include "physics/box2d_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hunt/rng.h"

namespace hunt::physics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Box2D works in float: readings agree with double geometry to float rounding.
constexpr double kTol = 1e-5;

AgentSpec robot(int id, Vec2 p, double heading = 0.0, double range = 3.0, double radius = 0.2) {
  AgentSpec a;
  a.id = id;
  a.role = Role::Robot;
  a.pose = {p, heading};
  a.radius = radius;
  a.sensing_range = range;
  return a;
}

AgentSpec evader(Vec2 p, double range = 3.0) {
  AgentSpec a = robot(0, p, 0.0, range);
  a.role = Role::Evader;
  return a;
}

Obstacle circle(Vec2 c, double r) {
  Obstacle o;
  o.kind = Obstacle::Kind::Circle;
  o.center = c;
  o.radius = r;
  return o;
}

Obstacle box(Vec2 c, Vec2 size, double angle) {
  Obstacle o;
  o.kind = Obstacle::Kind::Box;
  o.center = c;
  o.size = size;
  o.angle = angle;
  return o;
}

Obstacle polygon(std::vector<Vec2> pts) {
  Obstacle o;
  o.kind = Obstacle::Kind::Polygon;
  o.points = std::move(pts);
  return o;
}

// A world with the evader parked far from everything unless placed. These tests pin the
// sampled sensor (`model: rays`); the exact one is tested in test_sector_geometry.cpp and
// test_exact_sensor.cpp.
WorldSpec world(std::vector<AgentSpec> robots, int rays = 5,
                std::optional<Bounds> bounds = std::nullopt) {
  WorldSpec s;
  s.sensor_model = SensorModel::Rays;
  s.rays_per_sector = rays;
  s.bounds = bounds;
  s.robots = std::move(robots);
  s.evader = evader(Vec2(500.0, 500.0));
  return s;
}

Bounds square(double lo, double hi) { return Bounds{lo, lo, hi, hi}; }

// Where Box2D puts a body created at p.
Vec2 as_float(const Vec2& p) { return Vec2(static_cast<float>(p.x()), static_cast<float>(p.y())); }

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

// ---- Analytic reference: exact ray distances in double. ----------------------------------

// Distance along unit ray (o, d) to a circle's surface, +inf if missed (o outside).
double ray_circle(const Vec2& o, const Vec2& d, const Vec2& c, double r) {
  const Vec2 s = o - c;
  const double b = s.dot(d), q = s.squaredNorm() - r * r;
  const double disc = b * b - q;
  if (disc < 0.0) return kInf;
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : kInf;
}

// Distance from a point inside the bounds to the first wall face along (o, d), with its id.
std::pair<double, int> ray_bounds(const Vec2& o, const Vec2& d, const Bounds& b) {
  std::pair<double, int> best{kInf, -1};
  auto take = [&](double t, int id) {
    if (t >= 0.0 && t < best.first) best = {t, id};
  };
  if (d.y() < 0) take((b.ymin - o.y()) / d.y(), 0);
  if (d.x() > 0) take((b.xmax - o.x()) / d.x(), 1);
  if (d.y() > 0) take((b.ymax - o.y()) / d.y(), 2);
  if (d.x() < 0) take((b.xmin - o.x()) / d.x(), 3);
  return best;
}

struct Disc {
  Vec2 c;
  double r;
  HitKind what;
  int id;
};

// The reading the sensor should give: the minimum over the sector's K ray directions.
SectorScan expected_scan(const Vec2& o, double heading, double range, int rays,
                         const std::vector<Disc>& discs, const std::optional<Bounds>& bounds) {
  SectorScan s = empty_scan(range);
  for (int t = 0; t < kSectors; ++t) {
    SectorReading& r = s.sectors[static_cast<size_t>(t)];
    for (int k = 0; k < rays; ++k) {
      const Vec2 d = unit(heading + sector_lo(t) + (k + 0.5) * kSectorWidth / rays);
      double best = kInf;
      HitKind what = HitKind::None;
      int id = -1;
      for (const Disc& c : discs) {
        const double dist = ray_circle(o, d, c.c, c.r);
        if (dist < best) best = dist, what = c.what, id = c.id;
      }
      if (bounds) {
        const auto [dist, wall] = ray_bounds(o, d, *bounds);
        if (dist < best) best = dist, what = HitKind::Wall, id = wall;
      }
      if (best <= range && (!r.hit || best < r.distance)) r = {true, best, what, id};
    }
  }
  return s;
}

// Largest |distance error| over the sectors; fails on any flag or identity mismatch.
double compare_scans(const SectorScan& got, const SectorScan& want) {
  double err = 0.0;
  for (int t = 0; t < kSectors; ++t) {
    const SectorReading& g = got.sectors[static_cast<size_t>(t)];
    const SectorReading& w = want.sectors[static_cast<size_t>(t)];
    EXPECT_EQ(g.hit, w.hit) << "sector " << t;
    if (g.hit != w.hit) continue;
    if (!g.hit) {
      EXPECT_EQ(g.distance, got.range) << "sector " << t;
      EXPECT_EQ(g.what, HitKind::None);
      continue;
    }
    EXPECT_EQ(g.what, w.what) << "sector " << t;
    EXPECT_EQ(g.id, w.id) << "sector " << t;
    err = std::max(err, std::abs(g.distance - w.distance));
  }
  return err;
}

// ---- Sector readings ---------------------------------------------------------------------

TEST(Box2dWorldScan, WallReadsPerpendicularDistanceOverTheRays) {
  const Bounds b = square(0.0, 10.0);
  // 1.5 below the top wall, facing it with a 0.1 rad offset; the left wall 1.25 away.
  const double heading = kPi / 2 + 0.1;
  Box2dWorld w(world({robot(1, Vec2(1.25, 8.5), heading)}, 5, b));
  const SectorScan got = w.scan(0, heading);
  const SectorScan want = expected_scan(w.position(0), heading, 3.0, 5, {}, b);
  EXPECT_LT(compare_scans(got, want), kTol);

  // Sector 4: exactly the minimum of 1.5 / cos over the five rays (−16°..16° plus 0.1 rad).
  double expect4 = kInf;
  for (int k = 0; k < 5; ++k)
    expect4 = std::min(expect4, 1.5 / std::cos(0.1 + deg2rad(-16.0 + 8.0 * k)));
  EXPECT_TRUE(got.sectors[4].hit);
  EXPECT_EQ(got.sectors[4].what, HitKind::Wall);
  EXPECT_EQ(got.sectors[4].id, 2);  // top
  EXPECT_NEAR(got.sectors[4].distance, expect4, kTol);
  EXPECT_GT(got.sectors[4].distance, 1.5);  // sampling never reads closer than the truth
  EXPECT_EQ(got.sectors[6].id, 3);          // left wall is to the left of an agent facing up
}

TEST(Box2dWorldScan, WallIdsFollowBottomRightTopLeft) {
  const Bounds b{-2.0, -1.0, 2.0, 1.0};
  Box2dWorld w(world({robot(1, Vec2(0.0, 0.0))}, 5, b));
  const double headings[4] = {-kPi / 2, 0.0, kPi / 2, kPi};
  const double dist[4] = {1.0, 2.0, 1.0, 2.0};
  for (int id = 0; id < 4; ++id) {
    const SectorScan s = w.scan(0, headings[id]);
    EXPECT_EQ(s.sectors[4].what, HitKind::Wall);
    EXPECT_EQ(s.sectors[4].id, id);
    EXPECT_NEAR(s.sectors[4].distance, dist[id], kTol);  // central ray hits perpendicularly
  }
}

TEST(Box2dWorldScan, CircleObstacleReadsCentreDistanceMinusRadius) {
  WorldSpec s = world({robot(1, Vec2(2.0, 5.0))});
  s.obstacles = {circle(Vec2(4.0, 5.0), 0.5)};
  Box2dWorld w(s);
  const SectorScan got = w.scan(0, 0.0);
  EXPECT_TRUE(got.sectors[4].hit);
  EXPECT_EQ(got.sectors[4].what, HitKind::Obstacle);
  EXPECT_EQ(got.sectors[4].id, 0);
  EXPECT_NEAR(got.sectors[4].distance, 1.5, 1e-6);  // the central ray passes the centre
  for (int t = 0; t < kSectors; ++t)
    if (t != 4) {
      EXPECT_FALSE(got.sectors[static_cast<size_t>(t)].hit) << t;
    }
}

TEST(Box2dWorldScan, RobotAndEvaderAreIdentified) {
  WorldSpec s = world({robot(3, Vec2(0.0, 0.0)), robot(7, Vec2(1.5, 0.0))});
  s.evader = evader(Vec2(-2.0, 0.0));
  Box2dWorld w(s);
  const SectorScan got = w.scan(0, 0.0);
  EXPECT_EQ(got.sectors[4].what, HitKind::Robot);
  EXPECT_EQ(got.sectors[4].id, 7);
  EXPECT_NEAR(got.sectors[4].distance, 1.3, 1e-6);
  // Behind: the evader sits on the boundary between sectors 0 and 8.
  for (int t : {0, 8}) {
    EXPECT_EQ(got.sectors[static_cast<size_t>(t)].what, HitKind::Evader) << t;
    EXPECT_EQ(got.sectors[static_cast<size_t>(t)].id, 0);
  }
  const double want = expected_scan(w.position(0), 0.0, 3.0, 5,
                                    {{w.position(1), 0.2, HitKind::Robot, 7},
                                     {w.position(2), 0.2, HitKind::Evader, 0}},
                                    std::nullopt)
                          .sectors[0]
                          .distance;
  EXPECT_NEAR(got.sectors[0].distance, want, kTol);
  // The evader sees the robot 3 in front (its own fixture is skipped).
  const SectorScan ev = w.scan(2, 0.0);
  EXPECT_EQ(ev.sectors[4].what, HitKind::Robot);
  EXPECT_EQ(ev.sectors[4].id, 3);
  EXPECT_NEAR(ev.sectors[4].distance, 1.8, 1e-6);
}

TEST(Box2dWorldScan, NothingInRangeReadsTheRange) {
  WorldSpec s = world({robot(1, Vec2(0.0, 0.0), 0.0, 2.5)});
  s.obstacles = {circle(Vec2(10.0, 0.0), 1.0)};
  Box2dWorld w(s);
  const SectorScan got = w.scan(0, 0.3);
  EXPECT_FALSE(got.any_hit());
  EXPECT_EQ(got.range, 2.5);
  for (const auto& r : got.sectors) {
    EXPECT_EQ(r.distance, 2.5);
    EXPECT_EQ(r.what, HitKind::None);
    EXPECT_EQ(r.id, -1);
  }
}

TEST(Box2dWorldScan, RangeEdge) {
  // Surfaces 0.01 beyond and 0.01 inside the 3.0 range, straight ahead.
  for (double gap : {0.01, -0.01}) {
    WorldSpec s = world({robot(1, Vec2(0.0, 0.0))});
    s.obstacles = {circle(Vec2(3.0 + gap + 0.5, 0.0), 0.5)};
    Box2dWorld w(s);
    const SectorScan got = w.scan(0, 0.0);
    EXPECT_EQ(got.sectors[4].hit, gap < 0) << gap;
    EXPECT_NEAR(got.sectors[4].distance, gap < 0 ? 2.99 : 3.0, 1e-6);
  }
}

TEST(Box2dWorldScan, SectorNumbering) {
  const double heading = 0.7;
  struct Case {
    double rel;  // direction of the object relative to the heading
    std::vector<int> sectors;
  };
  for (const Case& c : std::vector<Case>{
           {kPi, {0, 8}}, {0.0, {4}}, {kPi / 2, {6}}, {-kPi / 2, {2}}, {deg2rad(-120.0), {1}}}) {
    WorldSpec s = world({robot(1, Vec2(0.0, 0.0), heading)});
    // Radius 0.2 at 1.5 spans ±7.7°, wider than the 8° gaps between rays.
    s.obstacles = {circle(1.5 * unit(heading + c.rel), 0.2)};
    Box2dWorld w(s);
    const SectorScan got = w.scan(0, heading);
    for (int t = 0; t < kSectors; ++t) {
      const bool in = std::find(c.sectors.begin(), c.sectors.end(), t) != c.sectors.end();
      if (!in) {
        EXPECT_FALSE(got.sectors[static_cast<size_t>(t)].hit) << c.rel << " sector " << t;
      }
    }
    bool any = false;
    for (int t : c.sectors) any = any || got.sectors[static_cast<size_t>(t)].hit;
    EXPECT_TRUE(any) << c.rel;
  }
}

TEST(Box2dWorldScan, RaysPerSector) {
  // A disc 15° off the heading in sector 4: the single central ray of K = 1 misses it,
  // K = 9 hits it with the analytic minimum over its rays.
  const Vec2 c = 2.0 * unit(deg2rad(15.0));
  for (int rays : {1, 9}) {
    WorldSpec s = world({robot(1, Vec2(0.0, 0.0))}, rays);
    s.obstacles = {circle(c, 0.3)};
    Box2dWorld w(s);
    const SectorScan got = w.scan(0, 0.0);
    const SectorScan want = expected_scan(w.position(0), 0.0, 3.0, rays,
                                          {{c, 0.3, HitKind::Obstacle, 0}}, std::nullopt);
    EXPECT_LT(compare_scans(got, want), kTol) << rays;
    EXPECT_EQ(got.sectors[4].hit, rays == 9);
  }
  // On the axis, one ray suffices and is exact.
  WorldSpec s = world({robot(1, Vec2(0.0, 0.0))}, 1);
  s.obstacles = {circle(Vec2(2.0, 0.0), 0.3)};
  Box2dWorld w(s);
  EXPECT_NEAR(w.scan(0, 0.0).sectors[4].distance, 1.7, 1e-6);
}

TEST(Box2dWorldScan, PolygonsAreHitWithoutTheirSkinRadius) {
  // Box2D gives polygons a 0.01 skin for contacts; ray casts hit the polygon itself.
  WorldSpec s = world({robot(1, Vec2(0.0, 0.0)), robot(2, Vec2(0.0, 5.0)), robot(3, Vec2(10, 0))});
  s.obstacles = {box(Vec2(2.0, 0.0), Vec2(1.0, 1.0), 0.0),
                 box(Vec2(2.0, 5.0), Vec2(1.0, 1.0), kPi / 4),
                 polygon({Vec2(11.0, -1.0), Vec2(13.0, 0.0), Vec2(11.0, 1.0)})};
  Box2dWorld w(s);
  EXPECT_NEAR(w.scan(0, 0.0).sectors[4].distance, 1.5, 1e-6);
  EXPECT_NEAR(w.scan(1, 0.0).sectors[4].distance, 2.0 - std::sqrt(0.5), 1e-6);  // a corner
  const SectorScan p = w.scan(2, 0.0);
  EXPECT_EQ(p.sectors[4].what, HitKind::Obstacle);
  EXPECT_EQ(p.sectors[4].id, 2);
  EXPECT_NEAR(p.sectors[4].distance, 1.0, 1e-6);
}

TEST(Box2dWorldScan, RandomConfigurationsMatchAnalyticReadings) {
  // Agents and circles at random in a walled arena, random headings, K = 5: every sector's
  // flag, identity and distance against exact double-precision ray geometry.
  const Bounds b = square(-4.0, 4.0);
  Rng rng(7, 1);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Disc> discs;
    auto free_at = [&](const Vec2& p, double r) {
      if (!b.contains(p, r + 0.05)) return false;
      for (const Disc& d : discs)
        if ((d.c - p).norm() < d.r + r + 0.05) return false;
      return true;
    };
    auto place = [&](double r) {
      for (;;) {
        const Vec2 p(rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0));
        if (free_at(p, r)) return p;
      }
    };
    WorldSpec s = world({}, 5, b);
    for (int i = 0; i < 4; ++i) {
      const Vec2 p = place(0.2);
      s.robots.push_back(robot(i + 1, p));
      discs.push_back({as_float(p), 0.2, HitKind::Robot, i + 1});
    }
    const Vec2 pe = place(0.2);
    s.evader = evader(pe);
    discs.push_back({as_float(pe), 0.2, HitKind::Evader, 0});
    for (int i = 0; i < 3; ++i) {
      const double r = rng.uniform(0.1, 0.8);
      const Vec2 p = place(r);
      s.obstacles.push_back(circle(p, r));
      discs.push_back({p, r, HitKind::Obstacle, i});
    }
    Box2dWorld w(s);
    for (int a = 0; a < w.agent_count(); ++a) {
      const double heading = rng.uniform(-kPi, kPi);
      std::vector<Disc> others;
      for (int i = 0; i < static_cast<int>(discs.size()); ++i)
        if (i != a) others.push_back(discs[static_cast<size_t>(i)]);
      const SectorScan want = expected_scan(w.position(a), heading, 3.0, 5, others, b);
      worst = std::max(worst, compare_scans(w.scan(a, heading), want));
    }
  }
  RecordProperty("max_reading_error", sci(worst));
  EXPECT_LT(worst, kTol);
}

TEST(Box2dWorldScan, FrozenRobotIsStillARobot) {
  Box2dWorld w(world({robot(4, Vec2(0.0, 0.0)), robot(9, Vec2(1.0, 0.0))}));
  w.freeze(1);
  const SectorScan got = w.scan(0, 0.0);
  EXPECT_EQ(got.sectors[4].what, HitKind::Robot);
  EXPECT_EQ(got.sectors[4].id, 9);
  EXPECT_NEAR(got.sectors[4].distance, 0.8, 1e-6);
}

// ---- Line of sight -----------------------------------------------------------------------

TEST(Box2dWorldSees, RangeAndObstacles) {
  WorldSpec s = world({robot(1, Vec2(0.0, 0.0)), robot(2, Vec2(2.9, 0.0)), robot(3, Vec2(0.0, 3.1)),
                       robot(4, Vec2(0.0, -2.5)), robot(5, Vec2(-1.5, 0.0)),
                       robot(6, Vec2(-2.5, 0.0)), robot(7, Vec2(2.0, 2.0))});
  s.obstacles = {circle(Vec2(0.0, -1.2), 0.3)};
  Box2dWorld w(s);
  EXPECT_TRUE(w.sees(0, 1));   // in range, clear
  EXPECT_FALSE(w.sees(0, 2));  // 3.1 > 3.0
  EXPECT_FALSE(w.sees(0, 3));  // obstacle between
  EXPECT_TRUE(w.sees(0, 5));   // robot 5 between doesn't block
  EXPECT_TRUE(w.sees(0, 6));   // centre distance sqrt(8) < 3
  w.freeze(4);
  EXPECT_TRUE(w.sees(0, 5));  // nor does a frozen robot
  EXPECT_TRUE(w.sees(0, 0));
}

TEST(Box2dWorldSees, ObstaclesOfEveryShapeBlock) {
  // Inside the (convex) bounds no wall can lie between two agents; boxes and polygons can.
  WorldSpec s = world({robot(1, Vec2(0.0, 0.0)), robot(2, Vec2(0.0, 2.0)), robot(3, Vec2(5.0, 0.0)),
                       robot(4, Vec2(5.0, 2.0))});
  s.obstacles = {box(Vec2(0.0, 1.0), Vec2(2.0, 0.2), 0.2),
                 polygon({Vec2(4.0, 0.9), Vec2(6.0, 0.9), Vec2(5.0, 1.1)})};
  Box2dWorld w(s);
  EXPECT_FALSE(w.sees(0, 1));
  EXPECT_FALSE(w.sees(1, 0));
  EXPECT_FALSE(w.sees(2, 3));
  EXPECT_FALSE(w.sees(3, 2));
}

// ---- Contacts ----------------------------------------------------------------------------

TEST(Box2dWorldContacts, CountedWhenDrivenTogether) {
  Box2dWorld w(world({robot(1, Vec2(0.0, 0.0)), robot(2, Vec2(1.0, 0.0))}));
  int total = 0, first = -1;
  for (int tick = 0; tick < 20; ++tick) {
    w.set_velocity(0, Vec2(0.1, 0.0));
    w.set_velocity(1, Vec2(-0.1, 0.0));
    w.step(1.0);
    if (w.contacts_begun_last_step() > 0 && first < 0) first = tick;
    total += w.contacts_begun_last_step();
  }
  // Gap 0.6 closes at 0.2 per tick: touching after the third step; Box2D finds touching
  // contacts at the start of a step, so the fourth reports it. Pushing on keeps it alive.
  EXPECT_EQ(first, 3);
  EXPECT_EQ(total, 1);
}

TEST(Box2dWorldContacts, NoneInFreeMotion) {
  Box2dWorld w(world({robot(1, Vec2(0.0, 0.0)), robot(2, Vec2(0.0, 1.0))}, 5, square(-5, 5)));
  for (int tick = 0; tick < 30; ++tick) {
    w.set_velocity(0, Vec2(0.1, 0.0));
    w.set_velocity(1, Vec2(0.1, 0.0));
    w.step(1.0);
    EXPECT_EQ(w.contacts_begun_last_step(), 0);
  }
  EXPECT_NEAR(w.position(0).x(), 3.0, 1e-5);  // 30 × 0.1, no damping, no drift
}

TEST(Box2dWorldContacts, VelocityIsZeroedAfterEachStep) {
  Box2dWorld w(world({robot(1, Vec2(0.0, 0.0))}));
  w.set_velocity(0, Vec2(0.1, 0.05));
  w.step(1.0);
  const Vec2 p = w.position(0);
  EXPECT_NEAR(p.x(), 0.1, 1e-7);
  EXPECT_NEAR(p.y(), 0.05, 1e-7);
  w.step(1.0);
  EXPECT_EQ(w.position(0), p);
}

// ---- Clearance ---------------------------------------------------------------------------

TEST(Box2dWorldClearance, CircleCircle) {
  WorldSpec s =
      world({robot(1, Vec2(0.0, 0.0), 0.0, 1.0, 0.2), robot(2, Vec2(1.0, 0.0), 0.0, 1.0, 0.3)});
  Box2dWorld w(s);
  EXPECT_NEAR(w.min_clearance(), 0.5, 1e-6);
  w.teleport(1, Vec2(0.4, 0.0));
  EXPECT_NEAR(w.min_clearance(), -0.1, 1e-6);
  w.teleport(1, Vec2(5.0, 0.0));  // beyond both margins (sensing ranges)
  EXPECT_EQ(w.min_clearance(), kInf);
}

TEST(Box2dWorldClearance, AgentWall) {
  Box2dWorld w(world({robot(1, Vec2(0.7, 5.0), 0.0, 1.0)}, 5, square(0.0, 10.0)));
  EXPECT_NEAR(w.min_clearance(), 0.5, 1e-6);
  w.teleport(0, Vec2(0.1, 5.0));
  EXPECT_NEAR(w.min_clearance(), -0.1, 1e-6);
}

TEST(Box2dWorldClearance, AgentBox) {
  WorldSpec s = world({robot(1, Vec2(5.0, 6.0), 0.0, 1.0)});
  s.obstacles = {box(Vec2(5.0, 5.0), Vec2(2.0, 1.0), 0.0)};
  Box2dWorld w(s);
  EXPECT_NEAR(w.min_clearance(), 0.3, 1e-6);  // face
  w.teleport(0, Vec2(6.6, 5.9));
  EXPECT_NEAR(w.min_clearance(), std::hypot(0.6, 0.4) - 0.2, 1e-6);  // corner
  w.teleport(0, Vec2(5.0, 5.4));  // centre inside, 0.1 from the top face
  EXPECT_NEAR(w.min_clearance(), -0.3, 1e-6);
  // Rotated 45°: the corner points up at y = 5 + sqrt(2)·0.75 (size 1.5 × 1.5).
  s.obstacles = {box(Vec2(5.0, 5.0), Vec2(1.5, 1.5), kPi / 4)};
  s.robots = {robot(1, Vec2(5.0, 7.0), 0.0, 1.0)};
  Box2dWorld r(s);
  EXPECT_NEAR(r.min_clearance(), 2.0 - 0.75 * std::sqrt(2.0) - 0.2, 1e-6);
}

// ---- Freeze and teleport -----------------------------------------------------------------

TEST(Box2dWorldFreeze, FrozenRobotDoesNotMoveWhenPushed) {
  Box2dWorld w(world({robot(1, Vec2(5.0, 5.0)), robot(2, Vec2(4.5, 5.0))}));
  w.freeze(0);
  const Vec2 p = w.position(0);
  for (int tick = 0; tick < 30; ++tick) {
    w.set_velocity(0, Vec2(-0.1, 0.0));  // ignored
    w.set_velocity(1, Vec2(0.1, 0.0));
    w.step(1.0);
    EXPECT_GE(w.min_clearance(), -0.01) << tick;
  }
  EXPECT_EQ(w.position(0), p);
  EXPECT_LT(w.position(1).x(), 4.6 + 0.01);  // pushed against it, not through
  EXPECT_GT(w.position(1).x(), 4.6 - 0.01);
}

TEST(Box2dWorldFreeze, FrozenRobotStillCountsContacts) {
  Box2dWorld w(world({robot(1, Vec2(5.0, 5.0)), robot(2, Vec2(4.0, 5.0))}));
  w.freeze(0);
  int total = 0;
  for (int tick = 0; tick < 10; ++tick) {
    w.set_velocity(1, Vec2(0.1, 0.0));
    w.step(1.0);
    total += w.contacts_begun_last_step();
  }
  EXPECT_EQ(total, 1);
}

TEST(Box2dWorldFreeze, FreezingInContactBeginsThatContactAgain) {
  // Box2D's SetType(static) destroys the body's contacts; the next step re-creates them.
  Box2dWorld w(world({robot(1, Vec2(5.0, 5.0)), robot(2, Vec2(4.7, 5.0))}));
  w.step(1.0);
  EXPECT_EQ(w.contacts_begun_last_step(), 1);  // the initial overlap
  w.step(1.0);
  EXPECT_EQ(w.contacts_begun_last_step(), 0);
  w.freeze(0);
  w.set_velocity(1, Vec2(0.1, 0.0));
  w.step(1.0);
  EXPECT_EQ(w.contacts_begun_last_step(), 1);
}

TEST(Box2dWorldTeleport, MovesInstantly) {
  Box2dWorld w(world({robot(1, Vec2(0.0, 0.0)), robot(2, Vec2(10.0, 0.0))}));
  w.teleport(1, Vec2(1.25, 0.0));
  EXPECT_EQ(w.position(1), Vec2(1.25, 0.0));
  EXPECT_NEAR(w.scan(0, 0.0).sectors[4].distance, 1.05, 1e-6);
  // Teleported into an overlap: the next step pushes the bodies apart.
  w.teleport(1, Vec2(0.3, 0.0));
  for (int tick = 0; tick < 20; ++tick) w.step(1.0);
  EXPECT_GT(w.min_clearance(), -0.01);
}

TEST(Box2dWorldSpec, RejectsShapesBox2dCannotRepresent) {
  WorldSpec s = world({robot(1, Vec2(0.0, 0.0))});
  s.obstacles = {polygon({Vec2(0, 0), Vec2(1, 0)})};
  EXPECT_THROW(Box2dWorld{s}, std::invalid_argument);
  s.obstacles = {polygon({Vec2(0, 0), Vec2(1, 1), Vec2(1, 0)})};  // clockwise
  EXPECT_THROW(Box2dWorld{s}, std::invalid_argument);
  s.obstacles = {polygon({Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)})};  // no area
  EXPECT_THROW(Box2dWorld{s}, std::invalid_argument);
  s.obstacles = {circle(Vec2(0, 0), 0.0)};
  EXPECT_THROW(Box2dWorld{s}, std::invalid_argument);
  s.obstacles = {polygon({Vec2(3, 0), Vec2(4, 0), Vec2(4, 1), Vec2(3, 1)})};
  EXPECT_NO_THROW(Box2dWorld{s});
  Box2dWorld w(s);
  EXPECT_THROW(w.position(2), std::out_of_range);
  EXPECT_THROW(w.scan(-1, 0.0), std::out_of_range);
  s.rays_per_sector = 0;
  EXPECT_THROW(Box2dWorld{s}, std::invalid_argument);
}

TEST(Box2dWorldSpec, ZeroRangeSeesNothing) {
  Box2dWorld w(world({robot(1, Vec2(0.0, 0.0), 0.0, 0.0), robot(2, Vec2(0.5, 0.0))}));
  const SectorScan s = w.scan(0, 0.0);
  EXPECT_FALSE(s.any_hit());
  EXPECT_EQ(s.sectors[4].distance, 0.0);
  EXPECT_FALSE(w.sees(0, 1));
  EXPECT_TRUE(w.sees(1, 0));
}

TEST(Box2dWorldSpec, MovesKeepTheWorld) {
  Box2dWorld a(world({robot(1, Vec2(0.0, 0.0)), robot(2, Vec2(1.0, 0.0))}));
  Box2dWorld b = std::move(a);
  b.set_velocity(0, Vec2(0.1, 0.0));
  b.step(1.0);
  EXPECT_NEAR(b.position(0).x(), 0.1, 1e-7);
  EXPECT_NEAR(b.scan(0, 0.0).sectors[4].distance, 0.7, 1e-6);  // 0.9 − 0.2
}

// ---- Long episode and determinism --------------------------------------------------------

WorldSpec arena(int agents) {
  WorldSpec s = world({}, 5, square(0.0, 10.0));
  s.obstacles = {circle(Vec2(3.0, 3.0), 0.6), box(Vec2(7.0, 7.0), Vec2(1.0, 2.0), 0.3),
                 polygon({Vec2(2.0, 7.0), Vec2(3.5, 7.0), Vec2(2.5, 8.2)})};
  int placed = 0;
  for (int gy = 0; gy < 9 && placed < agents; ++gy)
    for (int gx = 0; gx < 9 && placed < agents; ++gx) {
      const Vec2 p(1.0 + gx, 1.0 + gy);
      if ((p - Vec2(3, 3)).norm() < 1.2 || (p - Vec2(7, 7)).norm() < 1.6 ||
          (p - Vec2(2.7, 7.5)).norm() < 1.2)
        continue;
      if (placed + 1 < agents)
        s.robots.push_back(robot(placed + 1, p));
      else
        s.evader = evader(p);
      ++placed;
    }
  return s;
}

// Random velocities up to 0.1 per tick, each held for a random 5–60 ticks so that agents
// keep pushing into each other and the walls.
class Driver {
 public:
  Driver(int agents, uint64_t seed) : rng_(seed, 0), v_(agents), left_(agents, 0) {}
  void drive(Box2dWorld& w) {
    for (size_t i = 0; i < v_.size(); ++i) {
      if (left_[i]-- <= 0) {
        v_[i] = rng_.uniform(0.0, 0.1) * unit(rng_.uniform(-kPi, kPi));
        left_[i] = 5 + static_cast<int>(rng_.uniform(0.0, 55.0));
      }
      w.set_velocity(static_cast<int>(i), v_[i]);
    }
  }

 private:
  Rng rng_;
  std::vector<Vec2> v_;
  std::vector<int> left_;
};

// Signed distance from p to a convex counter-clockwise polygon (negative inside).
double polygon_distance(const Vec2& p, const std::vector<Vec2>& v) {
  double inside = -kInf, outside = kInf;
  for (size_t k = 0; k < v.size(); ++k) {
    const Vec2 a = v[k], e = v[(k + 1) % v.size()] - a;
    inside = std::max(inside, cross(p - a, e) / e.norm());
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    outside = std::min(outside, (p - a - t * e).norm());
  }
  return inside > 0.0 ? outside : inside;
}

std::vector<Vec2> box_corners(const Obstacle& o) {
  std::vector<Vec2> c;
  for (const Vec2& s : {Vec2(1, 1), Vec2(-1, 1), Vec2(-1, -1), Vec2(1, -1)})
    c.push_back(o.center + rotate(Vec2(s.x() * o.size.x() / 2, s.y() * o.size.y() / 2), o.angle));
  std::reverse(c.begin(), c.end());  // counter-clockwise, starting at (+, −)
  return c;
}

struct Gaps {
  double agents = kInf;   // agent–agent
  double statics = kInf;  // agent–wall and agent–obstacle
};

// Every gap of the arena below, computed independently of Box2dWorld.
Gaps arena_gaps(const Box2dWorld& w, const WorldSpec& s) {
  Gaps g;
  const std::vector<Vec2> box = box_corners(s.obstacles[1]);
  const Bounds& b = *s.bounds;
  for (int i = 0; i < w.agent_count(); ++i) {
    const Vec2 p = w.position(i);
    for (int j = i + 1; j < w.agent_count(); ++j)
      g.agents = std::min(g.agents, (w.position(j) - p).norm() - 0.4);
    const double wall = std::min({p.x() - b.xmin, b.xmax - p.x(), p.y() - b.ymin, b.ymax - p.y()});
    const double circle = (p - s.obstacles[0].center).norm() - s.obstacles[0].radius;
    const double obstacle =
        std::min({circle, polygon_distance(p, box), polygon_distance(p, s.obstacles[2].points)});
    g.statics = std::min(g.statics, std::min(wall, obstacle) - 0.2);
  }
  return g;
}

TEST(Box2dWorldEpisode, NoOverlapBeyondSlopAndNoEscape) {
  // Box2D resolves contacts at the start of a step, so two dynamic agents closing at up to
  // 0.2 per tick can overlap by up to that much for a step before being pushed apart (no
  // time-of-impact between non-bullet dynamic bodies). Against static bodies, time of
  // impact holds the overlap within Box2D's slop tolerances; at rest everything relaxes to
  // within 2 × b2_linearSlop.
  const WorldSpec s = arena(20);
  ASSERT_EQ(s.robots.size(), 19u);
  Box2dWorld w(s);
  Driver d(w.agent_count(), 99);
  Gaps worst;
  int contacts = 0, agent_overlaps = 0;
  for (int tick = 0; tick < 3000; ++tick) {
    d.drive(w);
    w.step(1.0);
    contacts += w.contacts_begun_last_step();
    const Gaps g = arena_gaps(w, s);
    worst.agents = std::min(worst.agents, g.agents);
    worst.statics = std::min(worst.statics, g.statics);
    if (g.agents < -0.01) ++agent_overlaps;
    // Time of impact stops at 3 × b2_linearSlop of overlap (± 0.25 × slop); 9 seeds: ≥ −0.0162.
    ASSERT_GE(g.statics, -0.02) << "tick " << tick;
    ASSERT_GE(g.agents, -0.2 - 0.01) << "tick " << tick;
    // min_clearance agrees with the independent computation (overlaps are within margin).
    ASSERT_NEAR(w.min_clearance(), std::min(g.agents, g.statics), 1e-5) << "tick " << tick;
    for (int i = 0; i < w.agent_count(); ++i)
      ASSERT_TRUE(s.bounds->contains(w.position(i), 0.2 - 0.01))
          << "agent " << i << " tick " << tick;
  }
  // Commands stop: every overlap relaxes to within the slop.
  for (int tick = 0; tick < 30; ++tick) w.step(1.0);
  EXPECT_GE(w.min_clearance(), -0.01);
  RecordProperty("worst_agent_gap", sci(worst.agents));
  RecordProperty("worst_static_gap", sci(worst.statics));
  RecordProperty("steps_with_agent_overlap_beyond_0.01", agent_overlaps);
  RecordProperty("contacts", contacts);
  EXPECT_GT(contacts, 100);  // the episode did exercise contacts
}

TEST(Box2dWorldEpisode, Deterministic) {
  const WorldSpec s = arena(20);
  Box2dWorld a(s), b(s);
  Driver da(a.agent_count(), 5), db(b.agent_count(), 5);
  for (int tick = 0; tick < 1000; ++tick) {
    if (tick == 300) a.freeze(3), b.freeze(3);
    if (tick == 600) a.teleport(19, Vec2(5.0, 5.0)), b.teleport(19, Vec2(5.0, 5.0));
    da.drive(a);
    db.drive(b);
    a.step(1.0);
    b.step(1.0);
    ASSERT_EQ(a.contacts_begun_last_step(), b.contacts_begun_last_step());
  }
  for (int i = 0; i < a.agent_count(); ++i) {
    EXPECT_EQ(a.position(i).x(), b.position(i).x());  // bit-identical, not just close
    EXPECT_EQ(a.position(i).y(), b.position(i).y());
    const SectorScan sa = a.scan(i, 0.5), sb = b.scan(i, 0.5);
    for (int t = 0; t < kSectors; ++t)
      EXPECT_EQ(sa.sectors[static_cast<size_t>(t)].distance,
                sb.sectors[static_cast<size_t>(t)].distance);
  }
  EXPECT_EQ(a.min_clearance(), b.min_clearance());
}

}  // namespace
}  // namespace hunt::physics
