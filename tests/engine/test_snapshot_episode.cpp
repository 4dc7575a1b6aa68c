// Episode::snapshot() / restore() (engine/episode_snapshot.cpp) on every shipped world: run to
// tick k, snapshot, run to the end writing trace.csv and summary.json; restore into another
// Episode of the same world and into the original, run again: the trace rows after k are
// byte-identical and so is the summary (fingerprint and narrative verdict included).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_helpers.h"
#include "hunt/hunt.h"
#include "output/atomic_file.h"
#include "engine/run_episode.h"
#include "recording/trace_writer.h"
#include "engine/engine_test_support.h"

using namespace hunt;
using hunt_test::world;

namespace {

// An episode writing trace.csv as `hunt run` does; text() is what it has written so far.
struct Traced {
  Traced(const WorldSpec& spec, const std::filesystem::path& path)
      : file(path.string()),
        writer(file, episode_columns(spec).team, episode_columns(spec).evader),
        episode(spec) {
    episode.set_recorder(&writer);
  }
  std::string text() {
    std::fflush(file.stream());
    return hunt_test::slurp(file.temp_path());
  }
  AtomicFile file;
  TraceWriter writer;
  Episode episode;
};

// The rows of a trace text whose step (the first column) is above k.
std::vector<std::string> rows_after(const std::string& text, int k) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line))
    if (std::stoi(line.substr(0, line.find(','))) > k) out.push_back(line);
  return out;
}

struct Case {
  const char* world;
  const char* cap;  // a max_steps override keeping the long worlds short
  int k;
};

class EpisodeSnapshotWorld : public testing::TestWithParam<Case> {};

TEST_P(EpisodeSnapshotWorld, RestoredEpisodesContinueByteIdentically) {
  const Case& c = GetParam();
  const WorldSpec spec = load_world(world(c.world), {c.cap});
  hunt_test::TempDir tmp;

  Traced a(spec, tmp / "a.csv");
  a.episode.step(c.k);
  ASSERT_FALSE(a.episode.done()) << "the episode ended before tick " << c.k;
  const std::shared_ptr<const EpisodeSnapshot> snap = a.episode.snapshot();
  a.episode.run();
  const std::string summary = a.episode.summary_json(false);
  const std::string first = a.text();
  const std::vector<std::string> after = rows_after(first, c.k);
  ASSERT_FALSE(after.empty());

  // Taking the snapshot changed nothing: the run is the one an untouched episode runs.
  Episode plain(spec);
  plain.run();
  EXPECT_EQ(plain.summary_json(false), summary);

  // Into another episode of the same world, which records only what comes after k.
  Traced b(spec, tmp / "b.csv");
  b.episode.restore(*snap);
  EXPECT_EQ(b.episode.state().tick, c.k);
  b.episode.run();
  EXPECT_EQ(b.episode.summary_json(false), summary);
  EXPECT_EQ(rows_after(b.text(), -1), after);

  // Back into the original, finished one: its trace gets the same rows again.
  a.episode.restore(*snap);
  EXPECT_FALSE(a.episode.done());
  a.episode.run();
  EXPECT_EQ(a.episode.summary_json(false), summary);
  const std::string again = a.text();
  ASSERT_EQ(again.compare(0, first.size(), first), 0);
  EXPECT_EQ(rows_after("header\n" + again.substr(first.size()), -1), after);
}

