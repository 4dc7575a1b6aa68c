// Worlds that Box2D's float32 cannot hold, or that make no sense, refused at load with the
// key's line:column and the engine limit (include/hunt/limits.h); names that are not one
// path component; input files that are not bounded regular files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "engine/convex_polygon.h"
#include "hunt/limits.h"
#include "hunt/world_loader.h"
#include "io/yaml_document.h"
#include "physics/box2d_world.h"
#include "strategies/catalog.h"

namespace hunt {
namespace {

using ::testing::HasSubstr;

// Line 1..: a valid world; BODY lines are appended (line numbers below count from here).
const char* const kBase =
    "name: hostile\n"                            // 1
    "bounds: [-10, -10, 10, 10]\n"               // 2
    "obstacles:\n"                               // 3
    "  - box: {center: [5, 5], size: [1, 1]}\n"  // 4
    "robots:\n"                                  // 5
    "  - {id: 1, pose: [-5, -5, 0]}\n"           // 6
    "  - {id: 2, pose: [-5, 5, 0]}\n"            // 7
    "evader:\n"                                  // 8
    "  pose: [0, 0, 0]\n"                        // 9
    "  strategy: safety-motion\n"                // 10
    "team:\n"                                    // 11
    "  strategy: greedy\n";                      // 12

struct Refusal {
  bool refused = false;
  int line = 0, col = 0;
  std::string key, message;
};

Refusal load(const std::string& text, const std::vector<std::string>& sets = {}) {
  Refusal r;
  try {
    (void)load_world_text(text, "w.yaml", sets, strategy_catalog());
  } catch (const InputError& e) {
    r = {true, e.line(), e.column(), e.key(), e.what()};
  }
  return r;
}

// kBase with one line replaced (1-based).
std::string with_line(int line, const std::string& replacement) {
  std::string out;
  int n = 1;
  const std::string base = kBase;
  size_t i = 0;
  while (i < base.size()) {
    const size_t j = base.find('\n', i);
    const std::string l = base.substr(i, j - i);
    out += (n == line ? replacement : l) + "\n";
    ++n;
    i = j + 1;
  }
  return out;
}

TEST(HostileWorlds, BaseWorldLoads) { EXPECT_FALSE(load(kBase).refused) << load(kBase).message; }

TEST(HostileWorlds, SliverPolygonThatFloat32FlattensIsRefused) {
  // In double the apex is 1e-7 off the base; in float32 -3.9999999 is -4: Box2D would assert.
  const Refusal r =
      load(with_line(4, "  - polygon: {points: [[-2, -4], [0, -4], [-1, -3.9999999]]}"));
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.line, 4);
  EXPECT_EQ(r.key, "obstacles[0].polygon.points");
  EXPECT_THAT(r.message, HasSubstr("float32"));
  EXPECT_THAT(r.message, HasSubstr("kPolygonMinOffset"));
}

TEST(HostileWorlds, PolygonVerticesWeldedInFloat32AreRefused) {
  // Distinct in double (1e-4 apart), but closer than the linear slop.
  const Refusal r =
      load(with_line(4, "  - polygon: {points: [[-2, -4], [0, -4], [0.0001, -4.0001], [-1, -2]]}"));
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.line, 4);
  EXPECT_THAT(r.message, HasSubstr("duplicate point"));
}

TEST(HostileWorlds, ShippedPolygonShapesStillLoad) {
  EXPECT_FALSE(
      load(with_line(4, "  - polygon: {points: [[-2, -4], [0, -4], [-1, -2.5]]}")).refused);
}

TEST(HostileWorlds, FloatPolygonCheckSeesWhatDoubleDoesNot) {
  const std::vector<Vec2> sliver{{-2, -4}, {0, -4}, {-1, -3.9999999}};
  EXPECT_EQ(find_polygon_defect(sliver).kind, PolygonDefect::Kind::None);
  EXPECT_EQ(find_polygon_defect(rounded_to_float(sliver), limits::kPolygonMinEdge,
                                limits::kPolygonMinOffset)
                .kind,
            PolygonDefect::Kind::Collinear);
}

