// World-file loader: the format of docs/worlds.md, every bad-input rule (one test per
// rule, asserting file:line:column and the key path), overrides and did_you_mean.
#include "engine/did_you_mean.h"
#include "hunt/world_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "engine/convex_polygon.h"

namespace hunt {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kInf = std::numeric_limits<double>::infinity();

ParamInfo number(const std::string& name, double def, double lo = -kInf, bool lo_open = false) {
  ParamInfo p;
  p.name = name;
  p.default_value = def;
  p.lo = lo;
  p.lo_open = lo_open;
  return p;
}

StrategyInfo strategy(const std::string& name, StrategyInfo::Kind kind,
                      std::vector<ParamInfo> params) {
  StrategyInfo s;
  s.name = name;
  s.kind = kind;
  s.params = std::move(params);
  return s;
}

// A catalog of our own, so these tests do not depend on strategies/.
const StrategyCatalog& catalog() {
  static const StrategyCatalog c = [] {
    using K = StrategyInfo::Kind;
    StrategyCatalog cat;
    ParamInfo share = number("share_target", 1.0);
    share.type = ParamInfo::Type::Bool;
    cat.strategies.push_back(strategy("greedy", K::Team,
                                      {number("tau_deg", 10), number("d_safe", 0.3, 0.0, true),
                                       number("zeta_rmax_deg", 90), share}));
    ParamInfo n_pred = number("n_prediction", 20, 1);
    n_pred.type = ParamInfo::Type::Integer;
    StrategyInfo bcsla =
        strategy("bcsla", K::Team,
                 {number("r_s", 2.0, 0.0, true), number("r_c", 0.5, 0.0, true), number("k_d", 0.75),
                  number("k_as", 0.9), number("tau_deg", 10), n_pred, number("zeta_rmax_deg", 90),
                  number("d_safe", 0.3, 0.0, true)});
    bcsla.min_robots = 3;
    cat.strategies.push_back(bcsla);
    StrategyInfo ddr =
        strategy("ddr-bounded", K::Team,
                 {number("L_goal", 1.25, 0.0, true), number("epsilon", 0.2, 0.0, true)});
    ddr.max_robots = 1;
    ddr.kinematics = {Kinematics::Differential};
    cat.strategies.push_back(ddr);

    ParamInfo q = number("Q", 24, 4);
    q.type = ParamInfo::Type::Integer;
    q.multiple_of = 4;
    cat.strategies.push_back(
        strategy("safety-motion", K::Evader, {q, number("L_safe", 0.39, 0.0, true)}));
    cat.strategies.push_back(strategy("static", K::Evader, {}));
    cat.strategies.push_back(strategy("random", K::Evader, {number("turn_deg", 45)}));
    StrategyInfo opt = strategy("ddr-optimal", K::Evader, {});
    opt.kinematics = {Kinematics::Omni};
    cat.strategies.push_back(opt);
    return cat;
  }();
  return c;
}

// A small valid world; tests swap one piece for a bad one, keeping the line layout.
const std::string kBase =
    "name: test\n"                                            // 1
    "bounds: [-10, -10, 10, 10]\n"                            // 2
    "robots:\n"                                               // 3
    "  - {id: 1, pose: [0, 0, 0]}\n"                          // 4  pose at col 19
    "  - {id: 2, pose: [1, 0, 90]}\n"                         // 5
    "evader: {pose: [5, 5, 180], strategy: safety-motion}\n"  // 6  pose at col 16
    "team: {strategy: greedy}\n";                             // 7  strategy value col 18

std::string swap(const std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the world";
  if (at == std::string::npos) return text;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

WorldSpec load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_world_text(text, "w.yaml", overrides, catalog());
}

InputError error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load(text, overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return InputError("", 0, 0, "", "");
}

// The error's file, position and key path; `what` must also contain `part`.
void expect_error(const InputError& e, const std::string& file, int line, int col,
                  const std::string& key, const std::string& part) {
  EXPECT_EQ(e.file(), file) << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.column(), col) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_THAT(e.what(), HasSubstr(part));
  const std::string prefix = file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " +
                             (key.empty() ? "" : key + ": ");
  EXPECT_THAT(e.what(), StartsWith(prefix));
}

void expect_error(const std::string& text, int line, int col, const std::string& key,
                  const std::string& part) {
  expect_error(error_of(text), "w.yaml", line, col, key, part);
}

// A temporary file removed when the test ends.
class TempFile {
 public:
  explicit TempFile(const std::string& contents) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = (std::filesystem::temp_directory_path() /
             ("hunt_loader_" + std::to_string(::getpid()) + "_" + info->name() + ".yaml"))
                .string();
    std::ofstream(path_, std::ios::binary) << contents;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// ---------------------------------------------------------------------------------------
// Valid worlds

const std::string kExample = R"(name: bcsla-sim1                 # required; used in outputs
description: "BCSLA paper, simulation 1: four robots, robot 4 fails"
seed: 7                          # default RNG seed; --seed overrides
max_steps: 4000                  # the run ends as a timeout after this many ticks
dt: 1.0                          # seconds per tick (hunting papers: one tick = one step)
bounds: [-12, -12, 12, 12]       # optional: xmin ymin xmax ymax, walls around the arena; omit = unbounded
obstacles:                       # static bodies
  - box:     {center: [3, 2], size: [1.0, 4.0], angle_deg: 30}
  - circle:  {center: [-4, 5], radius: 0.8}
  - polygon: {points: [[0, 0], [2, 0], [1, 1.5]]}       # convex, counter-clockwise or clockwise
robot_defaults: {radius: 0.2, max_step: 0.1, sensing_range: 3.0}
robots:                          # the hunting team (ids are positive integers, unique)
  - {id: 1, pose: [-8, -8, 45]}  # x, y, heading_deg
  - {id: 2, pose: [-7, -8, 90]}
  - {id: 3, pose: [-8, -7, 0]}
  - {id: 4, pose: [-7, -7, 45], fail_at: 600}     # becomes dysfunctional at tick 600: stops, sends nothing
evader:
  pose: [4, 4, 180]
  radius: 0.2                    # optional; defaults to robot_defaults
  max_step: 0.1
  sensing_range: 3.0
  strategy: safety-motion        # safety-motion | random | static | scripted | ddr-optimal | ...
  params: {Q: 24, L_safe: 0.39}
team:
  strategy: bcsla                # bcsla | bcslf | dsla | dslf | lilcs | ddr-bounded | ...
  params: {r_s: 2.0, r_c: 0.5, k_d: 0.75, k_as: 0.9, tau_deg: 10, n_prediction: 20,
           zeta_rmax_deg: 90, d_safe: 0.3}
events:                          # optional scripted interventions, applied before the tick's decisions
  - {at: 900, teleport_evader: [-3, 6]}
  - {at: 300, fail: 2}
)";

