// A 64-bit fingerprint of an episode's trajectory: a hash in the manner of FNV-1a (over
// 64-bit words) of the exact bits of every agent's position and heading, its failed flag and
// its state name (as trace.csv writes it) at every recorded tick, closed with the outcome. Two
// episodes with the same fingerprint almost surely ran identically, so replicates that only repeat
// one deterministic episode can be counted (results.csv `fingerprint`). It records as a Recorder
// and passes every tick on to `next`, so it chains in front of a trace writer.
#pragma once

#include <cstdint>
#include <string>

#include "hunt/episode_result.h"
#include "hunt/recorder.h"

namespace hunt {

class TrajectoryFingerprint final : public Recorder {
 public:
  explicit TrajectoryFingerprint(Recorder* next = nullptr) : next_(next) {}
  void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) override;
  // The fingerprint of what was recorded, closed with r's outcome, steps and capture step.
  uint64_t finish(const EpisodeResult& r) const;
  // The hash of the ticks recorded so far, and its return into another fingerprint (a
  // restored snapshot, engine/episode_snapshot.cpp).
  uint64_t running() const { return h_; }
  void resume(uint64_t running) { h_ = running; }

 private:
  Recorder* next_;
  uint64_t h_ = 0xcbf29ce484222325ULL;  // FNV-1a's offset basis
};

// 16 lowercase hex digits.
std::string fingerprint_hex(uint64_t fingerprint);

}  // namespace hunt
