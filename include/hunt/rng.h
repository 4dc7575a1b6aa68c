// Deterministic random numbers: one seed per run, one independent stream per agent.
// Streams are keyed by (seed, stream id), so adding a robot never changes another
// agent's draws. Reals are derived from the integers by our own conversion because
// std::uniform_real_distribution differs between standard libraries.
#pragma once

#include <cstdint>

namespace hunt {

// xoshiro256** seeded through SplitMix64 from (seed, stream).
class Rng {
 public:
  Rng() : Rng(0, 0) {}
  Rng(uint64_t seed, uint64_t stream);

  uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform01();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Standard normal (Box–Muller on our own uniforms; deterministic across libraries).
  double normal();
  // +1 or -1 with probability 1/2 each.
  int sign() { return uniform01() < 0.5 ? -1 : 1; }

 private:
  uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// Stream ids: robots use their positive id; the evader and engine-internal streams
// use reserved ids far away from any robot id.
constexpr uint64_t kEvaderStream = 0x45564144455200ULL;       // "EVADER"
constexpr uint64_t kNoiseStreamBase = 0x4E4F495345000000ULL;  // per-agent noise: base + id

}  // namespace hunt
