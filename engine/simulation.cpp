#include "engine/simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace hunt {

namespace {

class StreamsById final : public RngStreams {
 public:
  StreamsById(const std::unordered_map<int, int>& index, std::vector<Rng>& rngs)
      : index_(index), rngs_(rngs) {}
  Rng& robot(int id) override {
    const auto it = index_.find(id);
    if (it == index_.end())
      throw std::out_of_range("no random stream for robot id " + std::to_string(id));
    return rngs_[static_cast<size_t>(it->second)];
  }

 private:
  const std::unordered_map<int, int>& index_;
  std::vector<Rng>& rngs_;
};

AgentState initial_state(const AgentSpec& a) {
  AgentState s;
  s.id = a.id;
  s.role = a.role;
  s.pose = a.pose;
  s.belief = a.pose;
  return s;
}

const AgentSpec& agent_spec(const WorldSpec& spec, int index) {
  return index < static_cast<int>(spec.robots.size()) ? spec.robots[index] : spec.evader;
}

}  // namespace

Simulation::Simulation(const WorldSpec& spec, uint64_t seed, SimulationParts parts)
    : spec_(spec), parts_(parts) {
  if (!parts_.physics || !parts_.team || !parts_.evader || !parts_.planner)
    throw std::invalid_argument("Simulation: every part is required");
  const int n = static_cast<int>(spec.robots.size());
  if (parts_.physics->agent_count() != n + 1)
    throw std::invalid_argument("Simulation: physics world does not match the spec");
  // Who a robot sees matters for local strategies and for teams that ask (it costs a ray
  // cast per pair in range); otherwise only its sighting of the evader does.
  global_team_ = dynamic_cast<TeamStrategy*>(parts_.team);
  local_team_ = dynamic_cast<LocalTeam*>(parts_.team);
  if (!global_team_ == !local_team_)
    throw std::invalid_argument("Simulation: the team must be a TeamStrategy or a LocalTeam");
  team_sight_ = parts_.team->needs_robot_visibility();
  robots_see_all_ = team_sight_ || local_team_;
  capture_applies_ = parts_.team->capture_applies();
  for (const auto& r : spec.robots) {
    state_.agents.push_back(initial_state(r));
    state_.robot_rng.emplace_back(seed, static_cast<uint64_t>(r.id));
  }
  state_.agents.push_back(initial_state(spec.evader));
  state_.event_applied_at.assign(spec.events.size(), 0);
  state_.evader_rng = Rng(seed, kEvaderStream);
  for (int i = 0; i < n; ++i) robot_index_.emplace(spec.robots[i].id, i);
  state_.perception.assign(n + 1, Perception{empty_scan(0.0), {}, false, {}});
  prev_position_.assign(n + 1, Vec2::Zero());

  // Noise draws come from their own per-robot streams, so the decisions' streams
  // (robot_rng, evader_rng) draw exactly what they draw without noise.
  noise_ = NoiseModel::from(spec.team.params);
  for (const auto& r : spec.robots)
    state_.noise_rng.emplace_back(seed, kNoiseStreamBase + static_cast<uint64_t>(r.id));
}

void Simulation::restore(const SimState& s) {
  const size_t n = spec_.robots.size();
  const auto bad = [](const std::string& why) {
    return std::invalid_argument("Simulation::restore: the state " + why);
  };
  if (s.agents.size() != n + 1 || s.perception.size() != n + 1)
    throw bad("has " + std::to_string(s.agents.size()) + " agents, the world " +
              std::to_string(n + 1));
  if (s.robot_rng.size() != n || s.noise_rng.size() != n)
    throw bad("has another number of random streams");
  for (size_t i = 0; i < n; ++i)
    if (s.agents[i].id != spec_.robots[i].id || s.agents[i].role != Role::Robot)
      throw bad("has robot id " + std::to_string(s.agents[i].id) + " where the world has " +
                std::to_string(spec_.robots[i].id));
  if (s.agents[n].role != Role::Evader) throw bad("has no evader last");
  state_ = s;
  evader_sensed_ = false;
}

