#include "python/src/decisions.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <optional>
#include <vector>

#include "recording/trace_budget.h"

namespace py = pybind11;

namespace hunt::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// At most this many circles and lines a tick: a picture's worth, and a bound on what frames
// and the trace's debug rows hold per tick.
constexpr size_t kMaxShapes = 256;

[[noreturn]] void fail(const DecisionRules& r, const std::string& what) {
  throw py::value_error(r.who + ": decide(): " + what);
}

enum class Kind { Position, Direction, Motion, Controls };

Kind kind_of(const py::handle& obj, const DecisionRules& r) {
  const py::object k = py::getattr(obj, "kind", py::str("position"));
  if (!py::isinstance<py::str>(k)) fail(r, "kind must be a string");
  const std::string s = k.cast<std::string>();
  if (s == "position") return Kind::Position;
  if (s == "direction") return Kind::Direction;
  if (s == "motion") return Kind::Motion;
  if (s == "controls") return Kind::Controls;
  fail(r, "kind '" + s + "': expected position, direction, motion or controls");
}

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Position:
      return "position";
    case Kind::Direction:
      return "direction";
    case Kind::Motion:
      return "motion";
    case Kind::Controls:
      return "controls";
  }
  return "?";
}

// A command of `kind` from a target row (and a step for directions); the row is finite.
Command command_of(Kind kind, double x, double y, double step, Kinematics kin,
                   const std::string& robot, const DecisionRules& r) {
  const bool step_robot = kin == Kinematics::Step;
  if ((kind == Kind::Controls) == step_robot)
    fail(r, robot + ": a " + std::string(kind_name(kind)) + " command for a " + to_string(kin) +
                " agent (step agents take position, direction or motion; omni and "
                "differential agents take controls)");
  switch (kind) {
    case Kind::Position:
      return Command::position(Vec2(x, y));
    case Kind::Direction:
      return Command::direction(Vec2(x, y), step);
    case Kind::Motion:
      if (y < 0) fail(r, robot + ": a motion's step (its second value) must be >= 0");
      return Command::turn_and_step(x, y);
    case Kind::Controls:
      return Command::controls(x, y);
  }
  return Command::stay();
}

// n×cols of finite-or-NaN doubles, or nullopt for None.
std::optional<Array> rows(const py::handle& obj, py::ssize_t n, py::ssize_t cols,
                          const std::string& field, const DecisionRules& r) {
  if (obj.is_none()) return std::nullopt;
  Array a;
  try {
    a = Array::ensure(obj);
  } catch (const py::error_already_set&) {
  }
  if (!a) fail(r, field + ": expected an array of numbers");
  const bool ok = cols == 0 ? (a.ndim() == 1 && a.shape(0) == n)
                            : (a.ndim() == 2 && a.shape(0) == n && a.shape(1) == cols) ||
                                  (n == 0 && a.size() == 0);
  if (!ok)
    fail(r, field + ": expected shape (" + std::to_string(n) +
                (cols ? ", " + std::to_string(cols) : std::string(",")) +
                "): one row per robot of the view");
  return a;
}

