// results.csv has a schema, read by one reader (hunt/results_table.h) for --resume,
// --merge, hunt stats, hunt figures and hunt view: a row that is not an episode of the sweep, a
// second row of one episode, key columns that disagree with the point, an outcome hunt never
// writes, a broken row in the middle are each an error at FILE:LINE:COLUMN (exit 2, nothing
// written); values are RFC 4180 CSV, so a grid value with a comma, quote or newline round-trips.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>

#include <functional>

#include "hostile_files_helpers.h"

using namespace hunt_test;
using ::testing::HasSubstr;

namespace {

struct BadRow {
  std::string what;
  std::function<void(std::string&)> edit;  // on the results.csv of the small batch
  std::string where;                       // ":LINE:COL: " expected after the path
  std::string says;
};

// Line `n` (1-based) of a text.
std::string line_of(const std::string& text, size_t n) {
  size_t at = 0;
  for (size_t l = 1; l < n; ++l) at = text.find('\n', at) + 1;
  return text.substr(at, text.find('\n', at) - at);
}

void append(std::string& text, const std::string& row) { text += row + "\n"; }

std::vector<BadRow> bad_rows() {
  return {
      {"a point the sweep does not have",
       [](std::string& t) {
         std::string r = line_of(t, 2);
         r.replace(0, 1, "7");
         append(t, r);
       },
       ":6:1: ", "grid point 7 is not in the sweep"},
      {"a seed the sweep does not have",
       [](std::string& t) {
         std::string r = line_of(t, 2);
         r.replace(r.find(",20,1,") + 4, 1, "99");
         append(t, r);
       },
       ":6:", "seed 99 is not one of the sweep's seeds"},
      {"a second row of an episode, another outcome",
       [](std::string& t) {
         std::string r = line_of(t, 2);
         r.replace(r.find("timeout"), 7, "escaped");
         append(t, r);
       },
       ":6:1: ", "a second row of grid point 0, seed 1 (the first is at line 2)"},
      {"a key column that disagrees with its point",
       [](std::string& t) { t.replace(t.find("\n0,20,2,") + 3, 2, "25"); },
       ":3:3: ", "'25' at grid point 0, which has '20' at line 2"},
      {"an outcome hunt never writes",
       [](std::string& t) { t.replace(t.find("timeout"), 7, "Captured"); }, ":2:", "outcome"},
      {"a NUL byte", [](std::string& t) { t.replace(t.find("timeout"), 1, std::string(1, '\0')); },
       ":2:", "a NUL byte"},
      {"a short row in the middle", [](std::string& t) { t.erase(t.find(",0,0.1"), 2); },
       ":2:1: ", "fields, the header has"},
      {"a quote inside a field", [](std::string& t) { t.replace(t.find("timeout") + 1, 1, "\""); },
       ":2:", "a quote inside"},
      {"a quote never closed", [](std::string& t) { t.replace(t.find("timeout"), 1, "\""); },
       ":2:", "never closed"},
  };
}

class ResultsSchema : public ::testing::TestWithParam<BadRow> {};

}  // namespace

TEST_P(ResultsSchema, ResumeAndStatsRefuseAtTheRow) {
  TempDir d;
  const fs::path sweep = finished_batch(d.path());
  const fs::path results = d / "o/results.csv";
  std::string text = slurp(results);
  GetParam().edit(text);
  spit(results, text);
  fs::remove(d / "o/aggregate.csv");
  const Proc resume = guarded("batch " + sweep.string() +
                              " --quiet --reproducible --resume --out " + (d / "o").string());
  EXPECT_EQ(resume.status, 2) << GetParam().what << "\n" << resume.out;
  EXPECT_THAT(resume.out, HasSubstr(results.string() + GetParam().where)) << GetParam().what;
  EXPECT_THAT(resume.out, HasSubstr(GetParam().says)) << GetParam().what;
  EXPECT_EQ(slurp(results), text) << GetParam().what;
  // hunt stats knows no sweep: what it can tell from the file alone it refuses the same way.
  if (GetParam().says.find("not in the sweep") != std::string::npos ||
      GetParam().says.find("not one of the sweep's") != std::string::npos)
    return;
  const Proc stats = guarded("stats " + (d / "o").string() + " --quiet");
  EXPECT_EQ(stats.status, 2) << GetParam().what << "\n" << stats.out;
  EXPECT_THAT(stats.out, HasSubstr(results.string() + GetParam().where)) << GetParam().what;
  EXPECT_FALSE(fs::exists(d / "o/aggregate.csv")) << GetParam().what;
}

