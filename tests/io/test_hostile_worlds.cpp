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
#include "hostile_world.h"
#include "engine/text_rules.h"
#include "hunt/limits.h"
#include "hunt/registry.h"
#include "hunt/sweep_spec.h"
#include "hunt/world_loader.h"
#include "io/world_writer.h"
#include "io/yaml_document.h"
#include "physics/box2d_world.h"
#include "strategies/catalog.h"

namespace hunt {
namespace {

using ::testing::HasSubstr;

std::string source_world(const std::string& name) {
  std::string p = HUNT_SOURCE_DIR;
  p += "/worlds/";
  p += name;
  return p;
}

// Line 1..: a valid world (tests/hostile_world.h); BODY lines are appended (line numbers below
// count from there).
const char* const kBase = hunt_test::kHostileWorld;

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
  return hunt_test::hostile_world_with_line(line, replacement);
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
// Strict scalars: a number, a whole number, a seed or a bool is a plain, untagged scalar. A
// quoted "200" was refused while `!!str 200` was read as the number 200; both are strings.

struct StrictCase {
  const char* what;
  std::string text;  // replaces line 12 (`  strategy: greedy`), or the whole world when line = 0
  std::vector<std::string> sets;
  int line;
  std::string key;
  std::string said;
};

void PrintTo(const StrictCase& c, std::ostream* os) { *os << c.what; }

class StrictScalar : public ::testing::TestWithParam<StrictCase> {};

TEST_P(StrictScalar, RefusedAtItsKey) {
  const StrictCase& c = GetParam();
  const Refusal r = load(with_line(12, c.text), c.sets);
  ASSERT_TRUE(r.refused) << c.what;
  EXPECT_EQ(r.line, c.line) << c.what << ": " << r.message;
  EXPECT_GT(r.col, 0) << c.what;
  EXPECT_EQ(r.key, c.key) << c.what << ": " << r.message;
  EXPECT_THAT(r.message, HasSubstr(c.said)) << c.what;
}

const std::string kTeam = "  strategy: greedy";

INSTANTIATE_TEST_SUITE_P(
    TagsAndQuotes, StrictScalar,
    ::testing::Values(
        StrictCase{"!!str max_steps",
                   kTeam + "\nmax_steps: !!str 200",
                   {},
                   13,
                   "max_steps",
                   "'200' tagged !!str"},
        StrictCase{"quoted max_steps",
                   kTeam + "\nmax_steps: \"200\"",
                   {},
                   13,
                   "max_steps",
                   "the string '200'"},
        StrictCase{"!!int max_steps",
                   kTeam + "\nmax_steps: !!int 200",
                   {},
                   13,
                   "max_steps",
                   "tagged !!int"},
        StrictCase{"!!float dt", kTeam + "\ndt: !!float 0.1", {}, 13, "dt", "tagged !!float"},
        StrictCase{"local tag dt", kTeam + "\ndt: !mine 0.1", {}, 13, "dt", "tagged !mine"},
        StrictCase{"!!str seed", kTeam + "\nseed: !!str 5", {}, 13, "seed", "tagged !!str"},
        StrictCase{"quoted seed", kTeam + "\nseed: '5'", {}, 13, "seed", "the string '5'"},
        StrictCase{"!!str in a pose",
                   kTeam + "\nrobot_defaults: {radius: !!str 0.2}",
                   {},
                   13,
                   "robot_defaults.radius",
                   "tagged !!str"},
        StrictCase{"!!str parameter",
                   "  strategy: greedy\n  params: {d_safe: !!str 0.3}",
                   {},
                   13,
                   "team.params.d_safe",
                   "tagged !!str"},
        StrictCase{"!!str bool parameter",
                   "  strategy: bcsla\n  params: {catch_exit: !!str true}",
                   {},
                   13,
                   "team.params.catch_exit",
                   "expected true or false"},
        StrictCase{"!!str in a draw",
                   kTeam + "\nrandomize: {max_steps: {uniform: [!!str 10, 20]}}",
                   {},
                   13,
                   "randomize.max_steps.uniform",
                   "tagged !!str"},
        StrictCase{"quoted in a draw",
                   kTeam + "\nrandomize: {max_steps: {uniform: [\"10\", 20]}}",
                   {},
                   13,
                   "randomize.max_steps.uniform",
                   "the string '10'"},
        StrictCase{
            "!!str through --set", kTeam, {"max_steps=!!str 200"}, 1, "max_steps", "tagged !!str"},
        StrictCase{"quoted through --set",
                   kTeam,
                   {"max_steps=\"200\""},
                   1,
                   "max_steps",
                   "the string '200'"},
        StrictCase{"!!str pose through --set",
                   kTeam,
                   {"evader.pose=[0, !!str 1, 0]"},
                   1,
                   "evader.pose[1]",
                   "tagged !!str"}));

TEST(StrictScalar, PlainNumbersStillRead) {
  EXPECT_FALSE(load(with_line(12, kTeam + "\nmax_steps: 200\ndt: 0.1\nseed: 5")).refused);
  EXPECT_FALSE(load(kBase, {"max_steps=200", "evader.pose=[0, 1, 0]"}).refused);
}

// ---------------------------------------------------------------------------------------
// Text after YAML's escapes: yaml-cpp reads `\N` and `\_` as the single bytes 0x85 and 0xA0,
// which are not UTF-8; they passed the file's UTF-8 check (made before parsing), so `hunt check`
// said OK and `hunt run` failed writing them ("internal error").

struct TextCase {
  const char* what;
  int line;  // of kBase, replaced by text
  std::string text;
  std::vector<std::string> sets;
  std::string key;
  std::string said;
};

void PrintTo(const TextCase& c, std::ostream* os) { *os << c.what; }

class BadText : public ::testing::TestWithParam<TextCase> {};

TEST_P(BadText, RefusedAtItsKey) {
  const TextCase& c = GetParam();
  const Refusal r = load(with_line(c.line, c.text), c.sets);
  ASSERT_TRUE(r.refused) << c.what;
  EXPECT_GT(r.line, 0) << c.what;
  EXPECT_EQ(r.key, c.key) << c.what << ": " << r.message;
  EXPECT_THAT(r.message, HasSubstr(c.said)) << c.what;
  EXPECT_THAT(r.message, HasSubstr("the rule: UTF-8 text without control characters")) << c.what;
}

INSTANTIATE_TEST_SUITE_P(
    Escapes, BadText,
    ::testing::Values(
        TextCase{"\\N in the name", 1, "name: \"a\\Nb\"", {}, "name", "byte 0x85 at byte 1"},
        TextCase{"\\_ in the name", 1, "name: \"a\\_b\"", {}, "name", "byte 0xa0 at byte 1"},
        TextCase{"U+0085 in the name", 1, "name: \"a\\x85b\"", {}, "name", "U+0085"},
        TextCase{"U+009F in the name", 1, "name: \"\\u009f\"", {}, "name", "U+009F"},
        TextCase{"\\N in the description",
                 1,
                 "name: hostile\ndescription: \"x\\Ny\"",
                 {},
                 "description",
                 "byte 0x85"},
        TextCase{"\\_ in the description",
                 1,
                 "name: hostile\ndescription: \"\\_\"",
                 {},
                 "description",
                 "byte 0xa0"},
        TextCase{"bell in the description",
                 1,
                 "name: hostile\ndescription: \"ding\\a\"",
                 {},
                 "description",
                 "U+0007"},
        TextCase{"\\N in the narrative",
                 1,
                 "name: hostile\nnarrative: \"\\N\"",
                 {},
                 "narrative",
                 "byte 0x85"},
        TextCase{"\\N through --set", 1, "name: hostile", {"name=\"a\\Nb\""}, "name", "byte 0x85"},
        TextCase{"\\_ description through --set",
                 1,
                 "name: hostile",
                 {"description=\"\\_\""},
                 "description",
                 "byte 0xa0"}));

TEST(BadText, RawBytesInASetValueAreRefusedThere) {
  // `--set $'name=\xff'`: no file's UTF-8 check saw the argument; it was an internal error.
  const Refusal r = load(kBase, {"name=\xff"});
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.line, 1);
  EXPECT_EQ(r.col, 6);
  EXPECT_EQ(r.key, "name");
  EXPECT_THAT(r.message, HasSubstr("--set name=\xff:1:6: name: VALUE is not UTF-8 text"));
  const Refusal tab = load(kBase, {"description=a\x01z"});
  ASSERT_TRUE(tab.refused);
  EXPECT_THAT(tab.message, HasSubstr("control character 0x01"));
}

TEST(BadText, TheCharactersThemselvesAreFine) {
  // U+00A0 and U+0085 written as \u escapes are UTF-8; a no-break space is no control.
  EXPECT_FALSE(load(with_line(1, "name: \"a\\u00A0b\"")).refused);
  EXPECT_FALSE(load(with_line(1, "name: \"a\xc2\xa0z\"")).refused);
  const Refusal r = load(with_line(1, "name: hostile\ndescription: \"two\\nlines\\tand a tab\""));
  EXPECT_FALSE(r.refused) << r.message;
}

TEST(BadText, TextProblemIsTheRule) {
  EXPECT_EQ(text_problem("plain \xe2\x80\xa8 text \xf0\x9f\x90\x8d", false), "");
  EXPECT_NE(text_problem("a\nb", false), "");
  EXPECT_EQ(text_problem("a\nb\tc", true), "");
  EXPECT_NE(text_problem("a\rb", true), "");
  EXPECT_NE(text_problem("\xc2\x80", true), "");      // U+0080
  EXPECT_EQ(text_problem("\xc2\xa0", true), "");      // U+00A0
  EXPECT_NE(text_problem("\xed\xa0\x80", true), "");  // a surrogate
  EXPECT_NE(text_problem("\xc0\xaf", true), "");      // an overlong '/'
  EXPECT_NE(text_problem("\xe2\x82", true), "");      // cut short
}

// What a run writes as its world.yaml reads back to the same bytes (the description
// with \N made a run whose own world.yaml was then refused).
TEST(BadText, NamesAndDescriptionsRoundTripThroughTheWrittenWorld) {
  const std::vector<std::pair<std::string, std::string>> texts{
      {"plain", "plain"},
      {"nbsp\xc2\xa0here", " leading and trailing "},
      {"\xe2\x80\xa8line-sep", "two\nlines\n"},
      {"#hash", "# not a comment"},
      {"- dash", "key: value, [flow] {map}"},
      {"200", "true"},
      {"null", "~"},
      {"'quotes\" both", "tab\there"},
      {"emoji \xf0\x9f\x90\x8d", "\xc3\xa9t\xc3\xa9 \xe2\x80\x94 ok"},
      {"yes", ""},
      {"*star", "&anchor !tag %percent @at `tick"},
  };
  for (const auto& [name, description] : texts) {
    WorldSpec w = load_world_text(kBase, "w.yaml", {}, strategy_catalog());
    w.name = name;
    w.description = description;
    const std::string yaml = world_to_yaml(w, &strategy_catalog());
    WorldSpec back;
    try {
      back = load_world_text(yaml, "world.yaml", {}, strategy_catalog());
    } catch (const InputError& e) {
      ADD_FAILURE() << name << ": " << e.what() << "\n" << yaml;
      continue;
    }
    EXPECT_EQ(back.name, name) << yaml;
    EXPECT_EQ(back.description, description) << yaml;
    EXPECT_EQ(world_to_yaml(back, &strategy_catalog()), yaml);
  }
}

// ---------------------------------------------------------------------------------------
// Strategy names are plain words; `--set` holds one YAML document.

TEST(StrategyNames, AreRefusedUnlessPlainWords) {
  for (const std::string& bad :
       {std::string("\"\""), std::string("\"gree dy\""), std::string("\"greedy\\n\""),
        std::string("\"-greedy\""), std::string("\"a/b\""), std::string(40, 'g')}) {
    const Refusal r = load(with_line(12, "  strategy: " + bad));
    ASSERT_TRUE(r.refused) << bad;
    EXPECT_EQ(r.line, 12) << bad;
    EXPECT_EQ(r.col, 13) << bad;
    EXPECT_EQ(r.key, "team.strategy") << bad;
    EXPECT_THAT(r.message, HasSubstr("a strategy name")) << bad << ": " << r.message;
  }
  const Refusal ev = load(with_line(10, "  strategy: \"safety motion\""));
  ASSERT_TRUE(ev.refused);
  EXPECT_EQ(ev.key, "evader.strategy");
  EXPECT_THAT(ev.message, HasSubstr("a strategy name holds letters"));
  // A well-formed unknown name still gets the catalog's suggestion.
  EXPECT_THAT(load(with_line(12, "  strategy: greedi")).message, HasSubstr("greedy"));
}

TEST(StrategyNames, RegistrationTakesOnlyNamesAFileCanWrite) {
  StrategyInfo info = *strategy_catalog().find(StrategyInfo::Kind::Team, "greedy");
  const auto factory = [](const WorldSpec&) -> std::unique_ptr<Team> { return nullptr; };
  for (const std::string& bad : {"two words", "x=y", "",
                                 "t\xc3\xa9"
                                 "am"}) {
    info.name = bad;
    EXPECT_THROW(register_team_strategy(info, factory), std::invalid_argument) << bad;
  }
  info.name = "hostile-param-names";
  for (const std::string& bad : {"a.b", "a b", "1st", "x=1", "a#b"}) {
    StrategyInfo with = info;
    with.params.back().name = bad;
    EXPECT_THROW(register_team_strategy(with, factory), std::invalid_argument) << bad;
  }
  // Every built-in name and parameter keeps the rule it now holds others to.
  for (const StrategyInfo& s : strategy_catalog().strategies) {
    EXPECT_EQ(strategy_name_problem(s.name), "") << s.name;
    for (const ParamInfo& p : s.params) EXPECT_EQ(param_name_problem(p.name), "") << p.name;
  }
}

TEST(SetDocuments, ASecondDocumentIsRefused) {
  // yaml-cpp's Load kept the first document of `max_steps=200\n---\n300` and dropped the rest.
  const Refusal r = load(kBase, {"max_steps=200\n---\n300"});
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.line, 3);
  EXPECT_EQ(r.col, 1);
  EXPECT_EQ(r.key, "max_steps");
  EXPECT_THAT(r.message, HasSubstr("more than one YAML document"));
  const Refusal r2 = load(kBase, {"name=a\n--- b"});
  ASSERT_TRUE(r2.refused);
  EXPECT_THAT(r2.message, HasSubstr("more than one YAML document"));
  // An empty value is still a null (a map to fill), and a comment is still a comment.
  EXPECT_FALSE(load(kBase, {"max_steps=200 # two hundred"}).refused);
}

