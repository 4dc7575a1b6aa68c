#include "strategies/ddr/evaders.h"

#include <cmath>

#include "strategies/ddr/analysis.h"
#include "strategies/ddr/bounded.h"

namespace hunt::ddr {

namespace {

double get(const Params& p, const char* key, double fallback) {
  const auto it = p.find(key);
  return it == p.end() ? fallback : it->second;
}

EvaderDecision controls(double u1, double u2, std::string state) {
  EvaderDecision d;
  d.command = Command::controls(u1, u2);
  d.state = std::move(state);
  d.extra = {u1, rad2deg(wrap_2pi(u2))};
  return d;
}

EvaderDecision blind() {
  EvaderDecision d = controls(0.0, 0.0, "blind");
  d.command = Command::stay();
  return d;
}

}  // namespace

namespace {

ParamInfo L_goal_evader() {
  return schema::number("L_goal", 0.0, false, schema::kInf, false,
                        "the goal distance the evader plays against; 0: the team's L_goal");
}

}  // namespace

const schema::ParamTable<OptimalParams>& OptimalParams::table() {
  using namespace schema;
  using P = OptimalParams;
  static const ParamTable<P> t = {
      field(&P::radial,
            integer("radial", -1, 1,
                    "motion while the DDR is aligned (step ii): 1 away (Simulation 1), "
                    "-1 toward (Simulation 2), 0 against the goal (away iff L > L_goal)")),
      field(&P::L_goal, L_goal_evader()),
      field(&P::align_tol_deg, align_tol_deg_param()),
  };
  return t;
}

const schema::ParamTable<AdversaryParams>& AdversaryParams::table() {
  using namespace schema;
  using P = AdversaryParams;
  static const ParamTable<P> t = {
      field(&P::L_goal, L_goal_evader()),
      field(&P::directions, integer("directions", 4, 100000, "candidate headings per tick (360)")),
      field(&P::predict,
            boolean("predict",
                    "extrapolate the DDR's last-tick motion (else: the DDR stands still)")),
  };
  return t;
}

const schema::ParamTable<RandomOmniParams>& RandomOmniParams::table() {
  using namespace schema;
  using P = RandomOmniParams;
  static const ParamTable<P> t = {
      field(&P::mean_hold, number("mean_hold", 0.0, true, kInf, false,
                                  "mean time between direction changes, seconds (0.5)")),
      field(&P::full_speed,
            boolean("full_speed", "move at V_e (else a uniform speed in [0, V_e])")),
  };
  return t;
}

double evader_L_goal(const WorldSpec& w) {
  const double own = get(w.evader_strategy.params, "L_goal", 0.0);  // 0: not given
  if (own > 0.0) return own;
  return BoundedParams::from(w.team.params).L_goal;
}

// --- ddr-optimal ---------------------------------------------------------------------------

OptimalEvader::OptimalEvader(const Params& params, double L_goal) : L_goal_(L_goal) {
  const OptimalParams p = OptimalParams::from(params);
  radial_ = p.radial;
  align_tol_ = deg2rad(p.align_tol_deg);
}

EvaderDecision OptimalEvader::decide(const EvaderView& view, Rng& rng) {
  (void)rng;
  if (view.robots.empty()) {
    prev_p_.reset();
    return blind();
  }
  const auto& ddr = view.robots.front();
  const Vec2 xe = view.pose.p;
  const double L = (ddr.pose.p - xe).norm();
  const double phi = rod_angle(xe, ddr.pose.p);
  const double delta = ddr.pose.heading - phi;
  const double V_e = view.v_max;
  // Is the DDR in step (ii)? It starts one exactly when it sees itself aligned (the same
  // test, same tolerance, same tick), and then drives straight: u4 = 0 leaves its heading
  // bit-for-bit unchanged. Testing the straight drive as well keeps the evader radial for
  // the whole sub-motion even when δ grows past the tolerance during it: the residue step (i)
  // leaves turns the rod while the heading is fixed (docs/results-ddr.md, Simulation 1).
  const bool straight = prev_p_ && std::abs(wrap_pi(ddr.pose.heading - prev_heading_)) <= 1e-12 &&
                        (ddr.pose.p - *prev_p_).norm() > 0.0;
  prev_p_ = ddr.pose.p;
  prev_heading_ = ddr.pose.heading;
  if (aligned(delta, L, V_e, view.dt, align_tol_) || straight) {
    // The DDR is aligned: it is in step (ii). Move along the rod (ddr §5).
    const bool away = radial_ > 0 || (radial_ == 0 && L > L_goal_);
    return away ? controls(V_e, phi + kPi, "flee") : controls(V_e, phi, "approach");
  }
  return controls(V_e, u2_star(L, phi, ddr.pose.heading, ddr.b), "optimal");  // eq. 19
}

// --- ddr-adversary -------------------------------------------------------------------------

AdversaryEvader::AdversaryEvader(const Params& params, double L_goal) : L_goal_(L_goal) {
  const AdversaryParams p = AdversaryParams::from(params);
  directions_ = p.directions;
  predict_ = p.predict;
}

EvaderDecision AdversaryEvader::decide(const EvaderView& view, Rng& rng) {
  (void)rng;
  if (view.robots.empty()) {
    prev_p_.reset();
    return blind();
  }
  const auto& ddr = view.robots.front();
  // Where the DDR will be after this tick: its last tick's motion again (or still, at first).
  Vec2 xp = ddr.pose.p;
  double th = ddr.pose.heading;
  if (predict_ && prev_p_) {
    xp += ddr.pose.p - *prev_p_;
    th += wrap_pi(ddr.pose.heading - prev_heading_);
  }
  prev_p_ = ddr.pose.p;
  prev_heading_ = ddr.pose.heading;

  const Bounds k{ddr.v_max, view.v_max, ddr.b};
  const double step = view.v_max * view.dt;
  int best = 0;
  double best_M = -1e300, best_gap = -1.0;
  for (int q = 0; q < directions_; ++q) {
    const double psi = kTwoPi * q / directions_;
    const Vec2 xe = view.pose.p + step * unit(psi);
    const double L = (xp - xe).norm();
    const double m = M(L, th - rod_angle(xe, xp), k);
    const double gap = std::abs(L - L_goal_);
    const bool better = m > best_M + 1e-12;
    const bool tie = !better && m >= best_M - 1e-12;
    if (better || (tie && gap > best_gap)) {
      best = q;
      best_M = m;
      best_gap = gap;
    }
  }
  EvaderDecision d = controls(view.v_max, kTwoPi * best / directions_, "adversary");
  d.extra.push_back(best_M);
  return d;
}

// --- ddr-random ----------------------------------------------------------------------------

RandomOmniEvader::RandomOmniEvader(const Params& params) {
  const RandomOmniParams p = RandomOmniParams::from(params);
  mean_hold_ = p.mean_hold;
  full_speed_ = p.full_speed;
}

EvaderDecision RandomOmniEvader::decide(const EvaderView& view, Rng& rng) {
  if (left_ <= 0.0) {
    u2_ = rng.uniform(0.0, kTwoPi);
    u1_ = full_speed_ ? view.v_max : rng.uniform(0.0, view.v_max);
    left_ += -mean_hold_ * std::log(1.0 - rng.uniform01());  // exponential holding time
  }
  left_ -= view.dt;
  return controls(u1_, u2_, "random");
}

}  // namespace hunt::ddr
