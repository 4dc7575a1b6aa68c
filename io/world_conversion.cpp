#include "io/world_conversion.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <optional>

#include "engine/convex_polygon.h"
#include "engine/simulation.h"
#include "hunt/limits.h"
#include "io/map_reader.h"
#include "io/scalar_reader.h"

namespace hunt {

namespace {

std::string range_text(const ParamInfo& p) {
  const bool has_lo = std::isfinite(p.lo), has_hi = std::isfinite(p.hi);
  if (has_lo && has_hi)
    return std::string("in ") + (p.lo_open ? "(" : "[") + fmt(p.lo) + ", " + fmt(p.hi) +
           (p.hi_open ? ")" : "]");
  if (has_lo) return (p.lo_open ? "> " : ">= ") + fmt(p.lo);
  return (p.hi_open ? "< " : "<= ") + fmt(p.hi);
}

double read_param(const Ctx& ctx, const Val& v, const ParamInfo& p) {
  if (p.type == ParamInfo::Type::Bool) {
    const std::string s = v.node.IsScalar() && v.node.Tag() != "!" ? v.node.Scalar() : "";
    if (s == "true" || s == "True" || s == "TRUE") return 1.0;
    if (s == "false" || s == "False" || s == "FALSE") return 0.0;
    ctx.fail(v, "expected true or false, got " + describe(v.node));
  }
  const double x = read_number(ctx, v);
  const std::string& s = v.node.Scalar();
  if (p.type == ParamInfo::Type::Integer && x != std::floor(x))
    ctx.fail(v, "expected a whole number, got " + s);
  const bool above = p.above(x);
  if (p.below(x) || above) {
    // A strategy whose range stops at an engine limit (Q at kMaxDirections) says so.
    const bool at_limit =
        above && p.type == ParamInfo::Type::Integer && p.hi == limits::kMaxDirections;
    ctx.fail(v, "must be " + range_text(p) + (at_limit ? " (engine limit kMaxDirections)" : "") +
                    ", got " + s);
  }
  // The engine's limits on top of the strategy's own range.
  if (p.name == NoiseModel::kSlipKey && x > limits::kMaxSlipSigma)
    ctx.fail(v, "must be at most " + fmt(limits::kMaxSlipSigma) +
                    " (engine limit kMaxSlipSigma: wheel travel 1 + N(0, sigma)), got " + s);
  if (p.name == NoiseModel::kSenseKey && x > limits::kMaxSenseSigma)
    ctx.fail(v, "must be at most " + fmt(limits::kMaxSenseSigma) +
                    " (engine limit kMaxSenseSigma), got " + s);
  if (p.type == ParamInfo::Type::Integer && std::abs(x) > limits::kMaxIntegerParam)
    ctx.fail(v, "must be at most " + fmt(limits::kMaxIntegerParam) +
                    " in magnitude (engine limit kMaxIntegerParam), got " + s);
  if (std::abs(x) > limits::kMaxParamMagnitude)
    ctx.fail(v, "must be at most " + fmt(limits::kMaxParamMagnitude) +
                    " in magnitude (engine limit kMaxParamMagnitude), got " + s);
  if (p.multiple_of > 0.0) {
    const double q = x / p.multiple_of;
    if (std::abs(q - std::round(q)) > 1e-9)
      ctx.fail(v, "must be a multiple of " + fmt(p.multiple_of) + ", got " + s);
  }
  return x;
}

struct StrategyRead {
  StrategySpec spec;
  const StrategyInfo* info = nullptr;
  Val name_val;
  std::map<std::string, Val> param_vals;  // where each parameter the file sets is written
};

// `strategy` and `params` of a map (team, or the evader's).
StrategyRead read_strategy(const Ctx& ctx, const MapReader& m, StrategyInfo::Kind kind) {
  const std::string kind_name = kind == StrategyInfo::Kind::Team ? "team" : "evader";
  StrategyRead r;
  r.name_val = m.require("strategy");
  r.spec.name = read_string(ctx, r.name_val);
  r.info = ctx.catalog().find(kind, r.spec.name);
  if (!r.info)
    ctx.fail(r.name_val,
             unknown_problem(r.spec.name, ctx.catalog().names(kind), kind_name + " strategy", ""));
  for (const auto& p : r.info->params) r.spec.params[p.name] = p.default_value;
  if (const Val* pv = m.find_section("params")) {
    std::vector<std::string> names;
    for (const auto& p : r.info->params) names.push_back(p.name);
    const MapReader pm(ctx, *pv, names, "parameter",
                       " of " + kind_name + " strategy '" + r.spec.name + "'");
    for (const auto& e : pm.entries()) {
      r.spec.params[e.key] = read_param(ctx, e.val, *r.info->param(e.key));
      r.param_vals.emplace(e.key, e.val);
    }
  }
  return r;
}

// ---------------------------------------------------------------------------------------
// Agents

const std::vector<std::string> kPhysicalKeys{"radius",     "max_step", "sensing_range",
                                             "kinematics", "v_max",    "b"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Reads the physical keys present in `m` over `a` (which holds the defaults).
void read_physical(const Ctx& ctx, const MapReader& m, AgentSpec& a) {
  if (const Val* v = m.find("radius")) a.radius = read_size(ctx, *v);
  if (const Val* v = m.find("max_step")) {
    read_positive(ctx, *v);
    a.max_step = read_limited(ctx, *v, 0.0, limits::kMaxStepLength,
                              "kMaxStepLength, Box2D's b2_maxTranslation");
  }
  if (const Val* v = m.find("sensing_range")) {
    read_positive(ctx, *v);
    a.sensing_range = read_limited(ctx, *v, 0.0, limits::kMaxLength, "kMaxLength");
  }
  if (const Val* v = m.find("kinematics")) a.kinematics = read_kinematics(ctx, *v);
  if (const Val* v = m.find("v_max")) a.v_max = read_positive(ctx, *v);
  if (const Val* v = m.find("b")) a.b = read_size(ctx, *v);
}

// The bounds that make sense only for a resolved agent (defaults included); dt is the
// world's, for the distance v_max covers in one tick.
void check_kinematics_needs(const Ctx& ctx, const MapReader& m, const AgentSpec& a, double dt) {
  const std::string k = to_string(a.kinematics);
  if (a.kinematics != Kinematics::Step && !(a.v_max > 0.0))
    ctx.fail(m.self().loc, key_path_join(m.self().path, "v_max"),
             "kinematics '" + k + "' needs v_max > 0 (here or in robot_defaults)");
  if (a.kinematics == Kinematics::Differential && !(a.b > 0.0))
    ctx.fail(m.self().loc, key_path_join(m.self().path, "b"),
             "kinematics 'differential' needs b > 0, half the wheel base (here or in "
             "robot_defaults)");
  if (a.kinematics != Kinematics::Step && a.v_max * dt > limits::kMaxStepLength) {
    const Val* v = m.find("v_max");
    const std::string problem = "v_max " + fmt(a.v_max) + " x dt " + fmt(dt) + " = " +
                                fmt(a.v_max * dt) + " per tick, over " +
                                fmt(limits::kMaxStepLength) +
                                " (engine limit kMaxStepLength, Box2D's b2_maxTranslation)";
    if (v) ctx.fail(*v, problem);
    ctx.fail(m.self().loc, key_path_join(m.self().path, "v_max"), problem);
  }
}

// Where an agent was written, for the checks that come after reading.
struct AgentSource {
  Val map;
  Val id;
  Val pose;
  std::optional<Val> kinematics;
  std::string name;  // "robot 3" or "the evader"
};

AgentSpec read_robot(const Ctx& ctx, const Val& v, const AgentSpec& defaults, double dt,
                     AgentSource& src) {
  const MapReader m(ctx, v, with({"id", "pose", "fail_at"}, kPhysicalKeys));
  AgentSpec a = defaults;
  a.role = Role::Robot;
  src.id = m.require("id");
  const double id = read_number(ctx, src.id);
  if (id != std::floor(id) || id < 1)
    ctx.fail(src.id, "robot ids must be positive integers, got " + src.id.node.Scalar());
  a.id = read_int(ctx, src.id, 1, INT_MAX);
  src.pose = m.require("pose");
  a.pose = read_pose(ctx, src.pose);
  read_physical(ctx, m, a);
  if (const Val* f = m.find("fail_at")) a.fail_at = read_int(ctx, *f, 1, INT_MAX);
  check_kinematics_needs(ctx, m, a, dt);
  src.map = v;
  if (const Val* k = m.find("kinematics")) src.kinematics = *k;
  src.name = "robot " + std::to_string(a.id);
  return a;
}

// ---------------------------------------------------------------------------------------
// Obstacles

Obstacle read_box(const Ctx& ctx, const Val& v) {
  const MapReader m(ctx, v, {"center", "size", "angle_deg"});
  Obstacle o;
  o.kind = Obstacle::Kind::Box;
  o.center = read_vec2(ctx, m.require("center"));
  const Val& size = m.require("size");
  read_numbers(ctx, size, 2, "[width, height]");
  o.size = {read_size(ctx, ctx.element(size, 0, size.node[0])),
            read_size(ctx, ctx.element(size, 1, size.node[1]))};
  if (const Val* a = m.find("angle_deg")) o.angle = read_angle_deg(ctx, *a);
  o.points = box_corners(o.center, o.size, o.angle);
  return o;
}

Obstacle read_circle(const Ctx& ctx, const Val& v) {
  const MapReader m(ctx, v, {"center", "radius"});
  Obstacle o;
  o.kind = Obstacle::Kind::Circle;
  o.center = read_vec2(ctx, m.require("center"));
  o.radius = read_size(ctx, m.require("radius"));
  return o;
}

Obstacle read_polygon(const Ctx& ctx, const Val& v) {
  const MapReader m(ctx, v, {"points"});
  const Val& pv = m.require("points");
  const std::vector<Val> items = read_list(ctx, pv, "[x, y] points");
  if (items.size() < 3 || items.size() > 8)
    ctx.fail(pv, "a polygon needs 3 to 8 points (Box2D's limit is 8), got " +
                     std::to_string(items.size()));
  std::vector<Vec2> pts;
  for (const auto& item : items) pts.push_back(read_vec2(ctx, item));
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
                                     ? "kPolygonMinEdge " + fmt(limits::kPolygonMinEdge)
                                     : "kPolygonMinOffset: at least " + fmt(min_offset) + " off") +
                     ")"
               : "";
  const std::string at = "points[" + std::to_string(d.vertex) + "]";
  const std::string edge = "points[" + std::to_string(d.other) + "]-points[" +
                           std::to_string((d.other + 1) % pts.size()) + "]";
  switch (d.kind) {
    case PolygonDefect::Kind::Duplicate:
      ctx.fail(items[d.vertex], "duplicate point: closer than " + fmt(kPolygonWeldDistance) +
                                    " to points[" + std::to_string(d.other) + "]" + in_float);
    case PolygonDefect::Kind::Collinear:
      ctx.fail(pv, "degenerate polygon: " + at + " lies on the line of edge " + edge +
                       " (the polygon must be strictly convex)" + in_float);
    case PolygonDefect::Kind::NotConvex:
      ctx.fail(pv, "not a convex polygon: " + at + " lies outside edge " + edge + in_float);
    case PolygonDefect::Kind::None:
      break;
  }
  Obstacle o;
  o.kind = Obstacle::Kind::Polygon;
  o.points = counter_clockwise(pts);
  return o;
}

Obstacle read_obstacle(const Ctx& ctx, const Val& v) {
  const MapReader m(ctx, v, {"box", "circle", "polygon"});
  if (m.entries().empty()) ctx.fail(v, "an obstacle is a map with one key: box, circle or polygon");
  if (m.entries().size() > 1) {
    const auto& e = m.entries()[1];
    ctx.fail(e.key_loc, e.val.path,
             "an obstacle has exactly one shape, got both '" + m.entries()[0].key + "' and '" +
                 e.key + "' (write two list items)");
  }
  const auto& e = m.entries()[0];
  if (e.key == "box") return read_box(ctx, e.val);
  if (e.key == "circle") return read_circle(ctx, e.val);
  return read_polygon(ctx, e.val);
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

bool disc_overlaps_obstacle(const Vec2& c, double r, const Obstacle& o) {
  if (o.kind == Obstacle::Kind::Circle) return (c - o.center).norm() < r + o.radius;
  return disc_overlaps_convex(c, r, o.points);
}

std::string bounds_text(const Bounds& b) {
  return "[" + fmt(b.xmin) + ", " + fmt(b.ymin) + ", " + fmt(b.xmax) + ", " + fmt(b.ymax) + "]";
}

Bounds read_bounds(const Ctx& ctx, const Val& v) {
  read_numbers(ctx, v, 4, "[xmin, ymin, xmax, ymax]");
  double xs[4];
  for (size_t i = 0; i < 4; ++i) xs[i] = read_coordinate(ctx, ctx.element(v, i, v.node[i]));
  const Bounds b{xs[0], xs[1], xs[2], xs[3]};
  if (!(b.xmin < b.xmax)) ctx.fail(v, "xmin must be < xmax, got " + bounds_text(b));
  if (!(b.ymin < b.ymax)) ctx.fail(v, "ymin must be < ymax, got " + bounds_text(b));
  return b;
}

// ---------------------------------------------------------------------------------------
// Whole-world checks

// Every agent's disc inside the bounds, clear of obstacles and of the other agents.
void check_placement(const Ctx& ctx, const WorldSpec& w, const std::vector<AgentSpec>& agents,
                     const std::vector<AgentSource>& srcs) {
  for (size_t i = 0; i < agents.size(); ++i) {
    const AgentSpec& a = agents[i];
    const Val& at = srcs[i].pose;
    if (w.bounds && !w.bounds->contains(a.pose.p, a.radius))
      ctx.fail(at, srcs[i].name + " is outside the bounds " + bounds_text(*w.bounds) +
                       " (its disc of radius " + fmt(a.radius) + " must lie inside)");
    for (size_t k = 0; k < w.obstacles.size(); ++k)
      if (disc_overlaps_obstacle(a.pose.p, a.radius, w.obstacles[k]))
        ctx.fail(at, srcs[i].name + " overlaps obstacles[" + std::to_string(k) + "] (" +
                         obstacle_kind(w.obstacles[k]) + ")");
    for (size_t j = 0; j < i; ++j) {
      const double d = (a.pose.p - agents[j].pose.p).norm();
      if (d < a.radius + agents[j].radius)
        ctx.fail(at, srcs[i].name + " overlaps " + srcs[j].name + ": centres " + fmt(d) +
                         " apart, radii sum to " + fmt(a.radius + agents[j].radius));
    }
  }
}

void check_team_fits(const Ctx& ctx, const StrategyRead& team, const Val& robots_val,
                     const std::vector<AgentSpec>& robots, const std::vector<AgentSource>& srcs) {
  const StrategyInfo& info = *team.info;
  const int n = static_cast<int>(robots.size());
  const std::string who = "team strategy '" + info.name + "'";
  if (n < info.min_robots)
    ctx.fail(robots_val, who + " needs at least " + std::to_string(info.min_robots) +
                             " robots, got " + std::to_string(n));
  if (n > info.max_robots)
    ctx.fail(robots_val, who + " drives at most " + std::to_string(info.max_robots) + " robot" +
                             (info.max_robots == 1 ? "" : "s") + ", got " + std::to_string(n));
  std::vector<std::string> allowed;
  for (Kinematics k : info.kinematics) allowed.push_back(to_string(k));
  for (size_t i = 0; i < robots.size(); ++i) {
    const Kinematics k = robots[i].kinematics;
    if (std::find(info.kinematics.begin(), info.kinematics.end(), k) != info.kinematics.end())
      continue;
    const std::string problem = "kinematics '" + std::string(to_string(k)) +
                                "' is not supported by " + who + " (it drives: " + join(allowed) +
                                ")";
    if (srcs[i].kinematics) ctx.fail(*srcs[i].kinematics, problem);
    ctx.fail(srcs[i].map.loc, key_path_join(srcs[i].map.path, "kinematics"), problem);
  }
}

// A team that holds its distance to the evader in a band [L_goal - epsilon, L_goal + epsilon]
// (ddr-bounded) must sense the evader anywhere in that band, or it loses sight of it there.
void check_goal_in_range(const Ctx& ctx, const StrategyRead& team, const WorldSpec& w,
                         const std::vector<AgentSource>& srcs) {
  const auto goal = team.spec.params.find("L_goal");
  const auto eps = team.spec.params.find("epsilon");
  if (goal == team.spec.params.end() || eps == team.spec.params.end()) return;
  const double outer = goal->second + eps->second;
  for (size_t i = 0; i < w.robots.size(); ++i) {
    const AgentSpec& a = w.robots[i];
    if (!(outer > a.sensing_range)) continue;
    const std::string problem =
        "the goal band's outer edge L_goal + epsilon = " + fmt(goal->second) + " + " +
        fmt(eps->second) + " = " + fmt(outer) + " is beyond " + srcs[i].name + "'s sensing_range " +
        fmt(a.sensing_range) +
        ": it could not see the evader there (raise sensing_range or lower L_goal)";
    const auto at = team.param_vals.find("L_goal");
    if (at != team.param_vals.end()) ctx.fail(at->second, problem);
    const auto at_eps = team.param_vals.find("epsilon");
    if (at_eps != team.param_vals.end()) ctx.fail(at_eps->second, problem);
    ctx.fail(srcs[i].map.loc, key_path_join(srcs[i].map.path, "sensing_range"), problem);
  }
}

Event read_event(const Ctx& ctx, const Val& v, const WorldSpec& w) {
  const MapReader m(ctx, v, {"at", "teleport_evader", "fail"});
  Event e;
  e.at = read_int(ctx, m.require("at"), 1, INT_MAX);
  int actions = 0;
  for (const auto& entry : m.entries()) {
    if (entry.key == "at") continue;
    if (++actions > 1)
      ctx.fail(entry.key_loc, entry.val.path,
               "an event has exactly one action, got both teleport_evader and fail "
               "(write two events)");
  }
  if (actions == 0)
    ctx.fail(v, "an event needs one action: teleport_evader: [x, y] or fail: ROBOT_ID");
  const Val* tp = m.find("teleport_evader");
  const Val* fl = m.find("fail");
  if (tp) {
    e.kind = Event::Kind::TeleportEvader;
    e.position = read_vec2(ctx, *tp);
    const double r = w.evader.radius;
    if (w.bounds && !w.bounds->contains(e.position, r))
      ctx.fail(*tp, "teleport target is outside the bounds " + bounds_text(*w.bounds) +
                        " (the evader's disc of radius " + fmt(r) + " must lie inside)");
    for (size_t k = 0; k < w.obstacles.size(); ++k)
      if (disc_overlaps_obstacle(e.position, r, w.obstacles[k]))
        ctx.fail(*tp, "teleport target overlaps obstacles[" + std::to_string(k) + "] (" +
                          obstacle_kind(w.obstacles[k]) + ")");
    // Robots are known only where they start; a target on a start is onto a robot.
    for (const auto& robot : w.robots) {
      const double d = (e.position - robot.pose.p).norm();
      if (d < r + robot.radius)
        ctx.fail(*tp, "teleport target overlaps robot " + std::to_string(robot.id) +
                          " (at its initial pose): centres " + fmt(d) + " apart, radii sum to " +
                          fmt(r + robot.radius));
    }
  } else {
    e.kind = Event::Kind::Fail;
    e.robot = read_int(ctx, *fl, INT_MIN, INT_MAX);
    if (!w.robot_by_id(e.robot)) ctx.fail(*fl, "no robot has id " + fl->node.Scalar());
  }
  return e;
}

}  // namespace

WorldSpec convert(const Ctx& ctx, const Val& root) {
  const MapReader top(
      ctx, root,
      {"name", "description", "narrative", "seed", "max_steps", "dt", "sensor", "bounds",
       "obstacles", "robot_defaults", "robots", "evader", "team", "events", "randomize"});
  WorldSpec w;
  const Val& name = top.require("name");
  w.name = read_string(ctx, name);
  if (const std::string problem = name_problem(w.name); !problem.empty()) ctx.fail(name, problem);
  if (const Val* v = top.find("description")) w.description = read_string(ctx, *v);
  // The name is the apps' to check (core knows no narratives); here only its form.
  if (const Val* v = top.find("narrative")) {
    w.narrative = read_string(ctx, *v);
    if (w.narrative.empty())
      ctx.fail(*v, "must not be empty (a narrative's name; leave the key out for none)");
    w.narrative_at = {ctx.file_of(v->loc), v->loc.line, v->loc.col};
  }
  if (const Val* v = top.find("seed")) w.seed = read_seed(ctx, *v);
  if (const Val* v = top.find("max_steps")) {
    w.max_steps = read_int(ctx, *v, 1, INT_MAX);
    if (w.max_steps > limits::kMaxSteps)
      ctx.fail(*v, "must be at most " + std::to_string(limits::kMaxSteps) +
                       " (engine limit kMaxSteps), got " + v->node.Scalar());
  }
  if (const Val* v = top.find("dt")) {
    read_positive(ctx, *v);
    w.dt = read_limited(ctx, *v, limits::kMinDt, limits::kMaxDt, "kMinDt..kMaxDt");
  }
  if (const Val* v = top.find_section("sensor")) {
    const MapReader m(ctx, *v, {"model", "rays"});
    if (const Val* mv = m.find("model")) w.sensor_model = read_sensor_model(ctx, *mv);
    if (const Val* r = m.find("rays")) {
      // Rays only mean something for the sampled model; never ignore them silently.
      if (w.sensor_model != SensorModel::Rays)
        ctx.fail(*r, "rays applies to 'model: rays' only (the sensor model here is exact)");
      w.rays_per_sector = read_int(ctx, *r, 1, limits::kMaxRays);
    }
  }
  if (const Val* v = top.find_section("bounds")) w.bounds = read_bounds(ctx, *v);
  if (const Val* v = top.find_section("obstacles"))
    for (const Val& item :
         read_list_at_most(ctx, *v, "obstacles", limits::kMaxObstacles, "kMaxObstacles"))
      w.obstacles.push_back(read_obstacle(ctx, item));

  AgentSpec defaults;
  if (const Val* v = top.find_section("robot_defaults")) {
    const MapReader m(ctx, *v, kPhysicalKeys);
    read_physical(ctx, m, defaults);
  }

  const Val& robots_val = top.require("robots");
  const std::vector<Val> robot_vals =
      read_list_at_most(ctx, robots_val, "robots", limits::kMaxRobots, "kMaxRobots");
  if (robot_vals.empty()) ctx.fail(robots_val, "the team needs at least one robot");
  std::vector<AgentSource> srcs(robot_vals.size());
  for (size_t i = 0; i < robot_vals.size(); ++i) {
    w.robots.push_back(read_robot(ctx, robot_vals[i], defaults, w.dt, srcs[i]));
    for (size_t j = 0; j < i; ++j)
      if (w.robots[j].id == w.robots[i].id)
        ctx.fail(srcs[i].id, "duplicate robot id " + std::to_string(w.robots[i].id) +
                                 " (also robots[" + std::to_string(j) + "])");
  }

  const MapReader ev(ctx, top.require("evader"),
                     with({"pose", "strategy", "params"}, kPhysicalKeys));
  AgentSource evader_src;
  w.evader = defaults;
  w.evader.id = 0;
  w.evader.role = Role::Evader;
  evader_src.map = ev.self();
  evader_src.pose = ev.require("pose");
  evader_src.name = "the evader";
  w.evader.pose = read_pose(ctx, evader_src.pose);
  read_physical(ctx, ev, w.evader);
  check_kinematics_needs(ctx, ev, w.evader, w.dt);
  if (const Val* k = ev.find("kinematics")) evader_src.kinematics = *k;
  const StrategyRead evader_strategy = read_strategy(ctx, ev, StrategyInfo::Kind::Evader);
  w.evader_strategy = evader_strategy.spec;

  const MapReader team(ctx, top.require("team"), {"strategy", "params"});
  const StrategyRead team_strategy = read_strategy(ctx, team, StrategyInfo::Kind::Team);
  w.team = team_strategy.spec;
  check_team_fits(ctx, team_strategy, robots_val, w.robots, srcs);
  const auto& ek = evader_strategy.info->kinematics;
  if (std::find(ek.begin(), ek.end(), w.evader.kinematics) == ek.end()) {
    std::vector<std::string> allowed;
    for (Kinematics k : ek) allowed.push_back(to_string(k));
    const std::string problem = "kinematics '" + std::string(to_string(w.evader.kinematics)) +
                                "' is not supported by evader strategy '" +
                                evader_strategy.spec.name + "' (it drives: " + join(allowed) + ")";
    if (evader_src.kinematics) ctx.fail(*evader_src.kinematics, problem);
    ctx.fail(ev.self().loc, "evader.kinematics", problem);
  }

  check_goal_in_range(ctx, team_strategy, w, srcs);

  std::vector<AgentSpec> agents = w.robots;
  agents.push_back(w.evader);
  srcs.push_back(evader_src);
  check_placement(ctx, w, agents, srcs);

  if (const Val* v = top.find_section("events")) {
    for (const Val& item : read_list_at_most(ctx, *v, "events", limits::kMaxEvents, "kMaxEvents"))
      w.events.push_back(read_event(ctx, item, w));
  }
  std::stable_sort(w.events.begin(), w.events.end(),
                   [](const Event& a, const Event& b) { return a.at < b.at; });
  return w;
}

}  // namespace hunt
