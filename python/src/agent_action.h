// How an environment reads a learning agent's action (docs/python.md "Actions"): two numbers,
// clipped into the action space, turned into the command the loop executes, in the agent's
// own frame (x along its heading).
//   turn_step    (turn β in radians, step): turn first, then move (bcsla eq. 8)
//   velocity     (vx, vy) in length per second: turn toward it, step |v|·dt
//   ideal_point  (x, y): an ideal position handed to direction optimization (bcsla §4.6, the
//                papers' command), which keeps D_safe from what the sectors see
// normalized: each number in [-1, 1] instead (turn × π, step (a + 1)/2 × max_step, velocity
// × max_step/dt, point × sensing range).
#pragma once

#include <array>
#include <string>

#include "hunt/decision.h"
#include "hunt/world_spec.h"

namespace hunt::python {

enum class ActionMode { TurnStep, Velocity, IdealPoint };

// Throws std::invalid_argument naming the modes.
ActionMode action_mode_named(const std::string& name);

struct ActionBounds {
  std::array<float, 2> low{}, high{};
};

ActionBounds action_bounds(ActionMode mode, bool normalized, const AgentSpec& agent, double dt);

// The command of action (a0, a1) for `agent` (of the episode's world, with time step dt),
// its target (ideal_point) in the agent's own frame. The action is clipped into `bounds`
// first; it must be finite (the caller checks).
Command local_command(ActionMode mode, bool normalized, const ActionBounds& bounds, double a0,
                      double a1, const AgentSpec& agent, double dt);

}  // namespace hunt::python