const std::string kDdrExample = R"(name: ddr-decrease
dt: 0.005
max_steps: 4000
robots:
  - {id: 1, pose: [3.0, 0.0, 40], kinematics: differential, v_max: 1.0, b: 1.0}   # L = 2, phi = 0
evader: {pose: [1.0, 0.0, 0], kinematics: omni, v_max: 0.5, strategy: ddr-optimal}
team: {strategy: ddr-bounded, params: {L_goal: 1.25, epsilon: 0.2}}
)";

void expect_near(const Vec2& a, double x, double y) {
  EXPECT_NEAR(a.x(), x, 1e-12);
  EXPECT_NEAR(a.y(), y, 1e-12);
}

TEST(WorldLoader, InterfaceExampleLoadsWithEveryValue) {
  const WorldSpec w = load(kExample);
  EXPECT_EQ(w.name, "bcsla-sim1");
  EXPECT_EQ(w.description, "BCSLA paper, simulation 1: four robots, robot 4 fails");
  EXPECT_EQ(w.source, "w.yaml");
  EXPECT_EQ(w.seed, 7u);
  EXPECT_EQ(w.max_steps, 4000);
  EXPECT_EQ(w.dt, 1.0);
  EXPECT_EQ(w.rays_per_sector, 5);
  ASSERT_TRUE(w.bounds.has_value());
  EXPECT_EQ(w.bounds->xmin, -12);
  EXPECT_EQ(w.bounds->ymax, 12);

  ASSERT_EQ(w.robots.size(), 4u);
  EXPECT_EQ(w.robots[1].id, 2);
  EXPECT_EQ(w.robots[1].role, Role::Robot);
  expect_near(w.robots[1].pose.p, -7, -8);
  EXPECT_NEAR(w.robots[1].pose.heading, kPi / 2, 1e-12);
  EXPECT_NEAR(w.robots[0].pose.heading, kPi / 4, 1e-12);
  EXPECT_EQ(w.robots[0].radius, 0.2);
  EXPECT_EQ(w.robots[0].max_step, 0.1);
  EXPECT_EQ(w.robots[0].sensing_range, 3.0);
  EXPECT_EQ(w.robots[0].kinematics, Kinematics::Step);
  EXPECT_FALSE(w.robots[0].fail_at.has_value());
  EXPECT_EQ(w.robots[3].fail_at, 600);  // stays on the agent, not an event

  EXPECT_EQ(w.evader.id, 0);
  EXPECT_EQ(w.evader.role, Role::Evader);
  expect_near(w.evader.pose.p, 4, 4);
  EXPECT_NEAR(w.evader.pose.heading, kPi, 1e-12);
  EXPECT_EQ(w.evader_strategy.name, "safety-motion");
  EXPECT_EQ(w.evader_strategy.params.at("Q"), 24);
  EXPECT_EQ(w.evader_strategy.params.at("L_safe"), 0.39);

  EXPECT_EQ(w.team.name, "bcsla");
  EXPECT_EQ(w.team.params.size(), 8u);
  EXPECT_EQ(w.team.params.at("n_prediction"), 20);
  EXPECT_EQ(w.team.params.at("d_safe"), 0.3);

  ASSERT_EQ(w.events.size(), 2u);  // sorted by tick
  EXPECT_EQ(w.events[0].at, 300);
  EXPECT_EQ(w.events[0].kind, Event::Kind::Fail);
  EXPECT_EQ(w.events[0].robot, 2);
  EXPECT_EQ(w.events[1].at, 900);
  EXPECT_EQ(w.events[1].kind, Event::Kind::TeleportEvader);
  expect_near(w.events[1].position, -3, 6);
}

TEST(WorldLoader, InterfaceExampleObstacles) {
  const WorldSpec w = load(kExample);
  ASSERT_EQ(w.obstacles.size(), 3u);
  const Obstacle& box = w.obstacles[0];
  EXPECT_EQ(box.kind, Obstacle::Kind::Box);
  expect_near(box.center, 3, 2);
  expect_near(box.size, 1, 4);
  EXPECT_NEAR(box.angle, kPi / 6, 1e-12);
  // Corners: (±0.5, ±2) rotated by 30°, counter-clockwise from (-0.5, -2).
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  ASSERT_EQ(box.points.size(), 4u);
  expect_near(box.points[0], 3 - 0.5 * c + 2 * s, 2 - 0.5 * s - 2 * c);
  expect_near(box.points[1], 3 + 0.5 * c + 2 * s, 2 + 0.5 * s - 2 * c);
  expect_near(box.points[2], 3 + 0.5 * c - 2 * s, 2 + 0.5 * s + 2 * c);
  expect_near(box.points[3], 3 - 0.5 * c - 2 * s, 2 - 0.5 * s + 2 * c);
  EXPECT_NEAR(box.points[0].x(), 3.566987298, 1e-9);
  EXPECT_NEAR(box.points[0].y(), 0.017949192, 1e-9);
  EXPECT_GT(signed_area(box.points), 0.0);

  EXPECT_EQ(w.obstacles[1].kind, Obstacle::Kind::Circle);
  expect_near(w.obstacles[1].center, -4, 5);
  EXPECT_EQ(w.obstacles[1].radius, 0.8);

  EXPECT_EQ(w.obstacles[2].kind, Obstacle::Kind::Polygon);
  ASSERT_EQ(w.obstacles[2].points.size(), 3u);
  expect_near(w.obstacles[2].points[1], 2, 0);
}

TEST(WorldLoader, DifferentialExampleLoads) {
  const WorldSpec w = load(kDdrExample);
  EXPECT_EQ(w.dt, 0.005);
  EXPECT_FALSE(w.bounds.has_value());
  ASSERT_EQ(w.robots.size(), 1u);
  EXPECT_EQ(w.robots[0].kinematics, Kinematics::Differential);
  EXPECT_EQ(w.robots[0].v_max, 1.0);
  EXPECT_EQ(w.robots[0].b, 1.0);
  EXPECT_NEAR(w.robots[0].pose.heading, deg2rad(40), 1e-12);
  EXPECT_EQ(w.evader.kinematics, Kinematics::Omni);
  EXPECT_EQ(w.evader.v_max, 0.5);
  EXPECT_EQ(w.team.name, "ddr-bounded");
  EXPECT_EQ(w.team.params.at("L_goal"), 1.25);
  EXPECT_EQ(w.evader_strategy.name, "ddr-optimal");
  EXPECT_TRUE(w.evader_strategy.params.empty());
}