const Pose& Simulation::believed_pose(int i) const {
  const AgentState& a = state_.agents[i];
  return noise_.slip() ? a.belief : a.pose;
}

Vec2 Simulation::perceived_world(int i, int j) const {
  // The measurement is relative (Σ_i of the true pose, plus perception noise); the team
  // places it in the world through what robot i believes its pose to be.
  Vec2 rel = PolarFrame::of_pose(state_.agents[i].pose).to_local(state_.agents[j].pose.p);
  if (noise_.sense()) rel += sense_noise(i, j);
  return PolarFrame::of_pose(believed_pose(i)).to_world(rel);
}

Vec2 Simulation::sense_noise(int i, int j) const {
  const Perception& p = state_.perception[i];
  const std::vector<int>& seen = p.visible;
  const auto it = std::lower_bound(seen.begin(), seen.end(), j);
  if (it == seen.end() || *it != j) return Vec2::Zero();  // not measured this tick
  return p.sense_noise[static_cast<size_t>(it - seen.begin())];
}

// One draw per measurement actually made: robot i measures what it sees this tick, in
// ascending agent order, so the cost follows what is in sight, not N².
void Simulation::draw_sense_noise() {
  const int n = static_cast<int>(spec_.robots.size());
  const double sg = noise_.sense_sigma;
  for (int i = 0; i < n; ++i) {
    Perception& p = state_.perception[i];
    p.sense_noise.clear();
    if (state_.agents[i].failed) continue;
    Rng& g = state_.noise_rng[i];
    for (size_t k = 0; k < p.visible.size(); ++k) {
      const double dx = g.normal();
      const double dy = g.normal();
      p.sense_noise.emplace_back(sg * dx, sg * dy);
    }
  }
}

// Wheel slip on one commanded turn-and-step (docs/worlds.md "Noise"). A disc robot of
// radius r drives two wheels 2r apart; each wheel's travel is scaled by (1 + σ·N(0,1)):
//   turn in place (wheels ∓β·r):  β' = β·(1 + σ(a1 + a2)/2)
//   step (both wheels ρ):         ρ' = ρ·(1 + σ(b1 + b2)/2),  heading drift δ = ρσ(b2 − b1)/(2r)
// The robot moves ρ' along the chord of its arc (heading + β' + δ/2) and ends at heading
// + β' + δ. The turn's own translation residue (β·r·σ(a2 − a1)/2, under 10⁻³) is neglected.
Motion Simulation::slip(int i, const Motion& m, double radius, double& drift) {
  Rng& g = state_.noise_rng[i];
  const double sg = noise_.slip_sigma;
  const double a1 = g.normal(), a2 = g.normal(), b1 = g.normal(), b2 = g.normal();
  Motion x = m;
  x.beta = m.beta * (1.0 + sg * 0.5 * (a1 + a2));
  x.step = std::max(0.0, m.step * (1.0 + sg * 0.5 * (b1 + b2)));
  drift = m.step * sg * (b2 - b1) / (2.0 * radius);
  return x;
}

bool Simulation::evader_fits_at(const Vec2& p) const {
  for (size_t i = 0; i < spec_.robots.size(); ++i)
    if ((state_.agents[i].pose.p - p).norm() < spec_.robots[i].radius + spec_.evader.radius)
      return false;
  return true;
}

