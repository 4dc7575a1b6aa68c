#include "strategies/safety_test.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "strategies/safety_motion.h"

namespace hunt {

namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

// What eq. 10 reads of a scan: which sectors sense and at what distance.
bool same_readings(const SectorScan& a, const SectorScan& b) {
  for (int i = 0; i < kSectors; ++i) {
    const SectorReading& x = a.sectors[static_cast<size_t>(i)];
    const SectorReading& y = b.sectors[static_cast<size_t>(i)];
    if (x.hit != y.hit || (x.hit && !same_bits(x.distance, y.distance))) return false;
  }
  return true;
}

}  // namespace

SafetyTest::SafetyTest(int Q) : Q_(std::max(Q, 0)) {
  cos_delta_.resize(static_cast<size_t>(Q_) * kSectors);
  for (int q = 0; q < Q_; ++q)
    for (int i = 0; i < kSectors; ++i)
      cos_delta_[static_cast<size_t>(q * kSectors + i)] =
          std::cos(sector_angular_distance(candidate_direction(q, Q_), i));
  verdict_.dis.resize(static_cast<size_t>(Q_));
  verdict_.feasible.resize(static_cast<size_t>(Q_));
}

const SafetyVerdict& SafetyTest::of(const SectorScan& scan, double V_e, double L_safe) {
  if (!valid_ || !same_bits(V_e, last_V_e_) || !same_bits(L_safe, last_L_safe_) ||
      !same_readings(scan, last_scan_)) {
    evaluate(scan, V_e, L_safe);
    last_scan_ = scan;
    last_V_e_ = V_e;
    last_L_safe_ = L_safe;
    valid_ = true;
  }
  return verdict_;
}

void SafetyTest::evaluate(const SectorScan& scan, double V_e, double L_safe) {
  // The sensing sectors' terms of eq. 10 that do not depend on ζ.
  double a[kSectors], b[kSectors];
  int sensed[kSectors];
  int m = 0;
  for (int i = 0; i < kSectors; ++i) {
    const SectorReading& s = scan.sectors[static_cast<size_t>(i)];
    if (!s.hit) continue;
    a[m] = V_e * V_e + s.distance * s.distance;
    b[m] = 2.0 * V_e * s.distance;  // eq. 10's 2·V_e·ρ_i, grouped as it is there
    sensed[m++] = i;
  }
  int count = 0;
  for (int q = 0; q < Q_; ++q) {
    const double* c = &cos_delta_[static_cast<size_t>(q * kSectors)];
    // min_i sqrt(max(0, x_i)) = sqrt(max(0, min_i x_i)): sqrt is correctly rounded and
    // monotone, so one root per direction gives direction_clearance()'s value bit for bit.
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k < m; ++k) least = std::min(least, a[k] - b[k] * c[sensed[k]]);
    const double dis = m == 0 ? least : std::sqrt(std::max(0.0, least));
    const auto k = static_cast<size_t>(q);
    verdict_.dis[k] = dis;
    const bool ok = dis >= L_safe;
    verdict_.feasible[k] = ok;
    count += ok ? 1 : 0;
  }
  verdict_.feasible_count = count;
}

}  // namespace hunt
