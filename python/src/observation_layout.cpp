#include "python/src/observation_layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "hunt/geometry.h"
#include "hunt/sensing.h"

namespace hunt::python {

namespace {

constexpr std::array<std::pair<const char*, Feature>, 6> kNames{{
    {"sectors", Feature::Sectors},
    {"sector_hits", Feature::SectorHits},
    {"evader", Feature::Evader},
    {"robots", Feature::Robots},
    {"velocity", Feature::Velocity},
    {"tick", Feature::Tick},
}};
// The kinds a sector's one-hot encodes, in order (HitKind::None is all zeros).
constexpr std::array<HitKind, 4> kHitKinds{HitKind::Robot, HitKind::Evader, HitKind::Obstacle,
                                           HitKind::Wall};
constexpr int kMaxRobotsSeen = 64;

const AgentSpec& agent_spec(const WorldSpec& spec, int agent) {
  return agent < static_cast<int>(spec.robots.size()) ? spec.robots[agent] : spec.evader;
}

double speed_bound(const AgentSpec& a, double dt) {
  return a.kinematics == Kinematics::Step ? a.max_step / dt : a.v_max;
}

// Where agent `seer` measures agent `j` (listed at `k` of its visible agents), in its own
// frame: the true relative position plus this tick's perception noise, as its views get it.
Vec2 measured(const SimState& s, const Perception& p, int seer, int j, size_t k) {
  Vec2 rel = PolarFrame::of_pose(s.agents[seer].pose).to_local(s.agents[j].pose.p);
  if (k < p.sense_noise.size()) rel += p.sense_noise[k];
  return rel;
}

}  // namespace

Feature feature_named(const std::string& name) {
  for (const auto& [n, f] : kNames)
    if (name == n) return f;
  std::string known;
  for (const auto& [n, f] : kNames) known += std::string(known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown observation feature '" + name + "' (features: " + known +
                              ")");
}

const char* feature_name(Feature f) {
  for (const auto& [n, g] : kNames)
    if (g == f) return n;
  return "?";
}

ObservationLayout::ObservationLayout(const std::vector<Feature>& features, int k_robots,
                                     bool normalize, const WorldSpec& spec, int agent)
    : features_(features), k_(k_robots), normalize_(normalize), agent_(agent) {
  if (features_.empty()) throw std::invalid_argument("features: at least one feature is needed");
  if (k_ < 1 || k_ > kMaxRobotsSeen)
    throw std::invalid_argument("k_robots must be within 1.." + std::to_string(kMaxRobotsSeen));
  const bool evader = agent == static_cast<int>(spec.robots.size());
  const AgentSpec& a = agent_spec(spec, agent);
  const double range = normalize ? 1.0 : a.sensing_range;
  const double bearing = normalize ? 1.0 : kPi;
  const double speed = normalize ? 1.0 : speed_bound(a, spec.dt);
  const double ticks = normalize ? 1.0 : static_cast<double>(std::max(spec.max_steps, 1));
  const auto add = [&](const std::string& label, double lo, double hi) {
    labels_.push_back(label);
    low_.push_back(static_cast<float>(lo));
    high_.push_back(static_cast<float>(hi));
  };
  for (size_t i = 0; i < features_.size(); ++i) {
    const Feature f = features_[i];
    for (size_t j = 0; j < i; ++j)
      if (features_[j] == f)
        throw std::invalid_argument(std::string("features: '") + feature_name(f) + "' twice");
    switch (f) {
      case Feature::Sectors:
        for (int t = 0; t < kSectors; ++t) add("sectors[" + std::to_string(t) + "]", 0.0, range);
        break;
      case Feature::SectorHits:
        for (int t = 0; t < kSectors; ++t)
          for (HitKind k : kHitKinds)
            add("sector_hits[" + std::to_string(t) + "]." + to_string(k), 0.0, 1.0);
        break;
      case Feature::Evader:
        if (evader)
          throw std::invalid_argument("features: the evader cannot observe 'evader' (itself)");
        add("evader.seen", 0.0, 1.0);
        add("evader.distance", 0.0, range);
        add("evader.bearing", -bearing, bearing);
        break;
      case Feature::Robots:
        for (int r = 0; r < k_; ++r) {
          const std::string p = "robots[" + std::to_string(r) + "].";
          add(p + "seen", 0.0, 1.0);
          add(p + "x", -range, range);
          add(p + "y", -range, range);
        }
        break;
      case Feature::Velocity:
        add("velocity.x", -speed, speed);
        add("velocity.y", -speed, speed);
        break;
      case Feature::Tick:
        add("tick", 0.0, ticks);
        break;
    }
  }
}

bool ObservationLayout::needs_robot_sight() const {
  return std::find(features_.begin(), features_.end(), Feature::Robots) != features_.end();
}

void ObservationLayout::fill(const WorldSpec& spec, const SimState& s, int horizon,
                             float* out) const {
  const int n = static_cast<int>(spec.robots.size());
  const AgentSpec& a = agent_spec(spec, agent_);
  const AgentState& me = s.agents[agent_];
  const Perception& p = s.perception[agent_];
  const double range = normalize_ ? a.sensing_range : 1.0;
  const double bearing = normalize_ ? kPi : 1.0;
  const double speed = normalize_ ? speed_bound(a, spec.dt) : 1.0;
  int at = 0;
  const auto put = [&](double v) {
    const float x = static_cast<float>(v);
    out[at] = std::isnan(x) ? low_[at] : std::clamp(x, low_[at], high_[at]);
    ++at;
  };
  for (Feature f : features_) {
    switch (f) {
      case Feature::Sectors:
        for (const SectorReading& r : p.scan.sectors) put(r.distance / range);
        break;
      case Feature::SectorHits:
        for (const SectorReading& r : p.scan.sectors)
          for (HitKind k : kHitKinds) put(r.hit && r.what == k ? 1.0 : 0.0);
        break;
      case Feature::Evader: {
        if (!p.sees_evader) {
          put(0.0), put(0.0), put(0.0);
          break;
        }
        // The evader is the last agent, so the last one seen.
        const Vec2 rel = measured(s, p, agent_, n, p.visible.size() - 1);
        put(1.0);
        put(rel.norm() / range);
        put(angle_of(rel) / bearing);
        break;
      }
      case Feature::Robots: {
        std::vector<std::pair<double, Vec2>> seen;
        for (size_t k = 0; k < p.visible.size(); ++k) {
          const int j = p.visible[k];
          if (j >= n || j == agent_) continue;
          const Vec2 rel = measured(s, p, agent_, j, k);
          seen.emplace_back(rel.squaredNorm(), rel);
        }
        // Nearest first; equal distances keep the agents' order (stable), so it is deterministic.
        std::stable_sort(seen.begin(), seen.end(),
                         [](const auto& x, const auto& y) { return x.first < y.first; });
        for (int r = 0; r < k_; ++r) {
          if (r < static_cast<int>(seen.size())) {
            put(1.0), put(seen[r].second.x() / range), put(seen[r].second.y() / range);
          } else {
            put(0.0), put(0.0), put(0.0);
          }
        }
        break;
      }
      case Feature::Velocity: {
        const Vec2 v = rotate(me.velocity, -me.pose.heading);
        put(v.x() / speed);
        put(v.y() / speed);
        break;
      }
      case Feature::Tick:
        put(normalize_ ? static_cast<double>(s.tick) / std::max(horizon, 1)
                       : static_cast<double>(s.tick));
        break;
    }
  }
}

}  // namespace hunt::python
