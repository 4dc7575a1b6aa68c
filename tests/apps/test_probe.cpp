// End to end: `hunt probe` (every agent's sector readings at one step, as CSV on stdout) and
// `hunt run --trace-sensors` (the same readings as s0..s8 on every trace.csv row), through
// the real binary.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "recording/trace_reader.h"
#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

// stdout and stderr apart: bad input must leave stdout empty.
struct Split {
  int status = -1;
  std::string out, err;
};

Split run_split(const std::string& args) {
  TempDir tmp;
  const fs::path err = tmp / "stderr";
  const Proc q = run_command(std::string(HUNT_EXE) + " " + args + " 2>" + err.string());
  return {q.status, q.out, slurp(err)};
}

std::vector<std::string> split(const std::string& line, char sep = ',') {
  std::vector<std::string> out;
  size_t i = 0;
  for (;;) {
    const size_t j = line.find(sep, i);
    out.push_back(line.substr(i, j == std::string::npos ? std::string::npos : j - i));
    if (j == std::string::npos) break;
    i = j + 1;
  }
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v = split(text, '\n');
  if (!v.empty() && v.back().empty()) v.pop_back();
  return v;
}

// A probe's table: header, then rows keyed by the agent column.
struct Probe {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  size_t col(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  const std::vector<std::string>& row(const std::string& agent) const {
    for (const auto& r : rows)
      if (r.at(0) == agent) return r;
    ADD_FAILURE() << "no row for agent " << agent;
    static const std::vector<std::string> none(29);
    return none;
  }
};

Probe parse_probe(const std::string& out) {
  Probe p;
  const auto ls = lines(out);
  if (ls.empty()) return p;
  p.header = split(ls[0]);
  for (size_t i = 1; i < ls.size(); ++i) {
    p.rows.push_back(split(ls[i]));
    EXPECT_EQ(p.rows.back().size(), p.header.size()) << ls[i];
  }
  return p;
}

Probe probe_ok(const std::string& args) {
  const Split s = run_split("probe " + args);
  EXPECT_EQ(s.status, 0) << s.err;
  return parse_probe(s.out);
}

std::string expected_header() {
  std::string h = "agent";
  for (int t = 0; t < 9; ++t) h += ",s" + std::to_string(t);
  for (int t = 0; t < 9; ++t) h += ",h" + std::to_string(t);
  return h + ",x,y,heading_deg,sees_evader";
}

std::string sensor_suffix() {
  std::string h;
  for (int t = 0; t < 9; ++t) h += ",s" + std::to_string(t);
  return h;
}

const std::string kSim1 = world("bcsla_sim1.yaml");

// One robot at the origin heading 0 (+x), a circle obstacle of radius 0.5 centred 2 ahead,
// the static evader far out of range; unbounded.
const char* const kAnalytic = R"(name: probe-analytic
seed: 1
max_steps: 50
robot_defaults: {radius: 0.2, max_step: 0.1, sensing_range: 3.0}
obstacles:
  - circle: {center: [2, 0], radius: 0.5}
robots:
  - {id: 1, pose: [0, 0, 0]}
evader:
  pose: [20, 20, 0]
  strategy: static
team:
  strategy: greedy
)";

}  // namespace

TEST(Probe, HeaderRowsAndOrderOnAShippedWorld) {
  const Split s = run_split("probe " + kSim1);
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_TRUE(s.err.empty()) << s.err;
  const auto ls = lines(s.out);
  ASSERT_EQ(ls.size(), 1u + 4u + 1u);  // header, robots 1..4, the evader
  EXPECT_EQ(ls[0], expected_header());
  const Probe p = parse_probe(s.out);
  const char* const agents[] = {"1", "2", "3", "4", "evader"};
  for (size_t i = 0; i < 5; ++i) EXPECT_EQ(p.rows[i][0], agents[i]);
  // Step 0 is the world's initial poses.
  const auto& r1 = p.row("1");
  EXPECT_EQ(std::stod(r1[p.col("x")]), -8.0);
  EXPECT_EQ(std::stod(r1[p.col("y")]), -8.0);
  EXPECT_NEAR(std::stod(r1[p.col("heading_deg")]), 45.0, 1e-9);
  for (const auto& r : p.rows) {
    for (int t = 0; t < 9; ++t) {
      const double d = std::stod(r[p.col("s" + std::to_string(t))]);
      const std::string h = r[p.col("h" + std::to_string(t))];
      EXPECT_GT(d, 0.0);
      EXPECT_LE(d, 3.0);
      if (h.empty()) {
        EXPECT_EQ(d, 3.0) << "nothing seen reads the sensing range";
      }
    }
    const std::string sees = r[p.col("sees_evader")];
    EXPECT_EQ(sees, r[0] == "evader" ? "" : "0");  // the evader starts out of sight
  }
  // The robots start grouped: robot 1 at (-8, -8) sees robot 4 at (-7, -7) straight ahead
  // (heading 45°, sector 4), 0.2 radius away from √2.
  EXPECT_EQ(r1[p.col("h4")], "robot:4");
  EXPECT_NEAR(std::stod(r1[p.col("s4")]), std::sqrt(2.0) - 0.2, 1e-6);
}