TEST(HostileWorlds, EveryPolygonTheLoaderAcceptsBox2dTakes) {
  // Slivers around the tolerance, small and large, near and far from the origin: whatever
  // the loader accepts must build a Box2D world (a Box2D assert aborts this test).
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int accepted = 0, refused = 0;
  for (int i = 0; i < 3000; ++i) {
    const double scale = std::pow(10.0, -2.0 + 5.5 * unit(rng));  // base 0.01 .. ~3000
    const double x0 = 100 + 5000 * unit(rng), y0 = -5000 + 10000 * unit(rng);
    const double offset = std::pow(10.0, -9.0 + 8.0 * unit(rng));  // apex 1e-9 .. 0.1 off
    const double t = unit(rng);
    char text[1024];
    std::snprintf(text, sizeof text,
                  "name: p\nobstacles:\n  - polygon: {points: [[%.17g, %.17g], [%.17g, %.17g], "
                  "[%.17g, %.17g]]}\nrobots:\n  - {id: 1, pose: [-9990, 0, 0]}\n"
                  "evader: {pose: [-9990, 5, 0], strategy: static}\nteam: {strategy: greedy}\n",
                  x0, y0, x0 + scale, y0, x0 + t * scale, y0 + offset);
    WorldSpec w;
    try {
      w = load_world_text(text, "p.yaml", {}, strategy_catalog());
    } catch (const InputError&) {
      ++refused;
      continue;
    }
    ++accepted;
    EXPECT_NO_THROW(physics::Box2dWorld world(w)) << text;
  }
  EXPECT_GT(accepted, 100);
  EXPECT_GT(refused, 100);
}

struct Case {
  int line;  // the base line replaced by `text`
  std::string text;
  std::string marker;  // where the refused value starts (its first occurrence in the world)
  std::string key, limit;
};

