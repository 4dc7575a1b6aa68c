// check_world (include/hunt/check_world.h): every check on a world's content, in the order a
// world file is read (engine/world_checks.h). The texts are the ones world files' errors have
// always had: limits and derived numbers as printf's %g (fmt_general), the value at fault quoted
// last in its shortest form (a world file's reader quotes the file's spelling instead).
#include "hunt/check_world.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

#include "engine/convex_polygon.h"
#include "engine/did_you_mean.h"
#include "engine/key_path.h"
#include "engine/noise_model.h"
#include "engine/number_format.h"
#include "engine/text_rules.h"
#include "engine/world_checks.h"
#include "hunt/limits.h"
#include "hunt/registry.h"
#include "physics/uniform_grid.h"

namespace hunt {

namespace {

std::string g(double x) { return fmt_general(x); }
std::string num(double x) { return fmt_double(x); }
std::string whole(long long x) { return std::to_string(x); }

class Checks {
 public:
  std::vector<CheckedProblem> out;

  // A problem whose text ends by quoting `value` ("" for none); `after` defaults to `key`.
  void add(const std::string& key, const std::string& text, const std::string& value = "",
           const std::string& after = "", std::vector<std::string> also = {}) {
    out.push_back({{key, text + value, value, std::move(also)}, after.empty() ? key : after});
  }

