// End-to-end: the `hunt` binary, its outputs, exit codes and determinism.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "output/atomic_file.h"
#include "apps/commands.h"
#include "engine/run_episode.h"
#include "engine/summary.h"
#include "recording/trace_writer.h"
#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {
size_t count_lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}
}  // namespace

TEST(HuntCli, HelpExitsZeroAndNamesSubcommands) {
  const Proc p = run_hunt("--help");
  EXPECT_EQ(p.status, 0);
  EXPECT_NE(p.out.find("run"), std::string::npos);
  EXPECT_NE(p.out.find("check"), std::string::npos);
  const Proc r = run_hunt("run --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--seed"), std::string::npos);
  EXPECT_NE(r.out.find("--set"), std::string::npos);
}

TEST(HuntCli, UnknownSubcommandOrOptionIsExit2) {
  EXPECT_EQ(run_hunt("fly").status, 2);
  EXPECT_EQ(run_hunt("run " + world("greedy_arena.yaml") + " --bogus").status, 2);
  EXPECT_EQ(run_hunt("").status, 2);
  EXPECT_EQ(run_hunt("run " + world("greedy_arena.yaml") + " --seed minus-one").status, 2);
}

TEST(HuntCli, RunWritesSummaryAndTrace) {
  TempDir d;
  const Proc p =
      run_hunt("run " + world("greedy_arena.yaml") + " --quiet --out " + (d / "x").string());
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_TRUE(p.out.empty()) << p.out;
  const auto j = nlohmann::json::parse(slurp(d / "x/summary.json"));
  for (const char* k :
       {"world", "strategy", "evader_strategy", "seed", "outcome", "captured", "steps",
        "capture_step", "robots", "failed_robots", "collisions", "min_clearance", "wall_seconds"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["world"], "greedy-arena");
  EXPECT_EQ(j["strategy"], "greedy");
  EXPECT_EQ(j["robots"], 4);
  EXPECT_GT(j["wall_seconds"].get<double>(), 0.0);
  const std::string outcome = j["outcome"];
  EXPECT_TRUE(outcome == "captured" || outcome == "timeout") << outcome;
  EXPECT_EQ(j["captured"].get<bool>(), outcome == "captured");
  if (j["captured"].get<bool>())
    EXPECT_EQ(j["capture_step"], j["steps"]);
  else
    EXPECT_TRUE(j["capture_step"].is_null());

  const std::string trace = slurp(d / "x/trace.csv");
  EXPECT_EQ(trace.substr(0, trace.find('\n')),
            "step,time,agent,role,x,y,heading,state,leader,ideal_x,ideal_y,failed");
  // One row per agent per tick including step 0: (steps + 1) * (robots + 1) + header.
  const size_t steps = j["steps"].get<size_t>();
  EXPECT_EQ(count_lines(trace), (steps + 1) * 5 + 1);
  // No temporary files left behind.
  for (const auto& e : fs::directory_iterator(d / "x"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// One line — the outcome, the steps, where the files are — unless --json (summary.json
// itself, byte for byte) or --quiet (nothing); --json and --quiet together are refused.
TEST(HuntCli, RunPrintsOneLineOrTheSummaryWithJson) {
  TempDir d;
  const std::string y = (d / "y").string();
  const Proc p = run_hunt("run " + world("greedy_arena.yaml") + " --set max_steps=20 --out " + y);
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(p.out, "timeout after 20 steps; " + y + ": summary.json, world.yaml, trace.csv\n");
  const Proc c = run_hunt("run " + world("lilcs_sim1.yaml") + " --no-trace --out " + y);
  ASSERT_EQ(c.status, 0) << c.out;
  EXPECT_EQ(c.out, "captured after 86 steps; " + y + ": summary.json, world.yaml\n");
  const Proc j = run_hunt("run " + world("greedy_arena.yaml") +
                          " --set max_steps=20 --reproducible --json --out " + y);
  ASSERT_EQ(j.status, 0) << j.out;
  EXPECT_EQ(j.out, slurp(d / "y/summary.json"));
  EXPECT_EQ(nlohmann::json::parse(j.out)["steps"], 20);
  EXPECT_EQ(nlohmann::json::parse(j.out)["outcome"], "timeout");
  const Proc both =
      run_hunt("run " + world("greedy_arena.yaml") + " --json --quiet --out " + (d / "z").string());
  EXPECT_EQ(both.status, 2) << both.out;
  EXPECT_NE(both.out.find("--quiet excludes --json"), std::string::npos) << both.out;
  EXPECT_FALSE(fs::exists(d / "z"));
}

TEST(HuntCli, SeedAndStrategyOptionsApply) {
  TempDir d;
  const Proc p =
      run_hunt("run " + world("greedy_arena.yaml") +
               " --seed 99 --set max_steps=5 --set evader.strategy=static --quiet --out " +
               d.path().string());
  ASSERT_EQ(p.status, 0) << p.out;
  const auto j = nlohmann::json::parse(slurp(d / "summary.json"));
  EXPECT_EQ(j["seed"], 99);
  EXPECT_EQ(j["evader_strategy"], "static");
}

TEST(HuntCli, BadWorldIsExit2WithLocationAndWritesNothing) {
  TempDir d;
  spit(d / "bad.yaml", "name: bad\nrobots:\n  - {id: 1, pose: [0, 0]}\n");
  const Proc p = run_hunt("run " + (d / "bad.yaml").string() + " --out " + (d / "o").string());
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.out.find("bad.yaml:3:"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("robots[0].pose"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(d / "o"));
}

TEST(HuntCli, BadOverrideIsExit2AndWritesNothing) {
  TempDir d;
  const Proc p = run_hunt("run " + world("greedy_arena.yaml") +
                          " --set team.params.tau_dge=3 --out " + (d / "o").string());
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.out.find("tau_deg"), std::string::npos) << p.out;  // did you mean
  EXPECT_FALSE(fs::exists(d / "o"));
  const Proc q = run_hunt("run " + world("greedy_arena.yaml") + " --strategy grede --out " +
                          (d / "o").string());
  EXPECT_EQ(q.status, 2);
  EXPECT_NE(q.out.find("greedy"), std::string::npos) << q.out;
  EXPECT_FALSE(fs::exists(d / "o"));
}

TEST(HuntCli, MissingWorldFileIsExit2) {
  TempDir d;
  const Proc p = run_hunt("run " + (d / "nope.yaml").string() + " --out " + (d / "o").string());
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.out.find("nope.yaml"), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "o"));
}

TEST(HuntCli, UnwritableOutIsExit2) {
  TempDir d;
  spit(d / "file", "x");
  const Proc p = run_hunt("run " + world("greedy_arena.yaml") + " --out " + (d / "file").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_EQ(slurp(d / "file"), "x");
}

TEST(HuntCli, CheckDescribesTheWorld) {
  const Proc p = run_hunt("check " + world("greedy_open.yaml"));
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(p.out.find("greedy-open"), std::string::npos);
  EXPECT_NE(p.out.find("robot 5"), std::string::npos);
  EXPECT_NE(p.out.find("teleport"), std::string::npos);
  EXPECT_NE(p.out.find("robot 2 fails"), std::string::npos);
}

TEST(HuntCli, CheckRejectsBadWorldWithExit2) {
  TempDir d;
  spit(d / "w.yaml", "name: w\nrobts: []\n");
  const Proc p = run_hunt("check " + (d / "w.yaml").string());
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.out.find("w.yaml:2:1"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("robots"), std::string::npos) << p.out;
}

TEST(HuntCli, RerunReplacesEarlierResultsWhole) {
  TempDir d;
  const std::string base =
      "run " + world("greedy_arena.yaml") + " --quiet --reproducible --out " + d.path().string();
  ASSERT_EQ(run_hunt(base + " --set max_steps=30").status, 0);
  ASSERT_EQ(run_hunt(base + " --set max_steps=10").status, 0);
  const auto j = nlohmann::json::parse(slurp(d / "summary.json"));
  EXPECT_EQ(j["steps"], 10);
  EXPECT_EQ(count_lines(slurp(d / "trace.csv")), 11u * 5 + 1);
}

// Determinism: the same world and seed give byte-identical trace.csv and summary.json,
// in two processes...
TEST(Determinism, TwoProcessesByteIdentical) {
  TempDir d;
  for (const char* w : {"greedy_arena.yaml", "greedy_open.yaml"}) {
    const std::string a = (d / (std::string(w) + "a")).string();
    const std::string b = (d / (std::string(w) + "b")).string();
    ASSERT_EQ(run_hunt("run " + world(w) + " --quiet --reproducible --out " + a).status, 0);
    ASSERT_EQ(run_hunt("run " + world(w) + " --quiet --reproducible --out " + b).status, 0);
    EXPECT_EQ(slurp(fs::path(a) / "trace.csv"), slurp(fs::path(b) / "trace.csv")) << w;
    EXPECT_EQ(slurp(fs::path(a) / "summary.json"), slurp(fs::path(b) / "summary.json")) << w;
  }
}

// ...and twice in one process.
TEST(Determinism, TwiceInOneProcessByteIdentical) {
  const hunt::WorldSpec spec =
      hunt::load_world_for_run(world("greedy_open.yaml"), {"max_steps=600"}, "", std::nullopt);
  std::string traces[2], summaries[2];
  TempDir d;
  for (int k = 0; k < 2; ++k) {
    const std::string path = (d / ("t" + std::to_string(k))).string();
    {
      hunt::AtomicFile f(path);
      const auto cols = hunt::episode_columns(spec);
      hunt::TraceWriter w(f, cols.team, cols.evader);
      const auto r = hunt::run_episode(spec, &w);
      summaries[k] = hunt::summary_json(spec, r, false);
      f.commit();
    }
    traces[k] = slurp(path);
  }
  EXPECT_EQ(traces[0], traces[1]);
  EXPECT_EQ(summaries[0], summaries[1]);
  EXPECT_GT(traces[0].size(), 1000u);
}

TEST(Determinism, DifferentSeedsDiffer) {
  const auto a = hunt::load_world_for_run(world("greedy_open.yaml"), {"max_steps=300"}, "", 1);
  const auto b = hunt::load_world_for_run(world("greedy_open.yaml"), {"max_steps=300"}, "", 2);
  TempDir d;
  std::string t[2];
  int k = 0;
  for (const auto* s : {&a, &b}) {
    const std::string path = (d / ("t" + std::to_string(k))).string();
    {
      hunt::AtomicFile f(path);
      hunt::TraceWriter w(f, {}, {});
      hunt::run_episode(*s, &w);
      f.commit();
    }
    t[k++] = slurp(path);
  }
  EXPECT_NE(t[0], t[1]);
}

TEST(AtomicFile, UncommittedLeavesNothingAndKeepsOldContent) {
  TempDir d;
  spit(d / "r.txt", "old");
  {
    hunt::AtomicFile f((d / "r.txt").string());
    f.write("new but interrupted");
  }
  EXPECT_EQ(slurp(d / "r.txt"), "old");
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(d.path())) (void)e, ++files;
  EXPECT_EQ(files, 1u);
  hunt::write_file_atomic((d / "r.txt").string(), "new");
  EXPECT_EQ(slurp(d / "r.txt"), "new");
}

TEST(ShippedWorlds, EveryWorldLoadsAndChecks) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(source_dir() + "/worlds")) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    const Proc p = run_hunt("check " + e.path().string());
    EXPECT_EQ(p.status, 0) << e.path() << "\n" << p.out;
    const hunt::WorldSpec s = hunt::load_world_for_run(e.path().string(), {}, "", std::nullopt);
    EXPECT_FALSE(s.name.empty());
    EXPECT_FALSE(s.robots.empty());
  }
  EXPECT_GE(n, 2u);
}

