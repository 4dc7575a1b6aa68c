// The evader's safety test (bcsla eqs 9–10) over all Q candidate directions at once, with
// cos Δ(ζ_q, i) tabulated per Q: the only term of eq. 10 that depends on the direction and
// not on the scan. The evader's motion (eq. 11), its decision's feasible directions and the
// capture test all read one evaluation per scan (SafetyTest::of), so a tick evaluates it once.
// Each value is bit-identical to direction_clearance()/direction_feasible() on the same scan.
#pragma once

#include <vector>

#include "hunt/sensing.h"

namespace hunt {

// dis(ζ_q) and the feasibility of every candidate direction for one scan.
struct SafetyVerdict {
  std::vector<double> dis;     // dis(ζ_q), q = 0..Q−1 (+∞ when nothing is sensed)
  std::vector<bool> feasible;  // dis(ζ_q) ≥ L_safe
  int feasible_count = 0;
};

class SafetyTest {
 public:
  // Q candidate directions ζ_q = −π + 2πq/Q (eq. 9); Q ≤ 0 has none.
  explicit SafetyTest(int Q);
  int Q() const { return Q_; }
  // The verdict on `scan` for an evader of step V_e: computed when the scan, V_e or L_safe
  // differ from the last call's (bit for bit), else the last one again.
  const SafetyVerdict& of(const SectorScan& scan, double V_e, double L_safe);

 private:
  void evaluate(const SectorScan& scan, double V_e, double L_safe);

  int Q_ = 0;
  std::vector<double> cos_delta_;  // cos Δ(ζ_q, i), row q, column i (eq. 10)
  bool valid_ = false;
  SectorScan last_scan_;
  double last_V_e_ = 0.0, last_L_safe_ = 0.0;
  SafetyVerdict verdict_;
};

}  // namespace hunt