TEST(WorldLoader, MinimalWorldGetsThePapersDefaults) {
  const WorldSpec w = load(kBase);
  EXPECT_EQ(w.description, "");
  EXPECT_EQ(w.seed, 1u);
  EXPECT_EQ(w.max_steps, 4000);
  EXPECT_EQ(w.dt, 1.0);
  EXPECT_EQ(w.sensor_model, SensorModel::Exact);  // the papers' sensor unless asked
  EXPECT_EQ(w.rays_per_sector, 5);
  EXPECT_TRUE(w.obstacles.empty());
  EXPECT_TRUE(w.events.empty());
  EXPECT_EQ(w.evader.radius, 0.2);
  EXPECT_EQ(w.evader.max_step, 0.1);
  EXPECT_EQ(w.evader.sensing_range, 3.0);
  // Every schema parameter is present, from the defaults.
  EXPECT_EQ(w.team.params,
            (Params{{"tau_deg", 10}, {"d_safe", 0.3}, {"zeta_rmax_deg", 90}, {"share_target", 1}}));
  EXPECT_EQ(w.evader_strategy.params, (Params{{"Q", 24}, {"L_safe", 0.39}}));
}

TEST(WorldLoader, RobotDefaultsApplyToRobotsAndEvaderUnlessOverridden) {
  const WorldSpec w = load(
      "name: d\n"
      "robot_defaults: {radius: 0.3, max_step: 0.2, sensing_range: 5, kinematics: omni, "
      "v_max: 2}\n"
      "robots: [{id: 7, pose: [0, 0, 0], radius: 0.25, kinematics: step},\n"
      "         {id: 3, pose: [2, 0, 0], kinematics: step}]\n"
      "evader: {pose: [5, 0, 0], sensing_range: 4, strategy: ddr-optimal}\n"
      "team: {strategy: greedy}\n"
      "sensor: {rays: 9, model: rays}\n");
  EXPECT_EQ(w.robots[0].radius, 0.25);
  EXPECT_EQ(w.robots[1].radius, 0.3);
  EXPECT_EQ(w.robots[1].max_step, 0.2);
  EXPECT_EQ(w.evader.radius, 0.3);
  EXPECT_EQ(w.evader.sensing_range, 4);
  EXPECT_EQ(w.evader.kinematics, Kinematics::Omni);
  EXPECT_EQ(w.evader.v_max, 2);
  EXPECT_EQ(w.sensor_model, SensorModel::Rays);
  EXPECT_EQ(w.rays_per_sector, 9);
  EXPECT_EQ(w.robots[0].id, 7);  // file order is kept
}

TEST(WorldLoader, ClockwisePolygonIsStoredCounterClockwise) {
  const WorldSpec w =
      load(kBase + "obstacles:\n  - polygon: {points: [[3, 3], [3, 4], [4, 4], [4, 3]]}\n");
  ASSERT_EQ(w.obstacles.size(), 1u);
  EXPECT_GT(signed_area(w.obstacles[0].points), 0.0);
  EXPECT_EQ(w.obstacles[0].points.size(), 4u);
}

TEST(WorldLoader, FileValuesOverrideParamDefaultsAndBoolsAreZeroOne) {
  const WorldSpec w =
      load(swap(kBase, "team: {strategy: greedy}",
                "team: {strategy: greedy, params: {tau_deg: 5, share_target: false}}"));
  EXPECT_EQ(w.team.params.at("tau_deg"), 5);
  EXPECT_EQ(w.team.params.at("share_target"), 0);
  EXPECT_EQ(w.team.params.at("d_safe"), 0.3);
  EXPECT_EQ(w.team.params.size(), 4u);
}

TEST(WorldLoader, EventsAreSortedStably) {
  const WorldSpec w = load(kBase +
                           "events:\n"
                           "  - {at: 50, fail: 2}\n"
                           "  - {at: 10, teleport_evader: [6, 6]}\n"
                           "  - {at: 50, fail: 1}\n"
                           "  - {at: 10, fail: 2}\n");
  ASSERT_EQ(w.events.size(), 4u);
  EXPECT_EQ(w.events[0].kind, Event::Kind::TeleportEvader);
  EXPECT_EQ(w.events[1].robot, 2);
  EXPECT_EQ(w.events[1].at, 10);
  EXPECT_EQ(w.events[2].robot, 2);
  EXPECT_EQ(w.events[3].robot, 1);
}

TEST(WorldLoader, EmptyOptionalSectionsAreAbsent) {
  const WorldSpec w = load(kBase + "obstacles:\nevents:\ndescription: ''\n");
  EXPECT_TRUE(w.obstacles.empty());
  EXPECT_TRUE(w.events.empty());
}

TEST(WorldLoader, LoadsFromFileAndRecordsThePath) {
  const TempFile f(kBase);
  const WorldSpec w = load_world_file(f.path(), {}, catalog());
  EXPECT_EQ(w.source, f.path());
  EXPECT_EQ(w.robots.size(), 2u);
}

TEST(WorldLoader, LargeSeedIsExact) {
  const WorldSpec w = load(kBase + "seed: 18446744073709551615\n");
  EXPECT_EQ(w.seed, 18446744073709551615ull);
}

// ---------------------------------------------------------------------------------------
// The file itself

TEST(WorldLoaderFile, MissingFile) {
  try {
    load_world_file("/nonexistent/dir/x.yaml", {}, catalog());
    FAIL() << "no error";
  } catch (const InputError& e) {
    expect_error(e, "/nonexistent/dir/x.yaml", 1, 1, "", "cannot open");
  }
}

TEST(WorldLoaderFile, DirectoryIsNotAWorld) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  try {
    load_world_file(dir, {}, catalog());
    FAIL() << "no error";
  } catch (const InputError& e) {
    expect_error(e, dir, 1, 1, "", "directory");
  }
}

TEST(WorldLoaderFile, EmptyFile) {
  const TempFile f("");
  try {
    load_world_file(f.path(), {}, catalog());
    FAIL() << "no error";
  } catch (const InputError& e) {
    expect_error(e, f.path(), 1, 1, "", "empty");
  }
}

TEST(WorldLoaderFile, OnlyCommentsIsEmpty) {
  expect_error("# nothing here\n\n   \n", 1, 1, "", "empty");
}

TEST(WorldLoaderFile, NotUtf8) {
  const TempFile f("name: ok\nrobots: caf\xe9\n");
  try {
    load_world_file(f.path(), {}, catalog());
    FAIL() << "no error";
  } catch (const InputError& e) {
    expect_error(e, f.path(), 2, 12, "", "not UTF-8 text: invalid byte 0xe9");
  }
}

TEST(WorldLoaderFile, OverlongAndSurrogateUtf8AreRejected) {
  expect_error("name: \xc0\xae\n", 1, 7, "", "not UTF-8");      // overlong '.'
  expect_error("name: \xed\xa0\x80\n", 1, 7, "", "not UTF-8");  // U+D800
  expect_error("name: \xe2\x82\n", 1, 7, "", "not UTF-8");      // truncated
  EXPECT_EQ(load(swap(kBase, "name: test", "name: caf\xc3\xa9")).name, "caf\xc3\xa9");
}

TEST(WorldLoaderFile, NulByte) {
  expect_error(std::string("name: a\0b\n", 10), 1, 8, "", "NUL byte");
}

