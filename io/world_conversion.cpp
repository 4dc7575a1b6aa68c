#include "io/world_conversion.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <optional>

#include "engine/convex_polygon.h"
#include "engine/did_you_mean.h"
#include "engine/narratives.h"
#include "hunt/limits.h"
#include "hunt/notices.h"
#include "hunt/plugin_loader.h"
#include "io/map_reader.h"
#include "io/scalar_reader.h"

namespace hunt {

namespace {

// ---------------------------------------------------------------------------------------
// Strategies and their parameters

// As the file writes it: true/false for a boolean, else a number (its range is check_world's).
double read_param(const Ctx& ctx, const Val& v, const ParamInfo& p) {
  if (p.type == ParamInfo::Type::Bool) {
    const std::string s = plain_untagged(v.node) ? v.node.Scalar() : "";
    if (s == "true" || s == "True" || s == "TRUE") return 1.0;
    if (s == "false" || s == "False" || s == "FALSE") return 0.0;
    ctx.fail(v, "expected true or false, got " + describe(v.node));
  }
  return read_number(ctx, v);
}

// A strategy swap (`--strategy X`, a sweep's team.strategy value: an override naming another
// strategy than the file's, at `name`) keeps only the parameters X declares (`declared`): those
// of the `params` map written before the swap, for the strategy it replaced, are returned, to be
// left out, and named in a notice. Those written after it are the user's for X, checked as usual.
std::vector<std::string> swapped_out(const Ctx& ctx, const Val& name, const StrategySpec& s,
                                     StrategyInfo::Kind kind, const Val& params,
                                     const std::vector<std::string>& declared) {
  const std::string* file_name = ctx.file_name(name.path);
  if (!params.node.IsMap() || name.loc.ov < 0 || !file_name || *file_name == s.name) return {};
  std::vector<std::string> dropped;
  const auto consider = [&](const std::string& key, const Val& v) {
    if (v.loc.ov < name.loc.ov &&
        std::find(declared.begin(), declared.end(), key) == declared.end())
      dropped.push_back(key);
  };
  for (auto it = params.node.begin(); it != params.node.end(); ++it)
    if (it->first.IsScalar())
      consider(it->first.Scalar(),
               ctx.child(params, it->first.Scalar(), it->second, it->first.Mark()));
  // Keys an override adds to the file's map sit beside it as patches (MapReader reads them so).
  for (const auto& p : ctx.patches())
    if (p.created && p.parent == params.path)
      consider(p.key, ctx.child(params, p.key, p.node, YAML::Mark::null_mark()));
  if (dropped.empty()) return dropped;
  std::string by = ctx.file_of(name.loc);  // "--set team.strategy=X" (or a sweep's value)
  if (by.rfind("--set ", 0) == 0) by = by.substr(6);
  const std::string kind_name = kind == StrategyInfo::Kind::Team ? "team" : "evader";
  notice(by + ": " + kind_name + " strategy '" + s.name + "' does not declare " +
         join_names(dropped) + " of " + params.path + " (" + ctx.file_of(params.loc) +
         "): left out, as " + (dropped.size() == 1 ? "it belongs" : "they belong") +
         " to the strategy it replaced");
  return dropped;
}

// A narrative tells of one paper's team (engine/narratives.h). The world file's own team
// must be it: a narrative of another team could never happen, so that is an error at the
// narrative naming where team.strategy is written (also when an override names the
// narrative). An override that replaces the file's team (--strategy, --set, a sweep's value)
// makes another experiment on the paper's world: the narrative is left out, with a notice,
// as the parameters of a replaced strategy are.
void check_narrative_team(const Ctx& ctx, const Val& narrative, const Val& team, WorldSpec& w) {
  const Narrative* n = find_narrative(w.narrative);
  if (!n || n->team == w.team.name) return;  // an unknown name: check_world_narrative's
  const bool team_replaced = team.loc.ov >= 0 && narrative.loc.ov < 0;
  if (!team_replaced)
    ctx.fail(narrative, "narrative '" + n->name + "' (" + n->source + ") tells of a " + n->team +
                            " team, and this world's team is " + w.team.name +
                            " (team.strategy at " + ctx.file_of(team.loc) + ":" +
                            std::to_string(team.loc.line) + ":" + std::to_string(team.loc.col) +
                            "): its runs could never tell it; name the " + n->team +
                            " team or leave the key out");
  std::string by = ctx.file_of(team.loc);
  if (by.rfind("--set ", 0) == 0) by = by.substr(6);
  notice(by + ": team strategy '" + w.team.name + "' replaces the " + n->team +
         " team that narrative '" + n->name + "' (" + w.narrative_at.file + ":" +
         std::to_string(w.narrative_at.line) + ":" + std::to_string(w.narrative_at.col) +
         ") tells of: the narrative is left out");
  w.narrative.clear();
  w.narrative_at = {};
}

// `strategy` and `params` of a map (team, or the evader's) into `s`: the catalog's defaults, then
// the file's values. A strategy the catalog does not know has no parameters to read
// (check_world names it).
void read_strategy(const Ctx& ctx, const MapReader& m, StrategyInfo::Kind kind, StrategySpec& s) {
  const std::string kind_name = kind == StrategyInfo::Kind::Team ? "team" : "evader";
  const Val& name = m.require("strategy");
  s.name = read_string(ctx, name);
  ctx.read(name);
  const StrategyInfo* info = ctx.catalog().find(kind, s.name);
  if (!info) return;
  for (const auto& p : info->params) s.params[p.name] = p.default_value;
  if (const Val* pv = m.find_section("params")) {
    std::vector<std::string> names;
    for (const auto& p : info->params) names.push_back(p.name);
    const std::vector<std::string> dropped = swapped_out(ctx, name, s, kind, *pv, names);
    names.insert(names.end(), dropped.begin(), dropped.end());  // passed over, not read
    const MapReader pm(ctx, *pv, names, "parameter",
                       " of " + kind_name + " strategy '" + s.name + "'");
    for (const auto& e : pm.entries()) {
      if (std::find(dropped.begin(), dropped.end(), e.key) != dropped.end()) continue;
      s.params[e.key] = read_param(ctx, e.val, *info->param(e.key));
      ctx.read(e.val);
    }
  }
}

// `plugins: [PATH, ...]`: each loaded before the strategies are read (a relative path is taken
// from the folder of the file that writes it; from the current directory for --set).
std::vector<std::string> read_plugins(const Ctx& ctx, const Val& v) {
  std::vector<std::string> out;
  for (const Val& item :
       read_list_at_most(ctx, v, "plugin paths", limits::kMaxPlugins, "kMaxPlugins")) {
    const std::string given = read_string(ctx, item);
    if (given.empty()) ctx.fail(item, "an empty path (a plugin is a shared library's path)");
    std::filesystem::path p(given);
    if (p.is_relative() && item.loc.ov < 0 && !ctx.file_of(item.loc).empty())
      p = std::filesystem::path(ctx.file_of(item.loc)).parent_path() / p;
    try {
      out.push_back(load_plugin(p.string()).path);
    } catch (const PluginError& e) {
      ctx.fail(item, e.reason());
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Agents

const std::vector<std::string> kPhysicalKeys{"radius",     "max_step", "sensing_range",
                                             "kinematics", "v_max",    "b"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The physical keys present in `m` over `a` (which holds the defaults), in this order.
void read_physical(const Ctx& ctx, const MapReader& m, AgentBody& a) {
  const auto number = [&](const char* key, double& out, bool positive) {
    const Val* v = m.find(key);
    if (!v) return;
    out = positive ? read_positive(ctx, *v) : read_number(ctx, *v);
    ctx.read(*v);
  };
  number("radius", a.radius, false);
  number("max_step", a.max_step, false);
  number("sensing_range", a.sensing_range, false);
  if (const Val* v = m.find("kinematics")) a.kinematics = read_kinematics(ctx, *v);
  // A body's 0 is "none given", so a written value is > 0.
  number("v_max", a.v_max, true);
  number("b", a.b, true);
}

void read_robot(const Ctx& ctx, const Val& v, const AgentBody& defaults, AgentSpec& a) {
  const MapReader m(ctx, v, with({"id", "pose", "fail_at"}, kPhysicalKeys));
  a.body() = defaults;
  a.role = Role::Robot;
  const Val& id = m.require("id");
  const double x = read_number(ctx, id);
  if (x != std::floor(x))
    ctx.fail(id, "robot ids must be positive integers, got " + id.node.Scalar());
  a.id = read_whole(ctx, id);
  ctx.read(id);
  const Val& pose = m.require("pose");
  a.pose = read_pose(ctx, pose);
  ctx.read(pose);
  read_physical(ctx, m, a);
  if (const Val* f = m.find("fail_at")) {
    a.fail_at = read_whole(ctx, *f);
    ctx.read(*f);
  }
  ctx.read(v);
}

// ---------------------------------------------------------------------------------------
// Obstacles

void read_box(const Ctx& ctx, const Val& v, Obstacle& o) {
  const MapReader m(ctx, v, {"center", "size", "angle_deg"});
  o.kind = Obstacle::Kind::Box;
  const Val& center = m.require("center");
  o.center = read_vec2(ctx, center);
  ctx.read(center);
  const Val& size = m.require("size");
  const std::vector<double> s = read_numbers(ctx, size, 2, "[width, height]");
  o.size = {s[0], s[1]};
  ctx.read(size);
  if (const Val* a = m.find("angle_deg")) {
    o.angle = deg2rad(read_number(ctx, *a));
    ctx.read(*a);
  }
  o.points = box_corners(o.center, o.size, o.angle);
}

void read_circle(const Ctx& ctx, const Val& v, Obstacle& o) {
  const MapReader m(ctx, v, {"center", "radius"});
  o.kind = Obstacle::Kind::Circle;
  const Val& center = m.require("center");
  o.center = read_vec2(ctx, center);
  ctx.read(center);
  const Val& radius = m.require("radius");
  o.radius = read_number(ctx, radius);
  ctx.read(radius);
}

// The points as written (read_world turns them counter-clockwise once checked, so the checks
// name the file's points).
void read_polygon(const Ctx& ctx, const Val& v, Obstacle& o) {
  const MapReader m(ctx, v, {"points"});
  o.kind = Obstacle::Kind::Polygon;
  const Val& pv = m.require("points");
  const std::vector<Val> items = read_list(ctx, pv, "[x, y] points");
  o.points.assign(items.size(), Vec2::Zero());
  ctx.read(pv);  // their count
  for (size_t j = 0; j < items.size(); ++j) {
    o.points[j] = read_vec2(ctx, items[j]);
    ctx.read(items[j]);
  }
  ctx.read(v);  // its shape
}

void read_obstacle(const Ctx& ctx, const Val& v, Obstacle& o) {
  const MapReader m(ctx, v, {"box", "circle", "polygon"});
  if (m.entries().empty()) ctx.fail(v, "an obstacle is a map with one key: box, circle or polygon");
  if (m.entries().size() > 1) {
    const auto& e = m.entries()[1];
    ctx.fail(e.key_loc, e.val.path,
             "an obstacle has exactly one shape, got both '" + m.entries()[0].key + "' and '" +
                 e.key + "' (write two list items)");
  }
  const auto& e = m.entries()[0];
  if (e.key == "box") return read_box(ctx, e.val, o);
  if (e.key == "circle") return read_circle(ctx, e.val, o);
  read_polygon(ctx, e.val, o);
}

// ---------------------------------------------------------------------------------------
// Events

void read_event(const Ctx& ctx, const Val& v, Event& e) {
  const MapReader m(ctx, v, {"at", "teleport_evader", "fail"});
  const Val& at = m.require("at");
  e.at = read_whole(ctx, at);
  ctx.read(at);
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
  if (const Val* tp = m.find("teleport_evader")) {
    e.kind = Event::Kind::TeleportEvader;
    e.position = read_vec2(ctx, *tp);
    ctx.read(*tp);
  } else {
    const Val* fl = m.find("fail");
    e.kind = Event::Kind::Fail;
    e.robot = read_int(ctx, *fl, INT_MIN, INT_MAX);
    ctx.read(*fl);
  }
}

// ---------------------------------------------------------------------------------------
// The world

// The tree into `w` (and robot_defaults into `defaults`), in the order the file's parts are
// read; they hold what was read when a syntax error is thrown.
void convert(const Ctx& ctx, const Val& root, WorldSpec& w, AgentBody& defaults) {
  const MapReader top(
      ctx, root,
      {"name", "description", "narrative", "plugins", "seed", "max_steps", "dt", "sensor", "bounds",
       "obstacles", "robot_defaults", "robots", "evader", "team", "events", "randomize"});
  const Val& name = top.require("name");
  w.name = read_string(ctx, name);
  ctx.read(name);
  if (const Val* v = top.find("description")) {
    w.description = read_string(ctx, *v);
    ctx.read(*v);
  }
  // Its form here; the name and what it needs are check_world_narrative's (after any draw),
  // the team it tells of is checked below, once the team is read.
  const Val* narrative = top.find("narrative");
  if (const Val* v = narrative) {
    w.narrative = read_string(ctx, *v);
    if (w.narrative.empty())
      ctx.fail(*v, "must not be empty (a narrative's name; leave the key out for none)");
    w.narrative_at = {ctx.file_of(v->loc), v->loc.line, v->loc.col};
    ctx.read(*v);
  }
  if (const Val* v = top.find_section("plugins")) w.plugins = read_plugins(ctx, *v);
  if (const Val* v = top.find("seed")) w.seed = read_seed(ctx, *v);
  if (const Val* v = top.find("max_steps")) {
    w.max_steps = read_whole(ctx, *v);
    ctx.read(*v);
  }
  if (const Val* v = top.find("dt")) {
    w.dt = read_number(ctx, *v);
    ctx.read(*v);
  }
  if (const Val* v = top.find_section("sensor")) {
    const MapReader m(ctx, *v, {"model", "rays"});
    if (const Val* mv = m.find("model")) w.sensor_model = read_sensor_model(ctx, *mv);
    if (const Val* r = m.find("rays")) {
      // Rays only mean something for the sampled model; never ignore them silently.
      if (w.sensor_model != SensorModel::Rays)
        ctx.fail(*r, "rays applies to 'model: rays' only (the sensor model here is exact)");
      w.rays_per_sector = read_whole(ctx, *r, true);
      ctx.read(*r);
    }
  }
  if (const Val* v = top.find_section("bounds")) {
    const std::vector<double> x = read_numbers(ctx, *v, 4, "[xmin, ymin, xmax, ymax]");
    w.bounds = Bounds{x[0], x[1], x[2], x[3]};
    ctx.read(*v);
  }
  if (const Val* v = top.find_section("obstacles")) {
    if (ctx.same_obstacles)
      w.obstacles = *ctx.same_obstacles;
    else
      for (const Val& item :
           read_list_at_most(ctx, *v, "obstacles", limits::kMaxObstacles, "kMaxObstacles"))
        read_obstacle(ctx, item, w.obstacles.emplace_back());
  }

  if (const Val* v = top.find_section("robot_defaults")) {
    const MapReader m(ctx, *v, kPhysicalKeys);
    read_physical(ctx, m, defaults);
  }

  const Val& robots = top.require("robots");
  for (const Val& item : read_list_at_most(ctx, robots, "robots", limits::kMaxRobots, "kMaxRobots"))
    read_robot(ctx, item, defaults, w.robots.emplace_back());
  ctx.read(robots);

  const MapReader ev(ctx, top.require("evader"),
                     with({"pose", "strategy", "params"}, kPhysicalKeys));
  w.evader.body() = defaults;
  w.evader.id = 0;
  w.evader.role = Role::Evader;
  const Val& pose = ev.require("pose");
  w.evader.pose = read_pose(ctx, pose);
  ctx.read(pose);
  read_physical(ctx, ev, w.evader);
  ctx.read(ev.self());  // the evader's body, before its strategy
  read_strategy(ctx, ev, StrategyInfo::Kind::Evader, w.evader_strategy);

  const MapReader team(ctx, top.require("team"), {"strategy", "params"});
  read_strategy(ctx, team, StrategyInfo::Kind::Team, w.team);
  if (narrative) check_narrative_team(ctx, *narrative, team.require("strategy"), w);
  ctx.read(team.self());  // what spans the agents and the strategies

  if (const Val* v = top.find_section("events"))
    for (const Val& item : read_list_at_most(ctx, *v, "events", limits::kMaxEvents, "kMaxEvents"))
      read_event(ctx, item, w.events.emplace_back());
  ctx.read(root);
}

}  // namespace

WorldSpec read_world(const Ctx& ctx, const Val& root) {
  WorldSpec w;
  AgentBody defaults;
  std::optional<InputError> syntax;
  try {
    convert(ctx, root, w, defaults);
  } catch (const InputError& e) {
    syntax = e;
  }
  // check_world on what was read, and the defaults the world no longer holds as such; a
  // problem of a part read before a syntax error was found before it.
  std::vector<CheckedProblem> problems = body_problems(defaults, "robot_defaults");
  for (CheckedProblem& p : world_problems(w, ctx.catalog())) problems.push_back(std::move(p));
  if (const Problem* p = ctx.first_read(problems)) throw ctx.located(*p);
  if (syntax) throw *syntax;
  // A problem of values the file does not write (those a default gives are fine) is still one.
  if (!problems.empty()) throw ctx.located(problems.front().problem);
  // As the world holds them: polygons counter-clockwise, events in tick order.
  for (Obstacle& o : w.obstacles)
    if (o.kind == Obstacle::Kind::Polygon) o.points = counter_clockwise(o.points);
  std::stable_sort(w.events.begin(), w.events.end(),
                   [](const Event& a, const Event& b) { return a.at < b.at; });
  return w;
}

}  // namespace hunt
