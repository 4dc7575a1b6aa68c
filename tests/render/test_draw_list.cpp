// The renderer's pure parts: views, dashes, ticks, markup, contours, overlays, palette, SVG
// number format. No GL here.
#include <gtest/gtest.h>

#include <cmath>

#include "render/draw_list.h"
#include "render/plot.h"
#include "render/scene.h"
#include "render/svg_backend.h"
#include "render/text.h"

using namespace hunt;
using namespace hunt::render;

TEST(View, MapsWorldYUpIntoPixelsYDownWithOneScale) {
  const View v(-10, -5, 10, 5, Rect{0, 0, 400, 400});  // 20 × 10 world into a square
  EXPECT_DOUBLE_EQ(v.scale(), 20.0);
  const Vec2 c = v.to_px({0, 0});
  EXPECT_DOUBLE_EQ(c.x(), 200);
  EXPECT_DOUBLE_EQ(c.y(), 200);
  const Vec2 tl = v.to_px({-10, 5});  // top-left of the world: top-left of its pixel rectangle
  EXPECT_DOUBLE_EQ(tl.x(), 0);
  EXPECT_DOUBLE_EQ(tl.y(), 100);
  const Vec2 up = v.to_px({0, 1});
  EXPECT_LT(up.y(), c.y());  // y up in the world is up on screen
  const Vec2 back = v.to_world(v.to_px({3.5, -2.25}));
  EXPECT_NEAR(back.x(), 3.5, 1e-12);
  EXPECT_NEAR(back.y(), -2.25, 1e-12);
  const Rect r = v.world_rect_px();
  EXPECT_DOUBLE_EQ(r.width(), 400);
  EXPECT_DOUBLE_EQ(r.height(), 200);
}

TEST(DashPolyline, FollowsSvgSemanticsAcrossVertices) {
  // 10 on, 5 off along an L of lengths 12 and 12.
  const auto d = dash_polyline({{0, 0}, {12, 0}, {12, 12}}, {10, 5});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0].back().x(), 10, 1e-12);
  // The second dash starts at arc length 15 (3 down the second leg) and runs to 24 (the end).
  EXPECT_NEAR(d[1].front().x(), 12, 1e-12);
  EXPECT_NEAR(d[1].front().y(), 3, 1e-12);
  EXPECT_NEAR(d[1].back().y(), 12, 1e-12);
  ASSERT_EQ(dash_polyline({{0, 0}, {5, 0}}, {}).size(), 1u);
}

TEST(DrawList, ComposesArrowsAndDashedCirclesFromPrimitives) {
  DrawList d(100, 100);
  d.arrow({10, 10}, {50, 10}, Stroke(colors::black, 2));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<PolylineItem>(d.items()[0]));
  EXPECT_TRUE(std::holds_alternative<PolygonItem>(d.items()[1]));
  d.stroke_circle({50, 50}, 20, Stroke(colors::black, 1, {4, 2}));
  ASSERT_TRUE(std::holds_alternative<PolylineItem>(d.items().back()));
  const auto& pl = std::get<PolylineItem>(d.items().back());
  EXPECT_NEAR((pl.pts.front() - pl.pts.back()).norm(), 0, 1e-9);  // closed
  d.wedge({0, 0}, 0, 10, 2.0, 1.0, colors::black);                // swapped angles are ordered
  const auto& w = std::get<WedgeItem>(d.items().back());
  EXPECT_LT(w.a0, w.a1);
}

TEST(Ticks, AreNiceOneTwoFiveSteps) {
  EXPECT_DOUBLE_EQ(nice_step(10, 5), 2);
  EXPECT_DOUBLE_EQ(nice_step(1, 4), 0.2);
  EXPECT_DOUBLE_EQ(nice_step(3000, 6), 500);
  EXPECT_DOUBLE_EQ(nice_step(7, 7), 1);
  const auto t = nice_ticks(-0.3, 1.05, 6);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.front(), -0.2);
  EXPECT_DOUBLE_EQ(t.back(), 1.0);
  EXPECT_EQ(tick_label(0.5, 0.5), "0.5");
  EXPECT_EQ(tick_label(-2, 1), "\u22122");
  EXPECT_EQ(tick_label(1000, 500), "1000");
  EXPECT_EQ(tick_label(-1e-17, 0.2), "0.0");  // no "−0.0"
}

TEST(TextMarkup, SubscriptsSuperscriptsAndEscapes) {
  auto runs = parse_markup("θ_p", true);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].utf8, "θ");
  EXPECT_EQ(runs[1].utf8, "p");
  EXPECT_GT(runs[1].shift, 0);  // down
  EXPECT_LT(runs[1].scale, 1);
  runs = parse_markup("x_{ab}^2 y", true);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[1].utf8, "ab");
  EXPECT_EQ(runs[2].utf8, "2");
  EXPECT_LT(runs[2].shift, 0);  // up
  EXPECT_EQ(runs[3].utf8, " y");
  runs = parse_markup("frame\\_0", true);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].utf8, "frame_0");
  runs = parse_markup("a_b", false);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].utf8, "a_b");
  EXPECT_EQ(utf8_decode("δ\xff"), std::u32string(U"δ\uFFFD"));
}