TEST(WorldLoaderFile, ControlCharacter) {
  expect_error("name: test\nseed: 1\x01\n", 2, 8, "", "control character 0x01");
}

TEST(WorldLoaderFile, Utf16) { expect_error(std::string("\xff\xfen\0a\0", 6), 1, 1, "", "UTF-16"); }

TEST(WorldLoaderFile, NotYamlReportsTheParserMark) {
  expect_error("name: test\nrobots: [1, 2\n", 3, 1, "", "not valid YAML");
}

TEST(WorldLoaderFile, TopLevelNotAMap) {
  expect_error("just some words\n", 1, 1, "", "top level must be a map");
  expect_error("- a\n- b\n", 1, 1, "", "got a list of 2 items");
}

TEST(WorldLoaderFile, MoreThanOneDocument) {
  expect_error(kBase + "---\nname: other\n", 9, 1, "", "more than one YAML document");
}

TEST(WorldLoaderFile, DeepNestingIsAnErrorNotACrash) {
  const std::string deep = "name: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  const InputError e = error_of(deep);
  EXPECT_THAT(e.what(), HasSubstr("too deep"));
}

TEST(WorldLoaderFile, SelfReferencingAliasIsATypeError) {
  expect_error(swap(kBase, "robots:\n  - {id: 1, pose: [0, 0, 0]}\n  - {id: 2, pose: [1, 0, 90]}",
                    "robots: &r [*r]\n\n"),
               3, 9, "robots[0]", "expected a map, got a list of 1 item");
}

// ---------------------------------------------------------------------------------------
// Keys

TEST(WorldLoaderKeys, DuplicateKey) {
  expect_error(kBase + "seed: 2\nseed: 3\n", 9, 1, "seed", "duplicate key 'seed' (first at 8:1)");
}

TEST(WorldLoaderKeys, UnknownTopLevelKeyWithSuggestion) {
  expect_error(kBase + "max_step: 10\n", 8, 1, "max_step",
               "unknown key 'max_step', did you mean 'max_steps'?");
}

TEST(WorldLoaderKeys, UnknownNestedKeyWithSuggestion) {
  expect_error(swap(kBase, "{id: 2, pose: [1, 0, 90]}", "{id: 2, pose: [1, 0, 90], raduis: 1}"), 5,
               31, "robots[1].raduis", "unknown key 'raduis', did you mean 'radius'?");
}

TEST(WorldLoaderKeys, UnknownKeyWithoutSuggestionListsTheKeys) {
  expect_error(kBase + "sensor: {zzz: 3}\n", 8, 10, "sensor.zzz",
               "unknown key 'zzz' (expected one of: model, rays)");
}

TEST(WorldLoaderKeys, NonScalarKey) {
  expect_error(kBase + "? [a, b]\n: 1\n", 8, 3, "", "keys must be plain names");
}

TEST(WorldLoaderKeys, MissingRequiredTopLevelKeyPointsAtTheParentMap) {
  expect_error("# a comment first\n" + swap(kBase, "name: test\n", ""), 2, 1, "name",
               "missing required key 'name'");
}

TEST(WorldLoaderKeys, MissingRequiredNestedKey) {
  expect_error(swap(kBase, "strategy: safety-motion", "radius: 0.2"), 6, 9, "evader.strategy",
               "missing required key 'strategy'");
  expect_error(swap(kBase, "{id: 2, pose: [1, 0, 90]}", "{pose: [1, 0, 90]}"), 5, 5, "robots[1].id",
               "missing required key 'id'");
}

// ---------------------------------------------------------------------------------------
// Types and numbers

TEST(WorldLoaderTypes, StringWhereNumberExpected) {
  expect_error(kBase + "dt: fast\n", 8, 5, "dt", "expected a number, got 'fast'");
}

TEST(WorldLoaderTypes, QuotedNumberIsAString) {
  expect_error(kBase + "dt: \"0.5\"\n", 8, 5, "dt", "expected a number, got the string '0.5'");
}

TEST(WorldLoaderTypes, MapWhereListExpected) {
  expect_error(kBase + "obstacles: {box: 1}\n", 8, 12, "obstacles",
               "expected a list of obstacles, got a map");
}

TEST(WorldLoaderTypes, ListWhereMapExpected) {
  expect_error(swap(kBase, "team: {strategy: greedy}", "team: [greedy]"), 7, 7, "team",
               "expected a map, got a list of 1 item");
}

TEST(WorldLoaderTypes, MissingValueIsNothing) {
  expect_error(kBase + "dt:\n", 8, 1, "dt", "expected a number, got nothing");
}

TEST(WorldLoaderTypes, PoseWithTwoNumbersMatchesTheContractMessage) {
  const InputError e = error_of(swap(kBase, "pose: [1, 0, 90]", "pose: [1, 0]"));
  EXPECT_STREQ(e.what(),
               "w.yaml:5:19: robots[1].pose: expected 3 numbers [x, y, heading_deg], got 2");
}

TEST(WorldLoaderTypes, BadElementInsideAList) {
  expect_error(swap(kBase, "pose: [1, 0, 90]", "pose: [1, x, 90]"), 5, 23, "robots[1].pose[1]",
               "expected a number, got 'x'");
}

TEST(WorldLoaderTypes, NonFiniteNumbers) {
  expect_error(kBase + "dt: .nan\n", 8, 5, "dt", "non-finite number '.nan'");
  expect_error(kBase + "dt: .inf\n", 8, 5, "dt", "non-finite number '.inf'");
  expect_error(swap(kBase, "pose: [0, 0, 0]", "pose: [-.inf, 0, 0]"), 4, 20, "robots[0].pose[0]",
               "non-finite number '-.inf'");
  expect_error(kBase + "dt: 1e999\n", 8, 5, "dt", "out of range");
}

TEST(WorldLoaderTypes, NonPositiveRadiusStepRangeAndDt) {
  expect_error(kBase + "robot_defaults: {radius: 0}\n", 8, 26, "robot_defaults.radius",
               "must be > 0, got 0");
  expect_error(swap(kBase, "{id: 1, pose: [0, 0, 0]}", "{id: 1, pose: [0, 0, 0], max_step: -0.1}"),
               4, 40, "robots[0].max_step", "must be > 0, got -0.1");
  expect_error(swap(kBase, "strategy: safety-motion", "strategy: safety-motion, sensing_range: 0"),
               6, 69, "evader.sensing_range", "must be > 0");
  expect_error(kBase + "dt: 0\n", 8, 5, "dt", "must be > 0, got 0");
}

TEST(WorldLoaderTypes, SeedMustBeANonNegativeInteger) {
  expect_error(kBase + "seed: -1\n", 8, 7, "seed", "expected a non-negative integer, got -1");
  expect_error(kBase + "seed: 1.5\n", 8, 7, "seed", "non-negative integer");
}

