// Scenes of a known world: the evader's colour at its projected position, robots coloured by
// state, failed robots grey, overlays add what they should.
#include <gtest/gtest.h>

#include "hunt/world_loader.h"
#include "render/gl_backend.h"
#include "render/scene.h"
#include "render/svg_backend.h"
#include "render_test_helpers.h"
#include "strategies/catalog.h"

using namespace hunt;
using namespace hunt::render;
using namespace render_test;

namespace {

WorldSpec arena() {
  return load_world_file(hunt_test::world("greedy_arena.yaml"), {}, strategy_catalog());
}

}  // namespace

TEST(Scene, EvaderColourAtItsProjectedPosition) {
  const WorldSpec spec = arena();
  SceneFrame f = initial_frame(spec);
  SceneOptions opt;
  opt.overlays = parse_overlays("all");
  const View view = scene_view(spec, f, opt);
  const DrawList d = draw_scene(spec, f, opt);
  const Image img = render_image(d);
  const Vec2 e = view.to_px(spec.evader.pose.p);
  const int x = static_cast<int>(e.x()), y = static_cast<int>(e.y());
  EXPECT_TRUE(pixel_is(img, x, y, kEvaderColor.r, kEvaderColor.g, kEvaderColor.b))
      << "at " << x << "," << y << ": " << pixel_str(img, x, y);
  // And somewhere else in the arena it is not the evader's colour.
  const Vec2 c = view.to_px({0, 0});
  EXPECT_FALSE(pixel_is(img, static_cast<int>(c.x()), static_cast<int>(c.y()), kEvaderColor.r,
                        kEvaderColor.g, kEvaderColor.b));
}

TEST(Scene, RobotsAreColouredByStateAndFailedOnesGrey) {
  const WorldSpec spec = arena();
  SceneFrame f = initial_frame(spec);
  f.agents[0].state = "search";
  f.agents[1].state = "pursue";
  f.agents[2].state = "catch";
  f.agents[3].state = "failed";
  f.agents[3].failed = true;
  SceneOptions opt;
  const View view = scene_view(spec, f, opt);
  const Image img = render_image(draw_scene(spec, f, opt));
  for (int i = 0; i < 4; ++i) {
    const Vec2 p = view.to_px(f.agents[i].pose.p);
    // Off-centre on the side away from the heading tick.
    const Vec2 q =
        p - Vec2(std::cos(f.agents[i].pose.heading), -std::sin(f.agents[i].pose.heading)) * 3.0;
    const Color c = f.agents[i].failed ? kFailedColor : state_color(f.agents[i].state);
    EXPECT_TRUE(pixel_is(img, static_cast<int>(q.x()), static_cast<int>(q.y()), c.r, c.g, c.b, 4))
        << "robot " << f.agents[i].id << " (" << f.agents[i].state
        << "): " << pixel_str(img, static_cast<int>(q.x()), static_cast<int>(q.y()));
  }
}

TEST(Scene, OverlaysAddTheirPrimitivesAndTheLegendNamesStates) {
  const WorldSpec spec = arena();
  SceneFrame f = initial_frame(spec);
  for (auto& a : f.agents) a.scan = empty_scan(a.sensing_range);
  f.agents[0].ideal = Vec2(1, 1);
  f.agents[0].state = "search";
  f.leader = 1;
  f.circles = {{spec.evader.pose.p, 2.0, "r_s"}};
  f.evader_directions = {0.0, 1.0, 2.0};
  Trails t;
  t.add(f);
  f.agents[0].pose.p += Vec2(0.5, 0.5);
  t.add(f);
  SceneOptions none;
  SceneOptions all;
  all.overlays = parse_overlays("all");
  const DrawList a = draw_scene(spec, f, none, &t), b = draw_scene(spec, f, all, &t);
  EXPECT_GT(b.size(), a.size() + 9 * 5);  // at least the nine sectors of five agents
  const std::string svg = to_svg(b);
  EXPECT_NE(svg.find(">search<"), std::string::npos);
  EXPECT_NE(svg.find(">leader<"), std::string::npos);
  EXPECT_NE(svg.find("step 0"), std::string::npos);
  EXPECT_NE(svg.find(">greedy-arena<"), std::string::npos);
  f.outcome = Outcome::Captured;
  EXPECT_NE(to_svg(draw_scene(spec, f, none)).find("captured"), std::string::npos);
}

TEST(Scene, UnboundedWorldsFollowTheAgentsAtAFixedScale) {
  WorldSpec spec = arena();
  spec.bounds.reset();
  SceneFrame f = initial_frame(spec);
  SceneOptions opt;
  const View v0 = scene_view(spec, f, opt);
  for (auto& a : f.agents) a.pose.p += Vec2(200, 0);  // far outside the initial box
  const View v1 = scene_view(spec, f, opt);
  EXPECT_DOUBLE_EQ(v0.scale(), v1.scale());
  for (const auto& a : f.agents) {  // everyone is in the picture again
    const Vec2 e = v1.to_px(a.pose.p);
    EXPECT_GT(e.x(), 0);
    EXPECT_LT(e.x(), opt.width);
    EXPECT_GT(e.y(), 0);
    EXPECT_LT(e.y(), opt.height);
  }
}
