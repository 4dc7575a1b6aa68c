#include "io/world_writer.h"

#include <yaml-cpp/yaml.h>

#include "engine/number_format.h"

namespace hunt {

namespace {

// Numbers go to the emitter as their text: yaml-cpp writes a double with a fixed number of
// digits (0.20000000000000001 at the 17 it needs to be exact), exact_double as briefly as reads
// back the same. The text is a plain scalar, so the file reads `0.2`.
std::string num(double v) { return exact_double(v); }

void xy(YAML::Emitter& e, const Vec2& p) {
  e << YAML::Flow << YAML::BeginSeq << num(p.x()) << num(p.y()) << YAML::EndSeq;
}

void agent_keys(YAML::Emitter& e, const AgentSpec& a) {
  e << YAML::Key << "pose" << YAML::Value << YAML::Flow << YAML::BeginSeq << num(a.pose.p.x())
    << num(a.pose.p.y()) << exact_degrees(a.pose.heading) << YAML::EndSeq;
  e << YAML::Key << "radius" << YAML::Value << num(a.radius);
  e << YAML::Key << "max_step" << YAML::Value << num(a.max_step);
  e << YAML::Key << "sensing_range" << YAML::Value << num(a.sensing_range);
  e << YAML::Key << "kinematics" << YAML::Value << to_string(a.kinematics);
  if (a.kinematics != Kinematics::Step) e << YAML::Key << "v_max" << YAML::Value << num(a.v_max);
  if (a.kinematics == Kinematics::Differential) e << YAML::Key << "b" << YAML::Value << num(a.b);
  if (a.fail_at) e << YAML::Key << "fail_at" << YAML::Value << *a.fail_at;
}

void params(YAML::Emitter& e, const Params& p, const StrategyInfo* info) {
  e << YAML::Key << "params" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& [k, v] : p)
    e << YAML::Key << k << YAML::Value << param_text(v, info ? info->param(k) : nullptr);
  e << YAML::EndMap;
}

}  // namespace

std::string world_to_yaml(const WorldSpec& w, const StrategyCatalog* catalog) {
  const StrategyInfo* team =
      catalog ? catalog->find(StrategyInfo::Kind::Team, w.team.name) : nullptr;
  const StrategyInfo* evader =
      catalog ? catalog->find(StrategyInfo::Kind::Evader, w.evader_strategy.name) : nullptr;
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << w.name;
  e << YAML::Key << "description" << YAML::Value << w.description;
  if (!w.narrative.empty()) e << YAML::Key << "narrative" << YAML::Value << w.narrative;
  if (!w.plugins.empty()) {  // absolute paths: the written world loads them from anywhere
    e << YAML::Key << "plugins" << YAML::Value << YAML::BeginSeq;
    for (const auto& p : w.plugins) e << p;
    e << YAML::EndSeq;
  }
  e << YAML::Key << "seed" << YAML::Value << w.seed;
  e << YAML::Key << "max_steps" << YAML::Value << w.max_steps;
  e << YAML::Key << "dt" << YAML::Value << num(w.dt);
  e << YAML::Key << "sensor" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "model"
    << YAML::Value << to_string(w.sensor_model);
  if (w.sensor_model == SensorModel::Rays)
    e << YAML::Key << "rays" << YAML::Value << w.rays_per_sector;
  e << YAML::EndMap;
  if (w.bounds)
    e << YAML::Key << "bounds" << YAML::Value << YAML::Flow << YAML::BeginSeq << num(w.bounds->xmin)
      << num(w.bounds->ymin) << num(w.bounds->xmax) << num(w.bounds->ymax) << YAML::EndSeq;
  if (!w.obstacles.empty()) {
    e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
    for (const auto& o : w.obstacles) {
      e << YAML::Flow << YAML::BeginMap;
      switch (o.kind) {
        case Obstacle::Kind::Box:
          e << YAML::Key << "box" << YAML::Value << YAML::BeginMap << YAML::Key << "center"
            << YAML::Value;
          xy(e, o.center);
          e << YAML::Key << "size" << YAML::Value;
          xy(e, o.size);
          e << YAML::Key << "angle_deg" << YAML::Value << exact_degrees(o.angle) << YAML::EndMap;
          break;
        case Obstacle::Kind::Circle:
          e << YAML::Key << "circle" << YAML::Value << YAML::BeginMap << YAML::Key << "center"
            << YAML::Value;
          xy(e, o.center);
          e << YAML::Key << "radius" << YAML::Value << num(o.radius) << YAML::EndMap;
          break;
        case Obstacle::Kind::Polygon:
          e << YAML::Key << "polygon" << YAML::Value << YAML::BeginMap << YAML::Key << "points"
            << YAML::Value << YAML::BeginSeq;
          for (const auto& p : o.points) xy(e, p);
          e << YAML::EndSeq << YAML::EndMap;
          break;
      }
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  e << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : w.robots) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << r.id;
    agent_keys(e, r);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "evader" << YAML::Value << YAML::BeginMap;
  agent_keys(e, w.evader);
  e << YAML::Key << "strategy" << YAML::Value << w.evader_strategy.name;
  params(e, w.evader_strategy.params, evader);
  e << YAML::EndMap;
  e << YAML::Key << "team" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "strategy" << YAML::Value << w.team.name;
  params(e, w.team.params, team);
  e << YAML::EndMap;
  if (!w.events.empty()) {
    e << YAML::Key << "events" << YAML::Value << YAML::BeginSeq;
    for (const auto& ev : w.events) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "at" << YAML::Value << ev.at;
      if (ev.kind == Event::Kind::TeleportEvader) {
        e << YAML::Key << "teleport_evader" << YAML::Value;
        xy(e, ev.position);
      } else {
        e << YAML::Key << "fail" << YAML::Value << ev.robot;
      }
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  // Still to be drawn (a drawn world has none: what was drawn is in its values above).
  if (!w.randomize.empty()) {
    e << YAML::Key << "randomize" << YAML::Value << YAML::BeginMap;
    for (const auto& r : w.randomize)
      e << YAML::Key << r.key << YAML::Value << YAML::Flow << YAML::Load(r.text);
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace hunt