TEST(WorldLoaderTypes, MaxStepsMustBePositiveInteger) {
  expect_error(kBase + "max_steps: 0\n", 8, 12, "max_steps", "must be >= 1, got 0");
  expect_error(kBase + "max_steps: 10.5\n", 8, 12, "max_steps", "expected a whole number");
}

TEST(WorldLoaderTypes, SensorRaysRange) {
  expect_error(kBase + "sensor: {model: rays, rays: 65}\n", 8, 29, "sensor.rays",
               "must be in [1, 64], got 65");
  // Rays are never silently ignored by the exact model.
  expect_error(kBase + "sensor: {rays: 9}\n", 8, 16, "sensor.rays",
               "applies to 'model: rays' only");
  expect_error(kBase + "sensor: {model: exact, rays: 9}\n", 8, 30, "sensor.rays",
               "applies to 'model: rays' only");
  expect_error(kBase + "sensor: {model: rayz}\n", 8, 17, "sensor.model", "did you mean 'rays'?");
}

TEST(WorldLoaderTypes, NameMustBeANonEmptyString) {
  expect_error(swap(kBase, "name: test", "name: ''"), 1, 7, "name", "must not be empty");
  expect_error(swap(kBase, "name: test", "name: [a]"), 1, 7, "name", "expected a string");
}

TEST(WorldLoaderTypes, UnknownKinematicsWithSuggestion) {
  expect_error(swap(kBase, "strategy: safety-motion", "strategy: safety-motion, kinematics: omin"),
               6, 66, "evader.kinematics", "unknown kinematics 'omin', did you mean 'omni'?");
}

TEST(WorldLoaderTypes, OmniNeedsVMax) {
  expect_error(swap(kBase, "strategy: safety-motion", "strategy: ddr-optimal, kinematics: omni"), 6,
               9, "evader.v_max", "kinematics 'omni' needs v_max > 0");
}

TEST(WorldLoaderTypes, DifferentialNeedsB) {
  expect_error(swap(kDdrExample, ", b: 1.0", ""), 5, 5, "robots[0].b",
               "kinematics 'differential' needs b > 0");
}

// ---------------------------------------------------------------------------------------
// Bounds and obstacles

TEST(WorldLoaderShapes, BoundsMustBeOrdered) {
  expect_error(swap(kBase, "[-10, -10, 10, 10]", "[10, -10, -10, 10]"), 2, 9, "bounds",
               "xmin must be < xmax");
  expect_error(swap(kBase, "[-10, -10, 10, 10]", "[-10, 10, 10, 10]"), 2, 9, "bounds",
               "ymin must be < ymax");
}

TEST(WorldLoaderShapes, BoundsNeedFourNumbers) {
  expect_error(swap(kBase, "[-10, -10, 10, 10]", "[-10, -10, 10]"), 2, 9, "bounds",
               "expected 4 numbers [xmin, ymin, xmax, ymax], got 3");
}

TEST(WorldLoaderShapes, NonConvexPolygon) {
  expect_error(kBase + "obstacles:\n  - polygon: {points: [[3, 3], [5, 3], [4, 3.5], [4, 5]]}\n", 9,
               23, "obstacles[0].polygon.points", "not a convex polygon");
}

TEST(WorldLoaderShapes, SelfIntersectingPolygon) {
  expect_error(kBase + "obstacles:\n  - polygon: {points: [[3, 3], [4, 4], [4, 3], [3, 4]]}\n", 9,
               23, "obstacles[0].polygon.points", "not a convex polygon");
}

TEST(WorldLoaderShapes, CollinearPolygon) {
  expect_error(kBase + "obstacles:\n  - polygon: {points: [[3, 3], [4, 3], [5, 3], [4, 5]]}\n", 9,
               23, "obstacles[0].polygon.points", "degenerate polygon: points[2] lies on the line");
}

TEST(WorldLoaderShapes, DuplicatePolygonPoint) {
  expect_error(kBase + "obstacles:\n  - polygon: {points: [[3, 3], [4, 3], [4, 3.001], [4, 5]]}\n",
               9, 40, "obstacles[0].polygon.points[2]",
               "duplicate point: closer than 0.005 to points[1]");
}

TEST(WorldLoaderShapes, PolygonPointCount) {
  expect_error(kBase + "obstacles:\n  - polygon: {points: [[3, 3], [4, 3]]}\n", 9, 23,
               "obstacles[0].polygon.points", "3 to 8 points (Box2D's limit is 8), got 2");
  std::string nine = "[";
  for (int i = 0; i < 9; ++i) {
    const double a = 2 * kPi * i / 9;
    nine += (i ? ", [" : "[") + std::to_string(6 + std::cos(a)) + ", " +
            std::to_string(-6 + std::sin(a)) + "]";
  }
  expect_error(kBase + "obstacles:\n  - polygon: {points: " + nine + "]}\n", 9, 23,
               "obstacles[0].polygon.points", "got 9");
}

TEST(WorldLoaderShapes, ObstacleWithTwoShapes) {
  expect_error(kBase + "obstacles:\n  - {circle: {center: [6, 6], radius: 1}, box: {}}\n", 9, 43,
               "obstacles[0].box", "exactly one shape");
}

TEST(WorldLoaderShapes, UnknownShapeWithSuggestion) {
  expect_error(kBase + "obstacles:\n  - circel: {center: [6, 6], radius: 1}\n", 9, 5,
               "obstacles[0].circel", "unknown key 'circel', did you mean 'circle'?");
}

TEST(WorldLoaderShapes, NonPositiveBoxSizeAndCircleRadius) {
  expect_error(kBase + "obstacles:\n  - box: {center: [6, 6], size: [1, 0]}\n", 9, 37,
               "obstacles[0].box.size[1]", "must be > 0, got 0");
  expect_error(kBase + "obstacles:\n  - circle: {center: [6, 6], radius: -1}\n", 9, 38,
               "obstacles[0].circle.radius", "must be > 0, got -1");
}

// ---------------------------------------------------------------------------------------
// Agents in the world

TEST(WorldLoaderAgents, DuplicateRobotIds) {
  expect_error(swap(kBase, "{id: 2,", "{id: 1,"), 5, 10, "robots[1].id",
               "duplicate robot id 1 (also robots[0])");
}

TEST(WorldLoaderAgents, NonPositiveRobotId) {
  expect_error(swap(kBase, "{id: 2,", "{id: 0,"), 5, 10, "robots[1].id",
               "robot ids must be positive integers, got 0");
  expect_error(swap(kBase, "{id: 2,", "{id: 1.5,"), 5, 10, "robots[1].id", "positive integers");
}

TEST(WorldLoaderAgents, EmptyTeam) {
  expect_error(swap(kBase, "robots:\n  - {id: 1, pose: [0, 0, 0]}\n  - {id: 2, pose: [1, 0, 90]}",
                    "robots: []\n\n"),
               3, 9, "robots", "at least one robot");
}

