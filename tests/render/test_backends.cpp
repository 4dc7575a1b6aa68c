// Both backends on a small fixed draw list against checked-in goldens (PNG with a per-pixel
// tolerance, SVG exact text; HUNT_UPDATE_GOLDEN=1 rewrites them), plus what the GL backend
// must get right: orientation, anti-aliasing, text, clipping, paths, the context count.
#include <gtest/gtest.h>

#include <cmath>

#include "render/gl_backend.h"
#include "render/gl_context.h"
#include "render/png_writer.h"
#include "render/svg_backend.h"
#include "render/text.h"
#include "render_test_helpers.h"

using namespace hunt;
using namespace hunt::render;
using namespace render_test;

namespace {

// Every primitive once: the golden picture.
DrawList golden_list() {
  DrawList d(320, 240, colors::white);
  d.fill_circle({40, 40}, 26, Color::rgb(0x1f77b4));
  d.circle({105, 40}, 26, Color::rgb(0xff7f0e, 0.6f), Stroke(colors::black, 2.5));
  d.polygon({{150, 16}, {205, 22}, {196, 66}, {154, 60}}, Color::rgb(0x2ca02c),
            Stroke(Color::rgb(0x114411), 1.5));
  d.rect({222, 14, 300, 66}, std::nullopt, Stroke(Color::rgb(0x555555), 2));
  d.polyline({{14, 100}, {70, 82}, {130, 112}, {190, 86}}, Stroke(Color::rgb(0xd62728), 3, {9, 5}));
  d.arrow({14, 130}, {120, 170}, Stroke(colors::black, 2), 11, 8);
  d.wedge({250, 130}, 0, 52, deg2rad(10), deg2rad(80), Color::rgb(0x9467bd, 0.55f),
          Stroke(colors::black, 1));
  d.wedge({250, 130}, 22, 40, deg2rad(150), deg2rad(300), Color::rgb(0x8c564b), std::nullopt);
  d.fill_path({{{140, 120}, {200, 120}, {200, 180}, {140, 180}},
               {{156, 136}, {184, 136}, {184, 164}, {156, 164}}},
              Color::rgb(0x17becf));
  d.push_clip({0, 180, 60, 240});
  d.fill_circle({60, 240}, 40, Color::rgb(0x333333));
  d.pop_clip();
  TextStyle t;
  t.size = 17;
  t.anchor = Anchor::Center;
  t.valign = VAlign::Middle;
  d.text({190, 215}, "δ φ θ_p u_3 L_G u₃", t);
  TextStyle r;
  r.size = 12;
  r.rotation = kPi / 2;
  r.anchor = Anchor::Center;
  r.color = Color::rgb(0x444444);
  d.text({312, 180}, "y label", r);
  return d;
}

}  // namespace

TEST(GoldenRender, GlBackendMatchesThePngGolden) {
  const DrawList d = golden_list();
  const Image img = render_image(d);
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  const std::string path = golden_path("primitives.png");
  if (update_goldens()) write_png(path, img);
  const Image ref = read_png(path);
  ASSERT_EQ(ref.width, img.width);
  ASSERT_EQ(ref.height, img.height);
  // Tolerance: llvmpipe and FreeType are deterministic on one machine; allow small drift
  // between CPUs (vector widths) and library patch levels.
  const size_t bad = count_differing(img, ref, 12);
  EXPECT_LE(bad, static_cast<size_t>(img.width * img.height / 500))
      << bad << " pixels differ; rerun with HUNT_UPDATE_GOLDEN=1 after checking the picture";
}

TEST(GoldenRender, SvgBackendMatchesTheSvgGoldenExactly) {
  const std::string svg = to_svg(golden_list());
  const std::string path = golden_path("primitives.svg");
  if (update_goldens()) hunt_test::spit(path, svg);
  EXPECT_EQ(svg, hunt_test::slurp(path))
      << "rerun with HUNT_UPDATE_GOLDEN=1 after checking the picture";
  EXPECT_EQ(svg, to_svg(golden_list()));  // deterministic
  EXPECT_NE(svg.find("font-family=\"DejaVu Sans"), std::string::npos);
  EXPECT_NE(svg.find("<tspan font-size=\"11.9\" dy=\"4\">p</tspan>"), std::string::npos) << svg;
  EXPECT_NE(svg.find("clip-path=\"url(#c1)\""), std::string::npos);
  EXPECT_NE(svg.find("fill-rule=\"evenodd\""), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray=\"9 5\""), std::string::npos);
}