bool finite2(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

std::string text_of(const py::handle& obj, const std::string& field, const DecisionRules& r) {
  if (!py::isinstance<py::str>(obj)) fail(r, field + ": expected a string");
  return obj.cast<std::string>();
}

std::string state_of(const py::handle& obj, const std::string& field, const DecisionRules& r) {
  if (obj.is_none()) return r.default_state;
  const std::string s = text_of(obj, field, r);
  if (const std::string p = state_name_problem(s); !p.empty()) fail(r, field + ": " + p);
  return s;
}

std::string label_of(const py::handle& obj, const std::string& field, const DecisionRules& r) {
  const std::string s = text_of(obj, field, r);
  if (s.size() > static_cast<size_t>(kMaxStateChars))
    fail(r, field + ": a label is at most " + std::to_string(kMaxStateChars) + " bytes");
  for (const unsigned char c : s)
    if (c < 0x20 || c == 0x7f) fail(r, field + ": a label holds no control character");
  return s;
}

std::vector<double> numbers(const py::handle& obj, size_t lo, size_t hi, const std::string& field,
                            const DecisionRules& r) {
  std::vector<double> v;
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj))
    fail(r, field + ": expected a tuple");
  const py::sequence s = py::reinterpret_borrow<py::sequence>(obj);
  if (s.size() < lo || s.size() > hi)
    fail(r, field + ": expected " + std::to_string(lo) + " numbers" +
                (hi > lo ? " and a label" : std::string()));
  for (size_t i = 0; i < std::min<size_t>(s.size(), lo); ++i) {
    double x = 0;
    try {
      x = s[i].cast<double>();
    } catch (const py::cast_error&) {
      fail(r, field + ": item " + std::to_string(i) + " is not a number");
    }
    if (!std::isfinite(x)) fail(r, field + ": item " + std::to_string(i) + " is not finite");
    v.push_back(x);
  }
  return v;
}

std::vector<double> extras(const py::handle& obj, size_t k, const std::string& field,
                           const DecisionRules& r) {
  std::vector<double> v;
  if (obj.is_none()) return v;
  Array a;
  try {
    a = Array::ensure(obj);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 1 || static_cast<size_t>(a.shape(0)) != k)
    fail(r, field + ": expected " + std::to_string(k) +
                " numbers (one per column of extra_columns())");
  v.assign(a.data(), a.data() + k);
  return v;
}

void shapes(const py::handle& obj, TeamDecision& d, const DecisionRules& r) {
  const py::object circles = py::getattr(obj, "circles", py::tuple());
  const py::object lines = py::getattr(obj, "lines", py::tuple());
  for (const auto& [what, list] : {std::pair{"circles", circles}, std::pair{"lines", lines}}) {
    if (!py::isinstance<py::sequence>(list) || py::isinstance<py::str>(list))
      fail(r, std::string(what) + ": expected a list of tuples");
  }
  if (py::len(circles) + py::len(lines) > kMaxShapes)
    fail(r, "at most " + std::to_string(kMaxShapes) + " circles and lines a tick");
  size_t i = 0;
  for (const py::handle c : circles) {
    const std::string f = "circles[" + std::to_string(i++) + "]";
    const std::vector<double> v = numbers(c, 3, 4, f + " (x, y, radius[, label])", r);
    if (v[2] < 0) fail(r, f + ": the radius must be >= 0");
    DebugCircle dc{Vec2(v[0], v[1]), v[2], ""};
    if (py::len(c) == 4) dc.label = label_of(py::reinterpret_borrow<py::sequence>(c)[3], f, r);
    d.circles.push_back(std::move(dc));
  }
  i = 0;
  for (const py::handle l : lines) {
    const std::string f = "lines[" + std::to_string(i++) + "]";
    const std::vector<double> v = numbers(l, 4, 5, f + " (x1, y1, x2, y2[, label])", r);
    DebugLine dl{Vec2(v[0], v[1]), Vec2(v[2], v[3]), ""};
    if (py::len(l) == 5) dl.label = label_of(py::reinterpret_borrow<py::sequence>(l)[4], f, r);
    d.lines.push_back(std::move(dl));
  }
}

Outcome end_of(const py::handle& obj, const DecisionRules& r) {
  const py::object e = py::getattr(obj, "end", py::none());
  if (e.is_none()) return Outcome::Running;
  const std::string s = text_of(e, "end", r);
  if (s == "goal_reached") return Outcome::GoalReached;
  if (s == "escaped") return Outcome::Escaped;
  fail(r, "end '" + s +
              "': a strategy may end an episode as goal_reached or escaped (capture is "
              "the evader's test)");
}

}  // namespace

std::string state_name_problem(const std::string& name) {
  if (name.empty()) return "a state name is not empty";
  if (name.size() > static_cast<size_t>(kMaxStateChars))
    return "'" + name + "': a state name is at most " + std::to_string(kMaxStateChars) + " bytes";
  for (const unsigned char c : name)
    if (c < 0x20 || c == 0x7f || c == ',' || c == '"')
      return "'" + name + "': a state name holds no comma, quote or control character";
  return "";
}