TEST(WorldLoaderAgents, OverlappingRobots) {
  expect_error(swap(kBase, "pose: [1, 0, 90]", "pose: [0.3, 0, 90]"), 5, 19, "robots[1].pose",
               "robot 2 overlaps robot 1: centres 0.3 apart, radii sum to 0.4");
}

TEST(WorldLoaderAgents, EvaderOverlapsRobot) {
  expect_error(swap(kBase, "pose: [5, 5, 180]", "pose: [1, 0.1, 180]"), 6, 16, "evader.pose",
               "the evader overlaps robot 2");
}

TEST(WorldLoaderAgents, AgentInsideCircleObstacle) {
  expect_error(kBase + "obstacles:\n  - circle: {center: [0, 1], radius: 0.85}\n", 4, 19,
               "robots[0].pose", "robot 1 overlaps obstacles[0] (circle)");
}

TEST(WorldLoaderAgents, AgentTouchingRotatedBox) {
  // A square turned 45°, half-diagonal 1, at (5, 3.5): corners at y = 2.5 and 4.5. The
  // evader (radius 0.2) at (5, 5) is clear; at (5, 2.4) it reaches over the lower corner.
  const std::string box =
      "obstacles:\n  - box: {center: [5, 3.5], size: [1.41421356, 1.41421356], angle_deg: 45}\n";
  EXPECT_NO_THROW(load(kBase + box));
  expect_error(swap(kBase, "pose: [5, 5, 180]", "pose: [5, 2.4, 180]") + box, 6, 16, "evader.pose",
               "the evader overlaps obstacles[0] (box)");
}

TEST(WorldLoaderAgents, AgentInsidePolygon) {
  expect_error(kBase + "obstacles:\n  - polygon: {points: [[4, 4], [7, 4], [5, 7]]}\n", 6, 16,
               "evader.pose", "overlaps obstacles[0] (polygon)");
}

TEST(WorldLoaderAgents, AgentOutsideBounds) {
  expect_error(swap(kBase, "pose: [5, 5, 180]", "pose: [9.9, 5, 180]"), 6, 16, "evader.pose",
               "the evader is outside the bounds [-10, -10, 10, 10]");
}

TEST(WorldLoaderAgents, FailAtMustBeAPositiveTick) {
  expect_error(swap(kBase, "{id: 1, pose: [0, 0, 0]}", "{id: 1, pose: [0, 0, 0], fail_at: 0}"), 4,
               39, "robots[0].fail_at", "must be >= 1, got 0");
}

// ---------------------------------------------------------------------------------------
// Strategies

TEST(WorldLoaderStrategies, UnknownTeamStrategyWithSuggestion) {
  expect_error(swap(kBase, "strategy: greedy", "strategy: greedyy"), 7, 18, "team.strategy",
               "unknown team strategy 'greedyy', did you mean 'greedy'?");
}

TEST(WorldLoaderStrategies, UnknownEvaderStrategyListsKnownOnes) {
  expect_error(swap(kBase, "strategy: safety-motion", "strategy: zzzzzz"), 6, 39, "evader.strategy",
               "unknown evader strategy 'zzzzzz' (expected one of: safety-motion, static, "
               "random, ddr-optimal)");
}

TEST(WorldLoaderStrategies, UnknownParameterWithSuggestion) {
  expect_error(swap(kBase, "{strategy: greedy}", "{strategy: greedy, params: {tau: 3}}"), 7, 35,
               "team.params.tau",
               "unknown parameter 'tau' of team strategy 'greedy', did you mean 'tau_deg'?");
}

TEST(WorldLoaderStrategies, ParametersOfAStrategyWithNone) {
  expect_error(swap(kBase, "strategy: safety-motion", "strategy: static, params: {x: 1}"), 6, 56,
               "evader.params.x", "(there are none)");
}

TEST(WorldLoaderStrategies, IntegerParameterMustBeWhole) {
  expect_error(swap(kBase, "strategy: safety-motion", "strategy: safety-motion, params: {Q: 24.5}"),
               6, 66, "evader.params.Q", "expected a whole number, got 24.5");
}

TEST(WorldLoaderStrategies, ParameterMultipleOf) {
  expect_error(swap(kBase, "strategy: safety-motion", "strategy: safety-motion, params: {Q: 22}"),
               6, 66, "evader.params.Q", "must be a multiple of 4, got 22");
}

TEST(WorldLoaderStrategies, ParameterRange) {
  expect_error(swap(kBase, "{strategy: greedy}", "{strategy: greedy, params: {d_safe: 0}}"), 7, 43,
               "team.params.d_safe", "must be > 0, got 0");
  expect_error(swap(kBase, "strategy: safety-motion", "strategy: safety-motion, params: {Q: 0}"), 6,
               66, "evader.params.Q", "must be >= 4, got 0");
}

TEST(WorldLoaderStrategies, BoolParameter) {
  expect_error(swap(kBase, "{strategy: greedy}", "{strategy: greedy, params: {share_target: yes}}"),
               7, 49, "team.params.share_target", "expected true or false, got 'yes'");
}

TEST(WorldLoaderStrategies, ParameterWrongType) {
  expect_error(swap(kBase, "{strategy: greedy}", "{strategy: greedy, params: {tau_deg: [1]}}"), 7,
               44, "team.params.tau_deg", "expected a number, got a list of 1 item");
  expect_error(swap(kBase, "{strategy: greedy}", "{strategy: greedy, params: [1]}"), 7, 34,
               "team.params", "expected a map");
}

TEST(WorldLoaderStrategies, TeamTooSmallForItsStrategy) {
  expect_error(swap(kBase, "strategy: greedy", "strategy: bcsla"), 4, 3, "robots",
               "team strategy 'bcsla' needs at least 3 robots, got 2");
}

TEST(WorldLoaderStrategies, TeamTooLargeForItsStrategy) {
  expect_error(swap(kDdrExample, "   # L = 2, phi = 0",
                    "\n  - {id: 2, pose: [9, 0, 0], kinematics: differential, v_max: 1, b: 1}"),
               5, 3, "robots", "team strategy 'ddr-bounded' drives at most 1 robot, got 2");
}

TEST(WorldLoaderStrategies, RobotKinematicsNotDrivenByTeamStrategy) {
  expect_error(swap(kDdrExample, "kinematics: differential", "kinematics: step"), 5, 47,
               "robots[0].kinematics",
               "kinematics 'step' is not supported by team strategy 'ddr-bounded' (it drives: "
               "differential)");
  // Kinematics from the defaults: the robot's map is blamed.
  expect_error(swap(swap(kBase, "  - {id: 2, pose: [1, 0, 90]}\n", ""), "{strategy: greedy}",
                    "{strategy: ddr-bounded}"),
               4, 5, "robots[0].kinematics", "kinematics 'step' is not supported");
}

