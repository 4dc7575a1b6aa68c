// End to end through the `hunt` binary: worlds that used to make Box2D abort, hang the
// reader or run silent nonsense now exit 2 at their line:column, naming the engine limit,
// and write nothing; so do bad names, unbounded sweeps and damaged traces.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hostile_world.h"
#include "test_helpers.h"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace hunt_test;
namespace fs = std::filesystem;

// A guard, not a timing assertion: a hang shows as exit 124 instead of a stuck suite.
Proc hunt_guarded(const std::string& args) {
  return run_command("timeout 120 " + std::string(HUNT_EXE) + " " + args + " 2>&1");
}

std::string replace_line(int line, const std::string& text) {
  return hostile_world_with_line(line, text);
}

struct CrashWorld {
  const char* what;
  int line;
  const char* text;
  const char* marker;  // where the refused value starts (its first occurrence in the world)
  const char* limit;
};

class HostileCli : public ::testing::TestWithParam<CrashWorld> {};

TEST_P(HostileCli, CheckAndRunExit2AtTheKeyNamingTheLimit) {
  const CrashWorld& c = GetParam();
  TempDir d;
  const fs::path w = d / "w.yaml";
  const std::string text = replace_line(c.line, c.text);
  spit(w, text);
  const size_t at = text.find(c.marker);
  const size_t line_start = text.rfind('\n', at) + 1;  // npos + 1 = 0 on the first line
  const std::string where =
      std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) +
      ":" + std::to_string(at - line_start + 1);
  const Proc check = hunt_guarded("check " + w.string());
  EXPECT_EQ(check.status, 2) << c.what << "\n" << check.out;
  EXPECT_THAT(check.out, HasSubstr(w.string() + ":" + where + ":")) << c.what;
  EXPECT_THAT(check.out, HasSubstr(c.limit)) << c.what;
  const Proc run = hunt_guarded("run " + w.string() + " --quiet --out " + (d / "o").string());
  EXPECT_EQ(run.status, 2) << c.what << "\n" << run.out;
  EXPECT_FALSE(fs::exists(d / "o")) << c.what;
}

INSTANTIATE_TEST_SUITE_P(
    Box2dAborts, HostileCli,
    ::testing::Values(
        CrashWorld{"sliver polygon", 4,
                   "  - polygon: {points: [[-2, -4], [0, -4], [-1, -3.9999999]]}", "[[-2",
                   "kPolygonMinOffset"},
        CrashWorld{"bounds 1e8", 2, "bounds: [-1e8, -1e8, 1e8, 1e8]", "-1e8", "kMaxCoordinate"},
        CrashWorld{"max_step 1e39", 6, "  - {id: 1, pose: [-5, -5, 0], max_step: 1e39}", "1e39",
                   "kMaxStepLength"},
        CrashWorld{"dt 1e38", 12, "  strategy: greedy\ndt: 1e38", "1e38", "kMaxDt"},
        CrashWorld{"box angle 1e308", 4,
                   "  - box: {center: [5, 5], size: [1, 1], angle_deg: 1e308}", "1e308",
                   "kMaxAngleDeg"},
        CrashWorld{"pose 1e39", 9, "  pose: [1e39, 0, 0]", "1e39", "kMaxCoordinate"},
        CrashWorld{"slip_sigma 1e300", 12, "  strategy: lilcs\n  params: {slip_sigma: 1e300}",
                   "1e300", "kMaxSlipSigma"},
        CrashWorld{"sensing_range 1e39", 6, "  - {id: 1, pose: [-5, -5, 0], sensing_range: 1e39}",
                   "1e39", "kMaxLength"},
        CrashWorld{"Q 4e9", 10, "  strategy: safety-motion\n  params: {Q: 4e9}", "4e9",
                   "kMaxDirections"},
        CrashWorld{"Q 1e9", 10, "  strategy: safety-motion\n  params: {Q: 1e9}", "1e9",
                   "kMaxDirections"},
        CrashWorld{"NUL in the name", 1, "name: \"a\\0b\"", "\"a", "control characters or NUL"},
        CrashWorld{"teleport onto a robot", 12,
                   "  strategy: greedy\nevents:\n  - {at: 5, teleport_evader: [-5, 5]}", "[-5, 5]}",
                   "overlaps robot 2"}));

