// Two things a world file's strategies do at load time: `plugins:` (loaded before the strategies
// are read, relative to the file; a bad one refused at its entry), and a strategy swap (an
// override of team.strategy or evader.strategy keeps only the parameters the new strategy
// declares, says which it left out once, and is strict about parameters written after it).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "hunt/hunt.h"
#include "hunt/notices.h"
#include "hunt/plugin_loader.h"
#include "io/world_writer.h"
#include "strategies/catalog.h"
#include "test_helpers.h"

namespace hunt {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// The notices given while it lives.
struct Notices {
  std::vector<std::string> texts;
  NoticeHandler previous;
  Notices() {
    forget_notices();
    previous = set_notice_handler([this](const std::string& t) { texts.push_back(t); });
  }
  ~Notices() { set_notice_handler(previous); }
};

std::string bad(const std::string& path, const std::vector<std::string>& sets = {}) {
  try {
    load_world_file(path, sets, strategy_catalog());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kWorld =
    "name: plugged\nmax_steps: 20\nplugins: [PLUGIN]\nrobots:\n  - {id: 1, pose: [0, 0, 0]}\n"
    "evader: {pose: [2, 0, 0], strategy: test-still}\nteam: {strategy: test-stride, "
    "params: {reach: 2}}\n";

std::string with_plugin(const std::string& plugin) {
  std::string w = kWorld;
  w.replace(w.find("PLUGIN"), 6, plugin);
  return w;
}

TEST(WorldPlugins, ALoadedWorldsPluginsAreLoadedFirstRelativeToTheFile) {
  hunt_test::TempDir tmp;
  const fs::path plugin = HUNT_TEST_PLUGIN_STRIDE1;
  hunt_test::spit(tmp / "w.yaml", with_plugin(fs::relative(plugin, tmp.path()).string()));
  const WorldSpec w = load_world_file((tmp / "w.yaml").string(), {}, strategy_catalog());
  ASSERT_EQ(w.plugins.size(), 1u);
  EXPECT_EQ(w.plugins[0], fs::canonical(plugin).string());
  EXPECT_EQ(w.team.name, "test-stride");
  EXPECT_EQ(w.team.params.at("reach"), 2.0);
  // Written back with the absolute path, the world loads from anywhere, unchanged.
  const std::string yaml = world_to_yaml(w, &strategy_catalog());
  EXPECT_THAT(yaml, HasSubstr("plugins:\n  - " + w.plugins[0]));
  hunt_test::spit(tmp / "again.yaml", yaml);
  WorldSpec again = load_world_file((tmp / "again.yaml").string(), {}, strategy_catalog());
  again.source = w.source;
  EXPECT_EQ(again, w);
}

TEST(WorldPlugins, ABadPluginEntryIsRefusedAtItsPlace) {
  hunt_test::TempDir tmp;
  hunt_test::spit(tmp / "w.yaml", with_plugin("absent.so"));
  EXPECT_THAT(bad((tmp / "w.yaml").string()),
              HasSubstr((tmp / "w.yaml").string() + ":3:11: plugins[0]: no such file"));
  hunt_test::spit(tmp / "text.so", "text\n");
  hunt_test::spit(tmp / "w2.yaml", with_plugin("text.so"));
  EXPECT_THAT(bad((tmp / "w2.yaml").string()),
              HasSubstr(":3:11: plugins[0]: not a loadable shared library"));
  hunt_test::spit(tmp / "w3.yaml", with_plugin(HUNT_TEST_PLUGIN_REGISTERS_NOTHING));
  EXPECT_THAT(bad((tmp / "w3.yaml").string()),
              HasSubstr(":3:11: plugins[0]: its registration registered no strategy"));
  std::string scalar = kWorld;
  scalar.replace(scalar.find("[PLUGIN]"), 8, "just-one.so");
  hunt_test::spit(tmp / "w4.yaml", scalar);
  EXPECT_THAT(bad((tmp / "w4.yaml").string()),
              HasSubstr(":3:10: plugins: expected a list of plugin paths, got 'just-one.so'"));
  // From --set: relative to the current directory, and blamed on the override.
  EXPECT_THAT(bad(hunt_test::world("greedy_open.yaml"), {"plugins=[nowhere/x.so]"}),
              HasSubstr("--set plugins=[nowhere/x.so]:1:10: plugins[0]: no such file"));
}

TEST(StrategySwap, AnOverriddenTeamStrategyKeepsOnlyTheParametersItDeclares) {
  Notices n;
  const std::string world = hunt_test::world("bcsla_sim1.yaml");
  for (int twice = 0; twice < 2; ++twice) {
    const WorldSpec w = load_world_file(world, {"team.strategy=greedy"}, strategy_catalog());
    // greedy's parameters only: those it shares with bcsla keep the file's values.
    EXPECT_EQ(w.team.params, (Params{{"d_safe", 0.3}, {"tau_deg", 10}, {"zeta_rmax_deg", 90}}));
  }
  ASSERT_EQ(n.texts.size(), 2u);  // each said once: the parameters, and the world's narrative
  EXPECT_EQ(n.texts[0],
            "team.strategy=greedy: team strategy 'greedy' does not declare r_s, r_c, k_d, k_as, "
            "n_prediction of team.params (" +
                world + "): left out, as they belong to the strategy it replaced");
  EXPECT_EQ(n.texts[1],
            "team.strategy=greedy: team strategy 'greedy' replaces the bcsla team that "
            "narrative 'bcsla-sim1' (" +
                world + ":13:12) tells of: the narrative is left out");
  // A parameter written after the swap is the user's: strict.
  EXPECT_THAT(bad(world, {"team.strategy=greedy", "team.params.r_s=1"}),
              HasSubstr("team.params.r_s: unknown parameter 'r_s' of team strategy 'greedy'"));
  // One written before the swap is left out like the file's.
  const WorldSpec w =
      load_world_file(world, {"team.params.r_s=1", "team.strategy=greedy"}, strategy_catalog());
  EXPECT_EQ(w.team.params.count("r_s"), 0u);
  // The same strategy named again drops nothing; the file's own name never drops anything.
  n.texts.clear();
  load_world_file(world, {"team.strategy=bcsla"}, strategy_catalog());
  EXPECT_TRUE(n.texts.empty());
  EXPECT_THAT(bad(world, {"team.params.leed=1"}),
              HasSubstr("unknown parameter 'leed' of team strategy 'bcsla'"));
  // No swap either when an override names the file's own strategy: its parameters are checked.
  hunt_test::TempDir tmp;
  std::string text = hunt_test::slurp(world);
  text.replace(text.find("params: {tau_deg: 10,"), 21, "params: {leed: 1, tau_deg: 10,");
  hunt_test::spit(tmp / "w.yaml", text);
  EXPECT_THAT(bad((tmp / "w.yaml").string(), {"team.strategy=bcsla"}),
              HasSubstr("team.params.leed: unknown parameter 'leed' of team strategy 'bcsla'"));
  EXPECT_TRUE(n.texts.empty());
}

TEST(StrategySwap, TheEvaderToo) {
  Notices n;
  const WorldSpec w =
      load_world_file(hunt_test::world("bcsla_sim1.yaml"),
                      {"evader.params.tau_deg=5", "evader.strategy=static"}, strategy_catalog());
  EXPECT_EQ(w.evader_strategy.name, "static");
  EXPECT_EQ(w.evader_strategy.params, (Params{{"L_safe", 0.39}, {"Q", 24}}));
  ASSERT_EQ(n.texts.size(), 1u);
  EXPECT_THAT(n.texts[0], HasSubstr("evader.strategy=static: evader strategy 'static' does not "
                                    "declare tau_deg of evader.params"));
}

}  // namespace
}  // namespace hunt
