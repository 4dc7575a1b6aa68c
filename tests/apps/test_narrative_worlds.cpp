// A world's `narrative: NAME` key (engine/narratives.h): kept by the loader with where it is
// written, checked by the apps wherever a world is loaded to run (unknown names and worlds
// lacking what the narrative names are errors at the key), written back by world.yaml, and
// judged on every run into EpisodeResult and summary.json's `narrative` object.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>

#include "apps/commands.h"
#include "engine/run_episode.h"
#include "engine/narrated_episode.h"
#include "engine/summary.h"
#include "hunt/notices.h"
#include "hunt/world_loader.h"
#include "io/world_writer.h"
#include "strategies/catalog.h"
#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

// Four robots (ids 1-4) and no teleport: fits bcsla-sim1 and lilcs-sim1, not lilcs-sim3.
// `narrative` goes on line 2 (its value at column 12).
std::string world_text(const std::string& narrative_line, const std::string& robots = "",
                       const std::string& team = "lilcs") {
  return "name: w\n" + narrative_line +
         "\nseed: 3\nmax_steps: 50\nbounds: [-8, -8, 8, 8]\nrobots:\n" +
         (robots.empty() ? "  - {id: 1, pose: [-2, 2, 0]}\n  - {id: 2, pose: [-1, 3, 0]}\n"
                           "  - {id: 3, pose: [-2, -2, 0]}\n  - {id: 4, pose: [4, 2, 0]}\n"
                         : robots) +
         "evader:\n  pose: [0, 0, 180]\n  strategy: safety-motion\nteam:\n  strategy: " + team +
         "\n";
}

hunt::WorldSpec load(const std::string& text, const std::vector<std::string>& sets = {}) {
  return hunt::load_world_text(text, "w.yaml", sets, hunt::strategy_catalog());
}

// The InputError check_world_narrative throws for `spec`, or nullopt.
std::optional<hunt::InputError> narrative_error(const hunt::WorldSpec& spec) {
  try {
    hunt::check_world_narrative(spec);
  } catch (const hunt::InputError& e) {
    return e;
  }
  return std::nullopt;
}

nlohmann::json summary_of(const fs::path& dir) {
  return nlohmann::json::parse(slurp(dir / "summary.json"));
}

}  // namespace

// ---- the loader keeps it, with its place; only its form is core's to check ----------------

TEST(NarrativeKey, LoaderKeepsTheNameAndWhereItIsWritten) {
  const hunt::WorldSpec w = load(world_text("narrative: lilcs-sim1"));
  EXPECT_EQ(w.narrative, "lilcs-sim1");
  EXPECT_EQ(w.narrative_at.file, "w.yaml");
  EXPECT_EQ(w.narrative_at.line, 2);
  EXPECT_EQ(w.narrative_at.col, 12);
  // Any string passes the loader: the names are the apps' (core knows none).
  EXPECT_EQ(load(world_text("narrative: nope")).narrative, "nope");
  EXPECT_TRUE(load(world_text("")).narrative.empty());
  // --set writes it too, located at the argument.
  const hunt::WorldSpec s = load(world_text(""), {"narrative=lilcs-sim1"});
  EXPECT_EQ(s.narrative, "lilcs-sim1");
  EXPECT_EQ(s.narrative_at.file, "--set narrative=lilcs-sim1");
  EXPECT_EQ(s.narrative_at.line, 1);
  EXPECT_EQ(s.narrative_at.col, 11);
}

TEST(NarrativeKey, LoaderRejectsWhatIsNotANameAtItsPlace) {
  for (const std::string& bad : std::vector<std::string>{
           "narrative: \"\"", "narrative: [lilcs-sim1]", "narrative: {a: 1}", "narrative:"}) {
    try {
      (void)load(world_text(bad));
      ADD_FAILURE() << bad << " was accepted";
    } catch (const hunt::InputError& e) {
      EXPECT_EQ(e.line(), 2) << bad << ": " << e.what();
      EXPECT_EQ(e.key(), "narrative") << e.what();
    }
  }
}

