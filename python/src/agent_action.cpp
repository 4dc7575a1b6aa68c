#include "python/src/agent_action.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hunt/geometry.h"

namespace hunt::python {

ActionMode action_mode_named(const std::string& name) {
  if (name == "turn_step") return ActionMode::TurnStep;
  if (name == "velocity") return ActionMode::Velocity;
  if (name == "ideal_point") return ActionMode::IdealPoint;
  throw std::invalid_argument("unknown action mode '" + name +
                              "' (modes: turn_step, velocity, ideal_point)");
}

ActionBounds action_bounds(ActionMode mode, bool normalized, const AgentSpec& a, double dt) {
  ActionBounds b;
  if (normalized) {
    b.low = {-1.0f, -1.0f};
    b.high = {1.0f, 1.0f};
    return b;
  }
  switch (mode) {
    case ActionMode::TurnStep:
      b.low = {static_cast<float>(-kPi), 0.0f};
      b.high = {static_cast<float>(kPi), static_cast<float>(a.max_step)};
      break;
    case ActionMode::Velocity: {
      const auto v = static_cast<float>(a.max_step / dt);
      b.low = {-v, -v};
      b.high = {v, v};
      break;
    }
    case ActionMode::IdealPoint: {
      const auto r = static_cast<float>(a.sensing_range);
      b.low = {-r, -r};
      b.high = {r, r};
      break;
    }
  }
  return b;
}

Command local_command(ActionMode mode, bool normalized, const ActionBounds& bounds, double a0,
                      double a1, const AgentSpec& a, double dt) {
  a0 = std::clamp(a0, static_cast<double>(bounds.low[0]), static_cast<double>(bounds.high[0]));
  a1 = std::clamp(a1, static_cast<double>(bounds.low[1]), static_cast<double>(bounds.high[1]));
  switch (mode) {
    case ActionMode::TurnStep: {
      // float32 bounds hold π rounded up: the turn is clipped to [−π, π] again in double.
      const double turn = std::clamp(normalized ? a0 * kPi : a0, -kPi, kPi);
      const double step = normalized ? 0.5 * (a1 + 1.0) * a.max_step : a1;
      return Command::turn_and_step(turn, std::clamp(step, 0.0, a.max_step));
    }
    case ActionMode::Velocity: {
      const double scale = normalized ? a.max_step / dt : 1.0;
      const Vec2 v(a0 * scale, a1 * scale);
      const double speed = v.norm();
      if (!(speed > 0.0)) return Command::turn_and_step(0.0, 0.0);
      return Command::turn_and_step(angle_of(v), std::min(speed * dt, a.max_step));
    }
    case ActionMode::IdealPoint: {
      const double scale = normalized ? a.sensing_range : 1.0;
      return Command::position(Vec2(a0 * scale, a1 * scale));
    }
  }
  return Command::stay();
}

}  // namespace hunt::python