TEST(HostileCliSets, SetValuesAreLimitedAtTheirArgument) {
  const Proc p =
      run_hunt("check " + world("greedy_open.yaml") + " --set 'robots[0].pose=[1e39, 0, 0]'");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("--set robots[0].pose=[1e39, 0, 0]:1:"));
  EXPECT_THAT(p.out, HasSubstr("kMaxCoordinate"));
}

TEST(HostileCliSets, UnreachableDdrGoalIsRefusedWithTheReason) {
  // L_goal 4 + epsilon 0.2 beyond a sensing range of 3: used to run 778 steps and end
  // "escaped" with lost_sight.
  TempDir d;
  const Proc p =
      run_hunt("run " + world("ddr_decrease.yaml") +
               " --set team.params.L_goal=4 --set 'robots[0].sensing_range=3' --quiet --out " +
               (d / "o").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("team.params.L_goal"));
  EXPECT_THAT(p.out,
              HasSubstr("L_goal + epsilon = 4 + 0.2 = 4.2 is beyond robot 1's sensing_range 3"));
  EXPECT_FALSE(fs::exists(d / "o"));
}

TEST(HostileCliSets, NamesThatAreNotOnePathComponentAreRefused) {
  for (const std::string name : {"..", ".", "../../x", "/abs", "a/b"}) {
    TempDir d;
    const Proc p = run_hunt("run " + world("greedy_arena.yaml") + " --set 'name=" + name +
                            "' --set max_steps=5 --quiet --out " + (d / "o").string());
    EXPECT_EQ(p.status, 2) << name << "\n" << p.out;
    EXPECT_THAT(p.out, HasSubstr("--set name=" + name + ":1:6: name:")) << name;
    EXPECT_FALSE(fs::exists(d / "o")) << name;
  }
}

TEST(HostileCliFiles, DevZeroIsRefused) {
  const Proc p = hunt_guarded("check /dev/zero");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("not a regular file"));
}

TEST(HostileCliFiles, FifoIsRefusedWithoutBlocking) {
  TempDir d;
  const fs::path fifo = d / "w.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Proc p = hunt_guarded("check " + fifo.string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("not a regular file"));
  const Proc b = hunt_guarded("batch " + fifo.string() + " --dry-run");
  EXPECT_EQ(b.status, 2) << b.out;
}

TEST(HostileCliSweeps, HugeSeedCountAndGridAreRefusedBeforeAnyWork) {
  TempDir d;
  const fs::path s = d / "s.yaml";
  spit(s, "name: s\nworld: " + world("greedy_open.yaml") + "\nseeds: {from: 1, count: 10000000}\n");
  Proc p = hunt_guarded("batch " + s.string() + " --dry-run");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("kMaxSeeds"));
  std::string values = "[";
  for (int i = 0; i < 1000; ++i) values += (i ? ", " : "") + std::to_string(i + 1);
  values += "]";
  // 1000^3 = 10^9 points: refused from the axes' lengths, not by building them.
  spit(s, "name: s\nworld: " + world("greedy_open.yaml") + "\ngrid:\n  max_steps: " + values +
              "\n  evader.max_step: " + values + "\n  robots[0].max_step: " + values +
              "\nseeds: [1]\n");
  p = hunt_guarded("batch " + s.string() + " --dry-run");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("1000000000 points"));
  EXPECT_THAT(p.out, HasSubstr("kMaxGridPoints"));
}

TEST(HostileCliSweeps, OneHostileGridValueIsRefusedBeforeAnyEpisode) {
  TempDir d;
  const fs::path s = d / "s.yaml";
  spit(s, "name: s\nworld: " + world("greedy_open.yaml") +
              "\ngrid:\n  robots[0].max_step: [0.1, 1e39]\nseeds: [1]\n");
  const Proc p = hunt_guarded("batch " + s.string() + " --dry-run");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("kMaxStepLength"));
}