TEST(NarrativeKey, WorldYamlWritesItBack) {
  const hunt::WorldSpec w = load(world_text("narrative: lilcs-sim1"));
  const std::string text = hunt::world_to_yaml(w, &hunt::strategy_catalog());
  EXPECT_NE(text.find("\nnarrative: lilcs-sim1\n"), std::string::npos) << text;
  EXPECT_EQ(hunt::load_world_text(text, "again", {}, hunt::strategy_catalog()).narrative,
            "lilcs-sim1");
  EXPECT_EQ(hunt::world_to_yaml(load(world_text(""))).find("narrative"), std::string::npos);
}

// ---- the apps check the name and the fit, at the key --------------------------------------

TEST(NarrativeKey, UnknownNameIsAnErrorAtTheKeyListingTheNames) {
  const auto e = narrative_error(load(world_text("narrative: lilcs-sim9")));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), "w.yaml");
  EXPECT_EQ(e->line(), 2);
  EXPECT_EQ(e->column(), 12);
  EXPECT_EQ(e->key(), "narrative");
  EXPECT_NE(e->problem().find("unknown narrative 'lilcs-sim9'"), std::string::npos) << e->what();
  EXPECT_NE(e->problem().find("did you mean 'lilcs-sim1'?"), std::string::npos) << e->what();
  EXPECT_NE(e->problem().find("bcsla-sim1, lilcs-sim1, lilcs-sim2, lilcs-sim3, ddr-sim1, ddr-sim2"),
            std::string::npos)
      << e->what();
}

TEST(NarrativeKey, AWorldLackingWhatTheNarrativeNamesIsAnErrorAtTheKey) {
  const auto no_teleport = narrative_error(load(world_text("narrative: lilcs-sim3")));
  ASSERT_TRUE(no_teleport);
  EXPECT_EQ(no_teleport->line(), 2);
  EXPECT_EQ(no_teleport->column(), 12);
  EXPECT_NE(no_teleport->problem().find(
                "does not fit this world: the world has no teleport_evader event"),
            std::string::npos)
      << no_teleport->what();
  const auto no_robot4 = narrative_error(
      load(world_text("narrative: bcsla-sim1",
                      "  - {id: 1, pose: [-2, 2, 0]}\n  - {id: 2, pose: [-1, 3, 0]}\n"
                      "  - {id: 3, pose: [-2, -2, 0]}\n",
                      "bcsla")));
  ASSERT_TRUE(no_robot4);
  EXPECT_NE(no_robot4->problem().find("the world has no robot 4"), std::string::npos)
      << no_robot4->what();
  EXPECT_FALSE(narrative_error(load(world_text("narrative: lilcs-sim1"))));
  EXPECT_FALSE(narrative_error(load(world_text(""))));
}

