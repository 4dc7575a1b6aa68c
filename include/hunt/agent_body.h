// An agent's physics: its disc, how far it moves per tick, how far it senses, and how it is
// driven. One struct, with the defaults written once, held by everything that carries an
// agent's physics (AgentSpec; the views RobotObs, LocalView, EvaderView; a recorded scene's
// SceneAgent), so it is copied whole, never field by field. It holds no position: a view that
// holds it still knows nothing of the world's frame.
#pragma once

namespace hunt {

enum class Kinematics { Step, Omni, Differential };
// Step: the hunting papers' agent, which turns by β and moves at most max_step per tick.
// Omni: the DDR paper's evader, velocity (u1, u2) with u1 <= v_max.
// Differential: the DDR paper's robot, controls (u3, u4) inside the rhombus of eq. 14.

const char* to_string(Kinematics k);

struct AgentBody {
  double radius = 0.2;         // the disc (bcsla Table I: r)
  double max_step = 0.1;       // length per tick, Step kinematics (bcsla Table I: v_max · 1 tick)
  double sensing_range = 3.0;  // s_max (bcsla Table I)
  Kinematics kinematics = Kinematics::Step;
  double v_max = 0.0;  // Omni / Differential: speed bound (length / second); 0 = none given
  double b = 0.0;      // Differential: half the wheel base; 0 = none given

  bool operator==(const AgentBody&) const = default;
  // The body of a struct that holds one (AgentSpec, the views): `view.body() = spec.body()`.
  AgentBody& body() { return *this; }
  const AgentBody& body() const { return *this; }
};

}  // namespace hunt