// Every shipped world; the caps keep each under a second, and k lies before each capped end.
INSTANTIATE_TEST_SUITE_P(Worlds, EpisodeSnapshotWorld,
                         testing::Values(Case{"bcsla_sim1.yaml", "max_steps=300", 120},
                                         Case{"bcsla_sim2_env1.yaml", "max_steps=300", 150},
                                         Case{"bcsla_sim2_env2.yaml", "max_steps=300", 150},
                                         Case{"ddr_decrease.yaml", "max_steps=3000", 1200},
                                         Case{"ddr_increase.yaml", "max_steps=3000", 1200},
                                         Case{"greedy_arena.yaml", "max_steps=400", 150},
                                         Case{"greedy_open.yaml", "max_steps=400", 150},
                                         Case{"lilcs_sim1.yaml", "max_steps=300", 40},
                                         Case{"lilcs_sim2.yaml", "max_steps=600", 450},
                                         Case{"lilcs_sim3.yaml", "max_steps=300", 60}),
                         [](const testing::TestParamInfo<Case>& i) {
                           const std::string n = i.param.world;
                           return n.substr(0, n.find('.'));
                         });

// A whole narrated run (lilcs_sim1 tells its story at tick 86): the narrative's log is part
// of the snapshot, so the verdict of a restored run is the original's.
TEST(EpisodeSnapshot, NarrativeVerdictSurvivesARestore) {
  const WorldSpec spec = load_world(world("lilcs_sim1.yaml"));
  ASSERT_FALSE(spec.narrative.empty());
  Episode a(spec);
  a.step(60);
  const auto snap = a.snapshot();
  a.run();
  ASSERT_TRUE(a.result().narrative.has_value());
  Episode b(spec);
  b.restore(*snap);
  b.run();
  EXPECT_EQ(b.summary_json(false), a.summary_json(false));
  EXPECT_EQ(b.result().narrative_why, a.result().narrative_why);
}

// A snapshot of a fresh episode puts a finished one back to the start.
TEST(EpisodeSnapshot, BeforeTheFirstStep) {
  const WorldSpec spec = load_world(world("greedy_open.yaml"), {"max_steps=200"});
  Episode fresh(spec);
  const auto snap = fresh.snapshot();
  Episode a(spec);
  a.run();
  const std::string summary = a.summary_json(false);
  a.restore(*snap);
  EXPECT_EQ(a.state().tick, 0);
  EXPECT_FALSE(a.done());
  a.run();
  EXPECT_EQ(a.summary_json(false), summary);
}

// A team that cannot be copied makes the episode impossible to snapshot, and says why.
TEST(EpisodeSnapshot, RefusesATeamWithoutClone) {
  struct Unclonable final : TeamStrategy {
    TeamDecision decide(const TeamView&, RngStreams&) override { return {}; }
  };
  const WorldSpec spec = load_world(world("greedy_open.yaml"), {"max_steps=20"});
  Episode e(spec, std::make_unique<Unclonable>());
  e.step(3);
  try {
    (void)e.snapshot();
    FAIL() << "no error";
  } catch (const std::logic_error& x) {
    EXPECT_NE(std::string(x.what()).find("team strategy cannot be copied"), std::string::npos)
        << x.what();
  }
  Episode ok(spec, std::make_unique<sim_test::ChaseTeam>());  // a caller's team with clone()
  ok.step(3);
  EXPECT_NO_THROW((void)ok.snapshot());
}

// Another world's (or seed's) snapshot is refused, and the episode is left as it was.
TEST(EpisodeSnapshot, RefusesAnotherWorldAndChangesNothing) {
  const WorldSpec spec = load_world(world("greedy_open.yaml"), {"max_steps=100"});
  const WorldSpec seed = load_world(world("greedy_open.yaml"), {"max_steps=100", "seed=4"});
  const WorldSpec other = load_world(world("lilcs_sim1.yaml"), {"max_steps=100"});
  Episode a(spec), ref(spec);
  a.step(30);
  ref.step(30);
  for (const WorldSpec* w : {&seed, &other}) {
    Episode o(*w);
    o.step(10);
    EXPECT_THROW(a.restore(*o.snapshot()), std::invalid_argument);
  }
  EXPECT_EQ(a.state().tick, 30);
  a.run();
  ref.run();
  EXPECT_EQ(a.summary_json(false), ref.summary_json(false));
}

}  // namespace