TEST(HostileCliSweeps, SweepNameMustBeOnePathComponent) {
  TempDir d;
  const fs::path s = d / "s.yaml";
  spit(s, "name: ../../x\nworld: " + world("greedy_open.yaml") + "\nseeds: [1]\n");
  const Proc p = hunt_guarded("batch " + s.string() + " --dry-run");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr(s.string() + ":1:7: name:"));
}

// ---------------------------------------------------------------------------------------
// Damaged traces

class DamagedTrace : public ::testing::Test {
 protected:
  void SetUp() override {
    const Proc p =
        run_hunt("run " + world("greedy_arena.yaml") +
                 " --set max_steps=3 --trace-sensors --quiet --out " + (d_ / "r").string());
    ASSERT_EQ(p.status, 0) << p.out;
    trace_ = slurp(d_ / "r/trace.csv");
  }
  // The trace with row `row` (0 = the first data row), column `col` (-1: the last) replaced
  // by `value`.
  void damage(int row, int col, const std::string& value) {
    std::string out;
    int n = -1;
    for (size_t i = 0; i < trace_.size();) {
      const size_t j = trace_.find('\n', i);
      std::string line = trace_.substr(i, j - i);
      if (n == row) {
        size_t a = 0;
        if (col < 0) a = line.rfind(',') + 1;  // the last column
        for (int c = 0; c < col; ++c) a = line.find(',', a) + 1;
        const size_t b = line.find(',', a);
        line = line.substr(0, a) + value + (b == std::string::npos ? "" : line.substr(b));
      }
      out += line + "\n";
      ++n;
      i = j + 1;
    }
    spit(d_ / "r/trace.csv", out);
  }
  Proc render() {
    return hunt_guarded("render " + (d_ / "r").string() + " --overlay sensors --out " +
                        (d_ / "f").string());
  }
  TempDir d_;
  std::string trace_;
};

TEST_F(DamagedTrace, IntactTraceRenders) { EXPECT_EQ(render().status, 0) << render().out; }

TEST_F(DamagedTrace, NanIsRefusedAtItsLineAndColumn) {
  damage(1, 4, "nan");
  const Proc p = render();
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("trace.csv:3: column 'x': 'nan' is not finite"));
}

TEST_F(DamagedTrace, ValueOutsideFloatRangeIsRefused) {
  damage(0, 5, "1e39");
  const Proc p = render();
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("trace.csv:2: column 'y': '1e39' is out of the float range"));
}

TEST_F(DamagedTrace, StepOutOfIntRangeIsRefusedBeforeConversion) {
  damage(0, 0, "1e12");
  const Proc p = render();
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("trace.csv:2: column 'step': '1e12' is out of range"));
}

TEST_F(DamagedTrace, AgentOutOfIntRangeIsRefused) {
  damage(0, 2, "3e9");
  const Proc p = render();
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("column 'agent': '3e9' is out of range"));
}

TEST_F(DamagedTrace, DecreasingStepIsRefused) {
  // The greedy arena has 4 robots and the evader: rows 0-4 are step 0, 5-9 step 1, 10-14
  // step 2; row 10 (line 12) goes back to step 0.
  damage(10, 0, "0");
  const Proc p = render();
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out,
              HasSubstr("trace.csv:12: column 'step': step 0 after step 1 (steps must increase)"));
}

TEST_F(DamagedTrace, AMillionBlankLinesAreSkippedAndCounted) {
  // Blank lines are skipped; a reader that recursed once per blank line overflowed the stack.
  const size_t header_end = trace_.find('\n') + 1;
  const std::string blanks(1000000, '\n');
  spit(d_ / "r/trace.csv", trace_.substr(0, header_end) + blanks + trace_.substr(header_end));
  const Proc ok = render();
  EXPECT_EQ(ok.status, 0) << ok.out;
  trace_ = slurp(d_ / "r/trace.csv");
  damage(1000000, 4, "nan");  // the first data row, after the blank "rows"
  const Proc p = render();
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("trace.csv:1000002: column 'x': 'nan' is not finite"));
}

