// The plugin loader (include/hunt/plugin_loader.h) on the test plugins (tests/plugins/): what a
// good plugin registers and reports, a second load of it, and every refusal with its reason,
// after which nothing of the refused plugin is registered. The registry is the process's, so
// each test plugin is loaded by one test only.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hunt/hunt.h"
#include "hunt/plugin_loader.h"
#include "hunt/version.h"
#include "test_helpers.h"

using namespace hunt;

namespace {

// The reason load_plugin gives for `path` ("" when it loads).
std::string refusal(const std::string& path) {
  try {
    load_plugin(path);
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()).find("plugin "), 0u) << e.what();
    return e.reason();
  }
  return "";
}

size_t catalog_size() { return strategy_catalog().strategies.size(); }

}  // namespace

TEST(PluginLoader, AGoodPluginRegistersItsStrategiesAndSaysWhatItIs) {
  ASSERT_EQ(strategy_catalog().find(StrategyInfo::Kind::Team, "test-stride"), nullptr);
  const PluginInfo p = load_plugin(HUNT_TEST_PLUGIN_STRIDE1);
  EXPECT_EQ(p.name, "stride");
  EXPECT_EQ(p.version, "2.1");
  EXPECT_EQ(p.path, std::filesystem::canonical(HUNT_TEST_PLUGIN_STRIDE1).string());
  EXPECT_EQ(p.hash.size(), 16u);
  EXPECT_EQ(p.api_version, HUNT_PLUGIN_API_VERSION);
  EXPECT_EQ(p.hunt_version, HUNT_VERSION);
  EXPECT_EQ(p.team_strategies, std::vector<std::string>{"test-stride"});
  EXPECT_EQ(p.evader_strategies, std::vector<std::string>{"test-still"});
  const StrategyInfo* info = strategy_catalog().find(StrategyInfo::Kind::Team, "test-stride");
  ASSERT_NE(info, nullptr);
  ASSERT_NE(info->param("reach"), nullptr);
  ASSERT_TRUE(plugin_of_strategy(StrategyInfo::Kind::Evader, "test-still"));
  EXPECT_EQ(plugin_of_strategy(StrategyInfo::Kind::Evader, "test-still")->path, p.path);
  EXPECT_FALSE(plugin_of_strategy(StrategyInfo::Kind::Team, "greedy"));

  // Loaded again (by another spelling of its path): the same plugin, nothing registered twice.
  const size_t n = catalog_size();
  const std::filesystem::path dir = std::filesystem::path(HUNT_TEST_PLUGIN_STRIDE1).parent_path();
  const PluginInfo again = load_plugin(
      (dir / "." / std::filesystem::path(HUNT_TEST_PLUGIN_STRIDE1).filename()).string());
  EXPECT_EQ(again.path, p.path);
  EXPECT_EQ(catalog_size(), n);
  bool listed = false;
  for (const PluginInfo& l : loaded_plugins()) listed = listed || l.path == p.path;
  EXPECT_TRUE(listed);

  // Its strategies run like a built-in's.
  const WorldSpec spec =
      load_world(hunt_test::world("greedy_open.yaml"),
                 {"team.strategy=test-stride", "evader.strategy=test-still", "max_steps=30"});
  Episode e(spec);
  e.run();
  EXPECT_EQ(e.state().tick, 30);
  EXPECT_EQ(plugins_of_world(spec).size(), 1u);

  // A second plugin of the same name (the other build of stride) is refused.
  const std::string r = refusal(HUNT_TEST_PLUGIN_STRIDE2);
  EXPECT_NE(r.find("a plugin named 'stride' is loaded already"), std::string::npos) << r;
}

TEST(PluginLoader, EveryBadPluginIsRefusedWithItsReasonAndLeavesNothingRegistered) {
  hunt_test::TempDir tmp;
  hunt_test::spit(tmp / "libtext.so", "not an ELF file\n");
  // Appended, not one + chain: GCC 12 warns falsely on that inlined chain (bug 105651).
  std::string other_api = "built against hunt plugin API 0.0 (hunt 0.0.1), and this hunt loads ";
  other_api += "plugin API ";
  other_api += HUNT_PLUGIN_API_VERSION;
  struct Case {
    std::string path, reason;
  } cases[] = {
      {(tmp / "absent.so").string(), "no such file"},
      {tmp.path().string(), "not a regular file"},
      {(tmp / "libtext.so").string(), "not a loadable shared library"},
      {HUNT_TEST_PLUGIN_NO_ENTRY, "not a hunt plugin: it exports no hunt_plugin_api_version"},
      {HUNT_TEST_PLUGIN_OTHER_API, other_api},
      {HUNT_TEST_PLUGIN_THROWS, "its registration failed: the test plugin's registration gives up"},
      {HUNT_TEST_PLUGIN_BUILTIN_NAME,
       "its registration failed: team strategy 'greedy': the name is taken by a built-in "
       "strategy"},
      {HUNT_TEST_PLUGIN_REGISTERS_NOTHING, "its registration registered no strategy"},
  };
  const size_t before = catalog_size();
  const size_t loaded = loaded_plugins().size();
  for (const Case& c : cases) {
    const std::string r = refusal(c.path);
    EXPECT_NE(r.find(c.reason), std::string::npos) << c.path << ": " << r;
  }
  EXPECT_EQ(catalog_size(), before);
  EXPECT_EQ(loaded_plugins().size(), loaded);
  // What the throwing plugin registered before it threw is gone; the other API's never ran.
  EXPECT_EQ(strategy_catalog().find(StrategyInfo::Kind::Evader, "test-throws-first"), nullptr);
  EXPECT_EQ(strategy_catalog().find(StrategyInfo::Kind::Evader, "test-other-api"), nullptr);
  // Refused again on a second try, for the same reason (nothing half-loaded stays behind).
  EXPECT_NE(refusal(HUNT_TEST_PLUGIN_THROWS).find("gives up"), std::string::npos);
}
