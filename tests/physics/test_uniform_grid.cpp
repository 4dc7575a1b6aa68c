// The grid broad phase (physics/uniform_grid.h) against Box2D's tree on random layouts:
// a query yields exactly the bodies of the tree's answer whose own box meets the (padded)
// square, never one the tree does not yield; and everything read through either broad phase
// (exact readings, sight, clearance; the rays' walk of one tree query against
// b2World::RayCast) is bit for bit the same, before and after steps that move the agents.
#include "physics/uniform_grid.h"

#include <gtest/gtest.h>

#include <box2d/box2d.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "engine/convex_polygon.h"
#include "physics/box2d_world.h"

namespace hunt::physics {
namespace {

struct Layout {
  WorldSpec spec;
  std::vector<Vec2> velocity;  // per agent, for the steps
};

// A random world: N agents of random radius and range (some overlapping, some far out of
// the arena's middle), circles, boxes and polygons of every size, bounds or none.
Layout random_layout(std::mt19937_64& g, SensorModel model) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Layout l;
  WorldSpec& s = l.spec;
  s.sensor_model = model;
  s.rays_per_sector = 5;
  const double half = 5.0 + 40.0 * u(g);
  if (u(g) < 0.7) s.bounds = Bounds{-half, -half, half, half};
  const int n = 1 + static_cast<int>(u(g) * 120);
  const auto agent = [&](int id, Role role) {
    AgentSpec a;
    a.id = id;
    a.role = role;
    a.radius = 0.05 + 0.6 * u(g);
    a.sensing_range = u(g) < 0.1 ? 0.0 : 0.5 + 6.0 * u(g);
    const double m = half - a.radius - 1e-3;
    a.pose = {Vec2(-m + 2 * m * u(g), -m + 2 * m * u(g)), kTwoPi * u(g)};
    return a;
  };
  for (int i = 0; i < n; ++i) s.robots.push_back(agent(i + 1, Role::Robot));
  s.evader = agent(0, Role::Evader);
  const int obstacles = static_cast<int>(u(g) * 30);
  for (int k = 0; k < obstacles; ++k) {
    Obstacle o;
    const Vec2 c(-half + 2 * half * u(g), -half + 2 * half * u(g));
    const double size = u(g) < 0.1 ? 10.0 + 30.0 * u(g) : 0.1 + 2.0 * u(g);
    const double pick = u(g);
    if (pick < 0.35) {
      o.kind = Obstacle::Kind::Circle;
      o.center = c;
      o.radius = 0.5 * size;
    } else if (pick < 0.7) {
      o.kind = Obstacle::Kind::Box;
      o.center = c;
      o.size = Vec2(size, 0.1 + size * u(g));
      o.angle = kPi * u(g);
      o.points = box_corners(o.center, o.size, o.angle);
    } else {
      o.kind = Obstacle::Kind::Polygon;  // a triangle, counter-clockwise
      o.points = {c, c + Vec2(size, 0.0), c + Vec2(0.3 * size, size)};
    }
    s.obstacles.push_back(o);
  }
  for (int i = 0; i <= n; ++i) {
    const double a = kTwoPi * u(g);
    l.velocity.push_back(0.15 * u(g) * Vec2(std::cos(a), std::sin(a)));
  }
  return l;
}

bool box_meets(const std::array<double, 4>& b, const Box& q) {
  return b[0] <= q.x1 && q.x0 <= b[2] && b[1] <= q.y1 && q.y0 <= b[3];
}

bool same_bits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

std::string text(const std::vector<NearBody>& v) {
  std::string s;
  for (const NearBody& b : v)
    s += std::to_string(static_cast<int>(b.kind)) + ":" + std::to_string(b.index) + " ";
  return s;
}

// The grid's answer is the tree's, trimmed to the bodies whose own box meets the square.
void expect_same_candidates(const Box2dWorld& w, const Vec2& c, double half, int self,
                            const std::string& where) {
  const std::vector<NearBody> grid = w.bodies_near(c, half, self, BroadPhase::Grid);
  const std::vector<NearBody> tree = w.bodies_near(c, half, self, BroadPhase::Box2dTree);
  const Box q = UniformGrid::square(c, half);
  std::vector<NearBody> trimmed;
  for (const NearBody& b : tree)
    if (box_meets(w.body_box(b), q)) trimmed.push_back(b);
  ASSERT_EQ(grid, trimmed) << where << "\n grid: " << text(grid) << "\n tree: " << text(tree);
}

void expect_same_reading(const SectorScan& a, const SectorScan& b, const std::string& where) {
  for (int t = 0; t < kSectors; ++t) {
    const SectorReading& x = a.sectors[static_cast<size_t>(t)];
    const SectorReading& y = b.sectors[static_cast<size_t>(t)];
    ASSERT_EQ(x.hit, y.hit) << where << " sector " << t;
    ASSERT_TRUE(same_bits(x.distance, y.distance))
        << where << " sector " << t << ": " << x.distance << " vs " << y.distance;
    ASSERT_EQ(x.what, y.what) << where << " sector " << t;
    ASSERT_EQ(x.id, y.id) << where << " sector " << t;
  }
}

// Everything the loop reads of the world, through both broad phases.
void expect_same_world(Box2dWorld& w, const WorldSpec& spec, std::mt19937_64& g,
                       const std::string& where) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int agents = w.agent_count();
  for (int i = 0; i < agents; ++i) {
    const std::string at = where + " agent " + std::to_string(i);
    const Vec2 p = w.position(i);
    const AgentSpec& a = i < agents - 1 ? spec.robots[static_cast<size_t>(i)] : spec.evader;
    expect_same_candidates(w, p, a.sensing_range, i, at + " sensing square");
    expect_same_candidates(w, p, a.radius + u(g) * a.sensing_range, i, at + " clearance square");
    // A square anywhere, owned by nobody.
    const Vec2 c(-50.0 + 100.0 * u(g), -50.0 + 100.0 * u(g));
    expect_same_candidates(w, c, 8.0 * u(g), -1, at + " free square");
    const double heading = kTwoPi * u(g);
    SectorScan by_grid, by_tree;
    std::vector<int> seen_grid, seen_tree;
    w.set_broad_phase(BroadPhase::Grid);
    w.sense(i, heading, false, by_grid, seen_grid);
    w.set_broad_phase(BroadPhase::Box2dTree);
    w.sense(i, heading, false, by_tree, seen_tree);
    expect_same_reading(by_grid, by_tree, at);
    ASSERT_EQ(seen_grid, seen_tree) << at;
    const int j = static_cast<int>(u(g) * agents) % agents;
    w.set_broad_phase(BroadPhase::Grid);
    const bool sees_grid = w.sees(i, j);
    w.set_broad_phase(BroadPhase::Box2dTree);
    ASSERT_EQ(sees_grid, w.sees(i, j)) << at << " sees " << j;
  }
  for (double bound : {0.0, 0.05, 0.5, 1e300}) {
    w.set_broad_phase(BroadPhase::Grid);
    const double grid = w.min_clearance_below(bound);
    w.set_broad_phase(BroadPhase::Box2dTree);
    ASSERT_TRUE(same_bits(grid, w.min_clearance_below(bound))) << where << " bound " << bound;
  }
  w.set_broad_phase(BroadPhase::Grid);
}

