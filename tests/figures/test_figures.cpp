// `hunt figures`: every implemented id gives a valid, non-blank PNG and the SVG of the same
// draw list; --list names exactly the registry; the index page shows them with captions.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "experiments/batch.h"
#include "figures/figure.h"
#include "render/png_writer.h"
#include "render/svg_backend.h"
#include "render/draw_list_boxes.h"
#include "render/render_test_helpers.h"

using namespace hunt_test;
using namespace render_test;
namespace fs = std::filesystem;

namespace {

// bcsla-fig7a/b read sweep results; the tests give them small sweeps of the same shape
// (the four approaches × two distances, two seeds), run once into a shared results folder.
const TempDir& fixture() {
  static const TempDir d = [] {
    TempDir t;
    fs::create_directories(t / "sweeps");
    for (int e = 1; e <= 2; ++e)
      spit(t / ("sweeps/bcsla_fig7_env" + std::to_string(e) + ".yaml"),
           "name: fig7-test-env" + std::to_string(e) +
               "\nworld: " + world("bcsla_sim2_env" + std::to_string(e) + ".yaml") +
               "\nset: [max_steps=600]\ngrid:\n  team.strategy: [bcsla, bcslf, dsla, dslf]\n"
               "  evader.pose[0]: [3, 7]\nseeds: [1, 2]\n");
    return t;
  }();
  return d;
}

hunt::figures::Context ctx() {
  hunt::figures::Context c;
  c.worlds = fs::path(source_dir()) / "worlds";
  c.sweeps = fixture() / "sweeps";
  c.results = fixture() / "results";
  c.quiet = true;
  return c;
}

bool has_text(const hunt::render::DrawList& list, const std::string& text) {
  for (const auto& item : list.items())
    if (const auto* t = std::get_if<hunt::render::TextItem>(&item); t && t->text == text)
      return true;
  return false;
}

std::string figure_args() {
  return " --worlds " + (fs::path(source_dir()) / "worlds").string() + " --sweeps " +
         (fixture() / "sweeps").string() + " --results " + (fixture() / "results").string() + " -q";
}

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
  // The figure ids, exactly, in paper order. (The issue says "40 figures"; its list
  // names 39: 10 of bcsla, 8 of lilcs and 21 of ddr.)
  std::vector<std::string> want = {
      "bcsla-fig2",  "bcsla-fig3",  "bcsla-fig5a", "bcsla-fig5b", "bcsla-fig5c", "bcsla-fig5d",
      "bcsla-fig6a", "bcsla-fig6b", "bcsla-fig7a", "bcsla-fig7b", "lilcs-fig1",  "lilcs-fig2",
      "lilcs-fig3",  "lilcs-fig4a", "lilcs-fig4b", "lilcs-fig4c", "lilcs-fig4d", "lilcs-fig5",
      "ddr-fig2",    "ddr-fig3",    "ddr-fig4"};
  for (int n = 8; n <= 25; ++n) want.push_back("ddr-fig" + std::to_string(n));
  ASSERT_EQ(want.size(), 39u);
  std::vector<std::string> in_order;
  for (const auto& f : hunt::figures::registry().all()) in_order.push_back(f.id);
  EXPECT_EQ(in_order, want);
}

// One test per registered id (ctest runs them in parallel): `hunt figures --only ID`.
class EveryFigure : public ::testing::TestWithParam<std::string> {};

std::vector<std::string> figure_ids() {
  std::vector<std::string> ids;
  for (const auto& f : hunt::figures::registry().all()) ids.push_back(f.id);
  return ids;
}

