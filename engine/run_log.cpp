#include "engine/run_log.h"

#include <algorithm>
#include <limits>

#include "engine/convex_polygon.h"

namespace hunt {

namespace {

// Signed distance from p to a counter-clockwise convex polygon's boundary (negative inside).
double signed_polygon_distance(const std::vector<Vec2>& ccw, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  bool inside = ccw.size() >= 3;
  for (size_t i = 0; i < ccw.size(); ++i) {
    const Vec2& a = ccw[i];
    const Vec2& b = ccw[(i + 1) % ccw.size()];
    d = std::min(d, distance_to_segment(p, a, b));
    if (cross(b - a, p - a) < 0.0) inside = false;
  }
  return inside ? -d : d;
}

// The state trace.csv writes for robot i at this record (recording/trace_writer.cpp).
std::string robot_state(const SimState& state, const TickRecord& tick, size_t i) {
  if (state.agents[i].failed) return "failed";
  const AgentDecision* d = i < tick.robot.size() ? tick.robot[i] : nullptr;
  if (d) return d->state;
  return tick.team ? "idle" : "start";
}

}  // namespace

int RunLog::index_of(int id) const {
  for (size_t i = 0; i < robots.size(); ++i)
    if (robots[i].id == id) return static_cast<int>(i);
  return -1;
}

const std::string& RunLog::state(int robot, int step) const {
  static const std::string none;
  const auto& spans = robots.at(robot).spans;
  // The last span starting at or before `step`.
  auto it = std::upper_bound(spans.begin(), spans.end(), step,
                             [](int s, const LogSpan& sp) { return s < sp.from; });
  if (it == spans.begin()) return none;
  --it;
  return step <= it->to ? it->state : none;
}

double wall_clearance(const Bounds& b, const Vec2& p, double r) {
  const double d = std::min({p.x() - b.xmin, b.xmax - p.x(), p.y() - b.ymin, b.ymax - p.y()});
  return d - r;
}

double obstacle_clearance(const Obstacle& o, const Vec2& p, double r) {
  if (o.kind == Obstacle::Kind::Circle) return (p - o.center).norm() - o.radius - r;
  // Boxes carry their corners in `points` after loading; a hand-built box may not.
  const std::vector<Vec2> pts = o.kind == Obstacle::Kind::Box && o.points.empty()
                                    ? box_corners(o.center, o.size, o.angle)
                                    : o.points;
  return signed_polygon_distance(counter_clockwise(pts), p) - r;
}

CaptureGeometry capture_geometry(const WorldSpec& spec, int step, const std::vector<Vec2>& robots,
                                 const Vec2& evader) {
  CaptureGeometry g;
  g.step = step;
  for (const Vec2& p : robots) g.robot_distance.push_back((p - evader).norm());
  const double r = spec.evader.radius;
  if (spec.bounds) g.wall_clearance = wall_clearance(*spec.bounds, evader, r);
  for (const Obstacle& o : spec.obstacles) {
    const double c = obstacle_clearance(o, evader, r);
    if (!g.obstacle_clearance || c < *g.obstacle_clearance) g.obstacle_clearance = c;
  }
  return g;
}

void RunLogRecorder::record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) {
  const size_t n = spec.robots.size();
  if (log_.robots.empty()) {
    log_.robots.resize(n);
    for (size_t i = 0; i < n; ++i) log_.robots[i].id = spec.robots[i].id;
    robot_positions_.assign(n, Vec2::Zero());
  }
  const int step = state.tick;
  for (size_t i = 0; i < n; ++i) {
    RobotRun& r = log_.robots[i];
    std::string st = robot_state(state, tick, i);
    if (state.agents[i].failed && !r.failed_at) r.failed_at = step;
    // Steps are recorded consecutively, so a span grows while the state holds.
    if (!r.spans.empty() && r.spans.back().state == st && r.spans.back().to + 1 == step)
      r.spans.back().to = step;
    else
      r.spans.push_back({std::move(st), step, step});
    robot_positions_[i] = state.agents[i].pose.p;
  }
  evader_position_ = state.evader().pose.p;
  log_.last_step = step;
}

RunLog RunLogRecorder::finish(const WorldSpec& spec, Outcome outcome,
                              std::optional<int> capture_step) const {
  RunLog log = log_;
  log.outcome = outcome;
  log.capture_step = capture_step;
  if (log.last_step >= 0)
    log.final_geometry = capture_geometry(spec, log.last_step, robot_positions_, evader_position_);
  return log;
}

}  // namespace hunt
