// randomize: free conditions drawn per episode from the seed. Draws reproduce per seed,
// depend only on the seed and the concrete key (so every strategy and grid point at one seed
// gets the same ones), land in the world exactly as recorded, and every malformed entry is an
// InputError at its place in the file.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "hunt/randomize.h"
#include "hunt/rng.h"
#include "hunt/sweep_spec.h"
#include "hunt/world_loader.h"
#include "io/world_writer.h"
#include "strategies/catalog.h"

using namespace hunt;

namespace {

// Lines 1-17 are fixed; `extra` starts at line 18.
std::string world_text(const std::string& extra) {
  return "name: r\n"                                    // 1
         "seed: 3\n"                                    // 2
         "max_steps: 50\n"                              // 3
         "bounds: [-5, -5, 5, 5]\n"                     // 4
         "obstacles:\n"                                 // 5
         "  - circle: {center: [0, 3], radius: 0.5}\n"  // 6
         "robots:\n"                                    // 7
         "  - {id: 1, pose: [-2, 0, 0]}\n"              // 8
         "  - {id: 2, pose: [-2, 1, 90]}\n"             // 9
         "  - {id: 3, pose: [-2, -1, 270]}\n"           // 10
         "evader:\n"                                    // 11
         "  pose: [2, 0, 180]\n"                        // 12
         "  strategy: safety-motion\n"                  // 13
         "team:\n"                                      // 14
         "  strategy: bcsla\n"                          // 15
         "  params: {tau_deg: 10}\n"                    // 16
         "description: randomize test world\n"          // 17
         + extra;
}

const std::string kDraws =
    "randomize:\n"                                 // 18
    "  evader.pose[2]: {uniform: [0, 360]}\n"      // 19
    "  robots[*].pose: {jitter: [0.1, 0, 10]}\n";  // 20

WorldTemplate tmpl(const std::string& extra, const std::vector<std::string>& sets = {},
                   const std::vector<RandomizeEntry>& more = {}) {
  return WorldTemplate::from_text(world_text(extra), "w.yaml", sets, strategy_catalog(), more);
}

const DrawnValue* find(const WorldSpec& w, const std::string& key) {
  for (const auto& v : w.drawn)
    if (v.key == key) return &v;
  return nullptr;
}

// The InputError of `f`, or a failure.
template <class F>
InputError error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, 0, "", "");
}

void expect_error(const InputError& e, const std::string& file, int line, int col,
                  const std::string& key, const std::string& problem_part) {
  EXPECT_EQ(e.file(), file) << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.column(), col) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_NE(e.problem().find(problem_part), std::string::npos) << e.what();
}

const std::string kWorld = std::string(HUNT_SOURCE_DIR) + "/worlds/greedy_arena.yaml";

// A world-file entry's error (the entry's line is 19).
InputError world_error(const std::string& entry, const std::vector<std::string>& sets = {}) {
  return error_of([&] { (void)tmpl("randomize:\n" + entry, sets); });
}

// A sweep-file entry's error (the entry's line is 4).
InputError sweep_error(const std::string& entry, const std::string& grid = "") {
  const std::string text =
      "name: t\nworld: " + kWorld + "\nrandomize:\n" + entry + grid + "seeds: [1]\n";
  return error_of([&] { (void)load_sweep_text(text, "s.yaml", "."); });
}

}  // namespace

TEST(Randomize, DrawsReproducePerSeed) {
  const WorldTemplate t = tmpl(kDraws);
  ASSERT_TRUE(t.randomized());
  const WorldSpec a = t.draw(7), b = t.draw(7);
  ASSERT_EQ(a.drawn.size(), 7u);  // evader heading, then x and heading of three robots
  for (size_t i = 0; i < a.drawn.size(); ++i) {
    EXPECT_EQ(a.drawn[i].key, b.drawn[i].key);
    EXPECT_EQ(a.drawn[i].value, b.drawn[i].value) << a.drawn[i].key;
  }
  EXPECT_EQ(a.evader.pose.heading, b.evader.pose.heading);
  EXPECT_EQ(a.seed, 7u);
  EXPECT_TRUE(a.randomize.empty());          // drawn
  EXPECT_EQ(t.base().randomize.size(), 2u);  // still to draw
  EXPECT_TRUE(t.base().drawn.empty());
}