void Simulation::apply_events() {
  const int t = state_.tick + 1;
  for (size_t k = 0; k < spec_.events.size(); ++k) {
    const Event& e = spec_.events[k];
    if (state_.event_applied_at[k] != 0 || e.at > t) continue;
    if (e.kind == Event::Kind::TeleportEvader) {
      // A hand cannot put the evader where a robot is: the teleport waits until the
      // target disc is free of every robot (the loader refuses targets on obstacles, walls
      // and starting poses; only the robots move). summary.json says when it happened.
      if (!evader_fits_at(e.position)) continue;
      parts_.physics->teleport(state_.evader_index(), e.position);
      state_.agents.back().pose.p = e.position;
      evader_sensed_ = false;
      // An earlier one still waiting is overtaken, not applied after.
      for (size_t j = 0; j < k; ++j)
        if (spec_.events[j].kind == Event::Kind::TeleportEvader && state_.event_applied_at[j] == 0)
          state_.event_applied_at[j] = -1;
    } else {
      for (size_t i = 0; i < spec_.robots.size(); ++i)
        if (spec_.robots[i].id == e.robot && !state_.agents[i].failed) {
          state_.agents[i].failed = true;
          parts_.physics->freeze(static_cast<int>(i));
        }
    }
    state_.event_applied_at[k] = t;
  }
  for (size_t i = 0; i < spec_.robots.size(); ++i) {
    const auto& f = spec_.robots[i].fail_at;
    if (f && *f == t && !state_.agents[i].failed) {
      state_.agents[i].failed = true;
      parts_.physics->freeze(static_cast<int>(i));
    }
  }
}

void Simulation::sense() {
  const int n = static_cast<int>(spec_.robots.size());
  const int e = n;
  // The evader's view lists the robots it sees.
  for (int i = 0; i <= n; ++i) {
    Perception& p = state_.perception[i];
    if (i < n && state_.agents[i].failed) {
      p.sees_evader = false;
      p.visible.clear();
      continue;
    }
    if (i == e && evader_sensed_) continue;  // check_capture sensed it where it still is
    parts_.physics->sense(i, state_.agents[i].pose.heading, i < n && !robots_see_all_, p.scan,
                          p.visible);
    if (i < n) p.sees_evader = !p.visible.empty() && p.visible.back() == e;
  }
  evader_sensed_ = false;
  if (noise_.sense()) draw_sense_noise();
}

TeamView Simulation::team_view() const {
  TeamView v;
  fill_team_view(v);
  return v;
}

void Simulation::fill_team_view(TeamView& v) const {
  // Refilled in place each tick, so a large team's view reuses its buffers.
  v.tick = state_.tick + 1;
  v.dt = spec_.dt;
  v.failed.clear();
  v.evader_seen_by.clear();
  v.evader.reset();
  v.evader_heading = 0.0;
  v.evader_velocity = Vec2::Zero();
  const int n = static_cast<int>(spec_.robots.size());
  size_t count = 0;
  for (int i = 0; i < n; ++i) count += state_.agents[i].failed ? 0 : 1;
  v.robots.resize(count);
  size_t at = 0;
  for (int i = 0; i < n; ++i) {
    const AgentState& s = state_.agents[i];
    if (s.failed) {
      v.failed.push_back(s.id);
      continue;
    }
    const AgentSpec& a = spec_.robots[i];
    RobotObs& o = v.robots[at++];
    o.sees_robots.clear();
    o.id = s.id;
    o.pose = believed_pose(i);  // the true pose unless slip makes odometry drift
    const Perception& seen = state_.perception[i];
    o.scan = seen.scan;
    o.sees_evader = seen.sees_evader;
    o.body() = a.body();
    if (team_sight_)
      for (int j : seen.visible)
        if (j < n) o.sees_robots.push_back(state_.agents[j].id);
    if (o.sees_evader) v.evader_seen_by.push_back(s.id);
  }
  const AgentState& ev = state_.evader();
  if (!v.evader_seen_by.empty()) {
    if (!noise_.slip() && !noise_.sense()) {
      v.evader = ev.pose.p;
      v.evader_heading = ev.pose.heading;
      v.evader_velocity = ev.velocity;
    } else {
      // Each seeing robot's measurement, placed through its own believed pose; the team
      // fuses them by averaging. Heading and velocity are rotated by the first seeing
      // robot's heading error.
      Vec2 sum = Vec2::Zero();
      int k = 0, first = -1;
      for (int i = 0; i < n; ++i) {
        if (state_.agents[i].failed || !state_.perception[i].sees_evader) continue;
        sum += perceived_world(i, n);
        if (first < 0) first = i;
        ++k;
      }
      const double off = believed_pose(first).heading - state_.agents[first].pose.heading;
      v.evader = sum / k;
      v.evader_heading = wrap_2pi(ev.pose.heading + off);
      v.evader_velocity = rotate(ev.velocity, off);
    }
  }
  v.evader_body = spec_.evader.body();
  v.evader_v_max = spec_.evader.kinematics == Kinematics::Step ? spec_.evader.max_step / spec_.dt
                                                               : spec_.evader.v_max;
}