TeamDecision team_decision(const py::handle& out, const TeamView& view, const DecisionRules& r) {
  const auto n = static_cast<py::ssize_t>(view.robots.size());
  const bool full = py::hasattr(out, "targets");
  const py::object targets =
      full ? py::object(out.attr("targets")) : py::reinterpret_borrow<py::object>(out);
  const Kind kind = full ? kind_of(out, r) : Kind::Position;
  std::optional<Array> t = rows(targets, n, 2, "targets", r);
  if (!t) fail(r, "targets: expected an array of shape (" + std::to_string(n) + ", 2)");
  std::optional<Array> steps, ideal, extra;
  py::object states = py::none();
  TeamDecision d;
  if (full) {
    steps = rows(py::getattr(out, "steps", py::none()), n, 0, "steps", r);
    if (steps && kind != Kind::Direction) fail(r, "steps: only a direction decision has steps");
    ideal = rows(py::getattr(out, "ideal", py::none()), n, 2, "ideal", r);
    const py::object ex = py::getattr(out, "extra", py::none());
    if (!ex.is_none() && r.extra_columns == 0)
      fail(r, "extra: the strategy declares no extra_columns()");
    extra = rows(ex, n, static_cast<py::ssize_t>(r.extra_columns), "extra", r);
    states = py::getattr(out, "states", py::none());
    if (!states.is_none()) {
      if (!py::isinstance<py::sequence>(states) || py::isinstance<py::str>(states) ||
          static_cast<py::ssize_t>(py::len(states)) != n)
        fail(r, "states: expected " + std::to_string(n) + " names, one per robot of the view");
    }
    const py::object ts = py::getattr(out, "team_state", py::str(""));
    d.team_state = text_of(ts, "team_state", r);
    if (!d.team_state.empty())
      if (const std::string p = state_name_problem(d.team_state); !p.empty())
        fail(r, "team_state: " + p);
    const py::object leader = py::getattr(out, "leader", py::int_(0));
    try {
      d.leader = leader.is_none() ? 0 : leader.cast<int>();
    } catch (const py::cast_error&) {
      fail(r, "leader: expected a robot id (0: none)");
    }
    if (d.leader != 0 && !std::any_of(view.robots.begin(), view.robots.end(),
                                      [&](const RobotObs& o) { return o.id == d.leader; }))
      fail(r, "leader " + std::to_string(d.leader) + ": not a robot of the view");
    shapes(out, d, r);
    d.end = end_of(out, r);
  }
  const auto tu = t->unchecked<2>();
  d.robots.reserve(view.robots.size());
  for (py::ssize_t i = 0; i < n; ++i) {
    const RobotObs& o = view.robots[i];
    const std::string robot = "row " + std::to_string(i) + " (robot " + std::to_string(o.id) + ")";
    AgentDecision a;
    a.id = o.id;
    a.state = states.is_none() ? r.default_state
                               : state_of(py::reinterpret_borrow<py::sequence>(states)[i],
                                          "states[" + std::to_string(i) + "]", r);
    const double x = tu(i, 0), y = tu(i, 1);
    if (std::isinf(x) || std::isinf(y))
      fail(r, "targets " + robot + " is infinite: give a finite row, or NaN to stay");
    if (std::isnan(x) || std::isnan(y)) {
      a.command = Command::stay();
    } else {
      double step = -1.0;
      if (steps) {
        step = steps->unchecked<1>()(i);
        if (!(step >= 0) || !std::isfinite(step))
          fail(r, "steps " + robot + ": a step is a finite number >= 0");
      }
      a.command = command_of(kind, x, y, step, o.kinematics, robot, r);
      if (kind == Kind::Position) a.ideal = Vec2(x, y);
    }
    if (ideal) {
      const auto iu = ideal->unchecked<2>();
      if (finite2(iu(i, 0), iu(i, 1)))
        a.ideal = Vec2(iu(i, 0), iu(i, 1));
      else
        a.ideal.reset();  // NaN: no ideal point drawn for this robot
    }
    if (extra) {
      const auto eu = extra->unchecked<2>();
      for (size_t c = 0; c < r.extra_columns; ++c) a.extra.push_back(eu(i, c));
    }
    d.robots.push_back(std::move(a));
  }
  return d;
}