// ---------------------------------------------------------------------------------------
// Sweeps: seeds are plain whole numbers; a sweep's name and description follow the text rule.

struct SweepCase {
  const char* what;
  std::string line;  // the sweep's third line
  std::string key;
  std::string said;
};

void PrintTo(const SweepCase& c, std::ostream* os) { *os << c.what; }

class StrictSweep : public ::testing::TestWithParam<SweepCase> {};

TEST_P(StrictSweep, RefusedAtItsKey) {
  const SweepCase& c = GetParam();
  const std::string text = "name: s\nworld: " + source_world("greedy_open.yaml") + "\n" + c.line +
                           "\n" + (c.line.rfind("seeds", 0) == 0 ? "" : "seeds: [1]\n");
  try {
    (void)load_sweep_text(text, "s.yaml", ".");
    ADD_FAILURE() << c.what << ": loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "s.yaml") << c.what;
    EXPECT_EQ(e.line(), 3) << c.what << ": " << e.what();
    EXPECT_EQ(e.key(), c.key) << c.what << ": " << e.what();
    EXPECT_THAT(e.what(), HasSubstr(c.said)) << c.what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Seeds, StrictSweep,
    ::testing::Values(
        SweepCase{"quoted seed", "seeds: [\"1\", 2]", "seeds[0]", "the string '1'"},
        SweepCase{"!!str seed", "seeds: [1, !!str 2]", "seeds[1]", "tagged !!str"},
        SweepCase{"quoted from", "seeds: {from: '1', count: 3}", "seeds.from", "the string '1'"},
        SweepCase{"!!int count", "seeds: {from: 1, count: !!int 3}", "seeds.count", "tagged !!int"},
        SweepCase{"\\N in the description", "description: \"a\\Nb\"", "description", "byte 0x85"},
        SweepCase{"bell in the description", "description: \"\\a\"", "description", "U+0007"}));

TEST(StrictSweep, NameAfterEscapesIsUtf8) {
  for (const char* name : {"\"a\\Nb\"", "\"a\\_b\"", "\"\\x85\""}) {
    const std::string text = std::string("name: ") + name +
                             "\nworld: " + source_world("greedy_open.yaml") + "\nseeds: [1]\n";
    try {
      (void)load_sweep_text(text, "s.yaml", ".");
      ADD_FAILURE() << name << ": loaded";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 1) << name;
      EXPECT_EQ(e.column(), 7) << name;
      EXPECT_EQ(e.key(), "name") << name;
      EXPECT_THAT(e.what(), HasSubstr("the rule: UTF-8 text")) << name;
    }
  }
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
