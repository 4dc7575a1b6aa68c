// Simulation::prepare_tick (engine/simulation.h) and Episode's evader argument
// (include/hunt/episode.h): what an environment needs of the loop. Preparing the next tick
// early changes nothing of what a run computes, noise and scripted failures included, and
// survives a snapshot; an evader strategy given to an Episode replaces the world's.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "test_helpers.h"
#include "hunt/hunt.h"
#include "engine/run_episode.h"
#include "engine/episode_parts.h"

using namespace hunt;
using hunt_test::world;

namespace {

struct Case {
  std::string file;
  std::vector<std::string> overrides;
};

// A team with a global frame, a team without one (lilcs, its robot 2 failing at tick 38),
// and perception noise and wheel slip, which draw from their streams whenever the loop senses.
const std::vector<Case> kCases = {
    {"greedy_arena.yaml", {"max_steps=400", "robots[3].fail_at=50"}},
    {"lilcs_sim2.yaml", {"max_steps=400"}},
    {"bcsla_sim1.yaml",
     {"max_steps=400", "team.params.sense_sigma=0.05", "team.params.slip_sigma=0.05"}},
};

uint64_t fingerprint(Episode& e) {
  const EpisodeResult r = e.result();
  EXPECT_TRUE(r.fingerprint.has_value());
  return r.fingerprint.value_or(0);
}

TEST(PrepareTick, ChangesNothingOfTheRun) {
  for (const Case& c : kCases) {
    const WorldSpec spec = load_world(world(c.file), c.overrides);
    Episode plain(spec), prepared(spec);
    plain.run();
    prepared.step(0);
    while (!prepared.done()) {
      parts_of(prepared).sim->prepare_tick();
      parts_of(prepared).sim->prepare_tick();  // a second call does nothing
      prepared.step();
    }
    EXPECT_EQ(prepared.state().tick, plain.state().tick) << c.file;
    EXPECT_EQ(fingerprint(prepared), fingerprint(plain)) << c.file;
  }
}

TEST(PrepareTick, PerceptionIsWhatTheNextTickDecidesOn) {
  const WorldSpec spec = load_world(world("greedy_arena.yaml"), {"robots[3].fail_at=3"});
  Episode e(spec);
  e.step(2);
  Simulation& sim = *parts_of(e).sim;
  EXPECT_FALSE(e.state().agents[3].failed);
  sim.prepare_tick();
  // Tick 3's failure is applied, and every agent is sensed where it stands now.
  EXPECT_TRUE(e.state().agents[3].failed);
  EXPECT_TRUE(e.state().prepared);
  for (int i = 0; i < 3; ++i)
    for (int t = 0; t < kSectors; ++t)
      EXPECT_EQ(e.state().perception[i].scan.sectors[t].distance, e.scan(i).sectors[t].distance)
          << i << " " << t;
  e.step();
  EXPECT_FALSE(e.state().prepared);
  EXPECT_EQ(e.state().tick, 3);
}

TEST(PrepareTick, ASnapshotTakenPreparedContinuesTheSame) {
  const WorldSpec spec =
      load_world(world("bcsla_sim1.yaml"), {"max_steps=300", "team.params.sense_sigma=0.05"});
  Episode a(spec), b(spec);
  a.step(120);
  parts_of(a).sim->prepare_tick();
  const auto snap = a.snapshot();
  b.restore(*snap);
  EXPECT_TRUE(b.state().prepared);
  a.run();
  b.run();
  EXPECT_EQ(fingerprint(a), fingerprint(b));
}

TEST(PrepareTick, AtTheEndItOnlySenses) {
  const WorldSpec spec =
      load_world(world("greedy_arena.yaml"), {"max_steps=5", "robots[3].fail_at=6"});
  Episode e(spec);
  e.run();
  ASSERT_TRUE(e.done());
  parts_of(e).sim->prepare_tick();
  EXPECT_FALSE(e.state().agents[3].failed);  // nothing scripted happens after the end
  EXPECT_EQ(e.state().perception[0].scan.sectors[4].distance, e.scan(0).sectors[4].distance);
}

// Stays where it is, whatever it sees; never captured.
class StillEvader final : public EvaderStrategy {
 public:
  EvaderDecision decide(const EvaderView&, Rng&) override {
    EvaderDecision d;
    d.state = "still";
    return d;
  }
  bool captured(const EvaderView&) const override { return false; }
};

TEST(Episode, ACallersEvaderReplacesTheWorlds) {
  const WorldSpec spec = load_world(world("greedy_arena.yaml"), {"max_steps=200"});
  Episode own(spec, nullptr, nullptr);
  Episode still(spec, nullptr, std::make_unique<StillEvader>());
  own.run();
  still.run();
  const Vec2 start = spec.evader.pose.p;
  EXPECT_EQ(still.state().evader().pose.p, start);
  EXPECT_NE(own.state().evader().pose.p, start);
  EXPECT_EQ(still.outcome(), Outcome::Timeout);
  // Null for both is the world's own episode.
  Episode plain(spec);
  plain.run();
  EXPECT_EQ(fingerprint(own), fingerprint(plain));
}

}  // namespace