// The 1-based line and column of the first occurrence of `marker` in `text`.
std::pair<int, int> position_of(const std::string& text, const std::string& marker) {
  const size_t at = text.find(marker);
  const size_t line_start = text.rfind('\n', at);
  const int line =
      1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  const int col = static_cast<int>(at - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
  return {line, col};
}

class EngineLimit : public ::testing::TestWithParam<Case> {};

TEST_P(EngineLimit, RefusedAtItsKeyNamingTheLimit) {
  const Case& c = GetParam();
  const std::string text = with_line(c.line, c.text);
  const Refusal r = load(text);
  ASSERT_TRUE(r.refused) << c.text;
  const auto [line, col] = position_of(text, c.marker);
  EXPECT_EQ(r.line, line) << r.message;
  EXPECT_EQ(r.col, col) << r.message;
  EXPECT_EQ(r.key, c.key) << r.message;
  EXPECT_THAT(r.message, HasSubstr(c.limit));
}

INSTANTIATE_TEST_SUITE_P(
    Box2dFloat, EngineLimit,
    ::testing::Values(
        Case{2, "bounds: [-1e8, -1e8, 1e8, 1e8]", "-1e8", "bounds[0]", "kMaxCoordinate"},
        Case{4, "  - box: {center: [5, 5], size: [1, 1], angle_deg: 1e308}", "1e308",
             "obstacles[0].box.angle_deg", "kMaxAngleDeg"},
        Case{4, "  - box: {center: [5, 5], size: [1e39, 1]}", "1e39", "obstacles[0].box.size[0]",
             "kMaxLength"},
        Case{4, "  - box: {center: [5, 5], size: [0.001, 1]}", "0.001", "obstacles[0].box.size[0]",
             "kMinSize"},
        Case{4, "  - circle: {center: [1e39, 5], radius: 1}", "1e39",
             "obstacles[0].circle.center[0]", "kMaxCoordinate"},
        Case{6, "  - {id: 1, pose: [1e39, -5, 0]}", "1e39", "robots[0].pose[0]", "kMaxCoordinate"},
        Case{6, "  - {id: 1, pose: [-5, -5, 1e39]}", "1e39", "robots[0].pose[2]", "kMaxAngleDeg"},
        Case{6, "  - {id: 1, pose: [-5, -5, 0], max_step: 1e39}", "1e39", "robots[0].max_step",
             "kMaxStepLength"},
        Case{6, "  - {id: 1, pose: [-5, -5, 0], sensing_range: 1e39}", "1e39",
             "robots[0].sensing_range", "kMaxLength"},
        Case{6, "  - {id: 1, pose: [-5, -5, 0], radius: 1e-9}", "1e-9", "robots[0].radius",
             "kMinSize"},
        Case{12, "  strategy: greedy\ndt: 1e38", "1e38", "dt", "kMinDt..kMaxDt"},
        Case{12, "  strategy: greedy\ndt: 1e-7", "1e-7", "dt", "kMinDt..kMaxDt"},
        Case{12, "  strategy: greedy\nmax_steps: 2000000000", "2000000000", "max_steps",
             "kMaxSteps"},
        Case{12, "  strategy: lilcs\n  params: {slip_sigma: 1e300}", "1e300",
             "team.params.slip_sigma", "kMaxSlipSigma"},
        Case{12, "  strategy: lilcs\n  params: {sense_sigma: 1e300}", "1e300",
             "team.params.sense_sigma", "kMaxSenseSigma"},
        Case{12, "  strategy: greedy\n  params: {d_safe: 1e300}", "1e300", "team.params.d_safe",
             "kMaxParamMagnitude"},
        Case{10, "  strategy: safety-motion\n  params: {Q: 4000000000}", "4000000000",
             "evader.params.Q", "[4, 3600] (engine limit kMaxDirections)"},
        Case{12, "  strategy: greedy\nevents:\n  - {at: 5, teleport_evader: [1e39, 0]}", "1e39",
             "events[0].teleport_evader[0]", "kMaxCoordinate"}));

TEST(HostileWorlds, QOverTheDirectionLimitIsRefused) {
  // Under kMaxIntegerParam, but every candidate direction costs work each tick.
  const Refusal r = load(with_line(10, "  strategy: safety-motion\n  params: {Q: 100000}"));
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.line, 11);
  EXPECT_THAT(r.message, HasSubstr(std::to_string(limits::kMaxDirections)));
  EXPECT_FALSE(load(with_line(10, "  strategy: safety-motion\n  params: {Q: 3600}")).refused);
}

TEST(HostileWorlds, SpeedTimesDtOverTheTickLimitIsRefused) {
  const std::string ddr =
      "name: d\ndt: 10\nrobots:\n"
      "  - {id: 1, pose: [3, 0, 40], kinematics: differential, v_max: 1.0, b: 1.0, sensing_range: "
      "100}\n"
      "evader: {pose: [1, 0, 0], kinematics: omni, v_max: 0.5, strategy: ddr-optimal}\n"
      "team: {strategy: ddr-bounded}\n";
  const Refusal r = load(ddr);
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.line, 4);
  EXPECT_EQ(r.key, "robots[0].v_max");
  EXPECT_THAT(r.message, HasSubstr("kMaxStepLength"));
}

TEST(HostileWorlds, OverridesAreLimitedToo) {
  const Refusal r = load(kBase, {"robots[0].pose=[1e39, 0, 0]"});
  ASSERT_TRUE(r.refused);
  EXPECT_THAT(r.message, HasSubstr("--set robots[0].pose=[1e39, 0, 0]:1:"));
  EXPECT_THAT(r.message, HasSubstr("kMaxCoordinate"));
}

TEST(HostileWorlds, RobotsTooFarOutToTellApartAreRefused) {
  // At 1e8 two robots 1 apart are the same float32 position; without bounds nothing else
  // would stop them.
  const Refusal far = load(with_line(2, ""), {"robots[0].pose=[100000000, 0, 0]"});
  ASSERT_TRUE(far.refused);
  EXPECT_EQ(far.key, "robots[0].pose[0]");
  EXPECT_THAT(far.message, HasSubstr("kMaxCoordinate"));
}

