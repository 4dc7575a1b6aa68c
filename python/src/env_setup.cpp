#include "python/src/env_setup.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hunt::python {

namespace {

std::vector<Feature> features_of(const std::vector<std::string>& names) {
  std::vector<Feature> out;
  for (const auto& n : names) out.push_back(feature_named(n));
  return out;
}

}  // namespace

std::shared_ptr<EnvSetup> EnvSetup::make(const WorldHandle& world, const EnvOptions& o) {
  const WorldSpec& spec = *world.base;
  if (!std::isfinite(o.step_reward) || !std::isfinite(o.capture_reward))
    throw std::invalid_argument("step_reward and capture_reward must be finite");
  auto s = std::shared_ptr<EnvSetup>(new EnvSetup{world,
                                                  o,
                                                  {},
                                                  {},
                                                  {},
                                                  {},
                                                  action_mode_named(o.action_mode),
                                                  {},
                                                  false,
                                                  false,
                                                  GlobalState(spec, o.normalize),
                                                  0});
  const int n = static_cast<int>(spec.robots.size());
  for (const auto& r : spec.robots) s->agent_names.push_back("robot_" + std::to_string(r.id));
  s->agent_names.push_back("evader_0");
  s->robot_learns.assign(n, false);
  if (o.agents.empty()) throw std::invalid_argument("agents: at least one agent must learn");
  for (const auto& name : o.agents) {
    const auto it = std::find(s->agent_names.begin(), s->agent_names.end(), name);
    if (it == s->agent_names.end()) {
      std::string known;
      for (const auto& a : s->agent_names) known += (known.empty() ? "" : ", ") + a;
      throw std::invalid_argument("agents: unknown agent '" + name +
                                  "' (this world's agents: " + known + ")");
    }
    const int i = static_cast<int>(it - s->agent_names.begin());
    if (std::find(s->learners.begin(), s->learners.end(), i) != s->learners.end())
      throw std::invalid_argument("agents: '" + name + "' is listed twice");
    const AgentSpec& a = i < n ? spec.robots[i] : spec.evader;
    if (a.kinematics != Kinematics::Step)
      throw std::invalid_argument(
          "agents: " + name + " has " + to_string(a.kinematics) +
          " kinematics; only step agents (a turn and a step per tick) can learn");
    s->learners.push_back(i);
  }
  std::sort(s->learners.begin(), s->learners.end());
  const std::vector<Feature> robot_features = features_of(o.robot_features);
  const std::vector<Feature> evader_features = features_of(o.evader_features);
  for (int i : s->learners) {
    const AgentSpec& a = i < n ? spec.robots[i] : spec.evader;
    s->layouts.emplace_back(i < n ? robot_features : evader_features, o.k_robots, o.normalize, spec,
                            i);
    s->bounds.push_back(action_bounds(s->mode, o.normalize_actions, a, spec.dt));
    if (i < n) {
      s->robot_learns[i] = true;
      s->robot_sight = s->robot_sight || s->layouts.back().needs_robot_sight();
    } else {
      s->evader_learns = true;
    }
    s->obs_size = std::max(s->obs_size, s->layouts.back().size());
  }
  return s;
}

}  // namespace hunt::python