namespace {

// A single agent's command from hunt.RobotDecision / hunt.EvaderDecision (target None: stay).
Command single_command(const py::handle& out, Kinematics kin, const DecisionRules& r,
                       std::optional<Vec2>* target) {
  const py::object t = py::getattr(out, "target", py::none());
  if (t.is_none()) return Command::stay();
  const Kind kind = kind_of(out, r);
  const std::vector<double> v = numbers(t, 2, 2, "target", r);
  double step = -1.0;
  const py::object s = py::getattr(out, "step", py::none());
  if (!s.is_none()) {
    if (kind != Kind::Direction) fail(r, "step: only a direction decision has a step");
    try {
      step = s.cast<double>();
    } catch (const py::cast_error&) {
      fail(r, "step: expected a number");
    }
    if (!(step >= 0) || !std::isfinite(step)) fail(r, "step: a finite number >= 0");
  }
  if (kind == Kind::Position) *target = Vec2(v[0], v[1]);
  return command_of(kind, v[0], v[1], step, kin, "the agent", r);
}

void require_type(const py::handle& out, const char* type, const DecisionRules& r) {
  if (!py::hasattr(out, "target"))
    fail(r, std::string("expected a hunt.") + type + ", got " +
                std::string(py::str(py::type::handle_of(out).attr("__name__"))));
}

}  // namespace

AgentDecision robot_decision(const py::handle& out, const LocalView& view, Kinematics kin,
                             const DecisionRules& r) {
  require_type(out, "RobotDecision", r);
  AgentDecision a;
  a.id = view.self;
  std::optional<Vec2> target;
  a.command = single_command(out, kin, r, &target);
  a.state = state_of(py::getattr(out, "state", py::none()), "state", r);
  a.ideal = target;
  const py::object ideal = py::getattr(out, "ideal", py::none());
  if (!ideal.is_none()) {
    const std::vector<double> v = numbers(ideal, 2, 2, "ideal", r);
    a.ideal = Vec2(v[0], v[1]);
  }
  a.extra = extras(py::getattr(out, "extra", py::none()), r.extra_columns, "extra", r);
  return a;
}

EvaderDecision evader_decision(const py::handle& out, const EvaderView& view,
                               const DecisionRules& r) {
  require_type(out, "EvaderDecision", r);
  EvaderDecision e;
  std::optional<Vec2> target;
  e.command = single_command(out, view.kinematics, r, &target);
  // The loop reads an evader's position and direction targets in its own frame.
  const PolarFrame frame = PolarFrame::of_pose(view.pose);
  if (e.command.kind == Command::Kind::Position)
    e.command.target = frame.to_local(e.command.target);
  else if (e.command.kind == Command::Kind::Direction)
    e.command.target = rotate(e.command.target, -view.pose.heading);
  e.state = state_of(py::getattr(out, "state", py::none()), "state", r);
  const py::object dirs = py::getattr(out, "directions", py::tuple());
  if (!dirs.is_none()) {
    Array a;
    try {
      a = Array::ensure(dirs);
    } catch (const py::error_already_set&) {
    }
    if (!a || a.ndim() != 1) fail(r, "directions: expected a list of world angles (radians)");
    if (static_cast<size_t>(a.shape(0)) > kMaxShapes)
      fail(r, "directions: at most " + std::to_string(kMaxShapes));
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
      if (!std::isfinite(a.data()[i])) fail(r, "directions: every angle is finite");
      e.directions.push_back(a.data()[i]);
    }
  }
  e.extra = extras(py::getattr(out, "extra", py::none()), r.extra_columns, "extra", r);
  return e;
}

}  // namespace hunt::python
