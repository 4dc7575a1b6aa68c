// `hunt check --seed N --strategy NAME`: the world `hunt run` runs with the same options, so
// that `--resolved` prints exactly the DIR/world.yaml that run writes; and the degrees it
// prints for people, without the radian-to-degree conversion's last-bit noise.
#include <gtest/gtest.h>

#include <cmath>

#include "apps/commands.h"
#include "test_helpers.h"
#include "hunt/geometry.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

// `hunt run WORLD ARGS` and `hunt check WORLD ARGS --resolved`: the run's world.yaml and what
// check printed.
std::pair<std::string, std::string> run_and_check(const std::string& world_file,
                                                  const std::string& args) {
  TempDir d;
  const Proc run = run_hunt("run " + world_file + " " + args + " --quiet --reproducible --out " +
                            (d / "r").string());
  EXPECT_EQ(run.status, 0) << run.out;
  // Appended piece by piece: GCC 12 warns falsely on a long inlined + chain (bug 105651).
  std::string check_cmd = HUNT_EXE;
  check_cmd += " check " + world_file + " " + args;
  check_cmd += " --resolved";
  const Proc check = run_command(check_cmd);  // stdout
  EXPECT_EQ(check.status, 0) << check.out;
  return {slurp(d / "r/world.yaml"), check.out};
}

}  // namespace

TEST(CheckOptions, ResolvedWithSeedAndStrategyIsTheRunsWorldYaml) {
  const auto [written, printed] =
      run_and_check(world("bcsla_sim1.yaml"), "--seed 11 --strategy dsla --set max_steps=40");
  EXPECT_EQ(printed, written);
  EXPECT_NE(printed.find("seed: 11"), std::string::npos) << printed;
  EXPECT_NE(printed.find("strategy: dsla"), std::string::npos) << printed;
}

// A world with randomize entries: --seed draws them for that seed, as the run does.
TEST(CheckOptions, SeedDrawsTheRandomizeEntriesAsTheRunDoes) {
  TempDir d;
  spit(d / "w.yaml",
       slurp(world("greedy_arena.yaml")) + "randomize:\n  evader.pose[2]: {uniform: [0, 360]}\n");
  const std::string w = (d / "w.yaml").string();
  const auto [written, printed] = run_and_check(w, "--seed 5 --set max_steps=20");
  EXPECT_EQ(printed, written);
  EXPECT_EQ(printed.find("randomize"), std::string::npos) << printed;  // drawn, not listed
  // Without --seed, the world as written: its entry listed, not drawn.
  const Proc as_written = run_hunt("check " + w);
  ASSERT_EQ(as_written.status, 0) << as_written.out;
  EXPECT_NE(as_written.out.find("randomize: 1"), std::string::npos) << as_written.out;
  // --strategy without --seed applies too, and is checked like --set team.strategy=.
  const Proc strategy = run_hunt("check " + world("bcsla_sim1.yaml") + " --strategy dslf");
  ASSERT_EQ(strategy.status, 0) << strategy.out;
  EXPECT_NE(strategy.out.find("team: dslf"), std::string::npos) << strategy.out;
  const Proc unknown = run_hunt("check " + world("bcsla_sim1.yaml") + " --strategy dslx");
  EXPECT_EQ(unknown.status, 2) << unknown.out;
  EXPECT_NE(unknown.out.find("team.strategy"), std::string::npos) << unknown.out;
  EXPECT_EQ(run_hunt("check " + w + " --seed -1").status, 2);  // as hunt run's --seed
}

TEST(CheckOptions, DegreesPrintWithoutConversionNoise) {
  // The radians of 30° convert back to 29.999999999999996 (the case the text must hide).
  const double thirty = hunt::deg2rad(30);
  ASSERT_NE(hunt::rad2deg(thirty), 30.0);
  EXPECT_EQ(hunt::degrees_text(thirty), "30");
  EXPECT_EQ(hunt::degrees_text(hunt::deg2rad(240)), "240");
  EXPECT_EQ(hunt::degrees_text(hunt::deg2rad(-90)), "-90");
  EXPECT_EQ(hunt::degrees_text(hunt::deg2rad(12.5)), "12.5");
  EXPECT_EQ(hunt::degrees_text(0.1), "5.72957795131");  // 12 significant digits at most
  EXPECT_EQ(hunt::degrees_text(0), "0");
  // greedy_arena's box is at angle_deg 30.
  const Proc p = run_hunt("check " + world("greedy_arena.yaml"));
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(p.out.find("angle 30°"), std::string::npos) << p.out;
  EXPECT_EQ(p.out.find("99999"), std::string::npos) << p.out;
}
