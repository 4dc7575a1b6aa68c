// The sweep parser's limits (include/hunt/limits.h): seeds counted and checked for
// duplicates in linear-logarithmic time and capped, grid sizes counted as a product before
// any point is built (without overflow), names one path component; and the loader's
// integer-parameter limit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "hunt/limits.h"
#include "hunt/sweep_spec.h"
#include "hunt/world_loader.h"
#include "strategies/catalog.h"

namespace hunt {
namespace {

using ::testing::HasSubstr;

struct Outcome {
  bool refused = false;
  int line = 0, col = 0;
  std::string key, message;
  SweepSpec spec;
};

Outcome sweep(const std::string& body) {
  Outcome o;
  const std::string text = "name: s\nworld: worlds/greedy_open.yaml\n" + body;
  try {
    o.spec = load_sweep_text(text, "s.yaml", HUNT_SOURCE_DIR);
  } catch (const InputError& e) {
    o = {true, e.line(), e.column(), e.key(), e.what(), {}};
  }
  return o;
}

TEST(SweepLimits, SeedCountAtTheCapIsCheckedQuickly) {
  // Was a quadratic duplicate check: hours at this size; now a sort.
  const Outcome o = sweep("seeds: {from: 1, count: " + std::to_string(limits::kMaxSeeds) + "}\n");
  ASSERT_FALSE(o.refused) << o.message;
  EXPECT_EQ(o.spec.seeds.size(), limits::kMaxSeeds);
}

TEST(SweepLimits, SeedCountOverTheCapIsRefused) {
  const Outcome o = sweep("seeds: {from: 1, count: 10000000}\n");
  ASSERT_TRUE(o.refused);
  EXPECT_EQ(o.line, 3);
  EXPECT_EQ(o.key, "seeds.count");
  EXPECT_THAT(o.message, HasSubstr("kMaxSeeds"));
}

TEST(SweepLimits, DuplicateSeedsInALongListAreFound) {
  std::string list = "seeds: [";
  for (int i = 1; i <= 20000; ++i) list += std::to_string(i) + ", ";
  list += "7]\n";
  const Outcome o = sweep(list);
  ASSERT_TRUE(o.refused);
  EXPECT_EQ(o.key, "seeds");
  EXPECT_THAT(o.message, HasSubstr("seed 7 is listed twice"));
}

std::string axis_values(int n) {
  std::string v = "[";
  for (int i = 0; i < n; ++i) v += (i ? ", " : "") + std::to_string(i * 0.001);
  return v + "]";
}

TEST(SweepLimits, GridOf2To64PointsIsCountedRightAndRefused) {
  // 8 axes of 256 values: 2^64 points, which a 64-bit product wraps to 0.
  std::string grid = "grid:\n";
  for (int a = 0; a < 8; ++a) grid += "  a.k" + std::to_string(a) + ": " + axis_values(256) + "\n";
  const Outcome o = sweep(grid + "seeds: [1]\n");
  ASSERT_TRUE(o.refused);
  EXPECT_THAT(o.message, HasSubstr("18446744073709551616 points"));
  EXPECT_THAT(o.message, HasSubstr("kMaxGridPoints"));
  EXPECT_EQ(o.line, 6);  // the axis at which the product passed the limit (the third)
}

TEST(SweepLimits, GridAtTheLimitIsAccepted) {
  const Outcome o = sweep("grid:\n  a.x: " + axis_values(1000) + "\n  a.y: " + axis_values(1000) +
                          "\nseeds: [1]\n");
  ASSERT_FALSE(o.refused) << o.message;
  EXPECT_EQ(o.spec.point_count(), limits::kMaxGridPoints);
}

TEST(SweepLimits, EpisodesOverTheLimitAreRefused) {
  const Outcome o =
      sweep("grid:\n  a.x: " + axis_values(1000) + "\nseeds: {from: 1, count: 20000}\n");
  ASSERT_TRUE(o.refused);
  EXPECT_EQ(o.line, 5);
  EXPECT_THAT(o.message, HasSubstr("20000000 episodes"));
  EXPECT_THAT(o.message, HasSubstr("kMaxEpisodes"));
}

TEST(SweepLimits, NameMustBeOnePathComponent) {
  for (const std::string bad : {"\"../../x\"", "/tmp/x", "..", "a/b", "\"x\\0y\""}) {
    Outcome o;
    try {
      (void)load_sweep_text("name: " + bad + "\nworld: worlds/greedy_open.yaml\nseeds: [1]\n",
                            "s.yaml", HUNT_SOURCE_DIR);
    } catch (const InputError& e) {
      o = {true, e.line(), e.column(), e.key(), e.what(), {}};
    }
    ASSERT_TRUE(o.refused) << bad;
    EXPECT_EQ(o.line, 1) << bad;
    EXPECT_EQ(o.col, 7) << bad;
    EXPECT_EQ(o.key, "name") << bad;
  }
}

TEST(SweepLimits, RandomizeArgumentsAreBounded) {
  const Outcome o = sweep("randomize:\n  evader.pose[2]: {uniform: [0, 1e308]}\nseeds: [1]\n");
  ASSERT_TRUE(o.refused);
  EXPECT_EQ(o.line, 4);
  EXPECT_EQ(o.key, "randomize.evader.pose[2].uniform");
  EXPECT_THAT(o.message, HasSubstr("kMaxParamMagnitude"));
}

TEST(WorldLimits, IntegerParamsAreBoundedWhereTheStrategyIsNot) {
  // step_catch's own range reaches 1e9 ticks.
  const std::string world =
      "name: w\nrobots:\n  - {id: 1, pose: [0, 0, 0]}\n"
      "evader: {pose: [5, 0, 0], strategy: static}\n"
      "team:\n  strategy: lilcs\n  params: {step_catch: 500000000}\n";
  try {
    (void)load_world_text(world, "w.yaml", {}, strategy_catalog());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.key(), "team.params.step_catch");
    EXPECT_THAT(e.problem(), HasSubstr("kMaxIntegerParam"));
  }
}

}  // namespace
}  // namespace hunt
