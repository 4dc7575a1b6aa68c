// `hunt figures`: every implemented id gives a valid, non-blank PNG and the SVG of the same
// draw list; --list names exactly the registry; the index page shows them with captions.
#include <gtest/gtest.h>

#include <set>

#include "apps/figures/figure.h"
#include "render/png_writer.h"
#include "render/svg_backend.h"
#include "render_test_helpers.h"

using namespace hunt_test;
using namespace render_test;
namespace fs = std::filesystem;

namespace {
hunt::figures::Context ctx() { return {fs::path(source_dir()) / "worlds"}; }
}  // namespace

TEST(Figures, ListNamesExactlyTheImplementedFigures) {
  const Proc p = run_hunt("figures --list");
  ASSERT_EQ(p.status, 0) << p.out;
  std::set<std::string> listed;
  std::istringstream in(p.out);
  std::string line;
  while (std::getline(in, line)) listed.insert(line.substr(0, line.find(' ')));
  std::set<std::string> ids;
  for (const auto& f : hunt::figures::registry().all()) ids.insert(f.id);
  EXPECT_EQ(listed, ids);
  for (const char* id : {"bcsla-fig3", "ddr-fig2"}) EXPECT_TRUE(ids.count(id)) << id;
}

TEST(Figures, EveryIdGivesAValidPngAndSvg) {
  for (const auto& f : hunt::figures::registry().all()) {
    SCOPED_TRACE(f.id);
    TempDir d;
    const Proc p = run_hunt("figures --only " + f.id + " --out " + d.path().string() +
                            " --worlds " + (fs::path(source_dir()) / "worlds").string());
    ASSERT_EQ(p.status, 0) << p.out;
    const hunt::render::DrawList list = f.make(ctx());
    const hunt::render::Image img = hunt::render::read_png((d / (f.id + ".png")).string());
    EXPECT_EQ(img.width, list.width());
    EXPECT_EQ(img.height, list.height());
    EXPECT_GT(non_background(img), static_cast<size_t>(img.width * img.height / 50));  // not blank
    const std::string svg = slurp(d / (f.id + ".svg"));
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(list.width())),
              std::string::npos);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_EQ(svg, hunt::render::to_svg(list));
    const std::string html = slurp(d / "index.html");
    EXPECT_NE(html.find("src=\"" + f.id + ".png\""), std::string::npos);
  }
}

TEST(Figures, IndexShowsEveryFigureWithItsCaption) {
  TempDir d;
  const Proc p = run_hunt("figures --out " + d.path().string() + " --worlds " + source_dir() + "/worlds");
  ASSERT_EQ(p.status, 0) << p.out;
  const std::string html = slurp(d / "index.html");
  for (const auto& f : hunt::figures::registry().all()) {
    EXPECT_TRUE(fs::exists(d / (f.id + ".png"))) << f.id;
    EXPECT_TRUE(fs::exists(d / (f.id + ".svg"))) << f.id;
    EXPECT_NE(html.find("<b>" + f.id + "</b>"), std::string::npos) << f.id;
  }
  EXPECT_NE(html.find("u<sub>3</sub>"), std::string::npos);  // markup in captions becomes HTML
}

TEST(Figures, UnknownIdIsExit2WithASuggestion) {
  TempDir d;
  const Proc p = run_hunt("figures --only bcsla-fig33 --out " + d.path().string());
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.out.find("did you mean 'bcsla-fig3'"), std::string::npos) << p.out;
}
