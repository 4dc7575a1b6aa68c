// The sweep file reader (include/hunt/sweep_spec.h): what it refuses, at which place, and how it
// reads `record:` facts that only some grid points write.
#include "hunt/sweep_spec.h"

#include <gtest/gtest.h>

#include <string>

#include "hunt/world_loader.h"

namespace {

const std::string kWorld = std::string(HUNT_SOURCE_DIR) + "/worlds/greedy_arena.yaml";

// The InputError message of loading `text`, or "" when it loads.
std::string error_of(const std::string& text) {
  try {
    hunt::load_sweep_text(text, "s.yaml", ".");
  } catch (const hunt::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// The seeds of a sweep are `seeds:`, run at every grid point: a `seed` swept in grid or zip,
// or set in `set:`, was silently overridden by them (and results.csv had two seed columns).
TEST(SweepSeeds, SeedIsNeitherSweptNorSet) {
  const std::string head = "name: t\nworld: " + kWorld + "\n";
  struct Case {
    std::string text, where;
  };
  const Case cases[] = {
      {head + "grid:\n  seed: [1, 2]\nseeds: [1]\n", "s.yaml:4:3: grid.seed: not a key to sweep"},
      {head + "grid:\n  dt: [0.1]\n  seeds: [1, 2]\nseeds: [1]\n",
       "s.yaml:5:3: grid.seeds: not a key to sweep"},
      {head + "zip:\n  seed: [1, 2]\n  dt: [0.1, 0.2]\nseeds: [1]\n",
       "s.yaml:4:3: zip.seed: not a key to sweep"},
      {head + "set: [max_steps=5, seed=4]\nseeds: [1]\n",
       "s.yaml:3:20: set[1]: seed cannot be set"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.where), std::string::npos) << c.text << "\n" << e;
    EXPECT_NE(e.find("`seeds:`"), std::string::npos) << e;  // where the seeds go instead
  }
  // With a seeds: block, the message says where it is.
  EXPECT_NE(
      error_of(head + "seeds: {from: 1, count: 3}\ngrid:\n  seed: [1, 2]\n").find("`seeds:` (3:8)"),
      std::string::npos);
  EXPECT_EQ(error_of(head + "grid:\n  dt: [0.1]\nseeds: [1]\n"), "");
}

TEST(SweepRecord, TrailingQuestionMarkMakesAFactOptional) {
  const std::string head = "name: t\nworld: " + kWorld + "\nseeds: [1]\n";
  // A '?' is quoted in a [flow, list] (the YAML reader takes it for a key indicator there).
  const hunt::SweepSpec s = hunt::load_sweep_text(
      head + "record: [\"bcsla.first_seen_at?\", ddr.max_M]\n", "s.yaml", ".");
  ASSERT_EQ(s.record.size(), 2u);
  EXPECT_EQ(s.record[0].text, "bcsla.first_seen_at");  // the column's name, without the '?'
  EXPECT_TRUE(s.record[0].optional);
  EXPECT_EQ(s.record[0].line, 4);
  EXPECT_EQ(s.record[0].col, 10);
  EXPECT_EQ(s.record[1].text, "ddr.max_M");
  EXPECT_FALSE(s.record[1].optional);
  // One a line, no quotes needed.
  const hunt::SweepSpec block = hunt::load_sweep_text(
      head + "record:\n  - bcsla.first_seen_at?\n  - ddr.max_M\n", "s.yaml", ".");
  ASSERT_EQ(block.record.size(), 2u);
  EXPECT_EQ(block.record[0].text, "bcsla.first_seen_at");
  EXPECT_TRUE(block.record[0].optional);
  EXPECT_FALSE(block.record[1].optional);
  // Unquoted in a flow list: the YAML error, at the '?', says how to write it.
  EXPECT_NE(
      error_of(head + "record: [bcsla.first_seen_at?]\n")
          .find("s.yaml:4:29: not valid YAML: unknown token: a '?' in a [flow, list] needs quotes"),
      std::string::npos)
      << error_of(head + "record: [bcsla.first_seen_at?]\n");
  // One column per fact, with or without the '?'; a '?' alone or inside is no fact.
  EXPECT_NE(error_of(head + "record: [a.b, \"a.b?\"]\n")
                .find("s.yaml:4:15: record[1]: 'a.b' is listed twice"),
            std::string::npos);
  EXPECT_NE(
      error_of(head + "record: [\"a?\"]\n").find("s.yaml:4:10: record[0]: expected a summary fact"),
      std::string::npos);
  EXPECT_NE(error_of(head + "record: [\"a.b??\"]\n").find("s.yaml:4:10: record[0]"),
            std::string::npos);
}