TEST(Text, DejaVuHasTheGlyphsThePapersNeed) {
  Font& f = default_font();
  for (char32_t c : std::u32string(U"δφθψΔπ₀₁₂₃ₚ−×°≤"))
    EXPECT_TRUE(f.has_glyph(c)) << static_cast<uint32_t>(c);
  TextStyle s;
  s.size = 20;
  const TextLayout a = f.layout("L_G", s);
  EXPECT_EQ(a.glyphs.size(), 2u);
  EXPECT_GT(a.glyphs[1].y, a.glyphs[0].y);  // the subscript sits lower
  EXPECT_LT(a.glyphs[1].h, a.glyphs[0].h);  // and is smaller
  s.anchor = Anchor::Center;
  const TextLayout c = f.layout("δ", s);
  EXPECT_NEAR(c.x_start, -c.width / 2, 1e-12);
  EXPECT_GT(c.width, 5);
}

TEST(Contours, MarchingSquaresFindsACircleAndItsInside) {
  const Grid g =
      Grid::sample(-2, 2, 81, -2, 2, 81, [](double x, double y) { return 1 - x * x - y * y; });
  const auto lines = contour_lines(g, 0);
  ASSERT_EQ(lines.size(), 1u);
  for (const auto& p : lines[0]) EXPECT_NEAR(p.norm(), 1.0, 0.01);
  const auto rings = region_rings(g, 0);
  ASSERT_EQ(rings.size(), 1u);
  double area = 0;
  const auto& r = rings[0];
  for (size_t i = 0; i < r.size(); ++i) area += cross(r[i], r[(i + 1) % r.size()]) / 2;
  EXPECT_NEAR(std::abs(area), kPi, 0.02);
  // A region that touches the border is closed along it.
  const Grid h = Grid::sample(0, 1, 11, 0, 1, 11, [](double x, double) { return x - 0.5; });
  const auto hr = region_rings(h, 0);
  ASSERT_EQ(hr.size(), 1u);
  double ha = 0;
  for (size_t i = 0; i < hr[0].size(); ++i)
    ha += cross(hr[0][i], hr[0][(i + 1) % hr[0].size()]) / 2;
  EXPECT_NEAR(std::abs(ha), 0.5, 1e-9);
}

TEST(Overlays, ParseNamesAllAndNone) {
  const Overlays o = parse_overlays("sensors, ideal,leader");
  EXPECT_TRUE(o.sensors);
  EXPECT_TRUE(o.ideal);
  EXPECT_TRUE(o.leader);
  EXPECT_FALSE(o.trails);
  const Overlays all = parse_overlays("all");
  EXPECT_TRUE(all.sensors && all.ideal && all.circles && all.leader && all.fan && all.trails &&
              all.rod);
  EXPECT_EQ(parse_overlays("none"), Overlays{});
  EXPECT_EQ(parse_overlays(""), Overlays{});
  EXPECT_THROW(parse_overlays("sensor"), std::invalid_argument);
}

TEST(Palette, ColourByStateIsFixedAndDistinct) {
  EXPECT_EQ(state_color("search"), Color::rgb(0x1f77b4));
  EXPECT_EQ(state_color("pursue"), Color::rgb(0xff7f0e));
  EXPECT_EQ(state_color("surround"), Color::rgb(0x2ca02c));
  EXPECT_EQ(state_color("catch"), Color::rgb(0x9467bd));
  EXPECT_EQ(state_color("predict"), Color::rgb(0x8c564b));
  EXPECT_EQ(state_color("failed"), kFailedColor);
  // Unknown names get a stable colour of their own, never the evader's.
  EXPECT_EQ(state_color("align"), state_color("align"));
  for (const char* s :
       {"search", "pursue", "surround", "catch", "predict", "idle", "start", "align", "x"})
    EXPECT_NE(state_color(s), kEvaderColor) << s;
}

TEST(Svg, NumbersAreFixedAndShort) {
  EXPECT_EQ(svg_num(0), "0");
  EXPECT_EQ(svg_num(-0.001), "0");
  EXPECT_EQ(svg_num(12.5), "12.5");
  EXPECT_EQ(svg_num(3.14159), "3.14");
  EXPECT_EQ(svg_num(-2.999), "-3");
  EXPECT_EQ(svg_num(100), "100");
  EXPECT_EQ(svg_num(0.05), "0.05");
}
