// The strategies' debug geometry round trip: what a run's live frames draw (`hunt run --frames`:
// circles, lines, ideal points, the leader, the fan, trails) is what a replay of its saved run
// directory draws (`hunt render`, `hunt view`: trace.csv, shapes.csv, fan.csv), compared as
// draw lists, item by item and exactly. A Python strategy's run is compared through its frames
// in tests/python/test_debug_geometry.py.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "engine/chain_recorder.h"
#include "hunt/episode.h"
#include "hunt/world_loader.h"
#include "recording/fan_reader.h"
#include "recording/run_outputs.h"
#include "recording/shapes_reader.h"
#include "recording/trace_reader.h"
#include "render/frames_recorder.h"
#include "render/scene.h"
#include "render/svg_backend.h"
#include "strategies/catalog.h"
#include "test_helpers.h"

using namespace hunt;
using namespace hunt::render;
namespace fs = std::filesystem;

namespace {

// The live path's scene frames, as FramesRecorder builds them.
class Capture final : public Recorder {
 public:
  void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) override {
    frames.push_back(scene_frame_from_state(spec, state, tick));
  }
  std::vector<SceneFrame> frames;
};

bool same_color(const std::optional<Color>& a, const std::optional<Color>& b) {
  return a.has_value() == b.has_value() && (!a || *a == *b);
}

// Exactly the same item (every coordinate and style), not just the same SVG text.
bool same_item(const Item& x, const Item& y) {
  if (x.index() != y.index()) return false;
  if (const auto* a = std::get_if<CircleItem>(&x)) {
    const auto& b = std::get<CircleItem>(y);
    return a->c == b.c && a->r == b.r && same_color(a->fill, b.fill) &&
           same_color(a->stroke, b.stroke) && a->stroke_width == b.stroke_width;
  }
  if (const auto* a = std::get_if<PolygonItem>(&x)) {
    const auto& b = std::get<PolygonItem>(y);
    return a->pts == b.pts && same_color(a->fill, b.fill) && same_color(a->stroke, b.stroke) &&
           a->stroke_width == b.stroke_width;
  }
  if (const auto* a = std::get_if<PolylineItem>(&x)) {
    const auto& b = std::get<PolylineItem>(y);
    return a->pts == b.pts && a->stroke.color == b.stroke.color &&
           a->stroke.width == b.stroke.width && a->stroke.dash == b.stroke.dash;
  }
  if (const auto* a = std::get_if<WedgeItem>(&x)) {
    const auto& b = std::get<WedgeItem>(y);
    return a->c == b.c && a->r_inner == b.r_inner && a->r_outer == b.r_outer && a->a0 == b.a0 &&
           a->a1 == b.a1 && same_color(a->fill, b.fill) && same_color(a->stroke, b.stroke);
  }
  if (const auto* a = std::get_if<TextItem>(&x)) {
    const auto& b = std::get<TextItem>(y);
    return a->pos == b.pos && a->text == b.text && a->style.size == b.style.size &&
           a->style.color == b.style.color;
  }
  if (const auto* a = std::get_if<PathItem>(&x)) {
    const auto& b = std::get<PathItem>(y);
    return a->rings == b.rings && a->fill == b.fill;
  }
  if (const auto* a = std::get_if<ClipPush>(&x)) return a->rect == std::get<ClipPush>(y).rect;
  return true;  // ClipPop
}

// "" when equal, else the first difference (its layer and both items' SVG).
std::string difference(const DrawList& live, const DrawList& replay) {
  const size_t n = std::min(live.items().size(), replay.items().size());
  for (size_t i = 0; i < n; ++i) {
    const auto ml = live.mark_of(i), mr = replay.mark_of(i);
    if (ml.layer != mr.layer || ml.agent != mr.agent ||
        !same_item(live.items()[i], replay.items()[i]))
      return "item " + std::to_string(i) + " (" + ml.layer + " / " + mr.layer + "): live " +
             svg_element(live.items()[i]) + " replay " + svg_element(replay.items()[i]);
  }
  if (live.items().size() != replay.items().size())
    return std::to_string(live.items().size()) + " items live, " +
           std::to_string(replay.items().size()) + " replayed (the first missing in layer " +
           (live.items().size() > n ? live.mark_of(n).layer : replay.mark_of(n).layer) + ")";
  return "";
}

size_t items_in(const DrawList& d, const std::string& layer) {
  size_t k = 0;
  for (size_t i = 0; i < d.items().size(); ++i) k += d.mark_of(i).layer == layer;
  return k;
}

}  // namespace

TEST(DebugGeometry, ABcslaRunsReplayDrawsWhatItsLiveFramesDraw) {
  // BCSLA's besieging and catch circles once it has T (from step 1149), every robot's ideal
  // point, the leader, and its evader's fan of feasible directions, every step.
  hunt_test::TempDir d;
  const WorldSpec spec =
      load_world_file(hunt_test::world("bcsla_sim1.yaml"), {"max_steps=1500"}, strategy_catalog());
  Capture live;
  {
    RunOutputs outputs(spec, d / "run", false, std::nullopt);
    ChainRecorder both(&outputs.recorder(), &live);
    Episode episode(spec);
    episode.set_recorder(&both);
    episode.run();
    outputs.finish(spec, episode.summary_json(false));
    outputs.commit();
  }
  ASSERT_TRUE(fs::exists(d / "run/shapes.csv"));
  ASSERT_TRUE(fs::exists(d / "run/fan.csv"));

  SceneOptions opt;
  opt.width = opt.height = 400;
  opt.overlays = parse_overlays("ideal,circles,leader,fan,trails,rod");
  TraceReader reader((d / "run/trace.csv").string());
  ShapesReader shapes((d / "run/shapes.csv").string());
  FanReader fan((d / "run/fan.csv").string());
  Trails live_trails, replay_trails;
  std::vector<TraceRow> rows;
  size_t step = 0, fan_items = 0, circle_items = 0;
  while (reader.next_step(rows)) {
    ASSERT_LT(step, live.frames.size());
    SceneFrame r = scene_frame_from_rows(spec, rows);
    shapes.fill(r);
    fan.fill(r);
    const SceneFrame& l = live.frames[step];
    ASSERT_EQ(r.step, l.step);
    live_trails.add(l);
    replay_trails.add(r);
    const DrawList a = draw_scene(spec, l, opt, &live_trails);
    const DrawList b = draw_scene(spec, r, opt, &replay_trails);
    const std::string diff = difference(a, b);
    ASSERT_EQ(diff, "") << "step " << l.step;
    fan_items += items_in(a, "fan");
    circle_items += items_in(a, "circles");
    ++step;
  }
  EXPECT_EQ(step, live.frames.size());
  // The comparison saw the geometry it is about.
  EXPECT_GT(fan_items, 1000u);
  EXPECT_GT(circle_items, 20u);
}
