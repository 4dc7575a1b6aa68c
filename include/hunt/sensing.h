// The range sensor S_range of the papers: nine sectors of 40°, sector 0 starting at the
// reverse of the heading, numbered anticlockwise (bcsla §4.6, lilcs §II-E).
#pragma once

#include <array>

#include "hunt/geometry.h"

namespace hunt {

constexpr int kSectors = 9;
constexpr double kSectorWidth = kTwoPi / kSectors;  // 40°

// Sector t spans [−π + 2πt/9, −π + 2π(t+1)/9] in the agent's frame (axis = heading).
inline double sector_lo(int t) { return -kPi + kSectorWidth * t; }
inline double sector_hi(int t) { return -kPi + kSectorWidth * (t + 1); }

enum class HitKind { None, Robot, Evader, Obstacle, Wall };
const char* to_string(HitKind k);

struct SectorReading {
  bool hit = false;
  // Centre of the sensing agent to the nearest surface point seen in the sector; equals the
  // sensing range when nothing is detected.
  double distance = 0.0;
  HitKind what = HitKind::None;
  int id = -1;  // robot id (Robot), 0 (Evader), obstacle index (Obstacle), wall index (Wall)
};

struct SectorScan {
  std::array<SectorReading, kSectors> sectors{};
  double range = 0.0;  // the sensing range used
  bool any_hit() const {
    for (const auto& s : sectors)
      if (s.hit) return true;
    return false;
  }
};

// A scan with nothing detected.
SectorScan empty_scan(double range);

}  // namespace hunt
