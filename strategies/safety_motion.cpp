// Labels such as (A11) are the decisions listed in docs/decisions.md.
#include "strategies/safety_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "hunt/limits.h"

namespace hunt {

namespace {

// Clearances this close count as equal, so symmetric scenes resolve by the tie rule.
constexpr double kTieEps = 1e-12;

bool same(double a, double b) { return a == b || std::abs(a - b) <= kTieEps; }

std::vector<double> world_directions(const std::vector<bool>& feasible, int Q, double heading) {
  std::vector<double> out;
  for (int q = 0; q < Q; ++q)
    if (feasible[static_cast<std::size_t>(q)])
      out.push_back(wrap_pi(heading + candidate_direction(q, Q)));
  return out;
}

EvaderDecision to_decision(const EvaderStep& step, const EvaderView& view,
                           const SafetyVerdict& verdict, int Q) {
  EvaderDecision d;
  d.command = Command::turn_and_step(step.motion.beta, step.motion.step, step.motion.feasible);
  d.state = step.state;
  d.directions = world_directions(verdict.feasible, Q, view.pose.heading);
  return d;
}

constexpr double kRightTurn = -kPi / 2.0;  // "turn right π/2 without moving" (bcsla §5, eq. 11)

}  // namespace

const schema::ParamTable<CaptureParams>& CaptureParams::table() {
  using namespace schema;
  using P = CaptureParams;
  static const ParamTable<P> t = [] {
    ParamInfo q = integer("Q", 4, limits::kMaxDirections,
                          "number of candidate escape directions, a multiple of 4 (eq. 9; bcsla "
                          "Table I: 24)");
    q.multiple_of = 4;
    return ParamTable<P>{
        field(&P::Q, std::move(q)),
        field(
            &P::L_safe,
            number("L_safe", 0.0, true, kInf, false,
                   "evader safety distance to every sensed border (eq. 10; bcsla Table I: 0.39)")),
    };
  }();
  return t;
}

const schema::ParamTable<SafetyParams>& SafetyParams::table() {
  using namespace schema;
  using P = SafetyParams;
  static const ParamTable<P> t = [] {
    ParamTable<P> out = base_fields<P>(CaptureParams::table());
    out.push_back(field(&P::tau_deg, schema::tau_deg()));
    return out;
  }();
  return t;
}

double candidate_direction(int q, int Q) { return -kPi + kTwoPi * q / Q; }  // eq. 9

double sector_angular_distance(double zeta, int i) {
  const double lo = sector_lo(i);
  if (wrap_2pi(zeta - lo) <= kSectorWidth) return 0.0;
  return std::min(std::abs(wrap_pi(zeta - lo)), std::abs(wrap_pi(zeta - sector_hi(i))));
}

double sector_clearance(double V_e, double rho_i, double zeta, int i) {
  const double delta = sector_angular_distance(zeta, i);
  // eq. 10; max(0, ·) only guards the square root against rounding at Δ = 0.
  return std::sqrt(std::max(0.0, V_e * V_e + rho_i * rho_i - 2.0 * V_e * rho_i * std::cos(delta)));
}

double direction_clearance(const SectorScan& scan, double V_e, double zeta) {
  double dis = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kSectors; ++i) {
    const SectorReading& s = scan.sectors[static_cast<std::size_t>(i)];
    if (!s.hit) continue;  // a sensor that senses nothing is ignored (ρ_i = +∞)
    dis = std::min(dis, sector_clearance(V_e, s.distance, zeta, i));
  }
  return dis;
}

bool direction_feasible(const SectorScan& scan, double V_e, double L_safe, double zeta) {
  return direction_clearance(scan, V_e, zeta) >= L_safe;
}

std::vector<bool> feasible_directions(const SectorScan& scan, double V_e, double L_safe, int Q) {
  std::vector<bool> out(static_cast<std::size_t>(std::max(Q, 0)));
  for (int q = 0; q < Q; ++q)
    out[static_cast<std::size_t>(q)] =
        direction_feasible(scan, V_e, L_safe, candidate_direction(q, Q));
  return out;
}

