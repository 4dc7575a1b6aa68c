// Physics costs at N = 5, 50, 500 agents on a 1.0-spaced grid in a walled arena with a few
// obstacles: one sector scan (BM_Scan), a bare Box2D tick as the reference a hunt tick is
// compared to (BM_BareBox2dTick: velocities, Step, 45 rays per body), and the same tick
// through Box2dWorld (BM_PhysicsTick). main() lives in bench/main.cpp.
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <cmath>
#include <vector>

#include "hunt/sensing.h"
#include "hunt/world_spec.h"
#include "physics/box2d_world.h"
#include "bench/grid_world.h"

namespace {

using hunt::Vec2;
using hunt_bench::grid_world;
using hunt_bench::kRange;
using hunt_bench::kRays;

// Every body moves a full step (0.1 per tick, like a hunting agent) round a small circle
// of radius 0.16, all in phase: the grid keeps its shape over any number of iterations, no
// two bodies meet, and the broad-phase tree sees the same proxy updates as in a hunt
// (a back-and-forth of 0.05 would stay inside Box2D's fat AABBs and never touch the tree).
Vec2 velocity(int agent, long tick) {
  (void)agent;
  return 0.1 * hunt::unit(hunt::kTwoPi * static_cast<double>(tick % 10) / 10.0);
}

// model 0: the exact sensor; model 1: 5 rays per sector (45 rays), the sampled one.
hunt::WorldSpec grid_world_with(int n, int model) {
  hunt::WorldSpec s = grid_world(n);
  s.sensor_model = model == 0 ? hunt::SensorModel::Exact : hunt::SensorModel::Rays;
  return s;
}

void BM_Scan(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const hunt::physics::Box2dWorld w(grid_world_with(n, static_cast<int>(state.range(1))));
  const int agent = n / 2;  // on the middle row
  for (auto _ : state) {
    hunt::SectorScan s = w.scan(agent, 0.3);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_Scan)
    ->ArgNames({"n", "rays"})
    ->ArgsProduct({{5, 50, 500}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

void BM_PhysicsTick(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  hunt::physics::Box2dWorld w(grid_world_with(n, static_cast<int>(state.range(1))));
  long tick = 0;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) w.set_velocity(i, velocity(i, tick));
    w.step(1.0);
    for (int i = 0; i < n; ++i) {
      hunt::SectorScan s = w.scan(i, 0.7 * i);
      benchmark::DoNotOptimize(s);
    }
    ++tick;
  }
}
BENCHMARK(BM_PhysicsTick)
    ->ArgNames({"n", "rays"})
    ->ArgsProduct({{5, 50, 500, 2000}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

// ---- The bare reference: a plain b2World with the same bodies. ---------------------------

class ClosestHit final : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (f == self) return -1.0f;
    hit = f;
    best = fraction;
    return fraction;
  }
  const b2Fixture* self = nullptr;
  b2Fixture* hit = nullptr;
  float best = 1.0f;
};

struct BareWorld {
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::vector<b2Body*> agents;
};

b2Vec2 to_b2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }

void build_bare(const hunt::WorldSpec& s, BareWorld& bw) {
  std::vector<hunt::AgentSpec> all = s.robots;
  all.push_back(s.evader);
  for (const auto& a : all) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = to_b2(a.pose.p);
    bd.fixedRotation = true;
    b2Body* body = bw.world.CreateBody(&bd);
    b2CircleShape c;
    c.m_radius = static_cast<float>(a.radius);
    b2FixtureDef fd;
    fd.shape = &c;
    fd.density = 1.0f;
    fd.friction = 0.0f;
    body->CreateFixture(&fd);
    bw.agents.push_back(body);
  }
  b2BodyDef sd;  // static, at the origin
  b2Body* statics = bw.world.CreateBody(&sd);
  for (const auto& o : s.obstacles) {
    if (o.kind == hunt::Obstacle::Kind::Circle) {
      b2CircleShape c;
      c.m_p = to_b2(o.center);
      c.m_radius = static_cast<float>(o.radius);
      statics->CreateFixture(&c, 0.0f);
    } else {
      b2PolygonShape p;
      p.SetAsBox(static_cast<float>(o.size.x() / 2), static_cast<float>(o.size.y() / 2),
                 to_b2(o.center), static_cast<float>(o.angle));
      statics->CreateFixture(&p, 0.0f);
    }
  }
  const hunt::Bounds& b = *s.bounds;
  const float w = static_cast<float>(b.xmax - b.xmin), h = static_cast<float>(b.ymax - b.ymin);
  const float cx = static_cast<float>(b.xmin + b.xmax) / 2,
              cy = static_cast<float>(b.ymin + b.ymax) / 2;
  b2PolygonShape wall;
  wall.SetAsBox(w / 2 + 1.0f, 0.5f, b2Vec2(cx, static_cast<float>(b.ymin) - 0.5f), 0.0f);
  statics->CreateFixture(&wall, 0.0f);
  wall.SetAsBox(w / 2 + 1.0f, 0.5f, b2Vec2(cx, static_cast<float>(b.ymax) + 0.5f), 0.0f);
  statics->CreateFixture(&wall, 0.0f);
  wall.SetAsBox(0.5f, h / 2, b2Vec2(static_cast<float>(b.xmin) - 0.5f, cy), 0.0f);
  statics->CreateFixture(&wall, 0.0f);
  wall.SetAsBox(0.5f, h / 2, b2Vec2(static_cast<float>(b.xmax) + 0.5f, cy), 0.0f);
  statics->CreateFixture(&wall, 0.0f);
}