TEST(Probe, RobotsAreListedByAscendingId) {
  TempDir d;
  std::string w = kAnalytic;
  w.replace(
      w.find("  - {id: 1, pose: [0, 0, 0]}"), std::string("  - {id: 1, pose: [0, 0, 0]}").size(),
      "  - {id: 7, pose: [0, 0, 0]}\n  - {id: 3, pose: [-2, 0, 0]}\n  - {id: 5, pose: [-4, 0, 0]}");
  spit(d / "w.yaml", w);
  const Probe p = probe_ok((d / "w.yaml").string());
  ASSERT_EQ(p.rows.size(), 4u);
  EXPECT_EQ(p.rows[0][0], "3");
  EXPECT_EQ(p.rows[1][0], "5");
  EXPECT_EQ(p.rows[2][0], "7");
  EXPECT_EQ(p.rows[3][0], "evader");
  EXPECT_EQ(std::stod(p.row("5")[p.col("x")]), -4.0);
}

// Sector 4 spans [-20°, 20°] about the heading; with 5 rays per sector its middle ray lies on
// the heading and passes through the obstacle's centre, so the reading is exact under any
// sampling: centre distance minus radius.
TEST(Probe, SingleObstacleStraightAheadReadsTheAnalyticDistance) {
  TempDir d;
  spit(d / "w.yaml", kAnalytic);
  const Probe p = probe_ok((d / "w.yaml").string());
  ASSERT_EQ(p.rows.size(), 2u);
  const auto& r = p.row("1");
  EXPECT_NEAR(std::stod(r[p.col("s4")]), 2.0 - 0.5, 1e-6);
  EXPECT_EQ(r[p.col("h4")], "obstacle:0");
  // The obstacle subtends ±asin(0.5/2) ≈ ±14.5°: no other sector sees anything.
  for (int t = 0; t < 9; ++t) {
    if (t == 4) continue;
    EXPECT_EQ(r[p.col("h" + std::to_string(t))], "") << t;
    EXPECT_EQ(std::stod(r[p.col("s" + std::to_string(t))]), 3.0) << t;
  }
  EXPECT_EQ(r[p.col("sees_evader")], "0");
  const auto& e = p.row("evader");
  for (int t = 0; t < 9; ++t) EXPECT_EQ(e[p.col("h" + std::to_string(t))], "") << t;

  // The evader straight ahead instead (heading 90°, 2 up): 2 − 0.2 to its surface, seen.
  const Probe q = probe_ok((d / "w.yaml").string() + " --set robots[0].pose=[0,0,90]" +
                           " --set evader.pose=[0,2,0]");
  const auto& s = q.row("1");
  EXPECT_NEAR(std::stod(s[q.col("s4")]), 2.0 - 0.2, 1e-6);
  EXPECT_EQ(s[q.col("h4")], "evader");
  EXPECT_EQ(s[q.col("sees_evader")], "1");
  EXPECT_EQ(s[q.col("heading_deg")], "90");
  // ...and the evader sees the robot behind it (its heading 0: the robot is at −90°,
  // inside sector 2 = [−100°, −60°]).
  EXPECT_EQ(q.row("evader")[q.col("h2")], "robot:1");
}

TEST(Probe, StepRunsTheWorldsStrategies) {
  const Probe a = probe_ok(kSim1);
  const Probe b = probe_ok(kSim1 + " --step 20");
  const Probe c = probe_ok(kSim1 + " --step 20");
  ASSERT_EQ(b.rows.size(), 5u);
  EXPECT_EQ(b.rows, c.rows);  // deterministic
  int moved = 0;
  for (const char* id : {"1", "2", "3", "4", "evader"})
    moved += a.row(id)[a.col("x")] != b.row(id)[b.col("x")] ||
             a.row(id)[a.col("y")] != b.row(id)[b.col("y")];
  EXPECT_GE(moved, 4) << "20 ticks move the agents";
  // Another seed searches differently.
  const Probe s = probe_ok(kSim1 + " --step 20 --seed 3");
  EXPECT_NE(s.rows, b.rows);
}