  // x in [lo, hi], the range of the engine limit `limit`.
  bool limited(const std::string& key, double x, double lo, double hi, const std::string& limit,
               const std::string& after = "") {
    if (x >= lo && x <= hi) return true;
    add(key, "must be in [" + g(lo) + ", " + g(hi) + "] (engine limit " + limit + "), got ", num(x),
        after);
    return false;
  }
  bool positive(const std::string& key, double x, const std::string& after = "") {
    if (x > 0.0) return true;
    add(key, "must be > 0, got ", num(x), after);
    return false;
  }
  bool coordinate(const std::string& key, double x, const std::string& after) {
    return limited(key, x, -limits::kMaxCoordinate, limits::kMaxCoordinate, "kMaxCoordinate",
                   after);
  }
  // A radius, side or half wheel base: > 0, at least Box2D's contact skin, at most kMaxLength.
  bool size(const std::string& key, double x, const std::string& after = "") {
    if (!positive(key, x, after)) return false;
    if (x < limits::kMinSize) {
      add(key,
          "must be at least " + g(limits::kMinSize) +
              " (engine limit kMinSize, Box2D's contact skin), got ",
          num(x), after);
      return false;
    }
    return limited(key, x, limits::kMinSize, limits::kMaxLength, "kMaxLength", after);
  }
  // An angle held in radians, bounded in the file's degrees.
  bool angle(const std::string& key, double rad, const std::string& after = "") {
    if (std::abs(rad) <= deg2rad(limits::kMaxAngleDeg)) return true;
    add(key,
        "must be in [" + g(-limits::kMaxAngleDeg) + ", " + g(limits::kMaxAngleDeg) +
            "] (engine limit kMaxAngleDeg), got ",
        std::isfinite(rad) ? exact_degrees(rad) : num(rad), after);
    return false;
  }
  bool at_least(const std::string& key, long long x, long long lo, const std::string& after = "") {
    if (x >= lo) return true;
    add(key, "must be >= " + whole(lo) + ", got ", whole(x), after);
    return false;
  }
  bool vec2(const std::string& key, const Vec2& p) {
    const bool x = coordinate(key_path_index(key, 0), p.x(), key);
    const bool y = coordinate(key_path_index(key, 1), p.y(), key);
    return x && y;
  }
  // A list over its count limit: the heavier checks are left out.
  bool count(const std::string& key, size_t n, const std::string& of, size_t most,
             const std::string& limit) {
    if (n <= most) return true;
    add(key, whole(static_cast<long long>(n)) + " " + of + ", more than " +
                 whole(static_cast<long long>(most)) + " (engine limit " + limit + ")");
    return false;
  }
};

std::string bounds_text(const Bounds& b) {
  return "[" + g(b.xmin) + ", " + g(b.ymin) + ", " + g(b.xmax) + ", " + g(b.ymax) + "]";
}

const char* obstacle_kind(const Obstacle& o) {
  switch (o.kind) {
    case Obstacle::Kind::Box:
      return "box";
    case Obstacle::Kind::Circle:
      return "circle";
    case Obstacle::Kind::Polygon:
      return "polygon";
  }
  return "?";
}

// Its outline counter-clockwise, whichever way the spec holds it (a loaded world holds a box's
// corners and a polygon counter-clockwise; one built in code need not).
std::vector<Vec2> outline(const Obstacle& o) {
  if (o.kind == Obstacle::Kind::Box)
    return o.points.size() == 4 ? o.points : box_corners(o.center, o.size, o.angle);
  return counter_clockwise(o.points);
}

bool disc_overlaps(const Vec2& c, double r, const Obstacle& o, const std::vector<Vec2>& ccw) {
  if (o.kind == Obstacle::Kind::Circle) return (c - o.center).norm() < r + o.radius;
  return disc_overlaps_convex(c, r, ccw);
}

void check_polygon(Checks& c, const std::string& at, const std::vector<Vec2>& pts) {
  const std::string points = key_path_join(at, "points");
  if (pts.size() < 3 || pts.size() > 8) {
    c.add(points, "a polygon needs 3 to 8 points (Box2D's limit is 8), got " +
                      whole(static_cast<long long>(pts.size())));
    return;
  }
  for (size_t j = 0; j < pts.size(); ++j) c.vec2(key_path_index(points, j), pts[j]);
  PolygonDefect d = find_polygon_defect(pts);
  // Then as Box2D will see it: float32 vertices, its slop-based tolerances.
  const bool as_float = d.kind == PolygonDefect::Kind::None;
  const std::vector<Vec2> as_box2d = rounded_to_float(pts);
  double diameter = 0.0;
  for (const auto& a : as_box2d)
    for (const auto& b : as_box2d) diameter = std::max(diameter, (a - b).norm());
  const double min_offset =
      std::max(limits::kPolygonMinOffset, limits::kPolygonRelativeOffset * diameter);
  if (as_float) d = find_polygon_defect(as_box2d, limits::kPolygonMinEdge, min_offset);
  const std::string in_float =
      as_float ? " once its vertices are rounded to float32 as Box2D gets them (engine limit " +
                     std::string(d.kind == PolygonDefect::Kind::Duplicate
                                     ? "kPolygonMinEdge " + g(limits::kPolygonMinEdge)
                                     : "kPolygonMinOffset: at least " + g(min_offset) + " off") +
                     ")"
               : "";
  const std::string vertex = "points[" + std::to_string(d.vertex) + "]";
  const std::string edge = "points[" + std::to_string(d.other) + "]-points[" +
                           std::to_string((d.other + 1) % pts.size()) + "]";
  switch (d.kind) {
    case PolygonDefect::Kind::Duplicate:
      c.add(key_path_index(points, static_cast<size_t>(d.vertex)),
            "duplicate point: closer than " + g(kPolygonWeldDistance) + " to points[" +
                std::to_string(d.other) + "]" + in_float,
            "", at);
      break;
    case PolygonDefect::Kind::Collinear:
      c.add(points,
            "degenerate polygon: " + vertex + " lies on the line of edge " + edge +
                " (the polygon must be strictly convex)" + in_float,
            "", at);
      break;
    case PolygonDefect::Kind::NotConvex:
      c.add(points, "not a convex polygon: " + vertex + " lies outside edge " + edge + in_float, "",
            at);
      break;
    case PolygonDefect::Kind::None:
      break;
  }
}

// Obstacle k; true when it is fine (placement is tested against fine obstacles only).
bool check_obstacle(Checks& c, const Obstacle& o, size_t k) {
  const size_t before = c.out.size();
  const std::string at = key_path_index("obstacles", k);
  switch (o.kind) {
    case Obstacle::Kind::Box: {
      const std::string box = key_path_join(at, "box");
      c.vec2(key_path_join(box, "center"), o.center);
      const std::string size = key_path_join(box, "size");
      c.size(key_path_index(size, 0), o.size.x(), size);
      c.size(key_path_index(size, 1), o.size.y(), size);
      c.angle(key_path_join(box, "angle_deg"), o.angle);
      break;
    }
    case Obstacle::Kind::Circle: {
      const std::string circle = key_path_join(at, "circle");
      c.vec2(key_path_join(circle, "center"), o.center);
      c.size(key_path_join(circle, "radius"), o.radius);
      break;
    }
    case Obstacle::Kind::Polygon:
      check_polygon(c, key_path_join(at, "polygon"), o.points);
      break;
  }
  return c.out.size() == before;
}

void check_body(Checks& c, const AgentBody& a, const std::string& at) {
  const auto key = [&](const char* k) { return key_path_join(at, k); };
  c.size(key("radius"), a.radius);
  if (c.positive(key("max_step"), a.max_step))
    c.limited(key("max_step"), a.max_step, 0.0, limits::kMaxStepLength,
              "kMaxStepLength, Box2D's b2_maxTranslation");
  if (c.positive(key("sensing_range"), a.sensing_range))
    c.limited(key("sensing_range"), a.sensing_range, 0.0, limits::kMaxLength, "kMaxLength");
  // 0 is "none given" (a step agent's); a world file writes only positive values.
  if (!(std::isfinite(a.v_max) && a.v_max >= 0.0))
    c.add(key("v_max"), "must be >= 0 (0: none), got ", num(a.v_max));
  if (!(std::isfinite(a.b) && a.b >= 0.0))
    c.add(key("b"), "must be >= 0 (0: none), got ", num(a.b));
  else if (a.b > 0.0)
    c.size(key("b"), a.b);
}

// What the agent's kinematics needs of its body; dt is the world's, for the distance v_max
// covers in one tick.
void check_kinematics_needs(Checks& c, const AgentBody& a, const std::string& at, double dt) {
  const std::string k = to_string(a.kinematics);
  const std::string v_max = key_path_join(at, "v_max");
  if (a.kinematics != Kinematics::Step && !(a.v_max > 0.0))
    c.add(v_max, "kinematics '" + k + "' needs v_max > 0 (here or in robot_defaults)", "", at);
  if (a.kinematics == Kinematics::Differential && !(a.b > 0.0))
    c.add(key_path_join(at, "b"),
          "kinematics 'differential' needs b > 0, half the wheel base (here or in "
          "robot_defaults)",
          "", at);
  if (a.kinematics != Kinematics::Step && a.v_max * dt > limits::kMaxStepLength)
    c.add(v_max,
          "v_max " + g(a.v_max) + " x dt " + g(dt) + " = " + g(a.v_max * dt) + " per tick, over " +
              g(limits::kMaxStepLength) +
              " (engine limit kMaxStepLength, Box2D's b2_maxTranslation)",
          "", at);
}

void check_agent(Checks& c, const AgentSpec& a, const std::string& at) {
  const std::string pose = key_path_join(at, "pose");
  // y before x: the order in which a pose's errors have always come.
  c.coordinate(key_path_index(pose, 1), a.pose.p.y(), pose);
  c.coordinate(key_path_index(pose, 0), a.pose.p.x(), pose);
  c.angle(key_path_index(pose, 2), a.pose.heading, pose);
  check_body(c, a, at);
}

void check_param(Checks& c, const std::string& key, double x, const ParamInfo& p) {
  // At its default, a parameter is the strategy's own choice (registration checks it against
  // the parameter's range); the engine's limits bound what a world sets.
  if (x == p.default_value) return;
  if (p.type == ParamInfo::Type::Bool) {
    if (x != 0.0 && x != 1.0) c.add(key, "expected true or false, got ", num(x));
    return;
  }
  if (p.type == ParamInfo::Type::Integer && x != std::floor(x)) {
    c.add(key, "expected a whole number, got ", num(x));
    return;
  }
  const auto range = [&] {
    const bool has_lo = std::isfinite(p.lo), has_hi = std::isfinite(p.hi);
    if (has_lo && has_hi)
      return std::string("in ") + (p.lo_open ? "(" : "[") + g(p.lo) + ", " + g(p.hi) +
             (p.hi_open ? ")" : "]");
    if (has_lo) return (p.lo_open ? "> " : ">= ") + g(p.lo);
    return (p.hi_open ? "< " : "<= ") + g(p.hi);
  };
  const bool above = p.above(x);
  if (p.below(x) || above) {
    // A strategy whose range stops at an engine limit (Q at kMaxDirections) says so.
    const bool at_limit =
        above && p.type == ParamInfo::Type::Integer && p.hi == limits::kMaxDirections;
    c.add(key, "must be " + range() + (at_limit ? " (engine limit kMaxDirections)" : "") + ", got ",
          num(x));
    return;
  }
  // The engine's limits on top of the strategy's own range.
  if (p.name == NoiseModel::kSlipKey && x > limits::kMaxSlipSigma)
    c.add(key,
          "must be at most " + g(limits::kMaxSlipSigma) +
              " (engine limit kMaxSlipSigma: wheel travel 1 + N(0, sigma)), got ",
          num(x));
  else if (p.name == NoiseModel::kSenseKey && x > limits::kMaxSenseSigma)
    c.add(key,
          "must be at most " + g(limits::kMaxSenseSigma) + " (engine limit kMaxSenseSigma), got ",
          num(x));
  else if (p.type == ParamInfo::Type::Integer && std::abs(x) > limits::kMaxIntegerParam)
    c.add(key,
          "must be at most " + g(limits::kMaxIntegerParam) +
              " in magnitude (engine limit kMaxIntegerParam), got ",
          num(x));
  else if (std::abs(x) > limits::kMaxParamMagnitude)
    c.add(key,
          "must be at most " + g(limits::kMaxParamMagnitude) +
              " in magnitude (engine limit kMaxParamMagnitude), got ",
          num(x));
  else if (p.multiple_of > 0.0) {
    const double q = x / p.multiple_of;
    if (std::abs(q - std::round(q)) > 1e-9)
      c.add(key, "must be a multiple of " + g(p.multiple_of) + ", got ", num(x));
  }
}

// The loop reads the noise model from any team's parameters (engine/noise_model.h), so a world
// built in code may give them to a team that does not list them; a world file may set only the
// parameters its strategy lists.
const ParamInfo* noise_param(const std::string& name) {
  for (const auto& f : NoiseModel::table())
    if (f.info.name == name) return &f.info;
  return nullptr;
}

// A strategy and its parameters at `at` ("team", "evader"); its catalog entry when it is known.
// `fine`: its parameters passed.
const StrategyInfo* check_strategy(Checks& c, const StrategySpec& s, const std::string& at,
                                   StrategyInfo::Kind kind, const StrategyCatalog& catalog,
                                   bool& fine) {
  const std::string kind_name = kind == StrategyInfo::Kind::Team ? "team" : "evader";
  const StrategyInfo* info = catalog.find(kind, s.name);
  fine = false;
  if (const std::string p = strategy_name_problem(s.name); !info && !p.empty()) {
    c.add(key_path_join(at, "strategy"), p);
    return nullptr;
  }
  if (!info) {
    c.add(key_path_join(at, "strategy"),
          unknown_problem(s.name, catalog.names(kind), kind_name + " strategy", ""));
    return nullptr;
  }
  const size_t before = c.out.size();
  std::vector<std::string> names;
  for (const auto& p : info->params) names.push_back(p.name);
  const std::string params = key_path_join(at, "params");
  for (const auto& [name, x] : s.params) {
    const std::string key = key_path_join(params, name);
    if (const ParamInfo* p = info->param(name))
      check_param(c, key, x, *p);
    else if (const ParamInfo* noise =
                 kind == StrategyInfo::Kind::Team ? noise_param(name) : nullptr)
      check_param(c, key, x, *noise);
    else
      c.add(key, unknown_problem(name, names, "parameter",
                                 " of " + kind_name + " strategy '" + s.name + "'"));
  }
  fine = c.out.size() == before;
  return info;
}

std::string kinematics_list(const StrategyInfo& info) {
  std::vector<std::string> names;
  for (Kinematics k : info.kinematics) names.push_back(to_string(k));
  return join_names(names);
}

bool drives(const StrategyInfo& info, Kinematics k) {
  return std::find(info.kinematics.begin(), info.kinematics.end(), k) != info.kinematics.end();
}

void check_team_fits(Checks& c, const StrategyInfo& info, const WorldSpec& w) {
  const int n = static_cast<int>(w.robots.size());
  const std::string who = "team strategy '" + info.name + "'";
  if (n < info.min_robots)
    c.add("robots",
          who + " needs at least " + std::to_string(info.min_robots) + " robots, got " +
              std::to_string(n),
          "", "team");
  if (n > info.max_robots)
    c.add("robots",
          who + " drives at most " + std::to_string(info.max_robots) + " robot" +
              (info.max_robots == 1 ? "" : "s") + ", got " + std::to_string(n),
          "", "team");
  for (size_t i = 0; i < w.robots.size(); ++i) {
    const Kinematics k = w.robots[i].kinematics;
    if (drives(info, k)) continue;
    c.add(key_path_join(key_path_index("robots", i), "kinematics"),
          "kinematics '" + std::string(to_string(k)) + "' is not supported by " + who +
              " (it drives: " + kinematics_list(info) + ")",
          "", "team");
  }
}

// Where the agents and the fine obstacles are, for the placement checks: a uniform grid (the
// engine's broad phase, physics/uniform_grid.h), so that a world of many robots is checked in
// about linear time rather than pair by pair. Each query yields, in ascending order, a superset
// of what overlaps the disc (the grid yields every box meeting the disc's square), and the
// callers test those as the pairwise loops would test all, so the problems are the same, in the
// same order. A world whose discs or query are out of the engine's ranges (already a problem
// of its values, where the grid's arithmetic would not hold) is searched pair by pair.
class Placement {
 public:
  Placement(const WorldSpec& w, const std::vector<const AgentSpec*>& agents,
            const std::vector<bool>& fine_obstacle, const std::vector<std::vector<Vec2>>& outlines)
      : n_obstacles_(w.obstacles.size()), n_agents_(agents.size()) {
    std::vector<physics::Box> boxes;
    for (size_t k = 0; k < w.obstacles.size(); ++k) {
      if (!fine_obstacle[k]) continue;
      const Obstacle& o = w.obstacles[k];
      physics::Box b;
      if (o.kind == Obstacle::Kind::Circle) {
        b = {o.center.x() - o.radius, o.center.y() - o.radius, o.center.x() + o.radius,
             o.center.y() + o.radius};
      } else {
        const std::vector<Vec2>& pts = outlines[k];
        b = {pts[0].x(), pts[0].y(), pts[0].x(), pts[0].y()};
        for (const Vec2& p : pts)
          b = {std::min(b.x0, p.x()), std::min(b.y0, p.y()), std::max(b.x1, p.x()),
               std::max(b.y1, p.y())};
      }
      boxes.push_back(b);
      obstacle_of_.push_back(static_cast<int>(k));
    }
    std::vector<Vec2> centres;
    std::vector<double> radii;
    double cell = 0.0;
    for (const AgentSpec* a : agents) {
      if (!in_range(a->pose.p, a->radius)) grid_ = false;
      centres.push_back(a->pose.p);
      radii.push_back(a->radius);
      cell = std::max(cell, 4.0 * a->radius);
    }
    if (!grid_) return;
    index_.build_static(boxes, cell);
    index_.build_agents(centres, radii);
  }

