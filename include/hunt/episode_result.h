// What one episode reports: the numbers summary.json holds (hunt::Episode::result, run_episode).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hunt/decision.h"
#include "hunt/strategy.h"

namespace hunt {

struct EpisodeResult {
  Outcome outcome = Outcome::Running;
  int steps = 0;
  std::optional<int> capture_step;
  // The first tick a working robot saw the evader (SimState::first_seen); none: never found.
  std::optional<int> first_seen;
  int robots = 0;
  std::vector<int> failed_robots;
  // Each scripted teleport (world order): its tick, target and the tick it happened, later
  // when a robot stood on the target (nullopt: never within the run, or overtaken by a later one).
  struct Teleport {
    int at = 0;
    Vec2 target = Vec2::Zero();
    std::optional<int> applied_at;
  };
  std::vector<Teleport> teleports;
  int collisions = 0;
  double min_clearance = 0.0;  // +inf when nothing ever came within sensing range
  double wall_seconds = 0.0;
  std::optional<SummaryBlock> block;  // the team strategy's own summary facts
  // summary.json's `capture` block: who makes the capture, at the capture step (null facts
  // when not captured). Every hunting world has it; none when capture does not apply to the
  // team (the DDR paper's goal-seeking DDR).
  std::optional<SummaryBlock> capture;
  // A 64-bit hash of the whole trajectory (every recorded pose, state and the outcome): two
  // episodes with the same fingerprint almost surely ran identically. Set once the episode is done.
  std::optional<uint64_t> fingerprint;
  // The world's narrative (WorldSpec::narrative) judged on this run: summary.json's
  // `narrative` block (happened 0/1 and the capture geometry) and its `why`, the sequence as
  // it happened or the first condition that failed. None when the world names no narrative.
  std::optional<SummaryBlock> narrative;
  std::string narrative_why;

  // A fact of `block` by key; nullopt when there is no block, no such key, or it is null.
  std::optional<double> fact(const std::string& key) const {
    const SummaryValue* v = block ? block->find(key) : nullptr;
    return v && !v->null ? std::optional<double>(v->value) : std::nullopt;
  }
};

}  // namespace hunt
