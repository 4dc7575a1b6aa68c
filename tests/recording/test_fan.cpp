// fan.csv: the evader's candidate directions (the fan overlay), written beside trace.csv and
// read back step by step (recording/fan_writer.h, recording/fan_reader.h), so the viewer and
// `hunt render` draw the fan as live frames draw it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "hunt/errors.h"
#include "hunt/geometry.h"
#include "recording/fan_reader.h"
#include "recording/fan_writer.h"
#include "recording/trace_reader.h"
#include "test_helpers.h"

using namespace hunt;
using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

void record(FanWriter& w, int tick, std::vector<double> directions) {
  WorldSpec spec;
  SimState state;
  state.tick = tick;
  EvaderDecision e;
  e.directions = std::move(directions);
  TickRecord t;
  t.evader = &e;
  w.record(spec, state, t);
}

// The papers' fan: Q candidates 360/Q degrees apart from the heading, the blocked ones left out.
std::vector<double> fan(double heading_deg, int q, std::vector<int> blocked = {}) {
  std::vector<double> out;
  for (int i = 0; i < q; ++i)
    if (std::find(blocked.begin(), blocked.end(), i) == blocked.end())
      out.push_back(wrap_pi(deg2rad(heading_deg + 360.0 * i / q)));
  return out;
}

}  // namespace

TEST(Fan, TextIsCentidegreesWithEvenRunsFolded) {
  EXPECT_EQ(fan_text({}), "");
  EXPECT_EQ(fan_text({5}), "5");
  EXPECT_EQ(fan_text({5, 7}), "5 7");
  EXPECT_EQ(fan_text({0, 1500, 3000, 4500, 100, -2}), "0:1500:4 100 -2");
  EXPECT_EQ(fan_text({-300, -200, -100, 9000}), "-300:100:3 9000");
  // 24 candidates from a heading of 12.34°: two runs, split where the angle wraps at ±180°.
  const std::vector<int> c = fan_centidegrees(fan(12.34, 24));
  EXPECT_EQ(fan_text(c), "1234:1500:12 -16766:1500:12");
  EXPECT_EQ(parse_fan_text(fan_text(c), "x: "), c);
  // Any finite angle (a Python evader's) is wrapped to (-180°, 180°] first.
  EXPECT_EQ(fan_centidegrees({deg2rad(370.0), deg2rad(-190.0)}), (std::vector<int>{1000, 17000}));
  // What live frames draw is what the reader gives back: to 0.01°.
  for (double d : fan(33.3333, 24, {3, 4, 5}))
    EXPECT_NEAR(fan_as_recorded({d})[0], d, deg2rad(0.005) + 1e-12);
}

TEST(Fan, RoundTripStepByStep) {
  TempDir d;
  const fs::path file = d / "fan.csv";
  ByteBudget budget(1 << 20, d.path().string(), "test");
  const OutputDir dir = OutputDir::open(d.path(), false);
  FanWriter w(dir, &budget);
  record(w, 0, {});  // no directions yet: no file
  EXPECT_FALSE(fs::exists(file));
  const std::vector<double> a = fan(10.0, 24, {0, 1, 2, 23}), b = {0.5, -3.0};
  record(w, 2, a);
  record(w, 3, {});  // boxed in: no row, an empty fan
  record(w, 4, b);
  w.finish();
  w.commit();
  ASSERT_TRUE(fs::exists(file));
  EXPECT_EQ(budget.used(), fs::file_size(file));  // every byte charged
  EXPECT_EQ(slurp(file), "step,directions\n2,5500:1500:9 -17000:1500:11\n4,2865 -17189\n");

  FanReader r(file.string());
  ASSERT_TRUE(r.present());
  SceneFrame f;
  for (int step : {1, 2, 3, 4, 5}) {
    f.step = step;
    r.fill(f);
    const std::vector<double> want = step == 2   ? fan_as_recorded(a)
                                     : step == 4 ? fan_as_recorded(b)
                                                 : std::vector<double>{};
    EXPECT_EQ(f.evader_directions, want) << "step " << step;
  }
  // A run without directions takes an earlier run's file away.
  FanWriter none(dir, nullptr);
  none.finish();
  none.commit();
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(FanReader(file.string()).present());
}

TEST(Fan, MalformedRowsAreRefusedNamingTheLine) {
  TempDir d;
  const std::string header = "step,directions\n";
  const std::pair<const char*, const char*> bad[] = {
      {"1,5\n1,6\n", ":3: step 1 comes after step 1"},
      {"x,5\n", ":2: step: 'x' is not a step number"},
      {"-1,5\n", ":2: step: '-1' is not a step number"},
      {"1,5,6\n", ":2: expected 2 fields"},
      {"1\n", ":2: expected 2 fields"},
      {"1,5.5\n", ":2: directions: '5.5' is not a whole number"},
      {"1,5  6\n", ":2: directions: '' is not a whole number"},
      {"1,18001\n", ":2: directions: '18001' leaves [-18000, 18000]"},
      {"1,0:100:182\n", ":2: directions: '0:100:182' leaves [-18000, 18000]"},
      {"1,0:100:0\n", ":2: directions: '0:100:0' is not A:D:N"},
      {"1,0:100\n", ":2: directions: '0:100' is not A:D:N"},
      {"1,0:0:100001\n", ":2: directions: '0:0:100001' makes more than 100000"},
  };
  for (const auto& [rows, message] : bad) {
    spit(d / "fan.csv", header + rows);
    FanReader r((d / "fan.csv").string());
    SceneFrame f;
    f.step = 1000;
    try {
      r.fill(f);
      ADD_FAILURE() << "accepted: " << rows;
    } catch (const TraceError& e) {
      EXPECT_NE(std::string(e.what()).find("fan.csv" + std::string(message)), std::string::npos)
          << e.what();
    }
  }
  spit(d / "fan.csv", "step,dirs\n");
  EXPECT_THROW(FanReader((d / "fan.csv").string()), TraceError);
}