TEST(HostileWorlds, TeleportOntoARobotIsRefused) {
  const Refusal r =
      load(with_line(12, "  strategy: greedy\nevents:\n  - {at: 5, teleport_evader: [-5, -4.8]}"));
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.line, 14);
  EXPECT_EQ(r.key, "events[0].teleport_evader");
  EXPECT_THAT(r.message, HasSubstr("overlaps robot 1"));
  EXPECT_FALSE(
      load(with_line(12, "  strategy: greedy\nevents:\n  - {at: 5, teleport_evader: [-5, -4]}"))
          .refused);
}

const char* const kDdr =
    "name: d\ndt: 0.001\nrobots:\n"
    "  - {id: 1, pose: [3, 0, 40], kinematics: differential, v_max: 1.0, b: 1.0}\n"
    "evader: {pose: [1, 0, 0], kinematics: omni, v_max: 0.5, strategy: ddr-optimal}\n"
    "team:\n  strategy: ddr-bounded\n  params: {L_goal: 4, epsilon: 0.2}\n";

TEST(HostileWorlds, DdrGoalBandBeyondSensingRangeIsRefused) {
  const Refusal r = load(kDdr);
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.line, 8);
  EXPECT_EQ(r.key, "team.params.L_goal");
  EXPECT_THAT(r.message, HasSubstr("L_goal + epsilon = 4 + 0.2 = 4.2"));
  EXPECT_THAT(r.message, HasSubstr("sensing_range 3"));
  EXPECT_FALSE(load(kDdr, {"robots[0].sensing_range=4.2"}).refused);
}

TEST(HostileWorlds, ListsOverTheirCountLimitAreRefusedBeforeReading) {
  std::string robots = "robots:\n";
  for (size_t i = 0; i <= limits::kMaxRobots; ++i)
    robots += "  - {id: " + std::to_string(i + 1) + ", pose: [0, 0, 0]}\n";
  const std::string text =
      "name: many\n" + robots +
      "evader: {pose: [0, 0, 0], strategy: safety-motion}\nteam: {strategy: greedy}\n";
  const Refusal r = load(text);
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.line, 3);
  EXPECT_THAT(r.message, HasSubstr("kMaxRobots"));
}

TEST(HostileWorlds, TooManyObstaclesOrEventsAreRefused) {
  std::string obstacles = "obstacles:\n";
  for (size_t i = 0; i <= limits::kMaxObstacles; ++i)
    obstacles += "  - circle: {center: [9, 9], radius: 0.1}\n";
  // Replaces "obstacles:"; the base's own box follows the list.
  Refusal r = load(with_line(3, obstacles.substr(0, obstacles.size() - 1)));
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.line, 4);
  EXPECT_EQ(r.key, "obstacles");
  EXPECT_THAT(r.message, HasSubstr("kMaxObstacles"));
  std::string events = "  strategy: greedy\nevents:\n";
  for (size_t i = 0; i <= limits::kMaxEvents; ++i) events += "  - {at: 5, fail: 1}\n";
  r = load(with_line(12, events.substr(0, events.size() - 1)));
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.line, 14);
  EXPECT_EQ(r.key, "events");
  EXPECT_THAT(r.message, HasSubstr("kMaxEvents"));
}

// ---------------------------------------------------------------------------------------
// Names

class BadName : public ::testing::TestWithParam<std::string> {};

TEST_P(BadName, RefusedAtTheNameInTheFile) {
  const Refusal r = load(with_line(1, "name: " + GetParam()));
  ASSERT_TRUE(r.refused) << GetParam();
  EXPECT_EQ(r.line, 1);
  EXPECT_EQ(r.col, 7);
  EXPECT_EQ(r.key, "name");
}

