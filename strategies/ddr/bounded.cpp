// Labels such as (C4) are the decisions listed in docs/decisions.md.
#include "strategies/ddr/bounded.h"

#include <algorithm>
#include <cmath>

namespace hunt::ddr {

namespace {

double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

SummaryValue num(std::string key, double v) { return {std::move(key), v, false, false}; }
SummaryValue integer(std::string key, double v) { return {std::move(key), v, true, false}; }
SummaryValue opt(std::string key, const std::optional<double>& v) {
  return {std::move(key), v.value_or(0.0), false, !v.has_value()};
}

}  // namespace

const schema::ParamTable<BoundedParams>& BoundedParams::table() {
  using namespace schema;
  using P = BoundedParams;
  static const ParamTable<P> t = {
      field(&P::L_goal, number("L_goal", 0.0, true, kInf, false,
                               "goal distance L_G (ddr Simulation 1: 1.25; Simulation 2: 3.0)")),
      field(&P::epsilon, number("epsilon", 0.0, true, kInf, false,
                                "tolerance band half-width epsilon (ddr simulations: 0.20)")),
      field(&P::stop_tolerance,
            number("stop_tolerance", 0.0, false, kInf, false,
                   "end goal_reached once |L - L_goal| <= this (1e-3 reproduces Figs 8 "
                   "and 17; epsilon stops at the band edge)")),
      field(&P::align_tol_deg, align_tol_deg_param()),
      field(
          &P::hold,
          boolean("hold",
                  "after the goal keep holding L with step (i) until max_steps instead of ending")),
      field(&P::remark1_clamp,
            boolean("remark1_clamp",
                    "L_B* = max(L_o*, b) + epsilon (Remark 1); false: L_o* + epsilon")),
      field(&P::turn_rate,
            number(
                "turn_rate", 0.0, true, 1.0, false,
                "step (i) turns at most this fraction of eq. 14's bound (V_p - |u3*|)/b; the paper "
                "gives no turn law, 1 turns as fast as the robot can")),
  };
  return t;
}

ParamInfo align_tol_deg_param() {
  return schema::number("align_tol_deg", BoundedParams{}.align_tol_deg, 0.0, true, 90.0, false,
                        "delta counts as aligned (0 or 180 deg) within this, degrees");
}

std::vector<std::string> BoundedTeam::extra_columns() const {
  return {"L", "delta", "phi", "M", "u1", "u2", "u3", "u4", "phi_dot"};
}

TeamDecision BoundedTeam::decide(const TeamView& view, RngStreams& rng) {
  (void)rng;
  TeamDecision d;
  if (view.robots.empty()) return d;  // the one DDR has failed: nothing to drive
  const RobotObs& r = view.robots.front();
  dt_ = view.dt;
  const double t = (view.tick - 1) * view.dt;  // the time of the state observed now
  if (!started_) {
    k_ = Bounds{r.v_max, view.evader_v_max, r.b};
    T_star_ = T_star(k_, p_.epsilon, p_.remark1_clamp);
    L_B_ = L_B_star(k_, p_.epsilon, p_.remark1_clamp);
  }
  if (!view.evader) {
    // The paper assumes full observation; a DDR world must give the DDR a sensing range
    // larger than any distance it will see. Losing sight is losing the bound.
    lost_sight_ = true;
    d.end = Outcome::Escaped;
    return d;
  }

  // The rod (eq. 15) and the evader's controls as observed over the last tick (C4).
  const Vec2 xe = *view.evader;
  const Vec2 xp = r.pose.p;
  const double th = r.pose.heading;
  const double L = (xp - xe).norm();
  const double phi = rod_angle(xe, xp);
  const double delta = wrap_pi(th - phi);
  const double m = M(L, delta, k_);
  // Before any motion has been observed (the first tick) assume the evader's optimal play
  // (eq. 19 at V_e): what the analysis guards against, and what it does in the paper.
  double u1, u2;
  if (view.tick <= 1) {
    u1 = k_.V_e;
    u2 = u2_star(L, phi, th, k_.b);
  } else {
    const Vec2 v = view.evader_velocity;
    u1 = v.norm();
    u2 = u1 > 0.0 ? wrap_2pi(angle_of(v)) : 0.0;
  }
  const double LG = p_.L_goal;

  if (!started_) {
    started_ = true;
    L_initial_ = L;
    delta_initial_ = delta;
    M_initial_ = m;
  }
  L_last_ = L;
  max_M_ = std::max(max_M_, m);
  const bool in_band = std::abs(L - LG) <= p_.epsilon;
  if (in_band && !band_time_) {
    band_time_ = t;
    L_band_entry_ = L;
  }
  if (band_time_) {
    max_band_excursion_ = std::max(max_band_excursion_, std::abs(L - LG));
    if (!in_band) left_band_ = true;
  }
  // Overshoot (eqs 40–41): how far L has gone past L_G, seen from the side the current
  // (or last) sub-motion started on.
  if (move_sign_ != 0.0) overshoot_ = std::max(overshoot_, -move_sign_ * (L - LG));

  if (phase_ == Phase::Move && move_ticks_left_ == 0) phase_ = Phase::Align;
  if (phase_ == Phase::Align && std::abs(L - LG) <= p_.stop_tolerance) {
    goal_ = true;
    goal_time_ = t;
    if (!p_.hold) {
      d.end = Outcome::GoalReached;
      return d;
    }
    phase_ = Phase::Hold;  // Remark 2: step (i) only from now on
  }
  if (phase_ == Phase::Align && aligned(delta, L, k_.V_e, view.dt, p_.align_tol())) {
    // Step (ii): a new sub-motion from L_C = L (frozen, Remark 2).
    if (!align_time_) align_time_ = t;
    // Whole ticks at full speed: T̂ rounded to the nearest tick, at least one.
    const double That = T_hat(T_star_, L, LG, k_.V_p);
    move_ticks_left_ = std::max(1, static_cast<int>(std::lround(That / view.dt)));
    move_u3_ = step_ii_speed(L, LG, delta, k_.V_p);
    move_sign_ = sgn(L - LG);
    ++submotions_;
    phase_ = Phase::Move;
  }

  AgentDecision a;
  a.id = r.id;
  double u3 = 0.0, u4 = 0.0;
  if (phase_ == Phase::Move) {
    // Straight, full speed, u4 = 0.
    u3 = move_u3_;
    u4 = 0.0;
    --move_ticks_left_;
    a.state = move_sign_ > 0.0 ? "approach" : "retreat";
  } else {
    // Step (i): hold L with u3* (eq. 16) and turn toward alignment (C4).
    double u3s = u3_star(phi, th, u1, u2);
    if (view.tick <= 1 && !(std::abs(u3s) <= k_.V_p)) {
      // M ≥ 0 at the start: the assumed optimal evader would already break the bound, but
      // only an observed motion may end the episode; take the evader as still for now.
      u1 = 0.0;
      u3s = 0.0;
    }
    if (!(std::abs(u3s) <= k_.V_p)) {
      tracking_lost_ = true;  // eq. 18 < 0: no feasible turn, L cannot be held
      d.end = Outcome::Escaped;
      return d;
    }
    u3 = u3s;
    u4 = align_turn_rate(delta, phi_dot_star(L, phi, th, u1, u2), u3s, view.dt, k_.V_p, k_.b,
                         p_.turn_rate);
    if (phase_ == Phase::Align) ++align_ticks_;
    a.state = phase_ == Phase::Align ? "align" : "hold";
  }
  const Controls c = clamp_to_rhombus(u3, u4, k_.V_p, k_.b);  // eq. 14 (a no-op here)
  const double rod = rod_rate(L, phi, th, u1, u2, c.u3);
  if (phase_ == Phase::Align && !align_time_) {
    // The first step (i), tick by tick: what Figs 12-15 plot while the DDR aligns.
    if (!first_align_.ticks++) first_align_.start = {rad2deg(u2), c.u3, c.u4, rod};
    first_align_.end = {rad2deg(u2), c.u3, c.u4, rod};
    first_align_.L_min = std::min(first_align_.L_min, L);
    first_align_.L_max = std::max(first_align_.L_max, L);
  }
  a.command = Command::controls(c.u3, c.u4);
  a.extra = {L, rad2deg(delta), rad2deg(phi), m, u1, rad2deg(u2), c.u3, c.u4, rod};
  d.robots.push_back(std::move(a));
  return d;
}

std::optional<double> BoundedTeam::first_align(double AlignSample::*field, bool start) const {
  if (!align_time_) return std::nullopt;  // the first alignment never ended
  return (start ? first_align_.start : first_align_.end).*field;
}

Outcome BoundedTeam::on_timeout() const {
  // max_steps while the band is held: success. "Held" = entered and never left since.
  if (band_time_ && !left_band_ && std::abs(L_last_ - p_.L_goal) <= p_.epsilon)
    return Outcome::GoalReached;
  return Outcome::Timeout;
}

std::optional<SummaryBlock> BoundedTeam::summary_block() const {
  SummaryBlock b;
  b.name = "ddr";
  const bool hyp = started_ && theorem1_hypotheses(L_initial_, delta_initial_, p_.L_goal,
                                                   p_.epsilon, k_, p_.remark1_clamp);
  const bool hyp_unclamped =
      started_ && theorem1_hypotheses(L_initial_, delta_initial_, p_.L_goal, p_.epsilon, k_, false);
  auto started = [&](double v) { return started_ ? std::optional<double>(v) : std::nullopt; };
  b.values = {
      // summary.json's "ddr" block (docs/results-ddr.md)
      opt("L_final", started(L_last_)),
      num("L_goal", p_.L_goal),
      num("epsilon", p_.epsilon),
      opt("max_M", started(max_M_)),
      opt("M_initial", started(M_initial_)),
      opt("L_o_star", started(L_o_star(k_))),
      opt("L_o_eff", started(L_o_eff(k_))),
      integer("submotions", submotions_),
      opt("align_time", align_time_),
      // The first alignment's first and last tick (Figs 12-15) and the L it held.
      opt("u2_align_start_deg", first_align(&AlignSample::u2_deg, true)),
      opt("u2_align_end_deg", first_align(&AlignSample::u2_deg, false)),  // Fig. 12's end
      opt("u3_align_start", first_align(&AlignSample::u3, true)),
      opt("u3_align_end", first_align(&AlignSample::u3, false)),
      opt("u4_align_start", first_align(&AlignSample::u4, true)),
      opt("u4_align_end", first_align(&AlignSample::u4, false)),
      opt("phi_dot_align_start", first_align(&AlignSample::phi_dot, true)),
      opt("phi_dot_align_end", first_align(&AlignSample::phi_dot, false)),
      opt("L_align_min", align_time_ ? std::optional<double>(first_align_.L_min) : std::nullopt),
      opt("L_align_max", align_time_ ? std::optional<double>(first_align_.L_max) : std::nullopt),
      opt("L_align_spread", align_time_
                                ? std::optional<double>(first_align_.L_max - first_align_.L_min)
                                : std::nullopt),
      // more facts
      num("stop_tolerance", p_.stop_tolerance),
      opt("L_initial", started(L_initial_)),
      opt("delta_initial_deg", started(rad2deg(delta_initial_))),
      opt("L_B_star", started(L_B_)),
      opt("T_star", started(T_star_)),
      integer("hypotheses", hyp ? 1 : 0),
      integer("hypotheses_unclamped", hyp_unclamped ? 1 : 0),
      opt("band_time", band_time_),
      opt("L_band_entry", L_band_entry_),
      opt("goal_time", goal_time_),
      integer("left_band", left_band_ ? 1 : 0),
      num("max_band_excursion", max_band_excursion_),
      num("overshoot", overshoot_),
      num("align_time_total", align_ticks_ * dt_),
      // Ticks of step (i) after the first alignment: a sub-motion that ended misaligned.
      integer("realign_ticks", align_ticks_ - first_align_.ticks),
      integer("tracking_lost", tracking_lost_ ? 1 : 0),
      integer("lost_sight", lost_sight_ ? 1 : 0),
  };
  return b;
}

}  // namespace hunt::ddr