TEST(Randomize, DrawsDifferAcrossSeeds) {
  const WorldTemplate t = tmpl(kDraws);
  std::set<double> headings;
  for (uint64_t seed = 1; seed <= 20; ++seed)
    headings.insert(find(t.draw(seed), "evader.pose[2]")->value);
  EXPECT_EQ(headings.size(), 20u);
}

// The draws at one seed are the same whatever else differs between the worlds (the team
// strategy, a grid value, other entries): what makes comparisons paired.
TEST(Randomize, DrawsDependOnlyOnSeedAndKey) {
  const WorldTemplate bcsla = tmpl(kDraws);
  const WorldTemplate dsla = tmpl(kDraws, {"team.strategy=dsla", "evader.pose[0]=3"});
  const WorldTemplate alone = tmpl("randomize:\n  evader.pose[2]: {uniform: [0, 360]}\n");
  for (uint64_t seed : {1u, 2u, 99u}) {
    const WorldSpec a = bcsla.draw(seed), b = dsla.draw(seed), c = alone.draw(seed);
    ASSERT_EQ(a.drawn.size(), b.drawn.size());
    for (size_t i = 0; i < a.drawn.size(); ++i)
      EXPECT_EQ(a.drawn[i].value, b.drawn[i].value) << a.drawn[i].key;
    EXPECT_EQ(find(a, "evader.pose[2]")->value, find(c, "evader.pose[2]")->value);
    EXPECT_EQ(a.evader.pose.heading, b.evader.pose.heading);
    EXPECT_EQ(b.evader.pose.p.x(), 3.0);  // the grid value stays
    EXPECT_EQ(b.team.name, "dsla");
  }
}

// Draw streams are apart from every stream the simulation uses.
TEST(Randomize, StreamsAreNotTheSimulations) {
  for (const std::string key : {"evader.pose[2]", "robots[0].pose[2]", "team.params.r_s"}) {
    const uint64_t s = randomize_stream(key);
    EXPECT_EQ(s >> 56, 0x52u) << key;
    EXPECT_NE(s >> 56, kEvaderStream >> 56);
    EXPECT_NE(s >> 56, kNoiseStreamBase >> 56);
    EXPECT_GT(s, static_cast<uint64_t>(INT32_MAX));  // no robot id
  }
  EXPECT_NE(randomize_stream("robots[0].pose[2]"), randomize_stream("robots[1].pose[2]"));
}

// What is recorded is what the world holds: headings in degrees read to the exact radians,
// a jitter is the base plus an offset within the half-width, zero half-widths draw nothing.
TEST(Randomize, RecordedValuesAreTheWorldsValues) {
  const WorldTemplate t = tmpl(kDraws);
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    const WorldSpec w = t.draw(seed);
    const DrawnValue* h = find(w, "evader.pose[2]");
    ASSERT_TRUE(h);
    EXPECT_GE(h->value, 0.0);
    EXPECT_LT(h->value, 360.0);
    EXPECT_EQ(deg2rad(h->value), w.evader.pose.heading);
    const double base_x[3] = {-2, -2, -2}, base_h[3] = {0, 90, 270}, base_y[3] = {0, 1, -1};
    for (int i = 0; i < 3; ++i) {
      const std::string k = "robots[" + std::to_string(i) + "].pose";
      const DrawnValue* x = find(w, k + "[0]");
      const DrawnValue* hd = find(w, k + "[2]");
      ASSERT_TRUE(x && hd) << k;
      EXPECT_EQ(find(w, k + "[1]"), nullptr);  // half-width 0
      EXPECT_EQ(x->value, w.robots[i].pose.p.x());
      EXPECT_EQ(w.robots[i].pose.p.y(), base_y[i]);
      EXPECT_LE(std::abs(x->value - base_x[i]), 0.1);
      EXPECT_LE(std::abs(hd->value - base_h[i]), 10.0);
      EXPECT_EQ(deg2rad(hd->value), w.robots[i].pose.heading);
    }
  }
}

