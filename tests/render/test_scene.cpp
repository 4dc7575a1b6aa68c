// Scenes of a known world: the evader's colour at its projected position, robots coloured by
// state, failed robots grey, overlays add what they should.
#include <gtest/gtest.h>

#include "hunt/world_loader.h"
#include "render/gl_backend.h"
#include "render/robot_colors.h"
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

namespace {

// The scale bar, in the legend layer (whose only lines it draws): a text "N m" and a line
// whose length is N metres at the view's scale; nullopt when the scene has none.
struct ScaleBar {
  double metres = 0, px = 0;
};
std::optional<ScaleBar> scale_bar(const DrawList& d) {
  std::optional<ScaleBar> bar;
  double longest = 0;
  for (size_t i = 0; i < d.items().size(); ++i) {
    if (d.mark_of(i).layer != "legend") continue;
    if (const auto* t = std::get_if<TextItem>(&d.items()[i])) {
      if (t->text.size() < 3 || t->text.substr(t->text.size() - 2) != " m") continue;
      if (!bar) bar = ScaleBar{};
      bar->metres = std::stod(t->text);
    } else if (const auto* l = std::get_if<PolylineItem>(&d.items()[i])) {
      longest = std::max(longest, (l->pts.back() - l->pts.front()).norm());
    }
  }
  if (bar) bar->px = longest;
  return bar;
}

}  // namespace

// Every scene has a scale bar in metres, and it is as long as it says: N m at the view's scale.
TEST(Scene, ScaleBarIsAsLongAsItSays) {
  for (const bool bounded : {true, false}) {
    WorldSpec spec = arena();
    if (!bounded) spec.bounds.reset();
    const SceneFrame f = initial_frame(spec);
    SceneOptions opt;
    const View view = scene_view(spec, f, opt);
    const auto bar = scale_bar(draw_scene(spec, f, opt));
    ASSERT_TRUE(bar) << "no scale bar (bounded " << bounded << ")";
    EXPECT_GT(bar->metres, 0);
    EXPECT_NEAR(bar->px, view.len(bar->metres), 0.01);
    // A readable length: between a tenth and a half of the view's width.
    EXPECT_GT(bar->px, 0.1 * opt.width);
    EXPECT_LT(bar->px, 0.5 * opt.width);
  }
}

// A robot's trail, outline and id label are its identity colour (robot_colors.h) while its
// fill stays its state's; the evader is labelled T, and the legend says T is the evader.
TEST(Scene, RobotsKeepTheirColourAndTheEvaderIsT) {
  const WorldSpec spec = arena();
  SceneFrame f = initial_frame(spec);
  for (auto& a : f.agents) a.state = "search";
  Trails t;
  t.add(f);
  for (auto& a : f.agents) a.pose.p += Vec2(0.5, 0.25);
  t.add(f);
  SceneOptions opt;
  opt.overlays.trails = true;
  const DrawList d = draw_scene(spec, f, opt, &t);
  const View view = scene_view(spec, f, opt);
  auto same_rgb = [](const Color& a, const Color& b) {
    return a.r == b.r && a.g == b.g && a.b == b.b;
  };
  for (size_t i = 0; i < d.items().size(); ++i) {
    const DrawList::Mark m = d.mark_of(i);
    if (m.agent < 0 || m.agent >= static_cast<int>(spec.robots.size())) continue;
    const Color want = robot_color(spec.robots[m.agent].id);
    if (m.layer == "trails") {
      const auto* l = std::get_if<PolylineItem>(&d.items()[i]);
      ASSERT_TRUE(l);
      EXPECT_TRUE(same_rgb(l->stroke.color, want)) << "trail of robot " << m.agent;
    } else if (m.layer == "agent") {
      if (const auto* c = std::get_if<CircleItem>(&d.items()[i])) {
        ASSERT_TRUE(c->fill && c->stroke);
        EXPECT_TRUE(same_rgb(*c->fill, state_color("search"))) << "fill of robot " << m.agent;
        EXPECT_TRUE(same_rgb(*c->stroke, want)) << "outline of robot " << m.agent;
      }
    }
  }
  // Two robots never share a colour in the papers' teams (ids 1..5).
  for (int a = 1; a <= 5; ++a)
    for (int b = a + 1; b <= 5; ++b) EXPECT_NE(robot_rgb(a), robot_rgb(b)) << a << " " << b;
  bool t_at_evader = false, legend = false;
  const Vec2 e = view.to_px(f.agents.back().pose.p);
  for (const auto& item : d.items())
    if (const auto* x = std::get_if<TextItem>(&item)) {
      t_at_evader = t_at_evader || (x->text == "T" && (x->pos - e).norm() < 3 * view.len(0.3) + 12);
      legend = legend || x->text.rfind("T: the evader", 0) == 0;
    }
  EXPECT_TRUE(t_at_evader);
  EXPECT_TRUE(legend);
}

// The strategy's circle labels (r_s, r_c) are set large enough to read: 14 px at 800 × 800.
TEST(Scene, CircleLabelsAreLegible) {
  const WorldSpec spec = arena();
  SceneFrame f = initial_frame(spec);
  f.circles = {{spec.evader.pose.p, 2.0, "r_s"}, {spec.evader.pose.p, 1.0, "r_c"}};
  SceneOptions opt;
  opt.overlays.circles = true;
  const DrawList d = draw_scene(spec, f, opt);
  int labels = 0;
  for (const auto& item : d.items())
    if (const auto* x = std::get_if<TextItem>(&item); x && (x->text == "r_s" || x->text == "r_c")) {
      ++labels;
      EXPECT_GE(x->style.size, 14.0) << x->text;
    }
  EXPECT_EQ(labels, 2);
}
