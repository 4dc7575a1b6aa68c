// The benchmark world: N agents (N − 1 robots, the evader last) on a 1.0-spaced grid in a
// walled arena with a few obstacles. Shared by the physics and whole-tick benchmarks so the
// bare Box2D reference and hunt's tick run over the same bodies.
#pragma once

#include <cmath>

#include "hunt/world_spec.h"

namespace hunt_bench {

using hunt::Vec2;

constexpr int kRays = 5;
constexpr double kRadius = 0.2;
constexpr double kRange = 3.0;

inline int grid_cols(int n) {
  return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
}

// N agents (N − 1 robots, the evader last) on a square grid, obstacles in the gaps between
// grid points, walls one spacing beyond the outer rows.
inline hunt::WorldSpec grid_world(int n) {
  hunt::WorldSpec s;
  s.rays_per_sector = kRays;
  const int cols = grid_cols(n), rows = (n + cols - 1) / cols;
  s.bounds = hunt::Bounds{-1.0, -1.0, static_cast<double>(cols), static_cast<double>(rows)};
  for (int i = 0; i < n; ++i) {
    hunt::AgentSpec a;
    a.id = i + 1;
    a.pose.p = Vec2(i % cols, i / cols);
    a.pose.heading = 0.1 * i;
    a.radius = kRadius;
    a.sensing_range = kRange;
    if (i + 1 < n) {
      s.robots.push_back(a);
    } else {
      a.id = 0;
      a.role = hunt::Role::Evader;
      s.evader = a;
    }
  }
  for (int k = 0; k < 4; ++k) {
    hunt::Obstacle o;
    o.kind = hunt::Obstacle::Kind::Circle;
    o.center = Vec2(0.5 + (k * cols) / 4, 0.5 + (k * rows) / 4);
    o.radius = 0.25;
    s.obstacles.push_back(o);
  }
  hunt::Obstacle b;
  b.kind = hunt::Obstacle::Kind::Box;
  b.center = Vec2(cols / 2 + 0.5, -0.5);
  b.size = Vec2(0.4, 0.3);
  b.angle = 0.4;
  s.obstacles.push_back(b);
  return s;
}

}  // namespace hunt_bench