TEST_F(DamagedTrace, SensorNanIsRefused) {
  damage(0, -1, "nan");
  const Proc p = render();
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("trace.csv:2: column 's8': 'nan' is not finite"));
}

// ---------------------------------------------------------------------------------------
// Strict scalars and text, end to end: each used to pass `hunt check` (and then break `hunt run`
// with exit 1 "internal error", or run with a value the file did not mean).

// `hunt check W ARGS` and `hunt run W ARGS --out D/o` both exit 2 with `said`, writing nothing.
void expect_refused(const TempDir& d, const fs::path& w, const std::string& args,
                    const std::string& said) {
  const Proc check = hunt_guarded("check " + w.string() + " " + args);
  EXPECT_EQ(check.status, 2) << args << "\n" << check.out;
  EXPECT_THAT(check.out, HasSubstr(said)) << args;
  EXPECT_THAT(check.out, Not(HasSubstr("internal error"))) << args;
  const Proc run =
      hunt_guarded("run " + w.string() + " " + args + " --quiet --out " + (d / "o").string());
  EXPECT_EQ(run.status, 2) << args << "\n" << run.out;
  EXPECT_THAT(run.out, HasSubstr(said)) << args;
  EXPECT_FALSE(fs::exists(d / "o")) << args;
}

TEST(HostileCliText, EscapesThatAreNotUtf8AreRefusedByCheckAndRun) {
  TempDir d;
  const fs::path w = d / "w.yaml";
  spit(w, replace_line(1, "name: \"a\\Nb\""));
  expect_refused(d, w, "", w.string() + ":1:7: name: is not UTF-8: byte 0x85");
  spit(w, replace_line(1, "name: hostile\ndescription: \"x\\_y\""));
  expect_refused(d, w, "", w.string() + ":2:14: description: the description is not UTF-8");
  spit(w, replace_line(1, "name: \"\\u0085\""));
  expect_refused(d, w, "", w.string() + ":1:7: name: contains the control character U+0085");
}

TEST(HostileCliText, RawBytesAndDocumentsInSetAreLocated) {
  TempDir d;
  const fs::path w = d / "w.yaml";
  spit(w, kHostileWorld);
  // The shell is sh: the raw byte and the newlines go in single quotes as they are.
  expect_refused(d, w, "--set 'name=\xff'", "--set name=\xff:1:6: name: VALUE is not UTF-8 text");
  expect_refused(d, w, "--set 'description=\"\\N\"'", "description: the description is not UTF-8");
  expect_refused(d, w, "--set 'max_steps=200\n---\n300'",
                 ":3:1: max_steps: VALUE: more than one YAML document");
}

TEST(HostileCliScalars, TaggedAndQuotedNumbersAreRefusedAlike) {
  TempDir d;
  const fs::path w = d / "w.yaml";
  spit(w, kHostileWorld);
  expect_refused(d, w, "--set 'max_steps=!!str 200'",
                 "--set max_steps=!!str 200:1:11: max_steps: expected a number, got '200' tagged "
                 "!!str");
  expect_refused(d, w, "--set 'max_steps=\"200\"'",
                 "max_steps: expected a number, got the string '200'");
  spit(w, replace_line(12, "  strategy: greedy\nmax_steps: !!str 200"));
  expect_refused(d, w, "", w.string() + ":13:12: max_steps: expected a number, got '200' tagged");
  spit(w, replace_line(12, "  strategy: greedy\nseed: \"7\""));
  expect_refused(d, w, "", w.string() + ":13:7: seed: expected a number, got the string '7'");
}