void BM_BareBox2dTick(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  BareWorld bw;
  build_bare(grid_world(n), bw);
  std::vector<Vec2> dirs;  // relative ray directions, as Box2dWorld precomputes them
  for (int t = 0; t < hunt::kSectors; ++t)
    for (int k = 0; k < kRays; ++k)
      dirs.push_back(hunt::unit(hunt::sector_lo(t) + (k + 0.5) * hunt::kSectorWidth / kRays));
  ClosestHit cb;
  long tick = 0;
  float sum = 0.0f;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i)
      bw.agents[static_cast<size_t>(i)]->SetLinearVelocity(to_b2(velocity(i, tick)));
    bw.world.Step(1.0f, 8, 3);
    for (int i = 0; i < n; ++i) {
      b2Body* body = bw.agents[static_cast<size_t>(i)];
      const b2Vec2 o = body->GetPosition();
      const double h = 0.7 * i, ch = std::cos(h), sh = std::sin(h);
      cb.self = body->GetFixtureList();
      for (const Vec2& u : dirs) {
        const b2Vec2 end(static_cast<float>(o.x + kRange * (ch * u.x() - sh * u.y())),
                         static_cast<float>(o.y + kRange * (sh * u.x() + ch * u.y())));
        cb.hit = nullptr;
        cb.best = 1.0f;
        bw.world.RayCast(&cb, o, end);
        sum += cb.best;
      }
    }
    ++tick;
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_BareBox2dTick)->Arg(5)->Arg(50)->Arg(500)->Unit(benchmark::kMicrosecond);

// The bare step alone (velocities and Step, no rays): what a whole hunt tick is held to.
void BM_BareBox2dStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  BareWorld bw;
  build_bare(grid_world(n), bw);
  long tick = 0;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i)
      bw.agents[static_cast<size_t>(i)]->SetLinearVelocity(to_b2(velocity(i, tick)));
    bw.world.Step(1.0f, 8, 3);
    ++tick;
  }
  state.counters["agents"] = n;
}
BENCHMARK(BM_BareBox2dStep)->Arg(5)->Arg(50)->Arg(500)->Arg(2000)->Unit(benchmark::kMicrosecond);

}  // namespace
