// Golden trajectory hashes (like Box2D's EXPECTED_HASH): every shipped world, run with its own
// seed as `hunt run` runs it, must give the trajectory fingerprint written here (summary.json's
// `fingerprint`, engine/trajectory_fingerprint.h: every agent's exact position, heading, failed
// flag and state name at every tick, and the outcome). Any change to what a run computes —
// a strategy, the loop, the physics, the loader's defaults, the compiler's floating point —
// changes it. Change a constant only deliberately, when the change in behaviour is meant,
// and say so in the commit.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "engine/run_episode.h"
#include "engine/trajectory_fingerprint.h"
#include "test_helpers.h"

using namespace hunt;

namespace {

struct Golden {
  const char* world;
  // A max_steps override, should a world grow too long for the suite; "" runs it as shipped.
  // Every shipped world runs whole today: all ten take under a second together (the DDR
  // worlds reach their goal after some 41000 and 46000 ticks of 0.1 ms).
  const char* cap;
  const char* fingerprint;  // 16 hex digits
};

const std::vector<Golden> kGolden = {
    {"bcsla_sim1.yaml", "", "1a557d9f8041ba0e"},
    {"bcsla_sim2_env1.yaml", "", "3322c73b6475066d"},
    {"bcsla_sim2_env2.yaml", "", "3a3240548d663e23"},
    {"ddr_decrease.yaml", "", "688096a4e0cb202e"},
    {"ddr_increase.yaml", "", "6b0cd768514b7a71"},
    {"greedy_arena.yaml", "", "e0edccbb035709cd"},
    {"greedy_open.yaml", "", "88a2f726af112e7c"},
    {"lilcs_sim1.yaml", "", "aee6f3967ba5e1c2"},
    {"lilcs_sim2.yaml", "", "5a99a44a7e605564"},
    {"lilcs_sim3.yaml", "", "b578d9846bec549a"},
};

class GoldenHash : public testing::TestWithParam<Golden> {};

TEST_P(GoldenHash, TrajectoryFingerprintIsTheRecordedOne) {
  const Golden& g = GetParam();
  std::vector<std::string> sets;
  if (*g.cap) sets.push_back(g.cap);
  const WorldSpec spec = load_world_for_run(hunt_test::world(g.world), sets, "", std::nullopt);
  const EpisodeResult r = run_episode(spec, nullptr);
  ASSERT_TRUE(r.fingerprint.has_value());
  const std::string got = fingerprint_hex(*r.fingerprint);
  EXPECT_EQ(got, g.fingerprint)
      << g.world << (*g.cap ? std::string(" with ") + g.cap : std::string()) << " (seed "
      << spec.seed << ", " << to_string(r.outcome) << " at step " << r.steps
      << ") now runs differently.\n"
      << "If the change in behaviour is deliberate, record the new value in "
         "tests/engine/test_golden_hashes.cpp:\n    {\""
      << g.world << "\", \"" << g.cap << "\", \"" << got << "\"},";
}

INSTANTIATE_TEST_SUITE_P(ShippedWorlds, GoldenHash, testing::ValuesIn(kGolden),
                         [](const testing::TestParamInfo<Golden>& i) {
                           const std::string n = i.param.world;
                           return n.substr(0, n.find('.'));
                         });

// A new world under worlds/ needs its golden hash here too.
TEST(GoldenHash, EveryShippedWorldHasOne) {
  std::vector<std::string> shipped, listed;
  for (const auto& e : std::filesystem::directory_iterator(hunt_test::source_dir() + "/worlds"))
    if (e.path().extension() == ".yaml") shipped.push_back(e.path().filename().string());
  for (const Golden& g : kGolden) listed.push_back(g.world);
  std::sort(shipped.begin(), shipped.end());
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(listed, shipped);
}

}  // namespace
