// summary.json's numbers (engine/summary.cpp): every double in its shortest round-trip text, the
// strategy parameters in their declared kinds (booleans true/false, integers whole), in
// nlohmann's layout otherwise.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

#include "test_helpers.h"
#include "hunt/hunt.h"
#include "engine/run_episode.h"
#include "engine/summary.h"

using namespace hunt;

namespace {

uint64_t bits(double v) {
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A result with awkward numbers in every kind of field summary.json has.
EpisodeResult awkward_result() {
  EpisodeResult r;
  r.outcome = Outcome::Captured;
  r.steps = 12;
  r.capture_step = 12;
  r.robots = 4;
  r.min_clearance = 0.1 + 0.2;
  r.wall_seconds = 2.0;
  r.teleports.push_back({3, Vec2(0.2, -0.0), 5});
  SummaryBlock b;
  b.name = "bcsla";
  b.values = {{"ratio", 0.2, false, false},
              {"tiny", 5e-324, false, false},
              {"count", 7, true, false},
              {"never", 0, false, true},
              {"whole", 3.0, false, false}};
  r.block = b;
  return r;
}

TEST(SummaryNumbers, DoublesAreShortestAndReadBackExactly) {
  const WorldSpec spec = load_world(hunt_test::world("bcsla_sim1.yaml"), {"dt=0.2"});
  const EpisodeResult r = awkward_result();
  const std::string text = summary_json(spec, r, true);
  EXPECT_TRUE(has(text, "\n  \"min_clearance\": 0.30000000000000004,\n")) << text;
  EXPECT_TRUE(has(text, "\n  \"wall_seconds\": 2,\n")) << text;
  EXPECT_TRUE(has(text, "\n  \"dt\": 0.2,\n")) << text;
  EXPECT_TRUE(has(text, "\n      \"target\": [\n        0.2,\n        0\n      ],\n")) << text;
  EXPECT_TRUE(
      has(text,
          "\n    \"ratio\": 0.2,\n    \"tiny\": 5e-324,\n    \"count\": 7,\n    \"never\": null,\n"
          "    \"whole\": 3\n  },\n"))
      << text;
  EXPECT_FALSE(has(text, "0.20000000000000001")) << text;  // no 17-digit tails, no 2.0
  EXPECT_FALSE(has(text, ".0,")) << text;
  EXPECT_FALSE(has(text, ".0\n")) << text;
  // JSON that reads back to the same doubles.
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(bits(j.at("min_clearance").get<double>()), bits(0.1 + 0.2));
  EXPECT_EQ(bits(j.at("bcsla").at("tiny").get<double>()), bits(5e-324));
  EXPECT_EQ(j.at("dt").get<double>(), spec.dt);
  EXPECT_TRUE(j.at("bcsla").at("count").is_number_integer());
  EXPECT_TRUE(j.at("bcsla").at("never").is_null());
  EXPECT_EQ(j.at("failed_robots"), nlohmann::json::array());
  EXPECT_TRUE(has(text, "\n  \"failed_robots\": [],\n")) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(SummaryNumbers, ParametersInTheirDeclaredKinds) {
  const WorldSpec spec = load_world(hunt_test::world("bcsla_sim1.yaml"), {"team.params.r_s=2.2"});
  const std::string text = summary_json(spec, awkward_result(), false);
  EXPECT_TRUE(has(text, "\n    \"catch_exit\": false,\n")) << text;  // a boolean parameter
  EXPECT_TRUE(has(text, "\n    \"n_prediction\": 20,\n")) << text;   // an integer one
  EXPECT_TRUE(has(text, "\n    \"r_s\": 2.2,\n")) << text;
  EXPECT_TRUE(has(text, "\n    \"Q\": 24,\n")) << text;  // the evader's integer
  EXPECT_TRUE(has(text, "\n  \"wall_seconds\": null,\n")) << text;
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_TRUE(j.at("team_params").at("catch_exit").is_boolean());
  const WorldSpec on =
      load_world(hunt_test::world("bcsla_sim1.yaml"), {"team.params.catch_exit=true"});
  EXPECT_TRUE(has(summary_json(on, awkward_result(), false), "\n    \"catch_exit\": true,\n"));
}

// The same layout as nlohmann's dump(2): re-dumped by nlohmann, only the number spellings differ.
TEST(SummaryNumbers, LayoutIsNlohmannsOwn) {
  const WorldSpec spec = load_world(hunt_test::world("lilcs_sim1.yaml"), {"max_steps=40"});
  const EpisodeResult r = run_episode(spec, nullptr);
  const std::string text = summary_json(spec, r, false);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  std::string ours = text, theirs = j.dump(2) + "\n";
  for (std::string* s : {&ours, &theirs}) {  // integral doubles: nlohmann's 2.0 is our 2
    for (size_t at; (at = s->find(".0,")) != std::string::npos;) s->erase(at, 2);
    for (size_t at; (at = s->find(".0\n")) != std::string::npos;) s->erase(at, 2);
  }
  EXPECT_EQ(ours, theirs);
}

}  // namespace
