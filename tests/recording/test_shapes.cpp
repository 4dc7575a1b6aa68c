// shapes.csv: the circles and lines a team strategy drew, written beside trace.csv and read
// back step by step (recording/shapes_writer.h, recording/shapes_reader.h), so the viewer and
// `hunt render` redraw the circles overlay as live frames draw it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hunt/errors.h"
#include "recording/shapes_reader.h"
#include "output/output_dir.h"
#include "recording/shapes_writer.h"
#include "recording/trace_reader.h"
#include "test_helpers.h"

using namespace hunt;
using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

// One tick's record with `team` as the team's decision.
void record(ShapesWriter& w, int tick, const TeamDecision& team) {
  WorldSpec spec;
  SimState state;
  state.tick = tick;
  TickRecord t;
  t.team = &team;
  w.record(spec, state, t);
}

TeamDecision drawn(std::vector<DebugCircle> c, std::vector<DebugLine> l) {
  TeamDecision d;
  d.circles = std::move(c);
  d.lines = std::move(l);
  return d;
}

}  // namespace

TEST(Shapes, RoundTripStepByStep) {
  TempDir d;
  const fs::path file = d / "shapes.csv";
  ByteBudget budget(1 << 20, d.path().string(), "test");
  const OutputDir dir = OutputDir::open(d.path(), false);
  ShapesWriter w(dir, &budget);
  record(w, 0, TeamDecision{});  // nothing drawn yet: no file
  EXPECT_FALSE(fs::exists(file));
  record(w, 3,
         drawn({{Vec2(1.5, -2.0), 0.5, "r_s"}, {Vec2(0.1, 0.2), 2.0, "a, \"quoted\" one"}},
               {{Vec2(0, 0), Vec2(1.0 / 3.0, 4), ""}}));
  record(w, 5, drawn({}, {{Vec2(-1, -1), Vec2(1, 1), "diag"}}));
  w.finish();
  w.commit();
  ASSERT_TRUE(fs::exists(file));
  EXPECT_GT(budget.used(), 0u);
  EXPECT_EQ(budget.used(), fs::file_size(file));  // every byte charged

  ShapesReader r(file.string());
  ASSERT_TRUE(r.present());
  SceneFrame f;
  f.step = 1;  // before any: none
  r.fill(f);
  EXPECT_TRUE(f.circles.empty() && f.lines.empty());
  f.step = 3;
  r.fill(f);
  ASSERT_EQ(f.circles.size(), 2u);
  ASSERT_EQ(f.lines.size(), 1u);
  EXPECT_EQ(f.circles[0].center, Vec2(1.5, -2.0));
  EXPECT_EQ(f.circles[0].radius, 0.5);
  EXPECT_EQ(f.circles[0].label, "r_s");
  EXPECT_EQ(f.circles[1].label, "a, \"quoted\" one");
  EXPECT_EQ(f.lines[0].to.x(), shape_number(1.0 / 3.0));  // twelve digits, as live frames round
  EXPECT_NE(f.lines[0].to.x(), 1.0 / 3.0);
  f.step = 4;
  r.fill(f);
  EXPECT_TRUE(f.circles.empty() && f.lines.empty());
  f.step = 5;
  r.fill(f);
  ASSERT_EQ(f.lines.size(), 1u);
  EXPECT_EQ(f.lines[0].label, "diag");
  f.step = 9;
  r.fill(f);
  EXPECT_TRUE(f.lines.empty());
}

TEST(Shapes, ARunThatDrawsNothingTakesAnEarlierFileAway) {
  TempDir d;
  const fs::path file = d / "shapes.csv";
  spit(file, "step,shape,x,y,radius,x2,y2,label\n1,circle,0,0,1,,,\n");
  const OutputDir dir = OutputDir::open(d.path(), false);
  ShapesWriter w(dir, nullptr);
  record(w, 1, TeamDecision{});
  w.finish();
  w.commit();
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(ShapesReader(file.string()).present());
}