TEST(HostileCliScalars, AnEmptyOrWordlessStrategyIsRefusedNotIgnored) {
  TempDir d;
  const fs::path w = d / "w.yaml";
  spit(w, kHostileWorld);
  expect_refused(d, w, "--strategy ''", "--strategy '': a strategy name has 1 to 32 characters");
  expect_refused(d, w, "--strategy 'greedy # x'", "--strategy 'greedy # x': a strategy name holds");
  expect_refused(d, w, "--strategy '{a: 1}'", "a strategy name");
  const Proc probe = hunt_guarded("probe " + w.string() + " --strategy ''");
  EXPECT_EQ(probe.status, 2) << probe.out;
  spit(w, replace_line(12, "  strategy: \"gree dy\""));
  expect_refused(d, w, "", w.string() + ":12:13: team.strategy: 'gree dy': a strategy name holds");
}

TEST(HostileCliScalars, QuotedSeedsOfASweepAreRefused) {
  TempDir d;
  spit(d / "w.yaml", kHostileWorld);
  for (const std::string& seeds : {"[\"1\", 2]", "{from: '1', count: 2}", "[1, !!str 2]"}) {
    spit(d / "s.yaml", "name: s\nworld: w.yaml\nseeds: " + seeds + "\n");
    const Proc p =
        hunt_guarded("batch " + (d / "s.yaml").string() + " --quiet --out " + (d / "o").string());
    EXPECT_EQ(p.status, 2) << seeds << "\n" << p.out;
    EXPECT_THAT(p.out, HasSubstr((d / "s.yaml").string() + ":3:")) << seeds;
    EXPECT_THAT(p.out, HasSubstr("expected a non-negative integer written plain")) << seeds;
    EXPECT_FALSE(fs::exists(d / "o")) << seeds;
  }
}

// What a run writes as its world.yaml, run again, writes the same world.yaml: names and
// descriptions read back byte for byte (a description with \N once made a run whose own
// world.yaml was then refused).
TEST(HostileCliText, ARunsOwnWorldReadsBackByteIdentically) {
  TempDir d;
  const std::string name =
      "n\xc2\xa0"
      "b \xf0\x9f\x90\x8d #1";
  spit(d / "w.yaml",
       replace_line(
           1,
           "name: \"n\\u00A0b \xf0\x9f\x90\x8d #1\"\n"
           "description: |\n  two \"lines\" # not a comment\n  and\ta tab, \xe2\x80\xa8 ok\n"
           "max_steps: 20"));
  const Proc first =
      hunt_guarded("run " + (d / "w.yaml").string() + " --quiet --out " + (d / "o1").string());
  ASSERT_EQ(first.status, 0) << first.out;
  const std::string written = slurp(d / "o1/world.yaml");
  const Proc again = hunt_guarded("run " + (d / "o1/world.yaml").string() + " --quiet --out " +
                                  (d / "o2").string());
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(slurp(d / "o2/world.yaml"), written);
  EXPECT_THAT(slurp(d / "o2/summary.json"), HasSubstr(name));
  const Proc check = hunt_guarded("check " + (d / "o2/world.yaml").string());
  EXPECT_EQ(check.status, 0) << check.out;
  EXPECT_THAT(check.out, HasSubstr(name));
}

// `hunt figures --worlds DIR` whose file of a shipped name is another world: exit 1 "internal
// error: figure: the run of ... has no trace column", now exit 2 naming the file.
TEST(HostileCliFigures, AWorldThatIsNotTheFiguresIsNamed) {
  TempDir d;
  fs::create_directories(d / "worlds");
  for (const auto& e : fs::directory_iterator(source_dir() + "/worlds"))
    if (e.path().extension() == ".yaml") fs::copy(e.path(), d / "worlds" / e.path().filename());
  fs::copy(world("greedy_open.yaml"), d / "worlds/lilcs_sim1.yaml",
           fs::copy_options::overwrite_existing);
  const Proc p = hunt_guarded("figures --only lilcs-fig2 --worlds " + (d / "worlds").string() +
                              " --out " + (d / "f").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "worlds/lilcs_sim1.yaml").string() +
                               ": not the world this figure plots"));
  EXPECT_THAT(p.out, HasSubstr("no trace column 'm_state'"));
  EXPECT_THAT(p.out, Not(HasSubstr("internal error")));
}

}  // namespace