INSTANTIATE_TEST_SUITE_P(Hostile, ResultsSchema, ::testing::ValuesIn(bad_rows()),
                         [](const auto& info) { return "case" + std::to_string(info.index); });

TEST(ResultsSchemaMerge, MadeUpRowsInAShardAreRefused) {
  TempDir d;
  spit(d / "s.yaml", small_sweep());
  for (const char* i : {"0", "1"})
    ASSERT_EQ(run_hunt("batch " + (d / "s.yaml").string() + " --quiet --reproducible --shard " + i +
                       "/2 --out " + (d / ("s" + std::string(i))).string())
                  .status,
              0);
  // Shard 0 with the rows of shard 1 made up (same sweep fingerprint): not its episodes.
  std::string text = slurp(d / "s0/results.csv");
  const std::string other = slurp(d / "s1/results.csv");
  text += other.substr(other.find('\n') + 1);
  spit(d / "s0/results.csv", text);
  const Proc p = guarded("batch --merge " + (d / "s0").string() + " --out " + (d / "m").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("more than the 2 episodes of its shard 0/2"));
  EXPECT_FALSE(fs::exists(d / "m/results.csv"));
}

TEST(ResultsSchemaCsv, AGridValueWithACommaAQuoteAndANewlineRoundTrips) {
  TempDir d;
  spit(d / "s.yaml", "name: q\nworld: " + world("greedy_arena.yaml") +
                         "\nset: [max_steps=20]\ngrid: {description: [\"a, \\\"b\\\"\\nc\", x]}\n"
                         "seeds: [1, 2]\n");
  const std::string s = (d / "s.yaml").string();
  ASSERT_EQ(
      run_hunt("batch " + s + " --quiet --reproducible -j 1 --out " + (d / "full").string()).status,
      0);
  const std::string full = slurp(d / "full/results.csv");
  EXPECT_THAT(full, HasSubstr("0,\"a, \"\"b\"\"\nc\",1,"));
  // Stopped after three episodes (the fourth row torn): --resume ends with the same file.
  fs::create_directories(d / "k");
  fs::copy(d / "full/sweep.json", d / "k/sweep.json");
  spit(d / "k/results.csv", full.substr(0, full.size() - 20));
  const Proc r =
      guarded("batch " + s + " --quiet --reproducible --resume -j 1 --out " + (d / "k").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(slurp(d / "k/results.csv"), full);
  const Proc st = guarded("stats " + (d / "full").string() + " --table md");
  EXPECT_EQ(st.status, 0) << st.out;
  EXPECT_THAT(slurp(d / "full/aggregate.csv"), HasSubstr("\"a, \"\"b\"\"\nc\",2,"));
}

TEST(ResultsSchemaNames, NamesHuntParsesThatDoNotFitAreErrors) {
  TempDir d;
  finished_batch(d.path(), "--traces");
  fs::create_directories(d / "o/traces/p99999999999_s1");
  fs::copy(d / "o/traces/p0_s1/trace.csv", d / "o/traces/p99999999999_s1/trace.csv");
  Proc p = guarded("view " + (d / "o").string() + " --quiet");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("p99999999999_s1: not an episode folder hunt batch writes"));
  ASSERT_EQ(run_hunt("run " + world("greedy_arena.yaml") + " --set max_steps=5 --quiet --out " +
                     (d / "r").string())
                .status,
            0);
  fs::create_directories(d / "r/frames");
  spit(d / "r/frames/frame_99999999999.png", "");
  p = guarded("view " + (d / "r").string() + " --quiet");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("frame_99999999999.png: not a frame hunt writes"));
}

TEST(ResultsSchemaLock, StatsRefusesAFolderAWriterHolds) {
  TempDir d;
  finished_batch(d.path());
  const std::string lock = (d / "o/.hunt.lock").string();
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string before = slurp(d / "o/aggregate.csv");
  const Proc p = guarded("stats " + (d / "o").string() + " --quiet");
  ::close(fd);
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("another hunt command is writing"));
  EXPECT_EQ(slurp(d / "o/aggregate.csv"), before);
}