TEST(WorldLoaderStrategies, EvaderKinematicsNotDrivenByEvaderStrategy) {
  expect_error(swap(kDdrExample, "strategy: ddr-optimal", "strategy: safety-motion"), 6, 43,
               "evader.kinematics", "not supported by evader strategy 'safety-motion'");
  expect_error(swap(kBase, "strategy: safety-motion", "strategy: ddr-optimal"), 6, 9,
               "evader.kinematics",
               "kinematics 'step' is not supported by evader strategy 'ddr-optimal'");
}

// ---------------------------------------------------------------------------------------
// Events

TEST(WorldLoaderEvents, BothActions) {
  expect_error(kBase + "events:\n  - {at: 5, fail: 1, teleport_evader: [1, 1]}\n", 9, 22,
               "events[0].teleport_evader", "exactly one action");
}

TEST(WorldLoaderEvents, NoAction) {
  expect_error(kBase + "events:\n  - {at: 5}\n", 9, 5, "events[0]", "needs one action");
}

TEST(WorldLoaderEvents, TickMustBePositive) {
  expect_error(kBase + "events:\n  - {at: 0, fail: 1}\n", 9, 10, "events[0].at",
               "must be >= 1, got 0");
  expect_error(kBase + "events:\n  - {fail: 1}\n", 9, 5, "events[0].at",
               "missing required key 'at'");
}

TEST(WorldLoaderEvents, FailMustNameAnExistingRobot) {
  expect_error(kBase + "events:\n  - {at: 5, fail: 9}\n", 9, 19, "events[0].fail",
               "no robot has id 9");
}

TEST(WorldLoaderEvents, TeleportOutsideBounds) {
  expect_error(kBase + "events:\n  - {at: 5, teleport_evader: [11, 0]}\n", 9, 30,
               "events[0].teleport_evader", "teleport target is outside the bounds");
}

TEST(WorldLoaderEvents, TeleportIntoAnObstacle) {
  expect_error(kBase +
                   "obstacles: [{circle: {center: [-5, -5], radius: 1}}]\n"
                   "events:\n  - {at: 5, teleport_evader: [-5, -4.5]}\n",
               10, 30, "events[0].teleport_evader", "overlaps obstacles[0] (circle)");
}

// ---------------------------------------------------------------------------------------
// Overrides

TEST(WorldLoaderOverrides, ParameterNumber) {
  const WorldSpec w = load(kExample, {"team.params.r_s=2.5"});
  EXPECT_EQ(w.team.params.at("r_s"), 2.5);
  EXPECT_EQ(w.team.params.at("r_c"), 0.5);
}

TEST(WorldLoaderOverrides, ListIndexAndDegrees) {
  const WorldSpec w = load(kExample, {"robots[0].pose=[-9,-9,90]"});
  expect_near(w.robots[0].pose.p, -9, -9);
  EXPECT_NEAR(w.robots[0].pose.heading, kPi / 2, 1e-12);
}

TEST(WorldLoaderOverrides, CreatesMissingMaps) {
  const WorldSpec w = load(kBase, {"team.params.tau_deg=3", "sensor.model=rays", "sensor.rays=7"});
  EXPECT_EQ(w.team.params.at("tau_deg"), 3);
  EXPECT_EQ(w.sensor_model, SensorModel::Rays);
  EXPECT_EQ(w.rays_per_sector, 7);
}

TEST(WorldLoaderOverrides, ChangesStrategyAndScalars) {
  const WorldSpec w = load(kExample, {"evader.strategy=random", "evader.params={turn_deg: 5}",
                                      "seed=3", "bounds=null", "name=renamed"});
  EXPECT_EQ(w.evader_strategy.name, "random");
  EXPECT_EQ(w.evader_strategy.params, (Params{{"turn_deg", 5}}));
  EXPECT_EQ(w.seed, 3u);
  EXPECT_FALSE(w.bounds.has_value());
  EXPECT_EQ(w.name, "renamed");
}

TEST(WorldLoaderOverrides, LaterOverrideWins) {
  const WorldSpec w = load(kBase, {"seed=3", "seed=4"});
  EXPECT_EQ(w.seed, 4u);
}

TEST(WorldLoaderOverrides, BadValueNamesTheOverride) {
  const InputError e = error_of(kExample, {"team.params.r_s=abc"});
  EXPECT_STREQ(e.what(),
               "--set team.params.r_s=abc:1:17: team.params.r_s: expected a number, got 'abc'");
}

TEST(WorldLoaderOverrides, BadElementInsideAListValue) {
  expect_error(error_of(kBase, {"robots[0].pose=[0, abc, 0]"}), "--set robots[0].pose=[0, abc, 0]",
               1, 20, "robots[0].pose[1]", "expected a number, got 'abc'");
}

TEST(WorldLoaderOverrides, PhysicalErrorNamesTheOverride) {
  expect_error(error_of(kBase, {"robots[1].pose=[0.1, 0, 0]"}), "--set robots[1].pose=[0.1, 0, 0]",
               1, 16, "robots[1].pose", "robot 2 overlaps robot 1");
}

TEST(WorldLoaderOverrides, UnknownKeyIntroducedByOverride) {
  expect_error(error_of(kBase, {"team.parms.r_s=1"}), "--set team.parms.r_s=1", 1, 6, "team.parms",
               "unknown key 'parms', did you mean 'params'?");
  expect_error(error_of(kBase, {"team.params.tau=1"}), "--set team.params.tau=1", 1, 13,
               "team.params.tau", "did you mean 'tau_deg'?");
}

TEST(WorldLoaderOverrides, ErrorsOutsideTheOverrideStillNameTheFile) {
  expect_error(error_of(kBase + "dt: -1\n", {"team.params.tau_deg=3"}), "w.yaml", 8, 5, "dt",
               "must be > 0");
}

TEST(WorldLoaderOverrides, MissingEquals) {
  expect_error(error_of(kBase, {"seed3"}), "--set seed3", 1, 1, "seed3", "expected KEY=VALUE");
}

TEST(WorldLoaderOverrides, MalformedKey) {
  expect_error(error_of(kBase, {"team..r_s=1"}), "--set team..r_s=1", 1, 6, "team..r_s",
               "expected a key name");
  expect_error(error_of(kBase, {"robots[x].pose=1"}), "--set robots[x].pose=1", 1, 8,
               "robots[x].pose", "expected a list index");
  expect_error(error_of(kBase, {"robots[0.pose=1"}), "--set robots[0.pose=1", 1, 9, "robots[0.pose",
               "expected ']'");
  expect_error(error_of(kBase, {"=1"}), "--set =1", 1, 1, "", "expected a key path");
  expect_error(error_of(kBase, {"a b=1"}), "--set a b=1", 1, 2, "a b", "unexpected character ' '");
}

