#include "engine/trajectory_fingerprint.h"

#include <algorithm>
#include <cstring>

namespace hunt {

namespace {

// FNV-1a's xor-then-multiply, over 64-bit words instead of bytes (an eighth of the
// multiplies: the fingerprint costs a few percent of a tick byte by byte), with a dense odd
// multiplier and a xor-shift so that high bits reach the low ones. Each step is a bijection
// of the hash for a given word, so one changed value always changes the fingerprint.
constexpr uint64_t kMultiplier = 0x9E3779B97F4A7C15ULL;

inline void mix_u64(uint64_t& h, uint64_t v) {
  h ^= v;
  h *= kMultiplier;
  h ^= h >> 29;
}

inline void mix_double(uint64_t& h, double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  mix_u64(h, bits);
}

// The length first, so that "ab" + "c" and "a" + "bc" differ.
inline void mix_string(uint64_t& h, const std::string& s) {
  mix_u64(h, s.size());
  for (size_t i = 0; i < s.size(); i += 8) {
    uint64_t w = 0;
    std::memcpy(&w, s.data() + i, std::min<size_t>(8, s.size() - i));
    mix_u64(h, w);
  }
}

}  // namespace

void TrajectoryFingerprint::record(const WorldSpec& spec, const SimState& state,
                                   const TickRecord& tick) {
  const size_t n = spec.robots.size();
  mix_u64(h_, static_cast<uint64_t>(state.tick));
  for (size_t i = 0; i < state.agents.size(); ++i) {
    const AgentState& s = state.agents[i];
    mix_double(h_, s.pose.p.x());
    mix_double(h_, s.pose.p.y());
    mix_double(h_, s.pose.heading);
    mix_u64(h_, s.failed ? 1 : 0);
    // The state name as trace.csv writes it.
    static const std::string kFailed = "failed", kIdle = "idle", kStart = "start";
    const std::string* name = &kStart;
    if (i < n) {
      const AgentDecision* d = i < tick.robot.size() ? tick.robot[i] : nullptr;
      if (s.failed)
        name = &kFailed;
      else if (d)
        name = &d->state;
      else if (tick.team)
        name = &kIdle;
    } else if (tick.evader) {
      name = &tick.evader->state;
    }
    mix_string(h_, *name);
  }
  if (next_) next_->record(spec, state, tick);
}

uint64_t TrajectoryFingerprint::finish(const EpisodeResult& r) const {
  uint64_t h = h_;
  mix_string(h, to_string(r.outcome));
  mix_u64(h, static_cast<uint64_t>(r.steps));
  mix_u64(h, r.capture_step ? static_cast<uint64_t>(*r.capture_step) + 1 : 0);
  // A final avalanche (MurmurHash3's), so that every hex digit depends on everything.
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return h;
}

std::string fingerprint_hex(uint64_t fingerprint) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, fingerprint >>= 4) s[i] = digits[fingerprint & 15];
  return s;
}

}  // namespace hunt