int feasible_count(const SectorScan& scan, double V_e, double L_safe, int Q) {
  const std::vector<bool> f = feasible_directions(scan, V_e, L_safe, Q);
  return static_cast<int>(std::count(f.begin(), f.end(), true));
}

bool no_feasible_direction(const SectorScan& scan, double V_e, double L_safe, int Q) {
  return feasible_count(scan, V_e, L_safe, Q) == 0;
}

int select_direction(const std::vector<double>& dis, const std::vector<bool>& feasible, int Q) {
  int best = -1;
  for (int q = Q / 4; q < 3 * Q / 4; ++q) {  // Ψ: the front half [−π/2, π/2)
    const auto k = static_cast<std::size_t>(q);
    if (!feasible[k]) continue;
    if (best < 0) {
      best = q;
      continue;
    }
    const auto b = static_cast<std::size_t>(best);
    const double z = std::abs(candidate_direction(q, Q));
    const double zb = std::abs(candidate_direction(best, Q));
    // eq. 11: max dis; A11: then smallest |ζ|; ascending q already keeps the smaller ζ.
    if ((!same(dis[k], dis[b]) && dis[k] > dis[b]) || (same(dis[k], dis[b]) && z < zb - kTieEps))
      best = q;
  }
  return best;
}

double random_turn(double tau, Rng& rng) {
  const int sig = rng.sign();  // −1 if u < 0.5
  return -tau * sig;           // eq. 1: Rot(−τ·sig)
}

EvaderStep safety_motion(const SectorScan& scan, double V_e, const SafetyParams& p, Rng& rng) {
  SafetyTest test(p.Q);
  return safety_motion(scan, V_e, p, test.of(scan, V_e, p.L_safe), rng);
}

EvaderStep safety_motion(const SectorScan& scan, double V_e, const SafetyParams& p,
                         const SafetyVerdict& verdict, Rng& rng) {
  // A11: with nothing sensed the evader moves randomly (the L_safe test then always passes).
  if (!scan.any_hit()) return random_motion(scan, V_e, p, rng);
  const int q = select_direction(verdict.dis, verdict.feasible, p.Q);
  if (q >= 0) return {{candidate_direction(q, p.Q), V_e, true}, "flee"};
  return {{kRightTurn, 0.0, false}, "turn"};
}

EvaderStep random_motion(const SectorScan& scan, double V_e, const SafetyParams& p, Rng& rng) {
  const double beta = random_turn(p.tau(), rng);
  if (direction_feasible(scan, V_e, p.L_safe, beta)) return {{beta, V_e, true}, "random"};
  return {{kRightTurn, 0.0, false}, "turn"};
}

EvaderDecision SafetyMotionEvader::decide(const EvaderView& view, Rng& rng) {
  const SafetyVerdict& v = test_.of(view.scan, view.max_step, p_.L_safe);
  return to_decision(safety_motion(view.scan, view.max_step, p_, v, rng), view, v, p_.Q);
}

bool SafetyMotionEvader::captured(const EvaderView& view) const {
  return test_.of(view.scan, view.max_step, p_.L_safe).feasible_count == 0;
}

EvaderDecision RandomEvader::decide(const EvaderView& view, Rng& rng) {
  const SafetyVerdict& v = test_.of(view.scan, view.max_step, p_.L_safe);
  return to_decision(random_motion(view.scan, view.max_step, p_, rng), view, v, p_.Q);
}

bool RandomEvader::captured(const EvaderView& view) const {
  return test_.of(view.scan, view.max_step, p_.L_safe).feasible_count == 0;
}

EvaderDecision StaticEvader::decide(const EvaderView& view, Rng& rng) {
  (void)rng;
  return to_decision({{0.0, 0.0, true}, "static"}, view,
                     test_.of(view.scan, view.max_step, p_.L_safe), p_.Q);
}

bool StaticEvader::captured(const EvaderView& view) const {
  return test_.of(view.scan, view.max_step, p_.L_safe).feasible_count == 0;
}

}  // namespace hunt
