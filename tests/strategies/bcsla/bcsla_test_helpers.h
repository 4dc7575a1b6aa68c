// Shared helpers for the bcsla family's tests: hand-made teams around an evader.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "hunt/geometry.h"
#include "hunt/observation.h"
#include "hunt/rng.h"
#include "hunt/strategy.h"
#include "strategies/bcsla/angular_matching.h"

namespace hunt::bcsla::test {

constexpr double kDeg = kPi / 180.0;

// The point at bearing `deg` (world, CCW from +x) and distance `rho` from `c`.
inline Vec2 at(double deg, double rho, const Vec2& c = Vec2::Zero()) {
  return c + rho * unit(deg * kDeg);
}

// Members with the given ids at the given bearings (degrees) and distances from `c`.
inline std::vector<Member> ring(const std::vector<int>& ids, const std::vector<double>& deg,
                                const std::vector<double>& rho, const Vec2& c = Vec2::Zero()) {
  std::vector<Member> team;
  for (std::size_t k = 0; k < ids.size(); ++k) team.push_back({ids[k], at(deg[k], rho[k], c)});
  return team;
}

inline std::vector<Member> ring(const std::vector<int>& ids, const std::vector<double>& deg,
                                double rho, const Vec2& c = Vec2::Zero()) {
  return ring(ids, deg, std::vector<double>(ids.size(), rho), c);
}

// One stream per robot id, as the simulation provides them.
class Streams final : public RngStreams {
 public:
  explicit Streams(uint64_t seed = 1) : seed_(seed) {}
  Rng& robot(int id) override {
    auto it = streams_.find(id);
    if (it == streams_.end())
      it = streams_.emplace(id, Rng(seed_, static_cast<uint64_t>(id))).first;
    return it->second;
  }

 private:
  uint64_t seed_;
  std::map<int, Rng> streams_;
};

inline RobotObs robot_obs(int id, const Vec2& p, double heading = 0.0) {
  RobotObs r;
  r.id = id;
  r.pose.p = p;
  r.pose.heading = heading;
  r.scan = empty_scan(3.0);
  return r;
}

}  // namespace hunt::bcsla::test