// A narrative tells of one paper's team; a world file that pairs it with another team (the
// example docs/worlds.md once showed: bcsla-sim1 and a greedy team) could never tell it, and
// is an error at the narrative key naming where team.strategy is written — also when an
// override names the narrative. A team put in by an override is another experiment on the
// paper's world: the narrative is left out, with a notice, as a replaced strategy's params are.
TEST(NarrativeKey, ANarrativeOfAnotherTeamIsAnErrorNamingBothKeys) {
  const auto load_error = [](const std::string& text, const std::vector<std::string>& sets = {}) {
    try {
      load(text, sets);
    } catch (const hunt::InputError& e) {
      return std::optional<hunt::InputError>(e);
    }
    return std::optional<hunt::InputError>();
  };
  const std::string text = world_text("narrative: bcsla-sim1");  // team: lilcs, on line 15
  const auto e = load_error(text);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), "w.yaml");
  EXPECT_EQ(e->line(), 2);
  EXPECT_EQ(e->column(), 12);
  EXPECT_EQ(e->key(), "narrative");
  EXPECT_EQ(e->problem(),
            "narrative 'bcsla-sim1' (bcsla, Simulation 1 (Fig. 5)) tells of a bcsla team, and "
            "this world's team is lilcs (team.strategy at w.yaml:15:13): its runs could never "
            "tell it; name the bcsla team or leave the key out");
  const auto by_set = load_error(world_text(""), {"narrative=ddr-sim1"});
  ASSERT_TRUE(by_set);
  EXPECT_EQ(by_set->file(), "--set narrative=ddr-sim1");
  EXPECT_NE(by_set->problem().find("tells of a ddr-bounded team, and this world's team is lilcs"),
            std::string::npos)
      << by_set->what();
  // Both by overrides: still the pairing asked for, still an error.
  EXPECT_TRUE(load_error(world_text(""), {"narrative=bcsla-sim1", "team.strategy=greedy"}));
  // The team it tells of: no error, the narrative kept.
  EXPECT_EQ(load(text, {"team.strategy=bcsla"}).narrative, "bcsla-sim1");
  // Another team by an override: the narrative is left out, with a notice naming both.
  std::vector<std::string> said;
  const hunt::NoticeHandler before =
      hunt::set_notice_handler([&said](const std::string& m) { said.push_back(m); });
  hunt::forget_notices();
  const hunt::WorldSpec swapped =
      load(world_text("narrative: lilcs-sim1"), {"team.strategy=bcsla"});
  hunt::set_notice_handler(before);
  EXPECT_EQ(swapped.narrative, "");
  EXPECT_FALSE(narrative_error(swapped));
  EXPECT_FALSE(hunt::run_episode(swapped, nullptr).narrative);
  EXPECT_NE(std::find(said.begin(), said.end(),
                      "team.strategy=bcsla: team strategy 'bcsla' replaces the lilcs team that "
                      "narrative 'lilcs-sim1' (w.yaml:2:12) tells of: the narrative is left out"),
            said.end())
      << (said.empty() ? std::string("no notice") : said.front());
  // A world built in code is held to the same by check_world_narrative.
  hunt::WorldSpec built = load(world_text("narrative: lilcs-sim1"));
  built.team.name = "bcsla";
  const auto code = narrative_error(built);
  ASSERT_TRUE(code);
  EXPECT_NE(code->problem().find("tells of a lilcs team, and this world's team is bcsla"),
            std::string::npos)
      << code->what();
}

// hunt run, check, probe and batch all refuse it before anything runs or is written.
TEST(NarrativeKey, EveryCommandThatLoadsAWorldToRunChecksIt) {
  TempDir d;
  spit(d / "w.yaml", world_text("narrative: lilcs-sim3"));
  const std::string w = (d / "w.yaml").string();
  const std::string where = "w.yaml:2:12: narrative: narrative 'lilcs-sim3'";
  for (const std::string& cmd : std::vector<std::string>{
           "run " + w + " --out " + (d / "o").string(), "check " + w, "probe " + w}) {
    const Proc p = run_hunt(cmd);
    EXPECT_EQ(p.status, 2) << cmd << "\n" << p.out;
    EXPECT_NE(p.out.find(where), std::string::npos) << cmd << "\n" << p.out;
  }
  EXPECT_FALSE(fs::exists(d / "o"));
  // In a sweep, every grid point's world, at load: the value that names it in the sweep file.
  spit(d / "s.yaml", "name: s\nworld: " + world("lilcs_sim1.yaml") +
                         "\ngrid:\n  narrative: [lilcs-sim1, lilcs-sim3]\nseeds: [1]\n");
  const Proc b = run_hunt("batch " + (d / "s.yaml").string() + " --out " + (d / "b").string());
  EXPECT_EQ(b.status, 2) << b.out;
  EXPECT_NE(b.out.find("s.yaml:4:27: grid.narrative: narrative 'lilcs-sim3'"), std::string::npos)
      << b.out;
  EXPECT_FALSE(fs::exists(d / "b"));
  // The world file's own key, when no sweep value names it.
  spit(d / "s2.yaml", "name: s\nworld: " + w + "\nseeds: [1]\n");
  const Proc b2 = run_hunt("batch " + (d / "s2.yaml").string() + " --dry-run");
  EXPECT_EQ(b2.status, 2) << b2.out;
  EXPECT_NE(b2.out.find(where), std::string::npos) << b2.out;
}

// ---- every run is judged ---------------------------------------------------------------