// A draw is the world the file makes with the drawn values set (--set KEY=VALUE): whether
// the draw touches the obstacles (they are read again) or not (a draw takes the template's).
TEST(Randomize, ADrawIsTheWorldOfItsValuesSet) {
  for (const std::string& extra :
       {std::string(kDraws),
        std::string(kDraws) + "  obstacles[0].circle.radius: {uniform: [0.2, 0.6]}\n",
        std::string("randomize:\n  obstacles[0].circle.center: {jitter: [0.5, 0.5]}\n")}) {
    const WorldTemplate t = tmpl(extra);
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      WorldSpec w = t.draw(seed);
      std::vector<std::string> sets;
      for (const auto& v : w.drawn) sets.push_back(v.key + "=" + v.text);
      WorldSpec fresh = load_world_text(world_text(""), "w.yaml", sets, strategy_catalog());
      fresh.seed = seed;
      fresh.drawn = w.drawn;
      w.source = fresh.source;
      EXPECT_EQ(w, fresh) << extra << " seed " << seed;
    }
  }
  const WorldSpec moved =
      tmpl("randomize:\n  obstacles[0].circle.center: {jitter: [0.5, 0.5]}\n").draw(4);
  EXPECT_NE(moved.obstacles[0].center, Vec2(0, 3));
}

// Templates made from one parsed file (a sweep's grid points) are those made from the text
// each time: their worlds and draws, with overrides the draws write into (a jitter at an
// overridden value, a list replaced and walked by [*]) or beside; and a draw changes
// neither the template nor the next draw.
TEST(Randomize, TemplatesOfOneParsedFileAreThoseOfTheText) {
  const std::string text = world_text(kDraws);
  const WorldSource src = WorldSource::from_text(text, "w.yaml");
  const std::vector<std::vector<std::string>> points = {
      {},
      {"evader.pose[0]=3"},
      {"robots[0].pose=[-3, 0.5, 10]", "team.params.tau_deg=20"},
      {"robots=[{id: 1, pose: [-2, 0, 0]}, {id: 7, pose: [-3, 2, 45]}, {id: 4, pose: [-3, -2, "
       "0]}]"},
      {"obstacles[0].circle.radius=0.3", "evader.pose[1]=0.5"}};
  for (const auto& sets : points) {
    const WorldTemplate shared = WorldTemplate::from_source(src, sets, strategy_catalog());
    const WorldTemplate own = WorldTemplate::from_text(text, "w.yaml", sets, strategy_catalog());
    const WorldSpec before = shared.base();
    EXPECT_EQ(shared.base(), own.base()) << sets.size();
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      const WorldSpec a = shared.draw(seed);
      EXPECT_EQ(a, own.draw(seed)) << seed;
      EXPECT_EQ(a, shared.draw(seed)) << seed;
      // The world of the overrides and then the drawn values set.
      std::vector<std::string> all = sets;
      for (const auto& v : a.drawn) all.push_back(v.key + "=" + v.text);
      WorldSpec set = load_world_text(world_text(""), "w.yaml", all, strategy_catalog());
      set.seed = seed;
      set.drawn = a.drawn;
      EXPECT_EQ(a, set) << seed;
    }
    EXPECT_EQ(shared.base(), before);
  }
  // An error in an override is where it is either way.
  try {
    (void)WorldTemplate::from_source(src, {"evader.pose[7]=1"}, strategy_catalog());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    expect_error(e, "--set evader.pose[7]=1", 1, 12, "evader.pose[7]", "index past the end");
  }
}