TEST(Probe, StepPastTheEndGivesTheLastStepWithANote) {
  const Split s = run_split("probe " + kSim1 + " --set max_steps=3 --step 10");
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_NE(s.err.find("step 3"), std::string::npos) << s.err;
  EXPECT_EQ(parse_probe(s.out).rows, probe_ok(kSim1 + " --set max_steps=3 --step 3").rows);
  const Split t = run_split("probe " + kSim1 + " --set max_steps=3 --step 3");
  EXPECT_TRUE(t.err.empty()) << t.err;
}

TEST(Probe, BadInputIsExit2WithNothingOnStdout) {
  TempDir d;
  spit(d / "bad.yaml", "name: bad\nrobots:\n  - {id: 1, pose: [0, 0]}\n");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {(d / "bad.yaml").string(), "bad.yaml:3:"},
      {(d / "nope.yaml").string(), "nope.yaml"},
      {kSim1 + " --set team.params.tau_dge=3", "tau_deg"},
      {kSim1 + " --set robots[0].pose=[1,2", "robots[0].pose"},
      {kSim1 + " --strategy grede", "greedy"},
      {kSim1 + " --step -1", "--step"},
      {kSim1 + " --step many", "--step"},
      {kSim1 + " --bogus", "--bogus"},
      {"", "world"},
  };
  for (const auto& c : cases) {
    const Split s = run_split("probe " + c.args);
    EXPECT_EQ(s.status, 2) << c.args << ": " << s.err;
    EXPECT_TRUE(s.out.empty()) << c.args << ": " << s.out;
    EXPECT_NE(s.err.find(c.message), std::string::npos) << c.args << ": " << s.err;
  }
  size_t files = 0;  // probe writes nothing
  for (const auto& e : fs::directory_iterator(d.path())) (void)e, ++files;
  EXPECT_EQ(files, 1u);
}

TEST(Probe, HelpNamesTheColumns) {
  const Split s = run_split("probe --help");
  EXPECT_EQ(s.status, 0);
  for (const char* k : {"--step", "--set", "--seed", "--strategy", "s0..s8", "sees_evader"})
    EXPECT_NE(s.out.find(k), std::string::npos) << k;
  EXPECT_NE(run_split("--help").out.find("probe"), std::string::npos);
  EXPECT_NE(run_split("run --help").out.find("--trace-sensors"), std::string::npos);
}

// --trace-sensors appends s0..s8; each row's values are the probe's at that step (robot 4
// fails at tick 10 here, so its frozen readings are checked too); without the flag the trace
// has no such columns and is the flagged trace without them, byte for byte.
TEST(TraceSensors, ColumnsEqualTheProbeAtThatStep) {
  TempDir d;
  const std::string sets = " --set max_steps=40 --set robots[3].fail_at=10";
  ASSERT_EQ(run_split("run " + kSim1 + sets + " --quiet --reproducible --trace-sensors --out " +
                      (d / "s").string())
                .status,
            0);
  ASSERT_EQ(run_split("run " + kSim1 + sets + " --quiet --reproducible --out " + (d / "p").string())
                .status,
            0);
  const auto with = lines(slurp(d / "s/trace.csv"));
  const auto without = lines(slurp(d / "p/trace.csv"));
  ASSERT_EQ(with.size(), without.size());
  ASSERT_EQ(with.size(), 41u * 5 + 1);
  const std::string suffix = sensor_suffix();
  ASSERT_GT(with[0].size(), suffix.size());
  EXPECT_EQ(with[0].substr(with[0].size() - suffix.size()), suffix) << with[0];
  EXPECT_EQ(
      with[0].rfind("step,time,agent,role,x,y,heading,state,leader,ideal_x,ideal_y,failed", 0), 0u);
  EXPECT_EQ(without[0].find(",s0"), std::string::npos) << without[0];
  for (size_t i = 0; i < with.size(); ++i) {
    auto c = split(with[i]);
    ASSERT_GE(c.size(), 9u);
    c.resize(c.size() - 9);
    std::string stripped;
    for (size_t k = 0; k < c.size(); ++k) stripped += (k ? "," : "") + c[k];
    ASSERT_EQ(stripped, without[i]) << "line " << i + 1;
  }
  EXPECT_EQ(slurp(d / "s/summary.json"), slurp(d / "p/summary.json"));

  const auto header = split(with[0]);
  const size_t s0 = header.size() - 9;
  for (int k : {0, 7, 25, 40}) {
    const Probe p = probe_ok(kSim1 + sets + " --step " + std::to_string(k));
    ASSERT_EQ(p.rows.size(), 5u);
    int matched = 0;
    for (size_t i = 1; i < with.size(); ++i) {
      const auto c = split(with[i]);
      if (c[0] != std::to_string(k)) continue;
      const std::string agent = c[3] == "evader" ? "evader" : c[2];
      const auto& r = p.row(agent);
      for (int t = 0; t < 9; ++t) {
        EXPECT_FALSE(c[s0 + t].empty()) << "step " << k << " agent " << agent;
        EXPECT_EQ(c[s0 + t], r[p.col("s" + std::to_string(t))])
            << "step " << k << " agent " << agent << " s" << t;
      }
      if (k >= 10 && agent == "4") {
        EXPECT_EQ(c[11], "1") << "robot 4 has failed";
      }
      ++matched;
    }
    EXPECT_EQ(matched, 5) << "step " << k;
  }
}