TEST(WorldLoaderOverrides, IndexPastTheEnd) {
  expect_error(error_of(kBase, {"robots[2].pose=[0,0,0]"}), "--set robots[2].pose=[0,0,0]", 1, 7,
               "robots[2]", "index past the end: 'robots' has 2 elements");
}

TEST(WorldLoaderOverrides, PathThroughAScalarOrAList) {
  expect_error(error_of(kBase + "seed: 5\n", {"seed.x=1"}), "--set seed.x=1", 1, 6, "seed.x",
               "'seed' is a single value, not a map");
  expect_error(error_of(kBase, {"robots.id=1"}), "--set robots.id=1", 1, 8, "robots.id",
               "'robots' is a list, not a map");
  expect_error(error_of(kBase, {"name[0]=1"}), "--set name[0]=1", 1, 5, "name[0]", "not a list");
}

TEST(WorldLoaderOverrides, InvalidYamlValue) {
  expect_error(error_of(kBase, {"bounds=[1, 2"}), "--set bounds=[1, 2", 1, 8, "bounds",
               "VALUE is not valid YAML");
}

TEST(WorldLoaderOverrides, MissingKeyInAMapCreatedByAnOverride) {
  expect_error(error_of(swap(kBase, "team: {strategy: greedy}\n", ""), {"team.params.tau_deg=1"}),
               "--set team.params.tau_deg=1", 1, 1, "team.strategy", "missing required key");
}

// ---------------------------------------------------------------------------------------
// Robustness: whatever the bytes, the loader returns a world or throws InputError

TEST(WorldLoaderRobustness, MutatedFilesNeverEscapeAsOtherExceptions) {
  std::mt19937 rng(12345);
  const std::string alphabet = "[]{}:,-#&*!|>'\"\n \t.0123456789abcxyz?%@`\x80\xff\xc3";
  int loaded = 0, rejected = 0;
  for (int iter = 0; iter < 800; ++iter) {
    std::string text = iter % 2 ? kExample : kBase;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      const size_t at = rng() % (text.size() + 1);
      const char c = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0:
          if (at < text.size()) text[at] = c;
          break;
        case 1:
          text.insert(text.begin() + static_cast<long>(at), c);
          break;
        default:
          if (at < text.size()) text.erase(at, 1 + rng() % 8);
          break;
      }
    }
    try {
      load(text);
      ++loaded;
    } catch (const InputError&) {
      ++rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "escaped: " << e.what() << "\nfor:\n" << text;
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_GT(loaded, 0);
}

TEST(WorldLoaderRobustness, ArbitraryOverridesNeverEscape) {
  std::mt19937 rng(777);
  const std::vector<std::string> keys{
      "seed",      "robots[0]", "robots[1].pose", "team",   "team.params",       "evader.params.Q",
      "obstacles", "events",    "bounds[2]",      "x.y[3]", "robots[0].pose[2]", "events[0]"};
  const std::vector<std::string> values{"",       "1",      "-1",        "abc",
                                        "[1, 2]", "{a: 1}", "[",         "null",
                                        "~",      ".nan",   "[0, 0, 0]", "{strategy: static}",
                                        "\"q\"",  "[[1]]"};
  for (int iter = 0; iter < 300; ++iter) {
    std::vector<std::string> ovs;
    for (int k = 0; k < 1 + static_cast<int>(rng() % 3); ++k)
      ovs.push_back(keys[rng() % keys.size()] + "=" + values[rng() % values.size()]);
    try {
      load(kExample, ovs);
    } catch (const InputError&) {
      // Blamed on the override or, for a cross-check like bounds vs. pose, on the file.
    } catch (const std::exception& e) {
      ADD_FAILURE() << "escaped: " << e.what();
    }
  }
}

// ---------------------------------------------------------------------------------------
// did_you_mean and InputError

TEST(DidYouMean, SuggestsTheClosestName) {
  const std::vector<std::string> keys{"radius", "max_step", "sensing_range", "max_steps"};
  EXPECT_EQ(did_you_mean("radus", keys), "radius");           // deletion
  EXPECT_EQ(did_you_mean("raduis", keys), "radius");          // transposition counts as one
  EXPECT_EQ(did_you_mean("RADIUS", keys), "radius");          // case
  EXPECT_EQ(did_you_mean("max_stepz", keys), "max_step");     // tie: the first listed
  EXPECT_EQ(did_you_mean("sensing", keys), "sensing_range");  // truncation
}

TEST(DidYouMean, SilentWhenNothingIsClose) {
  const std::vector<std::string> keys{"radius", "b", "v_max"};
  EXPECT_EQ(did_you_mean("colour", keys), "");
  EXPECT_EQ(did_you_mean("", keys), "");
  EXPECT_EQ(did_you_mean("x", {}), "");
  EXPECT_EQ(did_you_mean("c", keys), "b");  // one edit is always close enough
  EXPECT_EQ(did_you_mean("zzzzzz", {"greedy"}), "");
}

TEST(InputErrorTest, FormatsAndKeepsItsParts) {
  const InputError e("worlds/x.yaml", 14, 5, "robots[2].pose",
                     "expected 3 numbers [x, y, heading_deg], got 2");
  EXPECT_STREQ(e.what(),
               "worlds/x.yaml:14:5: robots[2].pose: expected 3 numbers [x, y, heading_deg], got 2");
  EXPECT_EQ(e.file(), "worlds/x.yaml");
  EXPECT_EQ(e.line(), 14);
  EXPECT_EQ(e.column(), 5);
  EXPECT_EQ(e.key(), "robots[2].pose");
  EXPECT_EQ(InputError("f", 1, 1, "", "empty").what(), std::string("f:1:1: empty"));
}

// ---------------------------------------------------------------------------------------
// Geometry helpers behind the checks

TEST(ConvexPolygon, DefectsAndDiscOverlap) {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(find_polygon_defect(square).kind, PolygonDefect::Kind::None);
  std::vector<Vec2> cw(square.rbegin(), square.rend());
  EXPECT_EQ(find_polygon_defect(cw).kind, PolygonDefect::Kind::None);
  EXPECT_GT(signed_area(counter_clockwise(cw)), 0.0);
  // A pentagram turns the same way at every vertex but is not convex.
  std::vector<Vec2> star;
  for (int i = 0; i < 5; ++i) star.push_back(unit(2 * kTwoPi * i / 5));
  EXPECT_EQ(find_polygon_defect(star).kind, PolygonDefect::Kind::NotConvex);

  EXPECT_TRUE(disc_overlaps_convex({0.5, 0.5}, 0.1, square));     // inside
  EXPECT_TRUE(disc_overlaps_convex({1.1, 0.5}, 0.2, square));     // across an edge
  EXPECT_FALSE(disc_overlaps_convex({1.25, 0.5}, 0.25, square));  // touching
  EXPECT_FALSE(disc_overlaps_convex({1.2, 1.2}, 0.25, square));   // near a corner, clear
}

}  // namespace
}  // namespace hunt
