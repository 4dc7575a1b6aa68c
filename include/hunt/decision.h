// What strategies return: a command per agent, plus debug facts for drawing and the trace.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hunt/geometry.h"
#include "hunt/motion.h"

namespace hunt {

struct Command {
  enum class Kind {
    Stay,       // do not move, keep the heading
    Position,   // go toward `target` (an ideal position) through direction optimization
    Direction,  // go along `target` (an ideal direction, any length) through direction optimization
    Motion,     // already decided: turn motion.beta, move motion.step (no optimization)
    Controls,   // kinematic controls: Differential (c1 = u3, c2 = u4); Omni (c1 = u1, c2 = u2)
  };
  Kind kind = Kind::Stay;
  // Position / Direction: world frame for team strategies, the robot's own frame for
  // local strategies (the loop converts).
  Vec2 target = Vec2::Zero();
  double step = -1.0;  // Direction: requested step length (< 0: max_step)
  hunt::Motion motion;
  double c1 = 0.0, c2 = 0.0;

  static Command stay() { return {}; }
  static Command position(const Vec2& p) {
    Command c;
    c.kind = Kind::Position;
    c.target = p;
    return c;
  }
  static Command direction(const Vec2& d, double step = -1.0) {
    Command c;
    c.kind = Kind::Direction;
    c.target = d;
    c.step = step;
    return c;
  }
  static Command turn_and_step(double beta, double step, bool feasible = true) {
    Command c;
    c.kind = Kind::Motion;
    c.motion = {beta, step, feasible};
    return c;
  }
  static Command controls(double a, double b) {
    Command c;
    c.kind = Kind::Controls;
    c.c1 = a;
    c.c2 = b;
    return c;
  }
};

// A circle to draw (besieging circle r_s, catch circle r_c, zones). World frame.
struct DebugCircle {
  Vec2 center = Vec2::Zero();
  double radius = 0.0;
  std::string label;
};

// A segment to draw (a bearing, a pairing, a planned path's leg). World frame.
struct DebugLine {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
  std::string label;
};

struct AgentDecision {
  int id = 0;
  Command command;
  std::string state;          // the paper's state name (trace.csv `state`)
  std::optional<Vec2> ideal;  // ideal position (world frame) for trace and drawing
  std::vector<double> extra;  // values for the strategy's extra trace columns
};

enum class Outcome { Running, Captured, Timeout, GoalReached, Escaped };
const char* to_string(Outcome o);

struct TeamDecision {
  std::vector<AgentDecision> robots;  // one per normal robot, any order
  std::string team_state;             // group state (BCSLA); "" when per-robot
  int leader = 0;                     // 0: none
  std::vector<DebugCircle> circles;
  std::vector<DebugLine> lines;
  // A strategy may end the episode (ddr: goal_reached / escaped).
  Outcome end = Outcome::Running;
};

struct EvaderDecision {
  Command command;
  std::string state;               // e.g. "flee", "turn", "random", "static"
  std::vector<double> directions;  // feasible candidate directions (world frame) for drawing
  std::vector<double> extra;
};

}  // namespace hunt