TEST(Randomize, NormalAndChoice) {
  const WorldTemplate t = tmpl(
      "randomize:\n  team.params.tau_deg: {normal: [10, 2]}\n  evader.strategy: {choice: "
      "[safety-motion, random, static]}\n");
  std::set<std::string> strategies;
  double sum = 0;
  const int n = 400;
  for (int seed = 1; seed <= n; ++seed) {
    const WorldSpec w = t.draw(seed);
    sum += w.team.params.at("tau_deg");
    EXPECT_EQ(w.team.params.at("tau_deg"), find(w, "team.params.tau_deg")->value);
    const DrawnValue* c = find(w, "evader.strategy");
    ASSERT_TRUE(c);
    EXPECT_FALSE(c->numeric);
    EXPECT_EQ(c->text, w.evader_strategy.name);
    strategies.insert(c->text);
  }
  EXPECT_NEAR(sum / n, 10.0, 0.5);  // 4 standard errors
  EXPECT_EQ(strategies.size(), 3u);
}

// A draw may write a key the world file leaves to its default.
TEST(Randomize, DrawsKeysTheFileDoesNotWrite) {
  const WorldTemplate t = tmpl(
      "randomize:\n  evader.params.L_safe: {uniform: [0.3, 0.5]}\n  robot_defaults.sensing_range: "
      "{uniform: [2, 4]}\n");
  const WorldSpec w = t.draw(4);
  EXPECT_EQ(w.evader_strategy.params.at("L_safe"), find(w, "evader.params.L_safe")->value);
  EXPECT_EQ(w.robots[1].sensing_range, find(w, "robot_defaults.sensing_range")->value);
  EXPECT_EQ(t.base().robots[1].sensing_range, 3.0);
}

// Drawing never changes the tree it draws from: a draw's values do not leak into the next.
TEST(Randomize, DrawsDoNotLeakIntoEachOther) {
  const WorldTemplate t = tmpl(
      "randomize:\n  evader.params.L_safe: {uniform: [0.3, 0.5]}\n  robots[0].pose: {jitter: [0.1, "
      "0.1, 5]}\n");
  const WorldSpec first = t.draw(1);
  (void)t.draw(2);
  const WorldSpec again = t.draw(1);
  EXPECT_EQ(first.robots[0].pose.p, again.robots[0].pose.p);
  EXPECT_EQ(first.evader_strategy.params, again.evader_strategy.params);
  EXPECT_EQ(t.base().robots[0].pose.p.x(), -2.0);
}

// A sweep's entry with the same key replaces the world's; the world's others stay.
TEST(Randomize, SweepEntryReplacesTheWorldsEntry) {
  const SweepSpec s =
      load_sweep_text("name: t\nworld: " + kWorld +
                          "\nrandomize:\n  evader.pose[2]: {uniform: [10, 20]}\nseeds: [1]\n",
                      "s.yaml", ".");
  const WorldTemplate t = tmpl(kDraws, {}, s.randomize);
  ASSERT_EQ(t.entries().size(), 2u);
  EXPECT_EQ(t.entries()[0].key, "robots[*].pose");
  EXPECT_EQ(t.entries()[1].source, "s.yaml");
  const double h = find(t.draw(5), "evader.pose[2]")->value;
  EXPECT_GE(h, 10.0);
  EXPECT_LT(h, 20.0);
}

