// check_world (include/hunt/check_world.h): a world built in code is checked as a world file is.
// Each class of bad content is refused by check_world and by Episode with the text the YAML
// path gives, less the location; a good world built in code is the loaded one and runs the same.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/engine_test_support.h"
#include "hunt/hunt.h"

using namespace hunt;

namespace {

// The catalog's defaults for a strategy, as the loader fills them in.
StrategySpec with_defaults(StrategyInfo::Kind kind, const std::string& name) {
  StrategySpec s;
  s.name = name;
  const StrategyInfo* info = strategy_catalog().find(kind, name);
  EXPECT_NE(info, nullptr) << name;
  if (info)
    for (const ParamInfo& p : info->params) s.params[p.name] = p.default_value;
  return s;
}

AgentSpec robot(int id, double x, double y, double heading_deg) {
  AgentSpec a;
  a.id = id;
  a.pose = {Vec2(x, y), deg2rad(heading_deg)};
  return a;
}

// Two greedy robots hunting a safety-motion evader, in code and as a world file.
const char* const kHunt =
    "name: checked\n"                   // 1
    "max_steps: 300\n"                  // 2
    "bounds: [-10, -10, 10, 10]\n"      // 3
    "robots:\n"                         // 4
    "  - {id: 1, pose: [-2, 0, 0]}\n"   // 5
    "  - {id: 2, pose: [-2, 1, 90]}\n"  // 6
    "evader: {pose: [3, 3, 180], strategy: safety-motion}\n"
    "team: {strategy: greedy}\n";

WorldSpec hunt_in_code() {
  WorldSpec w;
  w.name = "checked";
  w.max_steps = 300;
  w.bounds = Bounds{-10, -10, 10, 10};
  w.robots = {robot(1, -2, 0, 0), robot(2, -2, 1, 90)};
  w.evader = robot(0, 3, 3, 180);
  w.evader.role = Role::Evader;
  w.evader_strategy = with_defaults(StrategyInfo::Kind::Evader, "safety-motion");
  w.team = with_defaults(StrategyInfo::Kind::Team, "greedy");
  return w;
}

// The DDR paper's pursuit, in code and as a world file.
const char* const kDdr =
    "name: ddr\n"
    "dt: 0.01\n"
    "max_steps: 200\n"
    "robots:\n"
    "  - {id: 1, pose: [3, 0, 40], kinematics: differential, v_max: 1, b: 1}\n"
    "evader: {pose: [1, 0, 0], kinematics: omni, v_max: 0.5, strategy: ddr-optimal}\n"
    "team: {strategy: ddr-bounded}\n";

WorldSpec ddr_in_code() {
  WorldSpec w;
  w.name = "ddr";
  w.dt = 0.01;
  w.max_steps = 200;
  AgentSpec r = robot(1, 3, 0, 40);
  r.kinematics = Kinematics::Differential;
  r.v_max = 1;
  r.b = 1;
  w.robots = {r};
  w.evader = robot(0, 1, 0, 0);
  w.evader.role = Role::Evader;
  w.evader.kinematics = Kinematics::Omni;
  w.evader.v_max = 0.5;
  w.evader_strategy = with_defaults(StrategyInfo::Kind::Evader, "ddr-optimal");
  w.team = with_defaults(StrategyInfo::Kind::Team, "ddr-bounded");
  return w;
}

WorldSpec load(const std::string& text, const std::vector<std::string>& sets = {}) {
  return load_world_text(text, "", sets, strategy_catalog());
}

InputError yaml_refusal(const std::string& text, const std::vector<std::string>& sets) {
  try {
    load(text, sets);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "the world file was not refused";
  return InputError("", 0, 0, "", "");
}

InputError episode_refusal(const WorldSpec& spec) {
  try {
    Episode e(spec);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "Episode ran a world check_world refuses";
  return InputError("", 0, 0, "", "");
}

// The world in code and the file with `sets` hold the same bad content: check_world's first
// problem, Episode's refusal and the file's error say the same, the file's at a location.
void expect_refused_alike(const WorldSpec& spec, const std::string& text,
                          const std::vector<std::string>& sets, const std::string& key,
                          const std::string& part) {
  const std::vector<Problem> problems = check_world(spec);
  ASSERT_FALSE(problems.empty()) << key;
  EXPECT_EQ(problems.front().key, key);
  EXPECT_NE(problems.front().text.find(part), std::string::npos) << problems.front().text;

  const InputError yaml = yaml_refusal(text, sets);
  EXPECT_GT(yaml.line(), 0);
  EXPECT_EQ(yaml.key(), key) << yaml.what();
  EXPECT_EQ(yaml.problem(), problems.front().text);

  const InputError episode = episode_refusal(spec);
  EXPECT_EQ(episode.file(), "");
  EXPECT_EQ(episode.line(), 0);
  EXPECT_EQ(episode.key(), key);
  EXPECT_EQ(episode.problem(), problems.front().text);
  EXPECT_EQ(std::string(episode.what()), key + ": " + problems.front().text);
  EXPECT_EQ(std::string(episode.what()), problems.front().message());
}

TEST(CheckWorld, TheWorldsInCodeAreTheLoadedOnesAndPass) {
  EXPECT_EQ(hunt_in_code(), load(kHunt));
  EXPECT_EQ(ddr_in_code(), load(kDdr));
  EXPECT_TRUE(check_world(hunt_in_code()).empty());
  EXPECT_TRUE(check_world(ddr_in_code()).empty());
}

TEST(CheckWorld, AGoodWorldRunsTheSameFromCodeAndFromItsFile) {
  for (const auto& [code, text] :
       {std::pair{hunt_in_code(), kHunt}, std::pair{ddr_in_code(), kDdr}}) {
    Episode from_code(code), from_file(load(text));
    from_code.run();
    from_file.run();
    ASSERT_TRUE(from_code.result().fingerprint.has_value());
    EXPECT_EQ(from_code.result().fingerprint, from_file.result().fingerprint);
    EXPECT_EQ(from_code.summary_json(false), from_file.summary_json(false));
  }
}

TEST(CheckWorld, AnEvaderOverlappingARobotIsRefused) {
  WorldSpec w = hunt_in_code();
  w.evader.pose.p = Vec2(-2, 0.1);
  expect_refused_alike(w, kHunt, {"evader.pose=[-2, 0.1, 180]"}, "evader.pose",
                       "the evader overlaps robot 1: centres 0.1 apart, radii sum to 0.4");
}

TEST(CheckWorld, AParameterOutOfItsRangeIsRefused) {
  // The example: it ran as "captured after 0 steps" when built in code.
  WorldSpec w = hunt_in_code();
  w.team.params["tau_deg"] = 720;
  expect_refused_alike(w, kHunt, {"team.params.tau_deg=720"}, "team.params.tau_deg",
                       "must be in [0, 180], got 720");
}

TEST(CheckWorld, AnUnknownStrategyIsRefused) {
  WorldSpec w = hunt_in_code();
  w.team.name = "greedyy";
  expect_refused_alike(w, kHunt, {"team.strategy=greedyy"}, "team.strategy",
                       "unknown team strategy 'greedyy', did you mean 'greedy'?");
  w = hunt_in_code();
  w.evader_strategy.name = "ddr-nope";
  expect_refused_alike(w, kHunt, {"evader.strategy=ddr-nope"}, "evader.strategy",
                       "unknown evader strategy 'ddr-nope'");
}

TEST(CheckWorld, ADdrGoalBandBeyondItsSensingRangeIsRefused) {
  // The DDR family's own check (StrategyInfo::check), not the loader's.
  WorldSpec w = ddr_in_code();
  w.team.params["L_goal"] = 4;
  expect_refused_alike(w, kDdr, {"team.params.L_goal=4"}, "team.params.L_goal",
                       "L_goal + epsilon = 4 + 0.2 = 4.2 is beyond robot 1's sensing_range 3");
  const StrategyInfo* ddr = strategy_catalog().find(StrategyInfo::Kind::Team, "ddr-bounded");
  ASSERT_NE(ddr, nullptr);
  ASSERT_TRUE(static_cast<bool>(ddr->check));
  EXPECT_EQ(ddr->check(w).size(), 1u);
  w.robots[0].sensing_range = 4.2;  // the band's outer edge is still seen
  EXPECT_TRUE(check_world(w).empty());
}

TEST(CheckWorld, ListsEveryProblem) {
  WorldSpec w = hunt_in_code();
  w.team.params["tau_deg"] = 720;
  w.evader.pose.p = Vec2(-2, 0.1);
  w.robots[1].radius = 0.001;
  w.dt = 0;
  std::vector<std::string> keys;
  for (const Problem& p : check_world(w)) keys.push_back(p.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"dt", "robots[1].radius", "team.params.tau_deg",
                                            "evader.pose"}));
}

TEST(CheckWorld, ValuesAreQuotedShortestAndAFileQuotesItsOwnSpelling) {
  WorldSpec w = hunt_in_code();
  w.team.params["tau_deg"] = 720;
  ASSERT_FALSE(check_world(w).empty());
  const Problem p = check_world(w).front();
  EXPECT_EQ(p.value, "720");
  EXPECT_EQ(yaml_refusal(kHunt, {"team.params.tau_deg=7.2e2"}).problem(),
            "must be in [0, 180], got 7.2e2");
}

TEST(CheckWorld, AnyTeamMayCarryTheNoiseModelsParametersInRange) {
  // The loop reads slip_sigma and sense_sigma from any team's parameters (engine/noise_model.h);
  // greedy does not list them, so only a world built in code can give them to it.
  WorldSpec w = hunt_in_code();
  w.team.params["slip_sigma"] = 0.05;
  w.team.params["sense_sigma"] = 0.01;
  EXPECT_TRUE(check_world(w).empty());
  w.team.params["slip_sigma"] = -1;
  ASSERT_EQ(check_world(w).size(), 1u);
  EXPECT_EQ(check_world(w).front().key, "team.params.slip_sigma");
  EXPECT_EQ(check_world(w).front().text, "must be >= 0, got -1");
  // An evader's parameters are its strategy's only.
  w = hunt_in_code();
  w.evader_strategy.params["slip_sigma"] = 0.05;
  ASSERT_EQ(check_world(w).size(), 1u);
  EXPECT_EQ(check_world(w).front().key, "evader.params.slip_sigma");
}

TEST(CheckWorld, AnEpisodeWithItsOwnTeamSkipsTheTeamStrategysChecks) {
  WorldSpec w = hunt_in_code();
  w.team.name = "not-registered";
  w.team.params = {{"anything", 1e12}};
  Episode e(w, std::make_unique<sim_test::ChaseTeam>());
  e.step(3);
  EXPECT_EQ(e.state().tick, 3);
  w.robots[1].pose.p = w.robots[0].pose.p;  // the world itself is still checked
  EXPECT_THROW(Episode(w, std::make_unique<sim_test::ChaseTeam>()), InputError);
}

// An evader of the caller's that never moves.
class StillEvader final : public EvaderStrategy {
 public:
  EvaderDecision decide(const EvaderView&, Rng&) override {
    EvaderDecision d;
    d.command = Command::stay();
    return d;
  }
  bool captured(const EvaderView&) const override { return false; }
  std::unique_ptr<EvaderStrategy> clone() const override {
    return std::make_unique<StillEvader>(*this);
  }
};

TEST(CheckWorld, AnEpisodeWithItsOwnEvaderSkipsTheEvaderStrategysChecks) {
  WorldSpec w = hunt_in_code();
  w.evader_strategy = {"not-registered", {{"anything", 1e12}}};
  EXPECT_THROW(Episode{w}, InputError);
  Episode e(w, nullptr, std::make_unique<StillEvader>());
  e.step(3);
  EXPECT_EQ(e.state().tick, 3);
  w.team.params["tau_deg"] = 720;  // the world's own team is still checked
  EXPECT_THROW(Episode(w, nullptr, std::make_unique<StillEvader>()), InputError);
}

TEST(CheckWorld, AStrategysOwnCheckComesThroughItsCatalogEntry) {
  StrategyInfo info;
  info.name = "check-world-test-pair";
  info.params = {};
  info.check = [](const WorldSpec& w) {
    std::vector<Problem> out;
    if (w.robots.size() != 2) out.push_back({"robots", "this team hunts in pairs", "", {}});
    return out;
  };
  register_team_strategy(info, [](const WorldSpec&) -> std::unique_ptr<Team> {
    return std::make_unique<sim_test::ChaseTeam>();
  });
  WorldSpec w = hunt_in_code();
  w.team = {info.name, {}};
  EXPECT_TRUE(check_world(w).empty());
  w.robots.push_back(robot(3, -2, 2, 0));
  expect_refused_alike(w, kHunt,
                       {"team.strategy=" + info.name,
                        "robots=[{id: 1, pose: [-2, 0, 0]}, {id: 2, "
                        "pose: [-2, 1, 90]}, {id: 3, pose: [-2, 2, 0]}]"},
                       "robots", "this team hunts in pairs");
}

}  // namespace
