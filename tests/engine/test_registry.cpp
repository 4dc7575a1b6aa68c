// The run-time strategy registry (include/hunt/registry.h): a registered name is usable in the
// worlds loaded afterwards, with its schema's checks and defaults; what it refuses. Names are
// unique per test: the registry is the process's.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "test_helpers.h"
#include "hunt/hunt.h"
#include "engine/engine_test_support.h"

using namespace hunt;

namespace {

StrategyInfo chase_info(const std::string& name) {
  StrategyInfo info;
  info.name = name;
  info.summary = "every robot heads for the evader while it is seen";
  ParamInfo gain;
  gain.name = "gain";
  gain.default_value = 0.5;
  gain.lo = 0.0;
  gain.hi = 1.0;
  info.params.push_back(gain);
  return info;
}

TeamFactory chase_factory() {
  return [](const WorldSpec&) { return std::make_unique<sim_test::ChaseTeam>(); };
}

// The example's world (four robots around a static evader) with its team replaced by
// `team_yaml`, written to a file.
std::filesystem::path world_with_team(const hunt_test::TempDir& tmp, const std::string& team_yaml) {
  const std::string team = "team:\n  strategy: chase\n";
  std::string text =
      hunt_test::slurp(hunt_test::source_dir() + "/examples/custom_strategy/world.yaml");
  const size_t at = text.find(team);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, team.size(), team_yaml);
  const std::filesystem::path p = tmp / "world.yaml";
  hunt_test::spit(p, text);
  return p;
}

TEST(Registry, ARegisteredTeamIsUsableByNameWithItsDefaults) {
  const std::string name = "test-chase";
  EXPECT_EQ(strategy_catalog().find(StrategyInfo::Kind::Team, name), nullptr);
  register_team_strategy(chase_info(name), chase_factory());
  const StrategyInfo* info = strategy_catalog().find(StrategyInfo::Kind::Team, name);
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->kind, StrategyInfo::Kind::Team);

  hunt_test::TempDir tmp;
  const WorldSpec spec = load_world(
      world_with_team(tmp, "team:\n  strategy: " + name + "\n").string(), {"max_steps=400"});
  EXPECT_EQ(spec.team.name, name);
  EXPECT_EQ(spec.team.params.at("gain"), 0.5);  // the schema's default filled in
  Episode e(spec);
  e.run();
  EXPECT_EQ(e.outcome(), Outcome::Captured);
  EXPECT_EQ(e.result().collisions, 0);
  // The same through an override, as `hunt run --set team.strategy=NAME` gives it.
  const WorldSpec over =
      load_world(hunt_test::world("greedy_open.yaml"), {"team.strategy=" + name});
  EXPECT_EQ(over.team.name, name);
}

TEST(Registry, ATakenNameThrows) {
  EXPECT_THROW(register_team_strategy(chase_info("greedy"), chase_factory()),
               std::invalid_argument);
  register_team_strategy(chase_info("test-twice"), chase_factory());
  EXPECT_THROW(register_team_strategy(chase_info("test-twice"), chase_factory()),
               std::invalid_argument);
  // An evader of the same name is another kind: it does not clash.
  struct Still final : EvaderStrategy {
    EvaderDecision decide(const EvaderView&, Rng&) override { return {}; }
    bool captured(const EvaderView&) const override { return false; }
  };
  register_evader_strategy(chase_info("test-twice"),
                           [](const WorldSpec&) { return std::make_unique<Still>(); });
  EXPECT_NE(strategy_catalog().find(StrategyInfo::Kind::Evader, "test-twice"), nullptr);
}

TEST(Registry, RefusesWhatCouldNotWork) {
  EXPECT_THROW(register_team_strategy(chase_info(""), chase_factory()), std::invalid_argument);
  EXPECT_THROW(register_team_strategy(chase_info("test-nofactory"), nullptr),
               std::invalid_argument);
  StrategyInfo twice = chase_info("test-param-twice");
  twice.params.push_back(twice.params.front());
  EXPECT_THROW(register_team_strategy(twice, chase_factory()), std::invalid_argument);
  StrategyInfo outside = chase_info("test-default-outside");
  outside.params.front().default_value = 2.0;  // range [0, 1]
  EXPECT_THROW(register_team_strategy(outside, chase_factory()), std::invalid_argument);
  // Nothing of a refused registration is left behind.
  for (const char* n : {"test-nofactory", "test-param-twice", "test-default-outside"})
    EXPECT_EQ(strategy_catalog().find(StrategyInfo::Kind::Team, n), nullptr) << n;
}

TEST(Registry, AnUnknownParameterOfARegisteredTeamIsRefusedWhereItIsWritten) {
  register_team_strategy(chase_info("test-params"), chase_factory());
  hunt_test::TempDir tmp;
  const std::filesystem::path p =
      world_with_team(tmp, "team:\n  strategy: test-params\n  params: {gain: 0.2, gian: 1}\n");
  try {
    load_world(p.string());
    FAIL() << "loaded a world with an unknown parameter";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), p.string());
    EXPECT_GT(e.line(), 0);
    EXPECT_GT(e.column(), 0);
    const std::string what = e.what();
    EXPECT_NE(what.find(p.string() + ":" + std::to_string(e.line()) + ":" +
                        std::to_string(e.column()) + ":"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("gian"), std::string::npos) << what;
  }
  // Its range is checked too.
  const std::filesystem::path q =
      world_with_team(tmp, "team:\n  strategy: test-params\n  params: {gain: 3}\n");
  EXPECT_THROW(load_world(q.string()), InputError);
}

}  // namespace