void run_layouts(SensorModel model, int layouts) {
  std::mt19937_64 g(model == SensorModel::Exact ? 2828 : 2829);
  int worlds = 0;
  for (int k = 0; k < layouts; ++k) {
    Layout l = random_layout(g, model);
    Box2dWorld w(l.spec);
    ++worlds;
    const std::string where = "layout " + std::to_string(k);
    expect_same_world(w, l.spec, g, where);
    if (::testing::Test::HasFatalFailure()) return;
    // Steps move the agents (and push the overlapping ones apart): the grid follows.
    for (int t = 0; t < 3; ++t) {
      for (int i = 0; i < w.agent_count(); ++i)
        w.set_velocity(i, l.velocity[static_cast<size_t>(i)]);
      w.step(1.0);
      expect_same_world(w, l.spec, g, where + " step " + std::to_string(t + 1));
      if (::testing::Test::HasFatalFailure()) return;
    }
    // A teleport places the evader anew at once.
    w.teleport(w.agent_count() - 1, Vec2(0.25, -0.5));
    expect_same_world(w, l.spec, g, where + " after a teleport");
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_EQ(worlds, layouts);
}

TEST(UniformGrid, YieldsTheTreesBodiesTrimmedToTheirOwnBoxesAndTheSameReadings) {
  run_layouts(SensorModel::Exact, 60);
}

TEST(UniformGrid, TheRaysWalkOfOneTreeQueryFindsWhatRayCastFinds) {
  run_layouts(SensorModel::Rays, 40);
}

TEST(UniformGrid, ReportsEachStaticOnceAndAgentsOutsideItsExtent) {
  UniformGrid grid;
  // One large box (kept aside), one spanning a few cells, one small.
  grid.build_static({Box{-100, -1, 100, 0}, Box{0, 0, 5, 5}, Box{7, 7, 7.5, 7.5}}, 1.0);
  grid.build_agents({Vec2(0, 0), Vec2(3, 3), Vec2(50, 50)}, {0.5, 0.5, 0.5});
  std::vector<int> agents, statics;
  grid.query(Box{-2, -2, 8, 8}, 0, agents, statics);
  std::sort(agents.begin(), agents.end());
  std::sort(statics.begin(), statics.end());
  EXPECT_EQ(agents, (std::vector<int>{1}));  // 0 is self, 2 is far
  EXPECT_EQ(statics, (std::vector<int>{0, 1, 2}));
  // Far outside every extent: the clamped edge cells are read, and nothing is near.
  agents.clear();
  statics.clear();
  grid.query(Box{900, 900, 901, 901}, -1, agents, statics);
  EXPECT_TRUE(agents.empty());
  EXPECT_TRUE(statics.empty());
  // An agent's disc reaching into the square counts, though its centre is outside.
  agents.clear();
  grid.query(Box{50.4, 50.4, 51, 51}, -1, agents, statics);
  EXPECT_EQ(agents, (std::vector<int>{2}));
}

// b2World::Step's timers (physics/box2d_timers.cpp) read no clock: the profile is all zero.
TEST(Box2dTimers, StepsFillAZeroProfile) {
  b2World world(b2Vec2(0.0f, 0.0f));
  for (int i = 0; i < 200; ++i) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(0.1f * static_cast<float>(i % 20), 0.1f * static_cast<float>(i / 20));
    b2CircleShape c;
    c.m_radius = 0.2f;
    world.CreateBody(&bd)->CreateFixture(&c, 1.0f);
  }
  for (int t = 0; t < 20; ++t) world.Step(1.0f / 60.0f, 8, 3);
  const b2Profile& p = world.GetProfile();
  EXPECT_EQ(p.step, 0.0f);
  EXPECT_EQ(p.collide, 0.0f);
  EXPECT_EQ(p.solve, 0.0f);
  EXPECT_EQ(p.solveInit, 0.0f);
  EXPECT_EQ(p.broadphase, 0.0f);
  b2Timer timer;
  EXPECT_EQ(timer.GetMilliseconds(), 0.0f);
}

}  // namespace
}  // namespace hunt::physics
