// `--strategy X` on every shipped world, for every team strategy: X runs (the parameters of the
// world's own strategy that X does not declare left out, the ones it declares kept, summary.json
// recording exactly X's), or it is refused for a stated reason — robots that drive differentially
// for a stepping strategy and the other way round, or a team of a size it does not drive — and
// nothing is written.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "hunt/hunt.h"
#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

TEST(StrategySwap, EveryShippedWorldRunsEveryOtherTeamStrategyOrSaysWhyNot) {
  TempDir d;
  std::vector<const hunt::StrategyInfo*> teams;
  for (const auto& s : hunt::strategy_catalog().strategies)
    if (s.kind == hunt::StrategyInfo::Kind::Team) teams.push_back(&s);
  ASSERT_GE(teams.size(), 7u);
  int ran = 0, refused = 0, worlds = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(source_dir()) / "worlds")) {
    if (entry.path().extension() != ".yaml") continue;
    ++worlds;
    const hunt::WorldSpec w = hunt::load_world(entry.path().string());
    // The parameters the file writes (w.team.params also holds its strategy's defaults).
    std::map<std::string, double> written;
    for (const auto& kv : YAML::LoadFile(entry.path().string())["team"]["params"])
      written[kv.first.as<std::string>()] = w.team.params.at(kv.first.as<std::string>());
    std::set<hunt::Kinematics> kinds;
    for (const auto& r : w.robots) kinds.insert(r.kinematics);
    for (const hunt::StrategyInfo* s : teams) {
      if (s->name == w.team.name) continue;
      const fs::path out = d / (w.name + "-" + s->name);
      const Proc p = run_hunt("run " + entry.path().string() + " --strategy " + s->name +
                              " --set max_steps=25 --quiet --out " + out.string());
      const int n = static_cast<int>(w.robots.size());
      bool fits = n >= s->min_robots && n <= s->max_robots;
      for (const hunt::Kinematics k : kinds)
        fits =
            fits && std::find(s->kinematics.begin(), s->kinematics.end(), k) != s->kinematics.end();
      const std::string what = w.name + " --strategy " + s->name + ":\n" + p.out;
      if (!fits) {
        ++refused;
        EXPECT_EQ(p.status, 2) << what;
        const bool kinematics =
            p.out.find("is not supported by team strategy '" + s->name + "'") != std::string::npos;
        const bool count = p.out.find("needs at least") != std::string::npos ||
                           p.out.find("drives at most") != std::string::npos;
        EXPECT_TRUE(kinematics || count) << what;
        EXPECT_FALSE(fs::exists(out)) << what;
        continue;
      }
      ++ran;
      ASSERT_EQ(p.status, 0) << what;
      // The parameters recorded are exactly X's, a value the world sets for one X declares kept.
      const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
      std::set<std::string> declared, recorded;
      for (const auto& prm : s->params) declared.insert(prm.name);
      for (const auto& [k, v] : j["team_params"].items()) recorded.insert(k);
      EXPECT_EQ(recorded, declared) << what;
      for (const auto& [k, v] : written) {
        if (!declared.count(k)) continue;
        const auto& got = j["team_params"][k];
        EXPECT_EQ(got.is_boolean() ? double(got.get<bool>()) : got.get<double>(), v) << what << k;
      }
      EXPECT_EQ(j["strategy"], s->name);
      // A parameter of the world's own strategy that X lacks is named on stderr.
      for (const auto& [k, v] : written) {
        if (declared.count(k)) continue;
        EXPECT_NE(p.out.find("team strategy '" + s->name + "' does not declare"), std::string::npos)
            << what;
        EXPECT_NE(p.out.find(k), std::string::npos) << what << k;
      }
    }
  }
  EXPECT_EQ(worlds, 10);
  EXPECT_GT(ran, 30);      // the stepping worlds with the stepping teams
  EXPECT_GT(refused, 10);  // the DDR worlds, and ddr-bounded elsewhere
}
