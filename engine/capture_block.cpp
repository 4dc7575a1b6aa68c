#include "engine/capture_block.h"

#include <algorithm>

#include "strategies/catalog.h"

namespace hunt {

namespace {

SummaryValue number(const char* key, std::optional<double> v, bool integer = false) {
  SummaryValue s;
  s.key = key;
  s.null = !v;
  s.value = v.value_or(0.0);
  s.integer = integer;
  return s;
}

}  // namespace

bool world_hunts(const WorldSpec& spec) {
  const StrategyInfo* info = strategy_catalog().find(StrategyInfo::Kind::Team, spec.team.name);
  return info ? info->capture_applies : true;
}

int sectors_blocked_by_walls(const SectorScan& scan) {
  int n = 0;
  for (const SectorReading& s : scan.sectors)
    if (s.hit && (s.what == HitKind::Wall || s.what == HitKind::Obstacle)) ++n;
  return n;
}

CaptureFacts capture_facts(const CaptureGeometry& g, const std::vector<bool>& failed,
                           const SectorScan* evader_scan) {
  CaptureFacts f;
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < g.robot_distance.size(); ++i) {
    if (i < failed.size() && failed[i]) continue;  // a stopped robot does not capture
    const double d = g.robot_distance[i];
    f.robot_min_distance = f.robot_min_distance ? std::min(*f.robot_min_distance, d) : d;
    f.robot_max_distance = f.robot_max_distance ? std::max(*f.robot_max_distance, d) : d;
    sum += d;
    ++n;
  }
  if (n > 0) f.robot_mean_distance = sum / n;
  f.evader_wall_clearance = g.wall_clearance;
  f.evader_obstacle_clearance = g.obstacle_clearance;
  if (evader_scan) f.evader_blocked_by_walls = sectors_blocked_by_walls(*evader_scan);
  return f;
}

CaptureFacts episode_capture_facts(const WorldSpec& spec, const SimState& state,
                                   const Physics& physics) {
  if (state.outcome != Outcome::Captured) return {};
  const size_t n = spec.robots.size();
  std::vector<Vec2> robots;
  std::vector<bool> failed;
  for (size_t i = 0; i < n && i < state.agents.size(); ++i) {
    robots.push_back(state.agents[i].pose.p);
    failed.push_back(state.agents[i].failed);
  }
  const AgentState& evader = state.evader();
  const CaptureGeometry g = capture_geometry(spec, state.tick, robots, evader.pose.p);
  // The loop stops at the capture, so the physics world still holds the capture step.
  const SectorScan scan = physics.scan(state.evader_index(), evader.pose.heading);
  return capture_facts(g, failed, &scan);
}

SummaryBlock capture_block(const CaptureFacts& f) {
  SummaryBlock b;
  b.name = "capture";
  b.values.push_back(number("robot_min_distance", f.robot_min_distance));
  b.values.push_back(number("robot_max_distance", f.robot_max_distance));
  b.values.push_back(number("robot_mean_distance", f.robot_mean_distance));
  b.values.push_back(number("evader_wall_clearance", f.evader_wall_clearance));
  b.values.push_back(number("evader_obstacle_clearance", f.evader_obstacle_clearance));
  std::optional<double> blocked;
  if (f.evader_blocked_by_walls) blocked = *f.evader_blocked_by_walls;
  b.values.push_back(number("evader_blocked_by_walls", blocked, true));
  return b;
}

}  // namespace hunt