// A drawn world written out (what `hunt run` puts in world.yaml) has no randomize block and
// loads back to the same world, headings to the bit; the undrawn world keeps its block.
TEST(Randomize, WrittenWorldsRoundTrip) {
  const WorldTemplate t = tmpl(kDraws);
  const std::string undrawn = world_to_yaml(t.base(), &strategy_catalog());
  EXPECT_NE(undrawn.find("\nrandomize:"), std::string::npos);
  EXPECT_EQ(load_world_text(undrawn, "u", {}, strategy_catalog()).randomize.size(), 2u);
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const WorldSpec w = t.draw(seed);
    const std::string text = world_to_yaml(w, &strategy_catalog());
    EXPECT_EQ(text.find("\nrandomize:"), std::string::npos);
    const WorldSpec back = load_world_text(text, "d", {}, strategy_catalog());
    EXPECT_EQ(back.seed, seed);
    EXPECT_EQ(back.evader.pose.heading, w.evader.pose.heading) << seed;
    for (size_t i = 0; i < w.robots.size(); ++i) {
      EXPECT_EQ(back.robots[i].pose.heading, w.robots[i].pose.heading) << seed;
      EXPECT_EQ(back.robots[i].pose.p, w.robots[i].pose.p) << seed;
    }
  }
}

// An invalid drawn world is reported at the entry that drew it, with the seed and the
// reason; the seeds whose draws are fine still draw.
TEST(Randomize, InvalidDrawnWorldNamesTheSeed) {
  // Robot 1 at x = -2 jittered by up to 3.5: outside the bounds (disc inside [-5, 5]) for
  // about a quarter of the seeds.
  const WorldTemplate t = tmpl("randomize:\n  robots[0].pose: {jitter: [3.5, 0, 0]}\n");
  int bad = 0, good = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    try {
      (void)t.draw(seed);
      ++good;
    } catch (const InputError& e) {
      ++bad;
      expect_error(
          e, "w.yaml", 19, 3, "randomize.robots[0].pose",
          "with seed " + std::to_string(seed) +
              " the drawn world is invalid: robots[0].pose: robot 1 is outside the bounds");
    }
  }
  EXPECT_GT(bad, 0);
  EXPECT_GT(good, 0);
}

TEST(Randomize, InvalidDrawnValueNamesTheSeed) {
  const WorldTemplate t = tmpl("randomize:\n  robots[1].radius: {normal: [0.2, 0.5]}\n");
  bool found = false;
  for (uint64_t seed = 1; seed <= 40 && !found; ++seed) {
    try {
      (void)t.draw(seed);
    } catch (const InputError& e) {
      found = true;
      expect_error(e, "w.yaml", 19, 3, "randomize.robots[1].radius",
                   "with seed " + std::to_string(seed));
    }
  }
  EXPECT_TRUE(found);
}

// --- bad entries, one per rule: each at its place in the file ---------------------------

TEST(RandomizeErrors, UnknownKeyPath) {
  expect_error(world_error("  evader.pse[2]: {uniform: [0, 1]}\n"), "w.yaml", 19, 3,
               "randomize.evader.pse[2]",
               "unknown key path: the world has no 'evader.pse', did you mean 'evader.pose'?");
}

// Found by loading the drawn world, like any misspelt key (with a suggestion).
TEST(RandomizeErrors, UnknownKey) {
  const WorldTemplate t = tmpl("randomize:\n  evader.radus: {uniform: [0.1, 0.2]}\n");
  expect_error(error_of([&] { (void)t.draw(1); }), "w.yaml", 19, 3, "randomize.evader.radus",
               "with seed 1 the drawn world is invalid: evader.radus: unknown key 'radus', did you "
               "mean 'radius'?");
}

TEST(RandomizeErrors, BadKeyPathSyntax) {
  expect_error(world_error("  evader.pose[x]: {uniform: [0, 1]}\n"), "w.yaml", 19, 15,
               "randomize.evader.pose[x]", "expected a list index");
}

TEST(RandomizeErrors, WildcardOverANonList) {
  expect_error(world_error("  evader[*].pose: {uniform: [0, 1]}\n"), "w.yaml", 19, 3,
               "randomize.evader[*].pose", "[*] needs a list, and 'evader' is a map");
}

TEST(RandomizeErrors, UnknownDistribution) {
  expect_error(world_error("  evader.pose[2]: {unifrom: [0, 1]}\n"), "w.yaml", 19, 20,
               "randomize.evader.pose[2]",
               "unknown distribution 'unifrom', did you mean 'uniform'?");
}