LocalView Simulation::local_view(int i) const {
  const int n = static_cast<int>(spec_.robots.size());
  const AgentState& s = state_.agents[i];
  const AgentSpec& a = spec_.robots[i];
  const PolarFrame frame = PolarFrame::of_pose(s.pose);
  const Perception& seen = state_.perception[i];
  LocalView v;
  v.tick = state_.tick + 1;
  v.dt = spec_.dt;
  v.self = s.id;
  v.scan = seen.scan;
  v.body() = a.body();
  // What it believes it did: the commanded motion (equal to the executed one without slip).
  v.last_beta = s.commanded.beta;
  v.last_step = s.commanded.step;
  const bool noisy = noise_.sense();
  for (size_t k = 0; k < seen.visible.size(); ++k) {
    const int j = seen.visible[k];
    if (j >= n) continue;
    const AgentState& o = state_.agents[j];
    Vec2 p = frame.to_local(o.pose.p);
    if (noisy) p += seen.sense_noise[k];
    v.robots.push_back({o.id, p, wrap_pi(o.pose.heading - s.pose.heading)});
  }
  if (seen.sees_evader) {
    const AgentState& ev = state_.evader();
    Vec2 p = frame.to_local(ev.pose.p);
    if (noisy) p += sense_noise(i, n);
    v.evader = LocalSeen{0, p, wrap_pi(ev.pose.heading - s.pose.heading)};
  }
  return v;
}

EvaderView Simulation::evader_view() const {
  const int n = static_cast<int>(spec_.robots.size());
  const AgentState& ev = state_.evader();
  EvaderView v;
  v.tick = state_.tick + 1;
  v.dt = spec_.dt;
  v.pose = ev.pose;
  v.scan = state_.perception[n].scan;
  v.body() = spec_.evader.body();
  for (int j : state_.perception[n].visible) {
    const AgentSpec& a = spec_.robots[j];
    EvaderView::Seen& seen = v.robots.emplace_back();
    seen.body() = a.body();
    seen.id = a.id;
    seen.pose = state_.agents[j].pose;
  }
  return v;
}

Motion Simulation::plan_motion(int i, const Command& cmd, bool local_frame) const {
  const AgentSpec& a = agent_spec(spec_, i);
  // A world-frame target is brought into the robot's frame through the pose it believes.
  const bool robot = i < static_cast<int>(spec_.robots.size());
  const Pose& pose = robot ? believed_pose(i) : state_.agents[i].pose;
  const PolarFrame frame = PolarFrame::of_pose(pose);
  if (cmd.kind == Command::Kind::Position) {
    const Vec2 local = local_frame ? cmd.target : frame.to_local(cmd.target);
    const double rho_r = local.norm();
    const double theta_r = rho_r > 0.0 ? angle_of(local) : 0.0;
    const double rho_a = std::min(a.max_step, rho_r);  // docs/decisions.md A8: no overshoot
    return parts_.planner->plan(state_.perception[i].scan, rho_r, theta_r, rho_a);
  }
  // Direction: an ideal direction of any length; the step is the requested one.
  const Vec2 d = local_frame ? cmd.target : rotate(cmd.target, -pose.heading);
  const double theta_r = d.norm() > 0.0 ? angle_of(d) : 0.0;
  const double rho_a = cmd.step < 0.0 ? a.max_step : std::min(cmd.step, a.max_step);
  return parts_.planner->plan(state_.perception[i].scan, rho_a, theta_r, rho_a);
}

