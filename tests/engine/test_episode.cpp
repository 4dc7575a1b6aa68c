// hunt::Episode and write_run (include/hunt/episode.h) against the code paths `hunt run` and
// batch use: stepping equals running, and the outputs are byte-equal to the CLI's.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_helpers.h"
#include "hunt/hunt.h"
#include "engine/run_episode.h"
#include "engine/number_format.h"
#include "output/output_lock.h"
#include "hunt/errors.h"
#include "engine/summary.h"
#include "recording/trace_writer.h"
#include "engine/engine_test_support.h"

using namespace hunt;
using hunt_test::slurp;
using hunt_test::world;

namespace {

// Shipped worlds, capped so the suite stays short (the long ones end by timeout there).
const std::vector<std::string> kWorlds = {"greedy_open.yaml", "bcsla_sim1.yaml", "lilcs_sim1.yaml",
                                          "ddr_increase.yaml"};
const std::vector<std::string> kCap = {"max_steps=300"};

TEST(Episode, SteppingOneTickAtATimeEqualsRunEpisode) {
  for (const std::string& w : kWorlds) {
    const WorldSpec spec = load_world(world(w), kCap);
    const EpisodeResult ref = run_episode(spec, nullptr);
    Episode e(spec);
    int calls = 0;
    while (!e.done()) {
      e.step();
      ++calls;
    }
    EXPECT_EQ(calls, ref.steps) << w;
    const EpisodeResult r = e.result();
    EXPECT_EQ(r.outcome, ref.outcome) << w;
    EXPECT_EQ(r.steps, ref.steps) << w;
    ASSERT_TRUE(r.fingerprint && ref.fingerprint) << w;
    EXPECT_EQ(*r.fingerprint, *ref.fingerprint) << w;
    EXPECT_EQ(e.summary_json(false), summary_json(spec, ref, false)) << w;
  }
}

TEST(Episode, RunAfterSomeStepsEqualsOneRun) {
  const WorldSpec spec = load_world(world("greedy_open.yaml"), kCap);
  Episode a(spec), b(spec);
  a.step(0);  // only step 0
  EXPECT_EQ(a.state().tick, 0);
  a.step(17);
  EXPECT_EQ(a.state().tick, 17);
  a.run();
  b.run();
  EXPECT_EQ(a.summary_json(false), b.summary_json(false));
  const int end = a.state().tick;
  a.step(5);  // done: nothing more happens
  EXPECT_EQ(a.state().tick, end);
}

TEST(Episode, RecorderSeesStepZeroThenEveryTick) {
  struct Count final : Recorder {
    std::vector<int> ticks;
    void record(const WorldSpec&, const SimState& s, const TickRecord&) override {
      ticks.push_back(s.tick);
    }
  } count;
  const WorldSpec spec = load_world(world("greedy_open.yaml"), {"max_steps=20"});
  Episode e(spec);
  e.set_recorder(&count);
  e.step(3);
  EXPECT_EQ(count.ticks, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_THROW(e.set_recorder(nullptr), std::logic_error);  // too late: it has recorded
}

TEST(Episode, SummaryJsonEqualsHuntRunReproducible) {
  hunt_test::TempDir tmp;
  for (const std::string& w : {std::string("greedy_open.yaml"), std::string("lilcs_sim1.yaml")}) {
    const std::filesystem::path out = tmp.path() / w;
    const hunt_test::Proc p =
        hunt_test::run_hunt("run " + world(w) + " --reproducible --quiet --out " + out.string());
    ASSERT_EQ(p.status, 0) << p.out;
    Episode e(load_world(world(w)));
    e.run();
    EXPECT_EQ(e.summary_json(false), slurp(out / "summary.json")) << w;
  }
}

TEST(WriteRun, WritesWhatHuntRunWrites) {
  hunt_test::TempDir tmp;
  const std::filesystem::path cli = tmp.path() / "cli", lib = tmp.path() / "a" / "lib";
  const std::string w = world("greedy_open.yaml");
  const hunt_test::Proc p = hunt_test::run_hunt(
      "run " + w + " --set max_steps=300 --reproducible --quiet --out " + cli.string());
  ASSERT_EQ(p.status, 0) << p.out;
  write_run(load_world(w, kCap), lib.string(), false);
  for (const char* f : {"summary.json", "trace.csv", "world.yaml"})
    EXPECT_EQ(slurp(lib / f), slurp(cli / f)) << f;
}

TEST(WriteRun, RefusesAFileWhereTheDirectoryShouldBeAndWritesNothing) {
  hunt_test::TempDir tmp;
  const std::filesystem::path file = tmp.path() / "f";
  hunt_test::spit(file, "x");
  EXPECT_THROW(
      write_run(load_world(world("greedy_open.yaml"), kCap), (file / "out").string(), false),
      std::runtime_error);
  EXPECT_EQ(slurp(file), "x");
}

TEST(WriteRun, RefusesADirectoryAnotherWriterHoldsAndLeavesItsFilesAlone) {
  hunt_test::TempDir tmp;
  const std::filesystem::path dir = tmp.path() / "out";
  const WorldSpec spec = load_world(world("greedy_open.yaml"), {"max_steps=50"});
  write_run(spec, dir.string(), false);
  const std::string before = slurp(dir / "summary.json");
  const OutputLock held = OutputLock::acquire(dir.string());  // as a `hunt run` writing there
  EXPECT_THROW(
      write_run(load_world(world("greedy_open.yaml"), {"max_steps=60"}), dir.string(), false),
      UsageError);
  EXPECT_EQ(slurp(dir / "summary.json"), before);
}

TEST(Episode, StateAndScanAreWhatHuntProbeReports) {
  const std::string w = world("greedy_open.yaml");
  const WorldSpec spec = load_world(w);
  Episode e(spec);
  e.step(12);
  ASSERT_EQ(e.state().agents.size(), spec.robots.size() + 1);
  for (size_t i = 0; i < spec.robots.size(); ++i)
    EXPECT_EQ(e.state().agents[i].id, spec.robots[i].id);
  EXPECT_EQ(e.state().agents.back().role, Role::Evader);
  // hunt probe's rows: agent, s0..s8, h0..h8, x, y, ...; robots by id (here file order), then the
  // evader.
  const hunt_test::Proc p =
      hunt_test::run_command(std::string(HUNT_EXE) + " probe " + w + " --step 12");
  ASSERT_EQ(p.status, 0) << p.out;
  std::istringstream lines(p.out);
  std::string line;
  std::getline(lines, line);  // header
  for (int i = 0; i <= static_cast<int>(spec.robots.size()); ++i) {
    ASSERT_TRUE(std::getline(lines, line));
    std::string expect =
        i < static_cast<int>(spec.robots.size()) ? std::to_string(spec.robots[i].id) : "evader";
    for (const SectorReading& r : e.scan(i).sectors) expect += "," + fmt_double(r.distance);
    EXPECT_EQ(line.substr(0, expect.size()), expect) << "agent " << i;
  }
  EXPECT_THROW(e.scan(-1), std::out_of_range);
  EXPECT_THROW(e.scan(static_cast<int>(spec.robots.size()) + 1), std::out_of_range);
}

TEST(Episode, ACallersTeamRunsWithoutRegistration) {
  // The example's world: four robots around a static evader, two of them in sensing range.
  const WorldSpec spec = load_world(
      hunt_test::source_dir() + "/examples/custom_strategy/world.yaml", {"team.strategy=greedy"});
  Episode e(spec, std::make_unique<sim_test::ChaseTeam>());
  e.run();
  const EpisodeResult r = e.result();
  EXPECT_EQ(r.outcome, Outcome::Captured);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_THROW(Episode(spec, nullptr), std::invalid_argument);
}

TEST(Episode, CancelledRunStaysRunning) {
  const WorldSpec spec = load_world(world("greedy_open.yaml"), kCap);
  std::atomic<bool> cancel{true};
  Episode e(spec);
  EXPECT_EQ(e.run(&cancel), Outcome::Running);
  EXPECT_EQ(e.state().tick, 0);
  EXPECT_FALSE(e.result().fingerprint.has_value());  // only a finished episode has one
}

}  // namespace
