// The in-process run behind the figures: it keeps the steps a trace would hold, with the
// strategies' extra columns, and caches shipped runs.
#include <gtest/gtest.h>

#include <cmath>

#include "figures/figure_run.h"
#include "hunt/world_loader.h"
#include "strategies/catalog.h"
#include "test_helpers.h"

using namespace hunt;
using namespace hunt_test;

TEST(FigureRun, KeepsEveryStepWithStatesAndTheOutcome) {
  const WorldSpec spec = load_world_file(world("bcsla_sim1.yaml"), {}, strategy_catalog());
  const figures::FigureRun run = figures::run_for_figure(spec);
  ASSERT_EQ(static_cast<int>(run.steps.size()), run.result.steps + 1);
  EXPECT_EQ(run.steps.front().frame.step, 0);
  EXPECT_EQ(run.steps.back().frame.step, run.result.steps);
  ASSERT_TRUE(run.steps.back().frame.outcome);
  EXPECT_EQ(*run.steps.back().frame.outcome, run.result.outcome);
  for (size_t i = 0; i + 1 < run.steps.size(); ++i) EXPECT_FALSE(run.steps[i].frame.outcome);
  // Agents: the robots, then the evader; states as trace.csv names them.
  const auto& mid = run.at_step(run.result.steps / 2).frame;
  ASSERT_EQ(mid.agents.size(), spec.robots.size() + 1);
  EXPECT_TRUE(mid.agents.back().evader);
  EXPECT_EQ(run.steps.front().frame.agents[0].state, "start");
  EXPECT_NE(mid.agents[0].state, "start");
  // bcsla's extra columns (n_normal, slot) are filled for robots and NaN for the evader.
  const int c = run.column("n_normal");
  EXPECT_FALSE(std::isnan(run.steps[1].extra[0][c]));
  EXPECT_TRUE(std::isnan(run.steps[1].extra.back()[c]));
  EXPECT_THROW(run.column("no_such_column"), std::runtime_error);
}

TEST(FigureRun, EveryKKeepsMultiplesAndTheLastStep) {
  const WorldSpec spec = load_world_file(world("bcsla_sim1.yaml"), {}, strategy_catalog());
  const figures::FigureRun all = figures::run_for_figure(spec);
  const figures::FigureRun some = figures::run_for_figure(spec, 50);
  ASSERT_GE(some.steps.size(), 2u);
  for (size_t i = 0; i + 1 < some.steps.size(); ++i)
    EXPECT_EQ(some.steps[i].frame.step, 50 * static_cast<int>(i));
  EXPECT_EQ(some.steps.back().frame.step, all.result.steps);
  EXPECT_EQ(some.result.steps, all.result.steps);  // deterministic: the same run
  EXPECT_EQ(some.at_step(100).frame.step, 100);
  EXPECT_EQ(some.at_step(1 << 30).frame.step, all.result.steps);
}

TEST(FigureRun, ShippedRunsAreCachedPerWorldAndOverrides) {
  figures::Context ctx;
  ctx.worlds = std::filesystem::path(source_dir()) / "worlds";
  const auto& a = figures::shipped_run(ctx, "bcsla_sim1.yaml");
  const auto& b = figures::shipped_run(ctx, "bcsla_sim1.yaml");
  const auto& c = figures::shipped_run(ctx, "bcsla_sim1.yaml", {"seed=8"});
  EXPECT_EQ(&a, &b);
  EXPECT_NE(&a, &c);
  EXPECT_EQ(c.spec.seed, 8u);
}
