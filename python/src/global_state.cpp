#include "python/src/global_state.h"

#include <algorithm>
#include <cmath>

namespace hunt::python {

namespace {

// Where the agents can be: the walls, or without walls the box of their starting positions
// grown by the farthest any of them can travel in max_steps ticks.
Bounds reach_box(const WorldSpec& spec) {
  if (spec.bounds) return *spec.bounds;
  Bounds b{spec.evader.pose.p.x(), spec.evader.pose.p.y(), spec.evader.pose.p.x(),
           spec.evader.pose.p.y()};
  double reach = 0.0;
  const auto add = [&](const AgentSpec& a) {
    b.xmin = std::min(b.xmin, a.pose.p.x());
    b.ymin = std::min(b.ymin, a.pose.p.y());
    b.xmax = std::max(b.xmax, a.pose.p.x());
    b.ymax = std::max(b.ymax, a.pose.p.y());
    const double per_tick = a.kinematics == Kinematics::Step ? a.max_step : a.v_max * spec.dt;
    reach = std::max(reach, per_tick * std::max(spec.max_steps, 1) + a.radius);
  };
  for (const auto& r : spec.robots) add(r);
  add(spec.evader);
  return Bounds{b.xmin - reach, b.ymin - reach, b.xmax + reach, b.ymax + reach};
}

}  // namespace

GlobalState::GlobalState(const WorldSpec& spec, bool normalize)
    : normalize_(normalize), box_(reach_box(spec)) {
  const auto add = [&](const std::string& label, double lo, double hi) {
    labels_.push_back(label);
    low_.push_back(static_cast<float>(lo));
    high_.push_back(static_cast<float>(hi));
  };
  const auto agent = [&](const std::string& name) {
    if (normalize_) {
      add(name + ".x", -1.0, 1.0);
      add(name + ".y", -1.0, 1.0);
    } else {
      add(name + ".x", box_.xmin, box_.xmax);
      add(name + ".y", box_.ymin, box_.ymax);
    }
    add(name + ".cos_heading", -1.0, 1.0);
    add(name + ".sin_heading", -1.0, 1.0);
    add(name + ".failed", 0.0, 1.0);
  };
  for (const auto& r : spec.robots) agent("robot_" + std::to_string(r.id));
  agent("evader_0");
  add("tick", 0.0, normalize_ ? 1.0 : static_cast<double>(std::max(spec.max_steps, 1)));
}

void GlobalState::fill(const SimState& s, int horizon, float* out) const {
  int at = 0;
  const auto put = [&](double v) {
    const float x = static_cast<float>(v);
    out[at] = std::isnan(x) ? low_[at] : std::clamp(x, low_[at], high_[at]);
    ++at;
  };
  const auto scaled = [](double v, double lo, double hi) {
    return hi > lo ? 2.0 * (v - lo) / (hi - lo) - 1.0 : 0.0;
  };
  for (const AgentState& a : s.agents) {
    if (normalize_) {
      put(scaled(a.pose.p.x(), box_.xmin, box_.xmax));
      put(scaled(a.pose.p.y(), box_.ymin, box_.ymax));
    } else {
      put(a.pose.p.x());
      put(a.pose.p.y());
    }
    put(std::cos(a.pose.heading));
    put(std::sin(a.pose.heading));
    put(a.failed ? 1.0 : 0.0);
  }
  put(normalize_ ? static_cast<double>(s.tick) / std::max(horizon, 1)
                 : static_cast<double>(s.tick));
}

}  // namespace hunt::python