  // The fine obstacles that may overlap the disc (all obstacles, to be filtered by the caller,
  // when searched pair by pair).
  const std::vector<int>& obstacles_near(const Vec2& c, double r) const {
    out_.clear();
    if (!grid_ || !in_range(c, r)) {
      for (size_t k = 0; k < n_obstacles_; ++k) out_.push_back(static_cast<int>(k));
      return out_;
    }
    near(c, r);
    for (int s : statics_) out_.push_back(obstacle_of_[static_cast<size_t>(s)]);
    std::sort(out_.begin(), out_.end());
    return out_;
  }
  // The agents below `below` that may overlap the disc.
  const std::vector<int>& agents_near(const Vec2& c, double r, size_t below) const {
    out_.clear();
    if (!grid_ || !in_range(c, r)) {
      for (size_t j = 0; j < std::min(below, n_agents_); ++j) out_.push_back(static_cast<int>(j));
      return out_;
    }
    near(c, r);
    for (int j : agents_)
      if (static_cast<size_t>(j) < below) out_.push_back(j);
    std::sort(out_.begin(), out_.end());
    return out_;
  }

 private:
  static bool in_range(const Vec2& c, double r) {
    return std::abs(c.x()) <= limits::kMaxCoordinate && std::abs(c.y()) <= limits::kMaxCoordinate &&
           r > 0.0 && r <= limits::kMaxLength;
  }
  void near(const Vec2& c, double r) const {
    agents_.clear();
    statics_.clear();
    index_.query(physics::UniformGrid::square(c, r), -1, agents_, statics_);
  }
  size_t n_obstacles_, n_agents_;
  bool grid_ = true;
  physics::UniformGrid index_;
  std::vector<int> obstacle_of_;  // the obstacle of each of the grid's statics
  mutable std::vector<int> agents_, statics_, out_;
};

// Every agent's disc inside the bounds, clear of the (fine) obstacles and of the other agents.
void check_placement(Checks& c, const WorldSpec& w, const std::vector<const AgentSpec*>& agents,
                     const Placement& index, const std::vector<bool>& fine_obstacle,
                     const std::vector<std::vector<Vec2>>& outlines) {
  const auto name = [&](size_t i) {
    return i < w.robots.size() ? "robot " + std::to_string(agents[i]->id) : "the evader";
  };
  for (size_t i = 0; i < agents.size(); ++i) {
    const AgentSpec& a = *agents[i];
    const std::string at =
        i < w.robots.size() ? key_path_join(key_path_index("robots", i), "pose") : "evader.pose";
    if (w.bounds && !w.bounds->contains(a.pose.p, a.radius))
      c.add(at,
            name(i) + " is outside the bounds " + bounds_text(*w.bounds) + " (its disc of radius " +
                g(a.radius) + " must lie inside)",
            "", "team");
    for (int ki : index.obstacles_near(a.pose.p, a.radius)) {
      const size_t k = static_cast<size_t>(ki);
      if (fine_obstacle[k] && disc_overlaps(a.pose.p, a.radius, w.obstacles[k], outlines[k]))
        c.add(at,
              name(i) + " overlaps obstacles[" + std::to_string(k) + "] (" +
                  obstacle_kind(w.obstacles[k]) + ")",
              "", "team");
    }
    for (int ji : index.agents_near(a.pose.p, a.radius, i)) {
      const size_t j = static_cast<size_t>(ji);
      const double d = (a.pose.p - agents[j]->pose.p).norm();
      if (d < a.radius + agents[j]->radius)
        c.add(at,
              name(i) + " overlaps " + name(j) + ": centres " + g(d) + " apart, radii sum to " +
                  g(a.radius + agents[j]->radius),
              "", "team");
    }
  }
}

void check_event(Checks& c, const WorldSpec& w, const Event& e, size_t k, bool pairwise,
                 const Placement* index, const std::unordered_map<int, size_t>& robot_ids,
                 const std::vector<bool>& fine_obstacle,
                 const std::vector<std::vector<Vec2>>& outlines) {
  const std::string at = key_path_index("events", k);
  c.at_least(key_path_join(at, "at"), e.at, 1);
  if (e.kind == Event::Kind::Fail) {
    if (pairwise && !robot_ids.count(e.robot))
      c.add(key_path_join(at, "fail"), "no robot has id ", whole(e.robot));
    return;
  }
  const std::string tp = key_path_join(at, "teleport_evader");
  c.vec2(tp, e.position);
  if (!pairwise) return;
  const double r = w.evader.radius;
  if (w.bounds && !w.bounds->contains(e.position, r))
    c.add(tp, "teleport target is outside the bounds " + bounds_text(*w.bounds) +
                  " (the evader's disc of radius " + g(r) + " must lie inside)");
  for (int ji : index->obstacles_near(e.position, r)) {
    const size_t j = static_cast<size_t>(ji);
    if (fine_obstacle[j] && disc_overlaps(e.position, r, w.obstacles[j], outlines[j]))
      c.add(tp, "teleport target overlaps obstacles[" + std::to_string(j) + "] (" +
                    obstacle_kind(w.obstacles[j]) + ")");
  }
  // Robots are known only where they start; a target on a start is onto a robot.
  for (int ji : index->agents_near(e.position, r, w.robots.size())) {
    const AgentSpec& robot = w.robots[static_cast<size_t>(ji)];
    const double d = (e.position - robot.pose.p).norm();
    if (d < r + robot.radius)
      c.add(tp, "teleport target overlaps robot " + std::to_string(robot.id) +
                    " (at its initial pose): centres " + g(d) + " apart, radii sum to " +
                    g(r + robot.radius));
  }
}

}  // namespace

std::vector<CheckedProblem> body_problems(const AgentBody& body, const std::string& at) {
  Checks c;
  check_body(c, body, at);
  return c.out;
}

std::vector<CheckedProblem> world_problems(const WorldSpec& w, const StrategyCatalog& catalog,
                                           const WorldCheckOptions& options) {
  Checks c;
  // The header.
  if (const std::string p = name_problem(w.name); !p.empty()) c.add("name", p);
  if (const std::string p = text_problem(w.description, true); !p.empty())
    c.add("description", "the description " + p);
  if (const std::string p = text_problem(w.narrative, false); !p.empty())
    c.add("narrative", "the narrative's name " + p);
  if (c.at_least("max_steps", w.max_steps, 1) && w.max_steps > limits::kMaxSteps)
    c.add(
        "max_steps",
        "must be at most " + std::to_string(limits::kMaxSteps) + " (engine limit kMaxSteps), got ",
        whole(w.max_steps));
  if (c.positive("dt", w.dt))
    c.limited("dt", w.dt, limits::kMinDt, limits::kMaxDt, "kMinDt..kMaxDt");
  if (w.sensor_model == SensorModel::Rays &&
      !(w.rays_per_sector >= 1 && w.rays_per_sector <= limits::kMaxRays))
    c.add("sensor.rays", "must be in [1, " + std::to_string(limits::kMaxRays) + "], got ",
          whole(w.rays_per_sector));
  if (w.bounds) {
    const Bounds& b = *w.bounds;
    const double xs[4] = {b.xmin, b.ymin, b.xmax, b.ymax};
    for (size_t i = 0; i < 4; ++i) c.coordinate(key_path_index("bounds", i), xs[i], "bounds");
    if (!(b.xmin < b.xmax)) c.add("bounds", "xmin must be < xmax, got " + bounds_text(b));
    if (!(b.ymin < b.ymax)) c.add("bounds", "ymin must be < ymax, got " + bounds_text(b));
  }

  // The pairwise checks (placement, ids, teleport targets) only within the engine's counts.
  bool pairwise =
      c.count("obstacles", w.obstacles.size(), "obstacles", limits::kMaxObstacles, "kMaxObstacles");
  std::vector<bool> fine_obstacle;
  std::vector<std::vector<Vec2>> outlines;
  for (size_t k = 0; k < w.obstacles.size(); ++k) {
    fine_obstacle.push_back(check_obstacle(c, w.obstacles[k], k));
    outlines.push_back(fine_obstacle.back() ? outline(w.obstacles[k]) : std::vector<Vec2>{});
  }

  pairwise =
      c.count("robots", w.robots.size(), "robots", limits::kMaxRobots, "kMaxRobots") && pairwise;
  if (w.robots.empty()) c.add("robots", "the team needs at least one robot");
  std::unordered_map<int, size_t> robot_ids;  // id → the first robots[] index with it
  for (size_t i = 0; i < w.robots.size(); ++i) {
    const AgentSpec& a = w.robots[i];
    const std::string at = key_path_index("robots", i);
    if (a.id < 1)
      c.add(key_path_join(at, "id"), "robot ids must be positive integers, got ", whole(a.id));
    check_agent(c, a, at);
    if (a.fail_at) c.at_least(key_path_join(at, "fail_at"), *a.fail_at, 1);
    check_kinematics_needs(c, a, at, w.dt);
    if (pairwise) {
      const auto [it, fresh] = robot_ids.emplace(a.id, i);
      if (!fresh)
        c.add(key_path_join(at, "id"),
              "duplicate robot id " + std::to_string(a.id) + " (also robots[" +
                  std::to_string(it->second) + "])",
              "", at);
    }
  }
  check_agent(c, w.evader, "evader");
  check_kinematics_needs(c, w.evader, "evader", w.dt);

  bool evader_fine = false, team_fine = false;
  const StrategyInfo* evader =
      options.evader_strategy ? check_strategy(c, w.evader_strategy, "evader",
                                               StrategyInfo::Kind::Evader, catalog, evader_fine)
                              : nullptr;
  const StrategyInfo* team =
      options.team_strategy
          ? check_strategy(c, w.team, "team", StrategyInfo::Kind::Team, catalog, team_fine)
          : nullptr;

  // What spans the agents and the strategies, read once the team is.
  if (team) check_team_fits(c, *team, w);
  if (evader && !drives(*evader, w.evader.kinematics))
    c.add("evader.kinematics",
          "kinematics '" + std::string(to_string(w.evader.kinematics)) +
              "' is not supported by evader strategy '" + evader->name +
              "' (it drives: " + kinematics_list(*evader) + ")",
          "", "team");
  for (const auto& [info, fine] : {std::pair{team, team_fine}, std::pair{evader, evader_fine}})
    if (info && fine && info->check)
      for (Problem& p : info->check(w)) c.out.push_back({std::move(p), "team"});
  std::optional<Placement> index;
  if (pairwise) {
    std::vector<const AgentSpec*> agents;
    for (const auto& r : w.robots) agents.push_back(&r);
    agents.push_back(&w.evader);
    index.emplace(w, agents, fine_obstacle, outlines);
    check_placement(c, w, agents, *index, fine_obstacle, outlines);
  }

  const bool events =
      c.count("events", w.events.size(), "events", limits::kMaxEvents, "kMaxEvents");
  for (size_t k = 0; k < w.events.size(); ++k)
    check_event(c, w, w.events[k], k, pairwise && events, index ? &*index : nullptr, robot_ids,
                fine_obstacle, outlines);
  return c.out;
}

std::vector<Problem> check_world(const WorldSpec& spec, const StrategyCatalog& catalog) {
  std::vector<Problem> out;
  for (CheckedProblem& p : world_problems(spec, catalog)) out.push_back(std::move(p.problem));
  return out;
}

std::vector<Problem> check_world(const WorldSpec& spec) {
  return check_world(spec, strategy_catalog());
}

}  // namespace hunt
