// `hunt probe WORLD [--step K]`: what every agent's range sensor reads at one step, as CSV on
// stdout; nothing is written. The episode runs as in `hunt run` (a hunt::Episode: the world's
// strategies, seed and overrides) for K ticks, then each agent is scanned on the live physics
// world at its heading: the distances `hunt run --trace-sensors` writes as s0..s8 for step K.
//
// Columns: agent (the robot's id, or `evader`); s0..s8, the distance from the agent's centre
// to the nearest surface seen in sector t (the sensing range when nothing is within it);
// h0..h8, what that surface is: `robot:ID`, `evader`, `obstacle:INDEX` (world-file order),
// `wall:INDEX` (0 bottom, 1 right, 2 top, 3 left), or empty; x, y, heading_deg; sees_evader,
// for robots 1 when the evader is within range and in line of sight, else 0 (empty on the
// evader's row). Numbers are the shortest text that reads back to the same double, heading_deg
// that of the degrees rounded to 12 significant digits (the conversion's noise). Rows: the
// robots by ascending id, then the evader. A failed robot is a frozen body: its row is what
// it would sense from where it stopped.
#include <algorithm>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "engine/run_episode.h"
#include "engine/episode_parts.h"
#include "engine/number_format.h"

namespace hunt {

namespace {

std::string hit_text(const SectorReading& r) {
  if (!r.hit) return "";
  switch (r.what) {
    case HitKind::Robot:
      return "robot:" + std::to_string(r.id);
    case HitKind::Evader:
      return "evader";
    case HitKind::Obstacle:
      return "obstacle:" + std::to_string(r.id);
    case HitKind::Wall:
      return "wall:" + std::to_string(r.id);
    case HitKind::None:
      break;
  }
  return "";
}

}  // namespace

int probe_command(const ProbeOptions& o, std::ostream& out, std::ostream& err) {
  if (o.step < 0) throw UsageError("--step " + std::to_string(o.step) + ": must be 0 or more");
  const WorldSpec spec = load_world_for_run(o.world, o.sets, strategy_option(o.strategy), o.seed);

  Episode episode(spec);
  parts_of(episode).world.disable_snapshots();
  episode.step(o.step);
  const SimState& state = episode.state();
  if (state.tick < o.step)
    err << "hunt: note: the episode ended (" << to_string(state.outcome) << ") at step "
        << state.tick << ", before --step " << o.step << "; these are the readings at step "
        << state.tick << "\n";

  const int n = static_cast<int>(spec.robots.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return spec.robots[a].id < spec.robots[b].id; });
  order.push_back(n);  // the evader last

  std::string csv = "agent";
  for (int t = 0; t < kSectors; ++t) csv += ",s" + std::to_string(t);
  for (int t = 0; t < kSectors; ++t) csv += ",h" + std::to_string(t);
  csv += ",x,y,heading_deg,sees_evader\n";
  const Physics& physics = parts_of(episode).world;
  for (const int i : order) {
    const AgentState& a = state.agents[i];
    const bool robot = i < n;
    const SectorScan scan = physics.scan(i, a.pose.heading);
    csv += robot ? std::to_string(a.id) : std::string("evader");
    for (const SectorReading& r : scan.sectors) {
      csv += ',';
      append_double(csv, r.distance);
    }
    for (const SectorReading& r : scan.sectors) csv += "," + hit_text(r);
    csv += "," + fmt_double(a.pose.p.x()) + "," + fmt_double(a.pose.p.y()) + "," +
           fmt_degrees(a.pose.heading) + ",";
    if (robot) csv += physics.sees(i, n) ? '1' : '0';
    csv += '\n';
  }
  out << csv;
  out.flush();
  return 0;
}

}  // namespace hunt