TEST(NarrativeRun, EpisodeResultCarriesTheVerdictWhenTheWorldNamesANarrative) {
  const hunt::WorldSpec named = load(world_text("narrative: lilcs-sim1"));
  const hunt::EpisodeResult r = hunt::run_episode(named, nullptr);
  ASSERT_TRUE(r.narrative);
  EXPECT_EQ(r.narrative->name, "narrative");
  ASSERT_NE(r.narrative->find("happened"), nullptr);
  EXPECT_FALSE(r.narrative_why.empty());
  const hunt::EpisodeResult none = hunt::run_episode(load(world_text("")), nullptr);
  EXPECT_FALSE(none.narrative);
  EXPECT_EQ(none.fingerprint, r.fingerprint);  // judging leaves the run alone
  EXPECT_EQ(hunt::summary_json(load(world_text("")), none, false).find("\"narrative\""),
            std::string::npos);
}

// docs/results-bcsla.md: with the shipped seed robot 4 fails at 420 while the team still
// searches, so the run does not tell Fig. 5's story.
TEST(NarrativeRun, BcslaSim1SummarySaysRobotFourFailedInTheSearch) {
  TempDir d;
  const Proc p = run_hunt("run " + world("bcsla_sim1.yaml") + " --reproducible -q --out " +
                          (d / "o").string());
  ASSERT_EQ(p.status, 0) << p.out;
  const nlohmann::json n = summary_of(d / "o").at("narrative");
  EXPECT_EQ(n.at("name"), "bcsla-sim1");
  EXPECT_EQ(n.at("happened"), 0);
  EXPECT_TRUE(n.at("happened").is_number_integer());
  EXPECT_NE(n.at("why").get<std::string>().find(
                "robot 4 fails at step 420 while robots 1, 2 and 3 in search"),
            std::string::npos)
      << n;
  EXPECT_NEAR(n.at("capture_robot_max_distance").get<double>(), 1.10,
              0.01);  // captured, robot 4 left out
  EXPECT_TRUE(n.at("evader_obstacle_clearance").is_number());
  // world.yaml names it too, so `hunt run DIR/world.yaml` judges the same story.
  EXPECT_NE(slurp(d / "o/world.yaml").find("\nnarrative: bcsla-sim1\n"), std::string::npos);
}

TEST(NarrativeRun, LilcsSim1SummarySaysItHappened) {
  TempDir d;
  const Proc p = run_hunt("run " + world("lilcs_sim1.yaml") + " --reproducible -q --out " +
                          (d / "o").string());
  ASSERT_EQ(p.status, 0) << p.out;
  const nlohmann::json n = summary_of(d / "o").at("narrative");
  EXPECT_EQ(n.at("happened"), 1);
  EXPECT_NE(n.at("why").get<std::string>().find("captured at step 86"), std::string::npos) << n;
  // A world naming none has no narrative object.
  const Proc g = run_hunt("run " + world("greedy_arena.yaml") +
                          " --reproducible -q --set max_steps=20 --out " + (d / "g").string());
  ASSERT_EQ(g.status, 0) << g.out;
  EXPECT_FALSE(summary_of(d / "g").contains("narrative"));
}

// The narrated shipped worlds name their narrative, and each fits.
TEST(NarrativeRun, NarratedShippedWorldsNameTheirNarrative) {
  const std::vector<std::pair<std::string, std::string>> worlds = {
      {"bcsla_sim1.yaml", "bcsla-sim1"}, {"lilcs_sim1.yaml", "lilcs-sim1"},
      {"lilcs_sim2.yaml", "lilcs-sim2"}, {"lilcs_sim3.yaml", "lilcs-sim3"},
      {"ddr_decrease.yaml", "ddr-sim1"}, {"ddr_increase.yaml", "ddr-sim2"}};
  for (const auto& [file, name] : worlds) {
    const hunt::WorldSpec w = hunt::load_world_for_run(world(file), {}, "", std::nullopt);
    EXPECT_EQ(w.narrative, name) << file;
    EXPECT_FALSE(narrative_error(w)) << file;
  }
}