TEST(RandomizeErrors, NotOneDistribution) {
  expect_error(world_error("  evader.pose[2]: {uniform: [0, 1], normal: [0, 1]}\n"), "w.yaml", 19,
               19, "randomize.evader.pose[2]", "expected one distribution");
  expect_error(world_error("  evader.pose[2]: 90\n"), "w.yaml", 19, 19, "randomize.evader.pose[2]",
               "expected one distribution");
}

TEST(RandomizeErrors, WrongArity) {
  expect_error(world_error("  evader.pose[2]: {uniform: [0]}\n"), "w.yaml", 19, 29,
               "randomize.evader.pose[2].uniform",
               "expected 2 numbers [lo, hi], got a list of 1 item");
  expect_error(world_error("  evader.pose[2]: {normal: [0, 1, 2]}\n"), "w.yaml", 19, 28,
               "randomize.evader.pose[2].normal", "expected 2 numbers [mean, sigma]");
  expect_error(world_error("  evader.strategy: {choice: []}\n"), "w.yaml", 19, 29,
               "randomize.evader.strategy.choice", "expected a non-empty list");
}

TEST(RandomizeErrors, LoAboveHi) {
  expect_error(world_error("  evader.pose[2]: {uniform: [360, 0]}\n"), "w.yaml", 19, 29,
               "randomize.evader.pose[2].uniform", "lo must be <= hi, got [360, 0]");
}

TEST(RandomizeErrors, NonFiniteNumber) {
  expect_error(world_error("  evader.pose[2]: {uniform: [0, .inf]}\n"), "w.yaml", 19, 33,
               "randomize.evader.pose[2].uniform", "non-finite number '.inf'");
  expect_error(world_error("  evader.pose[2]: {normal: [.nan, 1]}\n"), "w.yaml", 19, 29,
               "randomize.evader.pose[2].normal", "non-finite number '.nan'");
}

TEST(RandomizeErrors, NotANumber) {
  expect_error(world_error("  evader.pose[2]: {uniform: [0, \"360\"]}\n"), "w.yaml", 19, 33,
               "randomize.evader.pose[2].uniform", "expected a number, got the string '360'");
}

TEST(RandomizeErrors, NegativeSigma) {
  expect_error(world_error("  evader.pose[2]: {normal: [180, -5]}\n"), "w.yaml", 19, 34,
               "randomize.evader.pose[2].normal", "sigma must be >= 0, got -5");
}

TEST(RandomizeErrors, NegativeJitter) {
  expect_error(world_error("  robots[*].pose: {jitter: [0.1, -0.1, 0]}\n"), "w.yaml", 19, 34,
               "randomize.robots[*].pose.jitter", "half-widths must be >= 0, got -0.1");
}

TEST(RandomizeErrors, JitterArityDiffersFromTheValue) {
  expect_error(world_error("  robots[*].pose: {jitter: [0.1, 0.1]}\n"), "w.yaml", 19, 3,
               "randomize.robots[*].pose",
               "jitter has 2 half-widths but robots[0].pose has 3 values");
  expect_error(world_error("  robots[0].pose: {jitter: 0.1}\n"), "w.yaml", 19, 3,
               "randomize.robots[0].pose",
               "robots[0].pose has 3 values: give one half-width per value");
}

TEST(RandomizeErrors, JitterNeedsAValue) {
  expect_error(world_error("  robots[0].fail_at: {jitter: 5}\n"), "w.yaml", 19, 3,
               "randomize.robots[0].fail_at",
               "a jitter adds to the value at robots[0].fail_at, which the world does not set");
  expect_error(world_error("  team.strategy: {jitter: 1}\n"), "w.yaml", 19, 3,
               "randomize.team.strategy", "a jitter adds to numbers, and team.strategy is 'bcsla'");
}