#include "hunt/world_loader.h"
#include "io/world_writer.h"
#include "strategies/catalog.h"

namespace {
void expect_same_world(const hunt::WorldSpec& a, const hunt::WorldSpec& b) {
  const double tol = 1e-12;
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.narrative, b.narrative);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.max_steps, b.max_steps);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.sensor_model, b.sensor_model);
  EXPECT_EQ(a.rays_per_sector, b.rays_per_sector);
  ASSERT_EQ(a.bounds.has_value(), b.bounds.has_value());
  if (a.bounds) {
    EXPECT_EQ(a.bounds->xmin, b.bounds->xmin);
    EXPECT_EQ(a.bounds->ymax, b.bounds->ymax);
  }
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].kind, b.obstacles[i].kind);
    EXPECT_NEAR(a.obstacles[i].angle, b.obstacles[i].angle, tol);
    EXPECT_EQ(a.obstacles[i].radius, b.obstacles[i].radius);
    ASSERT_EQ(a.obstacles[i].points.size(), b.obstacles[i].points.size());
    for (size_t k = 0; k < a.obstacles[i].points.size(); ++k)
      EXPECT_NEAR((a.obstacles[i].points[k] - b.obstacles[i].points[k]).norm(), 0.0, tol);
  }
  ASSERT_EQ(a.robots.size(), b.robots.size());
  auto same_agent = [&](const hunt::AgentSpec& x, const hunt::AgentSpec& y) {
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.pose.p, y.pose.p);
    EXPECT_NEAR(x.pose.heading, y.pose.heading, tol);
    EXPECT_EQ(x.radius, y.radius);
    EXPECT_EQ(x.max_step, y.max_step);
    EXPECT_EQ(x.sensing_range, y.sensing_range);
    EXPECT_EQ(x.kinematics, y.kinematics);
    EXPECT_EQ(x.v_max, y.v_max);
    EXPECT_EQ(x.b, y.b);
    EXPECT_EQ(x.fail_at, y.fail_at);
  };
  for (size_t i = 0; i < a.robots.size(); ++i) same_agent(a.robots[i], b.robots[i]);
  same_agent(a.evader, b.evader);
  EXPECT_EQ(a.team.name, b.team.name);
  EXPECT_EQ(a.team.params, b.team.params);
  EXPECT_EQ(a.evader_strategy.name, b.evader_strategy.name);
  EXPECT_EQ(a.evader_strategy.params, b.evader_strategy.params);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].at, b.events[i].at);
    EXPECT_EQ(a.events[i].kind, b.events[i].kind);
    EXPECT_EQ(a.events[i].robot, b.events[i].robot);
    EXPECT_EQ(a.events[i].position, b.events[i].position);
  }
}
}  // namespace

// Every shipped world survives load → write (all defaults explicit) → load unchanged.
TEST(ShippedWorlds, RoundTripThroughTheWriter) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(source_dir() + "/worlds")) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    SCOPED_TRACE(e.path().string());
    const hunt::WorldSpec a =
        hunt::load_world_file(e.path().string(), {}, hunt::strategy_catalog());
    const std::string text = hunt::world_to_yaml(a, &hunt::strategy_catalog());
    const hunt::WorldSpec b = hunt::load_world_text(text, "resolved", {}, hunt::strategy_catalog());
    expect_same_world(a, b);
    EXPECT_EQ(hunt::world_to_yaml(b, &hunt::strategy_catalog()),
              text);  // the writer is a fixed point
  }
  EXPECT_GE(n, 2u);
}

TEST(HuntCli, CheckResolvedPrintsLoadableYaml) {
  TempDir d;
  const Proc p = run_hunt("check --resolved " + world("greedy_arena.yaml"));
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(p.out.find("zeta_rmax_deg"), std::string::npos);
  spit(d / "r.yaml", p.out);
  EXPECT_EQ(run_hunt("check " + (d / "r.yaml").string()).status, 0);
}
