#include <iostream>
#include <sstream>

#include "apps/commands.h"
#include "apps/strategy_hint.h"
#include "engine/narrated_episode.h"
#include "engine/narratives.h"
#include "engine/number_format.h"
#include "hunt/plugin_loader.h"
#include "hunt/world_loader.h"
#include "io/world_writer.h"
#include "strategies/catalog.h"

namespace hunt {

std::string degrees_text(double rad) { return fmt_degrees(rad); }

namespace {
std::string num(double v) { return fmt_double(v); }
std::string pose(const Pose& p) {
  return "(" + num(p.p.x()) + ", " + num(p.p.y()) + ") heading " + degrees_text(p.heading) + "°";
}
// As its catalog entry declares it: catch_exit=false, Q=24.
std::string params(const Params& ps, StrategyInfo::Kind kind, const std::string& name) {
  const StrategyInfo* info = strategy_catalog().find(kind, name);
  std::string s;
  for (const auto& [k, v] : ps)
    s += (s.empty() ? "" : ", ") + k + "=" + param_text(v, info ? info->param(k) : nullptr);
  return s.empty() ? "(none)" : s;
}
std::string agent(const AgentSpec& a) {
  std::string s = pose(a.pose) + ", radius " + num(a.radius);
  if (a.kinematics == Kinematics::Step)
    s += ", step " + num(a.max_step) + ", sensing " + num(a.sensing_range);
  else
    s += ", " + std::string(to_string(a.kinematics)) + " v_max " + num(a.v_max) +
         (a.kinematics == Kinematics::Differential ? ", b " + num(a.b) : "");
  if (a.fail_at) s += ", fails at tick " + std::to_string(*a.fail_at);
  return s;
}
// " (plugin chase 1.0)" for a strategy a plugin registered.
std::string origin(StrategyInfo::Kind kind, const std::string& name) {
  const std::optional<PluginInfo> p = plugin_of_strategy(kind, name);
  return p ? " (plugin " + p->name + " " + p->version + ")" : "";
}
}  // namespace

std::string describe_world(const WorldSpec& w) {
  std::ostringstream o;
  o << "world " << w.name << " (" << w.source << "): OK\n";
  if (!w.description.empty()) o << "  " << w.description << "\n";
  if (!w.narrative.empty()) {
    const Narrative* n = find_narrative(w.narrative);
    o << "  narrative " << w.narrative << (n ? " (" + n->source + ")" : std::string())
      << ": every run is judged against it (summary.json `narrative`)\n";
  }
  for (const auto& p : w.plugins) o << "  plugin " << p << "\n";
  o << "  seed " << w.seed << ", max_steps " << w.max_steps << ", dt " << num(w.dt) << ", sensor "
    << (w.sensor_model == SensorModel::Exact
            ? std::string("exact (nearest surface point per sector)")
            : "rays (" + std::to_string(w.rays_per_sector) + " per sector)")
    << "\n";
  if (w.bounds)
    o << "  bounds [" << num(w.bounds->xmin) << ", " << num(w.bounds->ymin) << "] – ["
      << num(w.bounds->xmax) << ", " << num(w.bounds->ymax) << "] (walls)\n";
  else
    o << "  unbounded\n";
  o << "  obstacles: " << w.obstacles.size() << "\n";
  for (size_t i = 0; i < w.obstacles.size(); ++i) {
    const Obstacle& b = w.obstacles[i];
    o << "    [" << i << "] ";
    switch (b.kind) {
      case Obstacle::Kind::Box:
        o << "box at (" << num(b.center.x()) << ", " << num(b.center.y()) << ") size "
          << num(b.size.x()) << "×" << num(b.size.y()) << " angle " << degrees_text(b.angle) << "°";
        break;
      case Obstacle::Kind::Circle:
        o << "circle at (" << num(b.center.x()) << ", " << num(b.center.y()) << ") radius "
          << num(b.radius);
        break;
      case Obstacle::Kind::Polygon:
        o << "polygon with " << b.points.size() << " vertices";
        break;
    }
    o << "\n";
  }
  o << "  team: " << w.team.name << origin(StrategyInfo::Kind::Team, w.team.name) << " with "
    << w.robots.size() << " robots; "
    << params(w.team.params, StrategyInfo::Kind::Team, w.team.name) << "\n";
  for (const auto& r : w.robots) o << "    robot " << r.id << ": " << agent(r) << "\n";
  o << "  evader: " << w.evader_strategy.name
    << origin(StrategyInfo::Kind::Evader, w.evader_strategy.name) << "; "
    << params(w.evader_strategy.params, StrategyInfo::Kind::Evader, w.evader_strategy.name) << "\n";
  o << "    " << agent(w.evader) << "\n";
  if (!w.randomize.empty()) {
    o << "  randomize: " << w.randomize.size() << " (drawn per seed by hunt run and hunt batch)\n";
    for (const auto& r : w.randomize) o << "    " << r.key << ": " << r.text << "\n";
  }
  o << "  events: " << w.events.size() << "\n";
  for (const auto& e : w.events) {
    o << "    tick " << e.at << ": ";
    if (e.kind == Event::Kind::TeleportEvader)
      o << "teleport the evader to (" << num(e.position.x()) << ", " << num(e.position.y())
        << ")\n";
    else
      o << "robot " << e.robot << " fails\n";
  }
  return o.str();
}

int check_command(const CheckOptions& c) {
  // --seed: the world `hunt run` runs at that seed (drawn for it), so that `--resolved` prints
  // what that run writes as DIR/world.yaml.
  if (c.seed) {
    const WorldSpec spec = load_world_for_run(c.world, c.sets, strategy_option(c.strategy), c.seed);
    std::cout << (c.resolved ? world_to_yaml(spec, &strategy_catalog()) : describe_world(spec));
    return 0;
  }
  // The world as written: its randomize entries are listed, not drawn; the world of its own
  // seed is drawn once, so that an entry that makes an invalid world is reported here too.
  std::vector<std::string> sets = c.sets;
  const std::string strategy = strategy_option(c.strategy);
  if (!strategy.empty()) sets.push_back("team.strategy=" + strategy);  // as load_world_for_run
  const WorldTemplate world = [&] {
    try {
      return WorldTemplate::from_file(c.world, sets, strategy_catalog());
    } catch (const InputError& e) {
      throw with_strategy_hint(e, c.world);
    }
  }();
  const WorldSpec& spec = world.base();
  check_world_narrative(spec);
  if (world.randomized()) check_world_narrative(world.draw(world.base().seed));
  std::cout << (c.resolved ? world_to_yaml(spec, &strategy_catalog()) : describe_world(spec));
  return 0;
}

}  // namespace hunt