void Simulation::actuate(int i, const Command& cmd, bool local_frame) {
  AgentState& s = state_.agents[i];
  const AgentSpec& a = agent_spec(spec_, i);
  const double dt = spec_.dt;
  s.controls[0] = s.controls[1] = 0.0;
  s.motion = Motion{0.0, 0.0, true};
  s.commanded = s.motion;
  switch (cmd.kind) {
    case Command::Kind::Stay:
      parts_.physics->set_velocity(i, Vec2::Zero());
      return;
    case Command::Kind::Position:
    case Command::Kind::Direction:
    case Command::Kind::Motion: {
      if (a.kinematics != Kinematics::Step)
        throw std::logic_error("a turn-and-step command for an agent with " +
                               std::string(to_string(a.kinematics)) + " kinematics");
      Motion m = cmd.kind == Command::Kind::Motion ? cmd.motion : plan_motion(i, cmd, local_frame);
      m.step = std::clamp(m.step, 0.0, a.max_step);
      s.commanded = m;
      if (i < static_cast<int>(spec_.robots.size()) && noise_.slip()) {
        // Odometry integrates the command; the wheels execute it with slip.
        Pose& b = s.belief;
        b.heading = wrap_2pi(b.heading + m.beta);
        b.p += m.step * unit(b.heading);
        double drift = 0.0;
        const Motion x = slip(i, m, a.radius, drift);
        const double h = s.pose.heading + x.beta;
        s.motion = Motion{x.beta + drift, x.step, m.feasible};  // net heading change, step
        parts_.physics->set_velocity(i, (x.step / dt) * unit(h + 0.5 * drift));
        s.pose.heading = wrap_2pi(h + drift);
        return;
      }
      s.motion = m;
      s.pose.heading = wrap_2pi(s.pose.heading + m.beta);  // turn first, then move (eq. 8)
      parts_.physics->set_velocity(i, (m.step / dt) * unit(s.pose.heading));
      return;
    }
    case Command::Kind::Controls: {
      if (a.kinematics == Kinematics::Differential) {
        // Eq. 14: |u4| <= (V_p − |u3|) / b, with |u3| <= V_p.
        const double u3 = std::clamp(cmd.c1, -a.v_max, a.v_max);
        const double w = (a.v_max - std::abs(u3)) / a.b;
        const double u4 = std::clamp(cmd.c2, -w, w);
        s.controls[0] = u3;
        s.controls[1] = u4;
        // Explicit Euler on eq. 1: the position moves along the heading at the tick's start.
        parts_.physics->set_velocity(i, u3 * unit(s.pose.heading));
        s.pose.heading = wrap_2pi(s.pose.heading + u4 * dt);
      } else if (a.kinematics == Kinematics::Omni) {
        const double u1 = std::clamp(cmd.c1, 0.0, a.v_max);
        const double u2 = wrap_2pi(cmd.c2);
        s.controls[0] = u1;
        s.controls[1] = u2;
        parts_.physics->set_velocity(i, u1 * unit(u2));
        if (u1 > 0.0) s.pose.heading = u2;
      } else {
        throw std::logic_error("kinematic controls for a step agent");
      }
      return;
    }
  }
}

void Simulation::check_capture() {
  if (!capture_applies_ || done()) return;
  const int e = state_.evader_index();
  Perception& p = state_.perception[e];
  parts_.physics->sense(e, state_.agents[e].pose.heading, false, p.scan, p.visible);
  // Nothing moves before the next tick's sense() but a scripted teleport (a robot failing
  // only freezes where it stands), so that sense() keeps this reading of the evader.
  evader_sensed_ = true;
  if (parts_.evader->captured(evader_view())) {
    state_.outcome = Outcome::Captured;
    state_.capture_step = state_.tick;
  }
}