TEST(TraceSensors, ReaderAndRenderAcceptTheColumnsAndRejectBadOnes) {
  TempDir d;
  const std::string x = (d / "x").string();
  ASSERT_EQ(
      run_split("run " + kSim1 + " --set max_steps=12 --quiet --trace-sensors --out " + x).status,
      0);
  {
    hunt::TraceReader in((d / "x/trace.csv").string());
    EXPECT_TRUE(in.has_sensors());
    for (const auto& c : in.extra_columns()) EXPECT_NE(c, "s0");
    std::vector<hunt::TraceRow> rows;
    int steps = 0;
    while (in.next_step(rows)) {
      ASSERT_EQ(rows.size(), 5u);
      for (const auto& r : rows) {
        ASSERT_TRUE(r.sensors.has_value()) << "step " << r.step;
        for (double v : *r.sensors) {
          EXPECT_GT(v, 0.0);
          EXPECT_LE(v, 3.0);
        }
      }
      ++steps;
    }
    EXPECT_EQ(steps, 13);
  }
  const Split r = run_split("render " + x + " --every 4 --overlay sensors --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  size_t frames = 0;
  for (const auto& e : fs::directory_iterator(d / "x/frames")) (void)e, ++frames;
  EXPECT_EQ(frames, 4u);  // 0, 4, 8, 12

  // A trace without the flag still reads: no sensors.
  ASSERT_EQ(
      run_split("run " + kSim1 + " --set max_steps=2 --quiet --out " + (d / "p").string()).status,
      0);
  {
    hunt::TraceReader in((d / "p/trace.csv").string());
    EXPECT_FALSE(in.has_sensors());
    std::vector<hunt::TraceRow> rows;
    ASSERT_TRUE(in.next_step(rows));
    EXPECT_FALSE(rows[0].sensors.has_value());
  }

  // Malformed sensor values, or a row with a column too many or too few, are exit 2 naming
  // the line.
  const std::string good = slurp(d / "x/trace.csv");
  auto line_start = [&](const std::string& t, int line) {
    size_t at = 0;
    for (int l = 1; l < line; ++l) at = t.find('\n', at) + 1;
    return at;
  };
  const auto edit = [&](const std::string& what) {
    std::string t = good;
    const size_t a = line_start(t, 20), b = t.find('\n', a);
    std::string row = t.substr(a, b - a);
    if (what == "letters") row = row.substr(0, row.rfind(',')) + ",abc";
    if (what == "negative") row = row.substr(0, row.rfind(',')) + ",-1";
    if (what == "extra") row += ",1";
    if (what == "short") row = row.substr(0, row.rfind(','));
    t.replace(a, b - a, row);
    return t;
  };
  for (const char* what : {"letters", "negative", "extra", "short"}) {
    const fs::path y = d / (std::string("y_") + what);
    fs::create_directories(y);
    fs::copy_file(d / "x/world.yaml", y / "world.yaml");
    spit(y / "trace.csv", edit(what));
    const Split q = run_split("render " + y.string() + " --quiet");
    EXPECT_EQ(q.status, 2) << what << ": " << q.err;
    EXPECT_NE(q.err.find("trace.csv:20:"), std::string::npos) << what << ": " << q.err;
    EXPECT_FALSE(fs::exists(y / "frames")) << what;
  }
}