TEST(GlBackend, IsNotUpsideDownAndFillsWhatItShould) {
  DrawList d(200, 100, colors::white);
  d.rect({0, 0, 50, 20}, Color::rgb(0xff0000));       // top-left
  d.rect({150, 80, 200, 100}, Color::rgb(0x0000ff));  // bottom-right
  const Image img = render_image(d);
  EXPECT_TRUE(pixel_is(img, 5, 5, 1, 0, 0)) << pixel_str(img, 5, 5);
  EXPECT_TRUE(pixel_is(img, 195, 95, 0, 0, 1)) << pixel_str(img, 195, 95);
  EXPECT_TRUE(pixel_is(img, 5, 95, 1, 1, 1)) << pixel_str(img, 5, 95);
  EXPECT_TRUE(pixel_is(img, 100, 50, 1, 1, 1));
}

TEST(GlBackend, EdgesAreAntiAliased) {
  DrawList d(100, 100, colors::white);
  d.fill_circle({50, 50}, 30.3, colors::black);
  const Image img = render_image(d);
  int partial = 0;
  for (int x = 0; x < 100; ++x) {
    const int v = img.at(x, 50)[0];
    if (v > 10 && v < 245) ++partial;
  }
  EXPECT_GE(partial, 2);  // the two edge pixels along the row are grey
  EXPECT_TRUE(pixel_is(img, 50, 50, 0, 0, 0));
  // A line half a pixel wide is drawn fainter, not dropped.
  DrawList t(40, 40, colors::white);
  t.line({5, 20.5}, {35, 20.5}, Stroke(colors::black, 0.5));
  const Image ti = render_image(t);
  const int v = ti.at(20, 20)[0];
  EXPECT_GT(v, 60);
  EXPECT_LT(v, 200);
}

TEST(GlBackend, TextRendersNonEmptyGlyphsIncludingGreekAndSubscripts) {
  for (const char* s : {"δ", "θ_p", "u₃", "L_G", "φ'"}) {
    DrawList d(80, 40, colors::white);
    TextStyle ts;
    ts.size = 24;
    ts.anchor = Anchor::Center;
    ts.valign = VAlign::Middle;
    d.text({40, 20}, s, ts);
    const Image img = render_image(d);
    size_t dark = 0;
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 80; ++x) dark += img.at(x, y)[0] < 128;
    EXPECT_GT(dark, 20u) << s;
  }
  // The subscript of θ_p has ink below the baseline of a lone θ.
  auto lowest_ink = [](const std::string& s) {
    DrawList d(80, 60, colors::white);
    TextStyle ts;
    ts.size = 30;
    d.text({10, 35}, s, ts);
    const Image img = render_image(d);
    int low = -1;
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 80; ++x)
        if (img.at(x, y)[0] < 128) low = y;
    return low;
  };
  EXPECT_GT(lowest_ink("θ_p"), lowest_ink("θ") + 3);
}

TEST(GlBackend, ClipsAndFillsPathsWithHoles) {
  DrawList d(100, 100, colors::white);
  d.push_clip({0, 0, 50, 100});
  d.fill_circle({50, 50}, 40, colors::black);
  d.pop_clip();
  d.fill_path({{{10, 10}, {90, 10}, {90, 40}, {10, 40}}, {{30, 20}, {70, 20}, {70, 30}, {30, 30}}},
              Color::rgb(0x00ff00));
  const Image img = render_image(d);
  EXPECT_TRUE(pixel_is(img, 30, 60, 0, 0, 0));
  EXPECT_TRUE(pixel_is(img, 70, 60, 1, 1, 1)) << pixel_str(img, 70, 60);  // clipped away
  EXPECT_TRUE(pixel_is(img, 15, 15, 0, 1, 0)) << pixel_str(img, 15, 15);
  EXPECT_TRUE(pixel_is(img, 45, 25, 0, 0, 0))
      << pixel_str(img, 45, 25);  // the hole shows the circle
  EXPECT_TRUE(pixel_is(img, 80, 25, 0, 1, 0)) << pixel_str(img, 80, 25);
}

TEST(GlBackend, OneContextPerProcessReused) {
  render_image(golden_list());
  const int n = gl_contexts_created();
  EXPECT_EQ(n, 1);
  for (int i = 0; i < 3; ++i) render_image(golden_list());
  EXPECT_EQ(gl_contexts_created(), n);
  EXPECT_NE(GlRenderer::instance().description().find("OpenGL"), std::string::npos);
}

TEST(Png, RoundTripsAndWritesAtomically) {
  hunt_test::TempDir dir;
  Image img;
  img.resize(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      uint8_t* p = img.row(y) + x * 4;
      p[0] = static_cast<uint8_t>(x * 30);
      p[1] = static_cast<uint8_t>(y * 50);
      p[2] = 7;
      p[3] = 255;
    }
  const std::string path = (dir / "a.png").string();
  write_png(path, img);
  const Image back = read_png(path);
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  EXPECT_EQ(count_differing(img, back, 0), 0u);
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) (void)e, ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
  // Bottom-up images are flipped on the way out.
  Image up = img;
  up.bottom_up = true;
  write_png(path, up);
  const Image flipped = read_png(path);
  EXPECT_EQ(flipped.at(3, 0)[1], img.row(4)[3 * 4 + 1]);
}