void Simulation::start(Recorder* recorder) {
  state_.tick = 0;
  state_.prepared = false;
  for (size_t i = 0; i < state_.agents.size(); ++i)
    state_.agents[i].pose.p = parts_.physics->position(static_cast<int>(i));
  for (size_t i = 0; i < spec_.robots.size(); ++i) state_.agents[i].belief = state_.agents[i].pose;
  state_.min_clearance = std::min(state_.min_clearance, parts_.physics->min_clearance());
  sense();  // so views are valid before the first tick
  if (recorder) {
    TickRecord rec;
    rec.robot.assign(spec_.robots.size(), nullptr);
    recorder->record(spec_, state_, rec);
  }
  check_capture();
  if (!done() && spec_.max_steps <= 0) state_.outcome = Outcome::Timeout;
}

void Simulation::prepare_tick() {
  if (state_.prepared) return;
  if (!done()) apply_events();  // nothing is scripted after the end
  sense();
  state_.prepared = true;
}

void Simulation::tick(Recorder* recorder) {
  if (done()) return;
  prepare_tick();
  state_.prepared = false;

  const int n = static_cast<int>(spec_.robots.size());
  if (!state_.first_seen)  // sense() leaves a failed robot's sees_evader false
    for (int i = 0; i < n; ++i)
      if (state_.perception[i].sees_evader) {
        state_.first_seen = state_.tick + 1;
        break;
      }
  const bool local = local_team_ != nullptr;
  TeamDecision team;
  if (local) {
    for (int i = 0; i < n; ++i) {
      if (state_.agents[i].failed) continue;
      const int id = state_.agents[i].id;
      AgentDecision d = local_team_->controller(id).decide(local_view(i), state_.robot_rng[i]);
      d.id = id;
      if (d.ideal) d.ideal = PolarFrame::of_pose(state_.agents[i].pose).to_world(*d.ideal);
      team.robots.push_back(std::move(d));
    }
  } else {
    StreamsById streams(robot_index_, state_.robot_rng);
    fill_team_view(team_view_);
    team = global_team_->decide(team_view_, streams);
  }
  if (team.end != Outcome::Running) {  // the strategy ends the episode before moving
    state_.outcome = team.end;
    return;
  }
  const EvaderDecision evader = parts_.evader->decide(evader_view(), state_.evader_rng);

  // Actuate: robots follow their decisions; failed or undecided robots stay.
  TickRecord rec;
  rec.team = &team;
  rec.evader = &evader;
  rec.robot.assign(n, nullptr);
  for (const auto& d : team.robots) {
    const auto it = robot_index_.find(d.id);
    if (it != robot_index_.end() && !state_.agents[it->second].failed) rec.robot[it->second] = &d;
  }
  for (int i = 0; i <= n; ++i) prev_position_[i] = state_.agents[i].pose.p;
  for (int i = 0; i < n; ++i) {
    if (state_.agents[i].failed || !rec.robot[i]) {
      actuate(i, Command::stay(), false);
      continue;
    }
    actuate(i, rec.robot[i]->command, local);
  }
  actuate(n, evader.command, true);

  parts_.physics->step(spec_.dt);
  state_.tick += 1;
  for (int i = 0; i <= n; ++i) {
    AgentState& s = state_.agents[i];
    s.pose.p = parts_.physics->position(i);
    s.velocity = (s.pose.p - prev_position_[i]) / spec_.dt;
  }
  if (noise_.slip())  // slip applies to step kinematics; other robots localise exactly
    for (int i = 0; i < n; ++i)
      if (spec_.robots[i].kinematics != Kinematics::Step)
        state_.agents[i].belief = state_.agents[i].pose;
  state_.collisions += parts_.physics->contacts_begun_last_step();
  state_.min_clearance =
      std::min(state_.min_clearance, parts_.physics->min_clearance_below(state_.min_clearance));

  if (recorder) recorder->record(spec_, state_, rec);
  check_capture();
  if (!done() && state_.tick >= spec_.max_steps) state_.outcome = parts_.team->on_timeout();
}

Outcome Simulation::run(Recorder* recorder, const std::atomic<bool>* cancel) {
  start(recorder);
  while (!done() && !(cancel && cancel->load(std::memory_order_relaxed))) tick(recorder);
  return state_.outcome;
}

}  // namespace hunt