TEST_P(EveryFigure, GivesAValidPngAndSvg) {
  {
    const hunt::figures::Figure& f = *hunt::figures::registry().find(GetParam());
    TempDir d;
    const Proc p =
        run_hunt("figures --only " + f.id + " --out " + d.path().string() + figure_args());
    ASSERT_EQ(p.status, 0) << p.out;
    const hunt::render::DrawList list = f.make(ctx());
    const hunt::render::Image img = hunt::render::read_png((d / (f.id + ".png")).string());
    EXPECT_EQ(img.width, list.width());
    EXPECT_EQ(img.height, list.height());
    EXPECT_GT(non_background(img), static_cast<size_t>(img.width * img.height / 50));  // not blank
    const std::string svg = slurp(d / (f.id + ".svg"));
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                       std::to_string(list.width())),
              std::string::npos);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_EQ(svg, hunt::render::to_svg(list));
    const std::string html = slurp(d / "index.html");
    EXPECT_NE(html.find("src=\"" + f.id + ".png\""), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(Figures, EveryFigure, ::testing::ValuesIn(figure_ids()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(Figures, IndexShowsEveryFigureWithItsCaption) {
  TempDir d;
  const Proc p = run_hunt("figures --out " + d.path().string() + figure_args());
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

// Fig. 7 plots the sweep's aggregate in three panels defined at every point — the capture
// rate, the steps restricted to max_steps and the share of runs whose evader is never found —
// so every approach has a point at every d in every panel (the old figure's Kaplan–Meier
// panel drew one point of seven where most runs time out); a complete result is not run again.
TEST(Figures, Fig7DrawsEveryPointInEveryPanel) {
  const hunt::figures::Context c = ctx();
  const fs::path agg = hunt::figures::sweep_aggregate(c, "bcsla_fig7_env1");
  const std::string results =
      slurp(c.results / "fig7-test-env1/results.csv");  // the folder of its name
  ASSERT_EQ(std::count(results.begin(), results.end(), '\n'), 1 + 4 * 2 * 2);
  EXPECT_EQ(hunt::figures::sweep_aggregate(c, "bcsla_fig7_env1"), agg);
  EXPECT_EQ(slurp(c.results / "fig7-test-env1/results.csv"), results);  // nothing re-run
  const hunt::render::DrawList list = hunt::figures::registry().find("bcsla-fig7a")->make(c);
  const auto panels = points_per_panel(list);
  EXPECT_EQ(panels.size(), 3u);  // capture rate, steps, never found
  for (const auto& [panel, per_series] : panels) {
    SCOPED_TRACE(panel);
    EXPECT_EQ(per_series.size(), 4u);  // the four approaches
    for (const auto& [series, drawn] : per_series) {
      EXPECT_GE(2 * drawn, 2) << "series " << series << ": fewer than half its points drawn";
      EXPECT_EQ(drawn, 2) << "series " << series;  // both d of the test sweep
    }
  }
  // The legend names the four approaches; the title and caption say n.
  for (const char* name : {"BCSLA", "BCSLF", "DSLA", "DSLF"})
    EXPECT_TRUE(has_text(list, name)) << name;
  EXPECT_TRUE(has_text(list, "Fig. 7(a): environment 1 (sparse), n = 2 seeds per point"));
  const std::string cap = hunt::figures::registry().find("bcsla-fig7a")->caption.text(c);
  EXPECT_NE(cap.find("n = 2 runs (seeds) at every point"), std::string::npos) << cap;
  EXPECT_NE(cap.find("max_steps = 600"), std::string::npos) << cap;  // the test sweep's cap
}

// No two labels of Fig. 7 overlap and no label covers a data point.
TEST(Figures, Fig7LabelsDoNotCollide) {
  const hunt::figures::Context c = ctx();
  for (const char* id : {"bcsla-fig7a", "bcsla-fig7b"}) {
    SCOPED_TRACE(id);
    const hunt::render::DrawList list = hunt::figures::registry().find(id)->make(c);
    const auto texts = text_boxes(list);
    ASSERT_GT(texts.size(), 20u);
    for (size_t i = 0; i < texts.size(); ++i)
      for (size_t j = i + 1; j < texts.size(); ++j)
        EXPECT_FALSE(overlap(texts[i].first, texts[j].first))
            << "'" << texts[i].second << "' and '" << texts[j].second << "'";
    const auto marks = marker_boxes(list);
    EXPECT_EQ(marks.size(), 3u * 4 * 2);
    for (const auto& t : texts)
      for (const auto& m : marks)
        EXPECT_FALSE(overlap(t.first, m.box))
            << "'" << t.second << "' covers a point of " << m.layer << ", series " << m.series;
  }
}

// The collision test sees a collision: two labels drawn on one spot, and a label on a point.
TEST(Figures, LabelCollisionTestSeesOverlaps) {
  hunt::render::DrawList d(200, 100);
  hunt::render::TextStyle ts;
  d.text({20, 50}, "BCSLA", ts);
  d.text({30, 52}, "DSLA", ts);
  d.text({150, 50}, "alone", ts);
  const auto texts = text_boxes(d);
  ASSERT_EQ(texts.size(), 3u);
  EXPECT_TRUE(overlap(texts[0].first, texts[1].first));
  EXPECT_FALSE(overlap(texts[0].first, texts[2].first));
  hunt::render::Plot p;
  p.title = "t";
  hunt::render::Series s;
  s.marker = hunt::render::Marker::Square;
  s.points = {{0, 0}, {1, 1}};
  p.add(s);
  p.texts.push_back({{1, 1}, "on the point", {}});
  const hunt::render::DrawList q = hunt::render::plot_figure(p, 300, 200);
  const auto marks = marker_boxes(q);
  ASSERT_EQ(marks.size(), 2u);
  bool covered = false;
  for (const auto& t : text_boxes(q)) covered = covered || overlap(t.first, marks[1].box);
  EXPECT_TRUE(covered);
}

TEST(Figures, Fig7WithABadSweepIsExit2) {
  TempDir d;
  fs::create_directories(d / "sweeps");
  spit(d / "sweeps/bcsla_fig7_env1.yaml",
       "name: x\nworld: " + world("bcsla_sim2_env1.yaml") +
           "\ngrid:\n  team.strategy: [bcsla, bcsls]\nseeds: [1]\n");
  const Proc p = run_hunt("figures --only bcsla-fig7a --out " + (d / "o").string() + " --sweeps " +
                          (d / "sweeps").string() + " -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("bcsla_fig7_env1.yaml:4:26: grid.team.strategy"), std::string::npos)
      << p.out;
  EXPECT_FALSE(fs::exists(d / "o"));  // nothing written, not even the output directory
}

TEST(Figures, BadFolderOptionsAreExit2AndWriteNothing) {
  TempDir d;
  fs::create_directories(d / "empty");
  const std::string out = " --out " + (d / "o").string() + " -q";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"figures --only bcsla-fig7a --sweeps " + (d / "empty").string(),
       "bcsla_fig7_env1.yaml:1:1: cannot open the sweep file"},
      {"figures --only bcsla-fig7b --sweeps " + (d / "none").string(),
       "--sweeps " + (d / "none").string() + ": not a directory"},
      {"figures --worlds " + (d / "none").string(),
       "--worlds " + (d / "none").string() + ": not a directory"},
      {"figures --only bcsla-fig3 -j -1", "-j"},
      {"figures --only bcsla-fig3,bcsla-fig7a --results " + (d / "other").string(),
       "other/bcsla-fig7-env1/results.csv was written by a different sweep"},
  };
  fs::create_directories(d / "other/bcsla-fig7-env1");
  spit(d / "other/bcsla-fig7-env1/results.csv",
       "point,dt,seed,outcome,steps,capture_step,collisions,min_clearance,wall_seconds\n");
  for (const auto& [args, message] : cases) {
    const Proc p = run_hunt(args + out);
    EXPECT_EQ(p.status, 2) << args << "\n" << p.out;
    EXPECT_NE(p.out.find(message), std::string::npos) << args << "\n" << p.out;
    EXPECT_FALSE(fs::exists(d / "o")) << args;
  }
}

// Ctrl-C while `hunt figures` runs a Fig. 7 sweep: exit 130, no figure written, the finished
// episodes kept; the next `hunt figures` runs only the rest.
TEST(Figures, Fig7InterruptedKeepsTheEpisodesAndGoesOn) {
  TempDir d;
  fs::create_directories(d / "sweeps");
  spit(d / "sweeps/bcsla_fig7_env1.yaml",
       "name: x\nworld: " + world("bcsla_sim2_env1.yaml") +
           "\nset: [max_steps=2000]\ngrid:\n  team.strategy: [bcsla, dslf]\n"
           "  evader.pose[0]: [5, 9]\nseeds: {from: 1, count: 6}\n");
  const std::string out = (d / "o").string(), results = (d / "o/batch/x/results.csv").string();
  const std::string sweeps = (d / "sweeps").string();
  const pid_t pid =
      spawn_hunt({"figures", "--only", "bcsla-fig7a", "--out", out, "--sweeps", sweeps, "-j", "1"});
  wait_for_lines(results, 3);
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  ASSERT_EQ(WEXITSTATUS(st), 130);
  EXPECT_FALSE(fs::exists(d / "o/bcsla-fig7a.png"));
  const size_t kept = line_count(results);
  ASSERT_GE(kept, 3u);
  ASSERT_LT(kept, 25u);  // interrupted before the end
  const std::string before = slurp(results);
  const Proc p =
      run_hunt("figures --only bcsla-fig7a --out " + out + " --sweeps " + sweeps + " -q");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(line_count(results), 25u);
  EXPECT_TRUE(fs::exists(d / "o/bcsla-fig7a.png"));
  // The kept rows are still there (the canonical rewrite sorts them; each is unchanged).
  const std::string after = slurp(results);
  std::istringstream in(before);
  for (std::string line; std::getline(in, line);)
    EXPECT_NE(after.find(line + "\n"), std::string::npos) << line;
}