TEST(Shapes, TheBudgetRefusesARowPastIt) {
  TempDir d;
  ByteBudget budget(40, d.path().string(), "--max-bytes");
  const OutputDir dir = OutputDir::open(d.path(), false);
  ShapesWriter w(dir, &budget);
  EXPECT_THROW(
      record(w, 1, drawn({{Vec2(1, 2), 3, "a label long enough to pass forty bytes"}}, {})),
      OutputBudgetError);
}

TEST(Shapes, EveryMalformedRowNamesItsLine) {
  TempDir d;
  const std::string header = "step,shape,x,y,radius,x2,y2,label\n";
  const std::pair<std::string, std::string> bad[] = {
      {"1,circle,0,0,1,,\n", ":2: expected 8 fields"},
      {"1,square,0,0,1,,,\n", ":2: shape: 'square'"},
      {"1,circle,0,0,-1,,,\n", ":2: radius: '-1' is negative"},
      {"1,circle,0,nan,1,,,\n", ":2: y: 'nan' is not a finite number"},
      {"1,circle,0,0,1,2,3,\n", ":2: a circle leaves x2, y2 empty"},
      {"1,line,0,0,1,2,3,\n", ":2: a line leaves radius empty"},
      {"1.5,line,0,0,,2,3,\n", ":2: step: '1.5'"},
      {"2,line,0,0,,2,3,\n1,line,0,0,,2,3,\n", ":3: step 1 comes after step 2"},
      {"1,circle,0,0,1,,,\"open\n", ":2: expected 8 fields"},
  };
  for (const auto& [rows, message] : bad) {
    spit(d / "shapes.csv", header + rows);
    ShapesReader r((d / "shapes.csv").string());
    SceneFrame f;
    f.step = 10;
    try {
      r.fill(f);
      ADD_FAILURE() << "accepted: " << rows;
    } catch (const TraceError& e) {
      EXPECT_NE(std::string(e.what()).find("shapes.csv" + message), std::string::npos) << e.what();
    }
  }
  spit(d / "shapes.csv", "step,x,y\n");
  EXPECT_THROW(ShapesReader((d / "shapes.csv").string()), TraceError);
}

TEST(Shapes, ViewAndRenderRedrawABcslaRunsCircles) {
  // bcsla draws its besieging and catch circles (r_s, r_c) once it has a target: the run
  // directory holds them, the page offers the overlay, and `hunt render --overlay circles`
  // draws the frames `hunt run --frames --overlay circles` draws.
  TempDir d;
  const std::string live = (d / "live").string(), run = (d / "run").string();
  const std::string world = source_dir() + "/worlds/bcsla_sim1.yaml --set max_steps=1200";
  ASSERT_EQ(run_hunt("run " + world + " --quiet --out " + run).status, 0);
  ASSERT_TRUE(fs::exists(d / "run/shapes.csv"));
  const Proc v = run_hunt("view " + run + " --quiet");
  ASSERT_EQ(v.status, 0) << v.out;
  EXPECT_NE(slurp(d / "run/view.html").find("{\"name\":\"circles\",\"on\":false}"),
            std::string::npos);
  ASSERT_EQ(run_hunt("run " + world +
                     " --quiet --frames --every 150 --size 240x240 --overlay circles "
                     "--out " +
                     live)
                .status,
            0);
  const Proc r =
      run_hunt("render " + run + " --quiet --every 150 --size 240x240 --overlay circles");
  ASSERT_EQ(r.status, 0) << r.out;
  int compared = 0;
  for (const auto& e : fs::directory_iterator(d / "live/frames")) {
    EXPECT_EQ(slurp(e.path()), slurp(d / "run/frames" / e.path().filename())) << e.path();
    ++compared;
  }
  EXPECT_EQ(compared, 9);
  // A run without shapes: no file, and no circles toggle on its page.
  ASSERT_EQ(
      run_hunt("run " + source_dir() +
               "/worlds/greedy_arena.yaml --set max_steps=30 --quiet --out " + (d / "g").string())
          .status,
      0);
  EXPECT_FALSE(fs::exists(d / "g/shapes.csv"));
  ASSERT_EQ(run_hunt("view " + (d / "g").string() + " --quiet").status, 0);
  EXPECT_EQ(slurp(d / "g/view.html").find("\"name\":\"circles\""), std::string::npos);
}