TEST(RandomizeErrors, OverlappingEntries) {
  expect_error(
      world_error(
          "  robots[*].pose: {jitter: [0, 0, 1]}\n  robots[1].pose[2]: {uniform: [0, 1]}\n"),
      "w.yaml", 20, 3, "randomize.robots[1].pose[2]", "overlaps the entry 'robots[*].pose' (19:3)");
  expect_error(
      world_error("  evader.pose[2]: {uniform: [0, 1]}\n  evader.pose[2]: {uniform: [0, 2]}\n"),
      "w.yaml", 20, 3, "randomize.evader.pose[2]", "duplicate key (19:3)");
}

TEST(RandomizeErrors, SetCannotWriteRandomize) {
  expect_error(error_of([] { (void)tmpl(kDraws, {"randomize.evader.pose[0]={uniform: [0, 1]}"}); }),
               "--set randomize.evader.pose[0]={uniform: [0, 1]}", 1, 1, "randomize.evader.pose[0]",
               "randomize entries cannot be set with --set");
}

// An override of a drawn key would be replaced silently: an error at the override (a jitter
// adds to it, so that is fine).
TEST(RandomizeErrors, OverrideOfADrawnKey) {
  expect_error(error_of([] { (void)tmpl(kDraws, {"evader.pose[2]=90"}); }),
               "--set evader.pose[2]=90", 1, 12, "evader.pose[2]",
               "is drawn by randomize entry 'evader.pose[2]' (w.yaml:19:3)");
  EXPECT_NO_THROW((void)tmpl(kDraws, {"robots[0].pose=[-1, 0, 0]"}));
}

TEST(RandomizeErrors, SweepEntryOverlapsTheWorldsEntry) {
  const SweepSpec s =
      load_sweep_text("name: t\nworld: " + kWorld +
                          "\nrandomize:\n  robots[1].pose[2]: {uniform: [0, 1]}\nseeds: [1]\n",
                      "s.yaml", ".");
  expect_error(error_of([&] { (void)tmpl(kDraws, {}, s.randomize); }), "s.yaml", 4, 3,
               "randomize.robots[1].pose[2]",
               "overlaps the world's randomize entry 'robots[*].pose' (w.yaml:20:3)");
}

TEST(RandomizeErrors, SweepKeyAlsoSweptInGrid) {
  expect_error(
      sweep_error("  evader.pose[2]: {uniform: [0, 360]}\n", "grid:\n  evader.pose[2]: [0, 90]\n"),
      "s.yaml", 4, 3, "randomize.evader.pose[2]", "also swept in grid (6:3)");
}

TEST(RandomizeErrors, SweepKeyAlsoSweptInZip) {
  expect_error(sweep_error("  robots[*].pose: {jitter: [0, 0, 5]}\n",
                           "zip:\n  robots[0].pose: [[0, 0, 0]]\n"),
               "s.yaml", 4, 3, "randomize.robots[*].pose", "also swept in zip (6:3)");
}

TEST(RandomizeErrors, SweepDrawWouldReplaceASweptKey) {
  expect_error(sweep_error("  evader.pose: {choice: [[1, 0, 0], [2, 0, 0]]}\n",
                           "grid:\n  evader.pose[0]: [3, 5]\n"),
               "s.yaml", 4, 3, "randomize.evader.pose",
               "would replace the swept key grid.evader.pose[0]");
  // A jitter of a key holding a swept one adds to the swept value.
  EXPECT_NO_THROW((void)load_sweep_text("name: t\nworld: " + kWorld +
                                            "\nrandomize:\n  evader.pose: {jitter: [0, 0, 5]}\n"
                                            "grid:\n  evader.pose[0]: [3, 5]\nseeds: [1]\n",
                                        "s.yaml", "."));
}

TEST(RandomizeErrors, SweepBlockNotAMap) {
  expect_error(error_of([] {
                 (void)load_sweep_text(
                     "name: t\nworld: " + kWorld + "\nrandomize: [a]\nseeds: [1]\n", "s.yaml", ".");
               }),
               "s.yaml", 3, 12, "randomize", "expected a map of key path -> distribution");
}