TEST_P(BadName, RefusedThroughSet) {
  const Refusal r = load(kBase, {"name=" + GetParam()});
  ASSERT_TRUE(r.refused) << GetParam();
  EXPECT_EQ(r.key, "name");
  EXPECT_THAT(r.message, HasSubstr("--set name="));
}

INSTANTIATE_TEST_SUITE_P(Names, BadName,
                         ::testing::Values("\"../../x\"", "/abs", "..", ".", "a/b", "\"a\\0b\"",
                                           "\"tab\\there\"", "\"back\\\\slash\"",
                                           std::string(256, 'n')));

TEST(HostileWorlds, NameProblemAllowsOrdinaryNames) {
  EXPECT_EQ(name_problem("bcsla-sim1"), "");
  EXPECT_EQ(name_problem(std::string(255, 'n')), "");
  EXPECT_EQ(name_problem("..."), "");
  EXPECT_NE(name_problem(std::string("a\0b", 3)), "");
}

// ---------------------------------------------------------------------------------------
// Reading input files

TEST(BoundedReading, DevZeroIsRefusedWithoutReading) {
  try {
    (void)read_text_file("/dev/zero", "world file");
    FAIL() << "read /dev/zero";
  } catch (const InputError& e) {
    EXPECT_THAT(e.problem(), HasSubstr("not a regular file"));
  }
}

TEST(BoundedReading, FifoIsRefusedWithoutBlocking) {
  const std::string dir = ::testing::TempDir() + "hunt-fifo-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string fifo = dir + "/world.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // No writer ever opens it: a blocking open would hang this test forever.
  try {
    (void)read_text_file(fifo, "world file");
    ADD_FAILURE() << "read a FIFO";
  } catch (const InputError& e) {
    EXPECT_THAT(e.problem(), HasSubstr("not a regular file"));
  }
  std::filesystem::remove_all(dir);
}

TEST(BoundedReading, FileOverTheSizeCapIsRefused) {
  const std::string path =
      ::testing::TempDir() + "hunt-big-" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(path, std::ios::binary);
    out << std::string(limits::kMaxInputBytes + 1, '#');
  }
  try {
    (void)read_text_file(path, "world file");
    ADD_FAILURE() << "read an oversized file";
  } catch (const InputError& e) {
    EXPECT_THAT(e.problem(), HasSubstr("kMaxInputBytes"));
  }
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << std::string(limits::kMaxInputBytes, '#');
  }
  EXPECT_EQ(read_text_file(path, "world file").size(), limits::kMaxInputBytes);
  std::filesystem::remove(path);
}

TEST(BoundedReading, DirectoryIsRefused) {
  try {
    (void)read_text_file("/", "world file");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.problem(), HasSubstr("directory"));
  }
}

// yaml-cpp 0.7's LoadAll never returns on a stream whose next token starts no node (found by
// fuzz/world_loader_fuzz.cpp and fuzz/sweep_parser_fuzz.cpp): these are refused, located.
TEST(HostileWorlds, TokensThatStartNoNodeAreInvalidYamlNotAHang) {
  struct Text {
    std::string text;
    int line, col;
    std::string message;
  };
  for (const Text& t : {Text{",", 1, 1, "this token starts no YAML node"},
                        Text{",[", 1, 1, "this token starts no YAML node"},
                        Text{"---\n,", 2, 1, "this token starts no YAML node"},
                        Text{"a: 1\n---\nb: 2\n", 3, 1, "more than one YAML document"}}) {
    const Refusal r = load(t.text);
    ASSERT_TRUE(r.refused) << t.text;
    EXPECT_EQ(r.line, t.line) << t.text;
    EXPECT_EQ(r.col, t.col) << t.text;
    EXPECT_NE(r.message.find(t.message), std::string::npos) << r.message;
  }
  // One document with a comment and an explicit start still loads.
  EXPECT_FALSE(load("# a world\n---\n" + with_line(1, "name: hostile")).refused);
}

}  // namespace
}  // namespace hunt
