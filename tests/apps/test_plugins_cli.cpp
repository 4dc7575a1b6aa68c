// Plugins at the command line (the real binary, tests/plugins/): every way of loading one
// (--plugin before or after the subcommand, HUNT_PLUGINS, `plugins:` in world and sweep files),
// every bad plugin exit 2 with its reason and nothing written, a plugin's strategy in run, batch
// (its results fingerprinted by the plugin's file, so a rebuilt one is refused by --resume and
// --merge, a moved one is not), stats, and view, render and check of a run whose plugin is not
// loaded.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

const std::string kStride = HUNT_TEST_PLUGIN_STRIDE1;

// A short greedy_open run with the plugin's two strategies.
std::string stride_run(const fs::path& out) {
  return "run " + world("greedy_open.yaml") +
         " --strategy test-stride --set evader.strategy=test-still --set max_steps=40 --quiet "
         "--reproducible --out " +
         out.string();
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(PluginsCli, EveryWayOfLoadingAPluginRunsItsStrategy) {
  TempDir d;
  Proc p = run_hunt("--plugin " + kStride + " " + stride_run(d / "a"));
  ASSERT_EQ(p.status, 0) << p.out;
  p = run_hunt(stride_run(d / "b") + " --plugin " + kStride);  // after the subcommand
  ASSERT_EQ(p.status, 0) << p.out;
  p = run_command("HUNT_PLUGINS=::" + kStride + ": " + std::string(HUNT_EXE) + " " +
                  stride_run(d / "c") + " 2>&1");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(slurp(d / "a/trace.csv"), slurp(d / "b/trace.csv"));
  EXPECT_EQ(slurp(d / "a/summary.json"), slurp(d / "c/summary.json"));
  // The trace has the plugin's states; summary.json says where the strategies came from.
  const std::string trace = slurp(d / "a/trace.csv");
  EXPECT_NE(trace.find(",stride-ahead,"), std::string::npos);
  EXPECT_NE(trace.find(",still,"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(d / "a/summary.json"));
  ASSERT_TRUE(j.contains("plugins")) << j.dump(2);
  ASSERT_EQ(j["plugins"].size(), 1u);
  const auto& pl = j["plugins"][0];
  EXPECT_EQ(pl["name"], "stride");
  EXPECT_EQ(pl["version"], "2.1");
  EXPECT_EQ(pl["file"], fs::canonical(kStride).string());
  EXPECT_EQ(pl["team_strategy"], "test-stride");
  EXPECT_EQ(pl["evader_strategy"], "test-still");
  EXPECT_EQ(pl["hash"].get<std::string>().size(), 16u);
  // A built-in run's summary has no such key.
  p = run_hunt("--plugin " + kStride + " run " + world("greedy_open.yaml") +
               " --set max_steps=5 --quiet --out " + (d / "builtin").string());
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_FALSE(nlohmann::json::parse(slurp(d / "builtin/summary.json")).contains("plugins"));
  // check and probe know it too.
  p = run_hunt("--plugin " + kStride + " check " + world("greedy_open.yaml") +
               " --strategy test-stride");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(p.out.find("team: test-stride (plugin stride 2.1) with"), std::string::npos) << p.out;
  p = run_hunt("--plugin " + kStride + " probe " + world("greedy_open.yaml") +
               " --strategy test-stride --step 3");
  EXPECT_EQ(p.status, 0) << p.out;
}

TEST(PluginsCli, EveryBadPluginIsExit2WithTheReasonAndNothingWritten) {
  TempDir d;
  spit(d / "libtext.so", "not a library\n");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {(d / "absent.so").string(), "no such file"},
      {(d / "libtext.so").string(), "not a loadable shared library"},
      {HUNT_TEST_PLUGIN_NO_ENTRY, "not a hunt plugin"},
      {HUNT_TEST_PLUGIN_OTHER_API, "built against hunt plugin API 0.0 (hunt 0.0.1)"},
      {HUNT_TEST_PLUGIN_THROWS, "its registration failed: the test plugin's registration gives up"},
      {HUNT_TEST_PLUGIN_BUILTIN_NAME,
       "its registration failed: team strategy 'greedy': the name is taken by a built-in "
       "strategy"},
  };
  const std::string run = "run " + world("greedy_open.yaml") + " --quiet --out ";
  for (const auto& [plugin, reason] : bad) {
    const fs::path out = d / ("out-" + fs::path(plugin).stem().string());
    Proc p = run_hunt("--plugin " + plugin + " " + run + out.string());
    EXPECT_EQ(p.status, 2) << plugin << "\n" << p.out;
    EXPECT_NE(p.out.find("hunt: error: --plugin " + plugin + ": " + reason), std::string::npos)
        << p.out;
    p = run_command("HUNT_PLUGINS=" + plugin + " " + std::string(HUNT_EXE) + " " + run +
                    out.string() + " 2>&1");
    EXPECT_EQ(p.status, 2) << p.out;
    EXPECT_NE(p.out.find("hunt: error: HUNT_PLUGINS entry " + plugin + ": " + reason),
              std::string::npos)
        << p.out;
    EXPECT_FALSE(fs::exists(out)) << out;
  }
  // In a world file and in a sweep file: at the entry, file:line:column.
  spit(d / "w.yaml", slurp(world("greedy_open.yaml")) + "plugins: [libtext.so]\n");
  Proc p = run_hunt("run " + (d / "w.yaml").string() + " --out " + (d / "w-out").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find((d / "w.yaml").string() + ":"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find(": plugins[0]: not a loadable shared library"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(d / "w-out"));
  spit(d / "s.yaml", "name: s\nplugins: [" + std::string(HUNT_TEST_PLUGIN_THROWS) +
                         "]\nworld: " + world("greedy_open.yaml") + "\nseeds: [1]\n");
  p = run_hunt("batch " + (d / "s.yaml").string() + " --out " + (d / "s-out").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find((d / "s.yaml").string() + ":2:11: plugins[0]: its registration failed"),
            std::string::npos)
      << p.out;
  EXPECT_FALSE(fs::exists(d / "s-out"));
}

TEST(PluginsCli, ASweepOfAPluginStrategyResumesAndMergesOnlyWithTheSamePluginFile) {
  TempDir d;
  fs::create_directories(d / "lib");
  fs::copy_file(kStride, d / "lib/libstride.so");
  // The sweep names its plugin, relative to itself.
  spit(d / "s.yaml",
       "name: stride-vs-greedy\nplugins: [lib/libstride.so]\nworld: " + world("greedy_open.yaml") +
           "\nset: [max_steps=60]\ngrid:\n  team.strategy: [greedy, test-stride]\n"
           "seeds: {from: 1, count: 3}\n");
  const std::string batch = "batch " + (d / "s.yaml").string() + " --reproducible --quiet -j 2 ";
  Proc p = run_hunt(batch + "--out " + (d / "all").string());
  ASSERT_EQ(p.status, 0) << p.out;
  const std::string results = slurp(d / "all/results.csv");
  EXPECT_EQ(count(results, "\n"), 7u) << results;
  EXPECT_NE(results.find(",test-stride,"), std::string::npos);
  EXPECT_NE(slurp(d / "all/sweep.json").find("\"plugins\""), std::string::npos);
  p = run_hunt("stats " + (d / "all").string() + " --table md --quiet");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(p.out.find("| test-stride |"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("| greedy |"), std::string::npos) << p.out;

  // Shards merge into the same results.
  for (int i = 0; i < 2; ++i) {
    p = run_hunt(batch + "--shard " + std::to_string(i) + "/2 --out " +
                 (d / ("shard" + std::to_string(i))).string());
    ASSERT_EQ(p.status, 0) << p.out;
  }
  p = run_hunt("batch --merge " + (d / "shard0").string() + " " + (d / "shard1").string() +
               " --out " + (d / "merged").string() + " --quiet");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(slurp(d / "merged/results.csv"), results);

  // The same plugin moved elsewhere: the same experiment, --resume goes on.
  fs::create_directories(d / "moved/lib");
  fs::copy_file(kStride, d / "moved/lib/libstride.so");
  fs::copy_file(d / "s.yaml", d / "moved/s.yaml");
  p = run_hunt("batch " + (d / "moved/s.yaml").string() +
               " --reproducible --quiet --resume --out " + (d / "all").string());
  EXPECT_EQ(p.status, 0) << p.out;

  // Rebuilt with another behaviour (the same name and version, another file): refused.
  fs::copy_file(HUNT_TEST_PLUGIN_STRIDE2, d / "lib/libstride.so",
                fs::copy_options::overwrite_existing);
  p = run_hunt(batch + "--resume --out " + (d / "all").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("the plugins of its strategies differ (stride 2.1 ("), std::string::npos)
      << p.out;
  EXPECT_EQ(slurp(d / "all/results.csv"), results);
  p = run_hunt(batch + "--shard 1/2 --out " + (d / "rebuilt1").string());
  ASSERT_EQ(p.status, 0) << p.out;
  p = run_hunt("batch --merge " + (d / "shard0").string() + " " + (d / "rebuilt1").string() +
               " --out " + (d / "mixed").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("the plugins of its strategies differ"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(d / "mixed/results.csv"));
}

TEST(PluginsCli, ARunWhoseStrategyIsNotLoadedIsViewedRenderedAndExplained) {
  TempDir d;
  Proc p = run_hunt("--plugin " + kStride + " " + stride_run(d / "run"));
  ASSERT_EQ(p.status, 0) << p.out;
  // No plugin now: the page and the frames need only the run directory.
  p = run_hunt("view " + (d / "run").string() + " --quiet");
  ASSERT_EQ(p.status, 0) << p.out;
  const std::string page = slurp(d / "run/view.html");
  EXPECT_NE(page.find("test-stride"), std::string::npos);
  p = run_hunt("render " + (d / "run").string() + " --every 20 --size 200x200 --quiet");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_TRUE(fs::exists(d / "run/frames/frame_000040.png"));
  // `hunt check` of its world says which plugin it needs, from summary.json beside it: for the
  // evader (read first), and for the team.
  const std::string plugin = fs::canonical(kStride).string();
  p = run_hunt("check " + (d / "run/world.yaml").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("evader.strategy: unknown evader strategy 'test-still'"), std::string::npos)
      << p.out;
  EXPECT_NE(p.out.find("summary.json beside it says 'test-still' came from the plugin stride 2.1"),
            std::string::npos)
      << p.out;
  p = run_hunt("check " + (d / "run/world.yaml").string() + " --set evader.strategy=static");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("team.strategy: unknown team strategy 'test-stride'"), std::string::npos)
      << p.out;
  EXPECT_NE(
      p.out.find("summary.json beside it says 'test-stride' came from the plugin stride 2.1 (" +
                 fs::canonical(kStride).string()),
      std::string::npos)
      << p.out;
  EXPECT_NE(p.out.find("load it with --plugin " + fs::canonical(kStride).string()),
            std::string::npos)
      << p.out;
  // With it loaded, the same world checks and runs again.
  p = run_hunt("--plugin " + kStride + " check " + (d / "run/world.yaml").string());
  EXPECT_EQ(p.status, 0) << p.out;
  // A world naming an unknown strategy with no run beside it: what is loaded, and how to load.
  spit(d / "w.yaml", slurp(world("greedy_open.yaml")) + "\n");
  p = run_hunt("check " + (d / "w.yaml").string() + " --strategy chase");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("no plugin is loaded; a plugin's strategy needs hunt --plugin PATH"),
            std::string::npos)
      << p.out;
  p = run_hunt("--plugin " + kStride + " check " + (d / "w.yaml").string() + " --strategy chase");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("the plugins loaded register no team strategy 'chase': stride 2.1 ("),
            std::string::npos)
      << p.out;
  EXPECT_NE(p.out.find(") registers test-stride"), std::string::npos) << p.out;
}

TEST(PluginsCli, AStrategySwapSaysWhatItLeavesOutOncePerCommand) {
  TempDir d;
  Proc p = run_hunt("run " + world("bcsla_sim1.yaml") +
                    " --strategy greedy --set max_steps=5 --quiet --out " + (d / "r").string());
  ASSERT_EQ(p.status, 0) << p.out;
  // Once each: the parameters it leaves out, and the world's narrative (of the bcsla team).
  EXPECT_EQ(count(p.out, "hunt: note: team.strategy=greedy: team strategy 'greedy'"), 2u) << p.out;
  EXPECT_NE(p.out.find("does not declare r_s, r_c, k_d, k_as, n_prediction"), std::string::npos)
      << p.out;
  EXPECT_NE(p.out.find("replaces the bcsla team that narrative 'bcsla-sim1'"), std::string::npos)
      << p.out;
  const auto j = nlohmann::json::parse(slurp(d / "r/summary.json"));
  EXPECT_EQ(j["team_params"],
            nlohmann::json::parse(R"({"d_safe": 0.3, "tau_deg": 10, "zeta_rmax_deg": 90})"));
  // A sweep: once for the whole batch, not once per episode.
  spit(d / "s.yaml", "name: swap\nworld: " + world("bcsla_sim1.yaml") +
                         "\nset: [max_steps=5]\ngrid:\n  team.strategy: [bcsla, greedy, lilcs]\n"
                         "seeds: {from: 1, count: 4}\n");
  p = run_hunt("batch " + (d / "s.yaml").string() + " --quiet -j 2 --out " + (d / "b").string());
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(count(p.out, "hunt: note: team.strategy=greedy: team strategy 'greedy'"), 2u) << p.out;
  EXPECT_EQ(count(p.out, "hunt: note: team.strategy=lilcs: team strategy 'lilcs'"), 2u) << p.out;
  EXPECT_EQ(count(p.out, "hunt: note:"), 4u) << p.out;
}
