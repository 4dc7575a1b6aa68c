// A hand-edited results.csv whose values the writer never writes (NaN, infinities, signs,
// spaces): every command that reads it refuses it at FILE:LINE:COLUMN with exit status 2 and
// writes nothing. One `nan` in steps used to spin hunt stats, --paired, --resume and --merge for
// ever: the Kaplan–Meier walk never advanced past a value that equals nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hostile_files_helpers.h"

using namespace hunt_test;
using ::testing::HasSubstr;

namespace {

struct BadValue {
  std::string column, value;
};

class ResultsValues : public ::testing::TestWithParam<BadValue> {};

// Row 3 of the file (the second episode) gets the bad value.
std::string tampered(const fs::path& results, const BadValue& b, std::string& where) {
  std::string text = slurp(results);
  const size_t col =
      replace_field(text, 2, column_of(text.substr(0, text.find('\n')), b.column), b.value);
  where = results.string() + ":3:" + std::to_string(col) + ": " + b.column + ": '" + b.value + "'";
  return text;
}

}  // namespace

TEST_P(ResultsValues, StatsAndPairedRefuseAtTheValue) {
  TempDir d;
  finished_batch(d.path());
  const fs::path results = d / "o/results.csv";
  std::string where;
  spit(results, tampered(results, GetParam(), where));
  fs::remove(d / "o/aggregate.csv");
  const Proc stats = guarded("stats " + (d / "o").string() + " --quiet");
  EXPECT_EQ(stats.status, 2) << stats.out;
  EXPECT_THAT(stats.out, HasSubstr(where));
  EXPECT_FALSE(fs::exists(d / "o/aggregate.csv"));
  const Proc paired = guarded("stats " + (d / "o").string() + " --quiet --paired max_steps=20,30");
  EXPECT_EQ(paired.status, 2) << paired.out;
  EXPECT_THAT(paired.out, HasSubstr(where));
  EXPECT_FALSE(fs::exists(d / "o/paired.csv"));
}

TEST_P(ResultsValues, ResumeRefusesBeforeRunningAnything) {
  TempDir d;
  const fs::path sweep = finished_batch(d.path());
  const fs::path results = d / "o/results.csv";
  std::string where;
  std::string text = tampered(results, GetParam(), where);
  text = text.substr(0, text.rfind('\n', text.size() - 2) + 1);  // one episode left to run
  spit(results, text);
  const Proc p = guarded("batch " + sweep.string() + " --quiet --reproducible --resume --out " +
                         (d / "o").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr(where));
  EXPECT_EQ(slurp(results), text);  // nothing appended, nothing repaired
}

TEST_P(ResultsValues, MergeRefusesTheShard) {
  TempDir d;
  spit(d / "s.yaml", small_sweep());
  for (const char* i : {"0", "1"})
    ASSERT_EQ(run_hunt("batch " + (d / "s.yaml").string() + " --quiet --reproducible --shard " + i +
                       "/2 --out " + (d / ("s" + std::string(i))).string())
                  .status,
              0);
  const fs::path results = d / "s0/results.csv";
  std::string where;
  spit(results, tampered(results, GetParam(), where));
  const Proc p = guarded("batch --merge " + (d / "s0").string() + " " + (d / "s1").string() +
                         " --out " + (d / "m").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr(where));
  EXPECT_FALSE(fs::exists(d / "m/results.csv"));
}

INSTANTIATE_TEST_SUITE_P(Hostile, ResultsValues,
                         ::testing::Values(BadValue{"steps", "nan"}, BadValue{"steps", "-nan"},
                                           BadValue{"steps", "NAN"}, BadValue{"steps", "inf"},
                                           BadValue{"steps", "1e3"}, BadValue{"steps", "+20"},
                                           BadValue{"steps", " 20"}, BadValue{"steps", "-1"},
                                           BadValue{"point", "-1"}, BadValue{"seed", "0x1"},
                                           BadValue{"wall_seconds", "nan"},
                                           BadValue{"wall_seconds", "infinity"}));
