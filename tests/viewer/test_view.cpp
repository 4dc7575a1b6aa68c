// `hunt view`: bad directories and options are exit 2 with nothing written; the page is
// written atomically (an earlier page survives a failure whole); it is self-contained and
// embeds the repository's script and style; each step it holds is the frames' draw list, in
// the SVG backend's elements; batch pages list every grid point and link the episodes'
// pages, and leave out what aggregate.csv does not have. The browser side is tested by
// tests/browser/view_test.mjs (ctest: browser_view).
#include <gtest/gtest.h>
#include <zlib.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "test_helpers.h"
#include "recording/trace_reader.h"
#include "viewer/view_page.h"
#include "hunt/world_loader.h"
#include "physics/box2d_world.h"
#include "render/scene.h"
#include "render/svg_backend.h"
#include "strategies/catalog.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

const std::string kArena = world("greedy_arena.yaml");

std::vector<std::string> files_in(const fs::path& d) {
  std::vector<std::string> v;
  if (fs::is_directory(d))
    for (const auto& e : fs::directory_iterator(d)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

std::string unbase64(const std::string& in) {
  std::string out;
  int val = 0, bits = -8;
  for (unsigned char c : in) {
    int d;
    if (c >= 'A' && c <= 'Z')
      d = c - 'A';
    else if (c >= 'a' && c <= 'z')
      d = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      d = c - '0' + 52;
    else if (c == '+')
      d = 62;
    else if (c == '/')
      d = 63;
    else
      break;
    val = (val << 6) | d;
    bits += 6;
    if (bits >= 0) {
      out += static_cast<char>((val >> bits) & 0xff);
      bits -= 8;
    }
  }
  return out;
}

std::string inflate(const std::string& z) {
  std::string out(z.size() * 20 + 1024, '\0');
  for (;;) {
    uLongf n = out.size();
    const int rc = uncompress(reinterpret_cast<Bytef*>(out.data()), &n,
                              reinterpret_cast<const Bytef*>(z.data()), z.size());
    if (rc == Z_BUF_ERROR) {
      out.resize(out.size() * 2);
      continue;
    }
    EXPECT_EQ(rc, Z_OK);
    out.resize(n);
    return out;
  }
}

// The page's data: the JSON of <script id="hunt-data">.
nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script id=\"hunt-data\" type=\"application/json\">";
  const size_t a = html.find(open);
  if (a == std::string::npos) return nullptr;
  const size_t b = html.find("</script>", a);
  nlohmann::json d = nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
  // What grows with the run comes compressed (`bulk`: kept, views, view_of, trails).
  if (d.contains("bulk")) {
    d.update(nlohmann::json::parse(inflate(unbase64(d["bulk"].get<std::string>()))));
    d.erase("bulk");
  }
  return d;
}

// The SVG elements of a to_svg text, in order, without the document, background and clips.
std::vector<std::string> drawn_elements(const std::string& svg) {
  std::vector<std::string> v;
  std::stringstream ss(svg);
  std::string line;
  int n = 0;
  while (std::getline(ss, line)) {
    if (n++ < 3) continue;  // <?xml, <svg, background
    if (line.rfind("<clipPath", 0) == 0 || line.rfind("<g clip-path", 0) == 0 || line == "</g>" ||
        line == "</svg>")
      continue;
    v.push_back(line);
  }
  return v;
}

std::vector<std::string> element_lines(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  std::string line;
  while (std::getline(ss, line))
    if (!line.empty() && line.rfind("<g ", 0) != 0 && line != "</g>") v.push_back(line);
  return v;
}

}  // namespace

TEST(View, BadDirectoryIsExit2WithAClearMessageAndWritesNothing) {
  TempDir d;
  Proc p = run_hunt("view " + (d / "missing").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("no such directory"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(d / "missing"));

  fs::create_directories(d / "empty");
  p = run_hunt("view " + (d / "empty").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("neither a run directory (trace.csv"), std::string::npos) << p.out;
  EXPECT_TRUE(files_in(d / "empty").empty());

  // A trace without its world.
  fs::create_directories(d / "noworld");
  spit(d / "noworld/trace.csv",
       "step,time,agent,role,x,y,heading,state,leader,ideal_x,ideal_y,failed\n");
  p = run_hunt("view " + (d / "noworld").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("no world.yaml"), std::string::npos) << p.out;
  EXPECT_EQ(files_in(d / "noworld"), std::vector<std::string>{"trace.csv"});

  // A batch directory without aggregate.csv says how to make it.
  fs::create_directories(d / "batch");
  spit(d / "batch/results.csv", "point,seed,outcome,steps\n");
  p = run_hunt("view " + (d / "batch").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("hunt stats"), std::string::npos) << p.out;
  EXPECT_EQ(files_in(d / "batch"), std::vector<std::string>{"results.csv"});
}

TEST(View, BadOptionsAreExit2AndWriteNothing) {
  TempDir d;
  const std::string x = (d / "x").string();
  ASSERT_EQ(run_hunt("run " + kArena + " --set max_steps=20 --quiet --out " + x).status, 0);
  for (const char* bad : {" --size 10x10", " --size big", " --overlay sensor", " --every -1"}) {
    const Proc p = run_hunt("view " + x + bad);
    EXPECT_EQ(p.status, 2) << bad << ": " << p.out;
    EXPECT_FALSE(fs::exists(d / "x/view.html")) << bad;
  }
  EXPECT_NE(run_hunt("view " + x + " --overlay sensor").out.find("valid: sensors"),
            std::string::npos);
}

// A trace that breaks part-way: exit 2 naming the line; the page of an earlier `hunt view`
// stays as it was, and no temporary file is left beside it.
TEST(View, PageIsWrittenAtomically) {
  TempDir d;
  const std::string x = (d / "x").string();
  ASSERT_EQ(run_hunt("run " + kArena + " --set max_steps=60 --quiet --out " + x).status, 0);
  const Proc ok = run_hunt("view " + x);
  ASSERT_EQ(ok.status, 0) << ok.out;
  EXPECT_NE(ok.out.find("view.html (61 of 61 steps"), std::string::npos) << ok.out;
  const std::string before = slurp(d / "x/view.html");
  ASSERT_GT(before.size(), 10000u);
  EXPECT_EQ(files_in(d / "x"), (std::vector<std::string>{"fan.csv", "summary.json", "trace.csv",
                                                         "view.html", "world.yaml"}));

  std::string trace = slurp(d / "x/trace.csv");
  size_t at = 0;
  for (int line = 1; line < 150; ++line) at = trace.find('\n', at) + 1;
  trace.insert(at, "garbage,row\n");  // line 150
  spit(d / "x/trace.csv", trace);
  const Proc bad = run_hunt("view " + x);
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("trace.csv:150:"), std::string::npos) << bad.out;
  EXPECT_EQ(slurp(d / "x/view.html"), before);
  EXPECT_EQ(files_in(d / "x"), (std::vector<std::string>{"fan.csv", "summary.json", "trace.csv",
                                                         "view.html", "world.yaml"}));
}

TEST(View, PageIsSelfContainedAndEmbedsTheRepositorysScript) {
  TempDir d;
  const std::string x = (d / "x").string();
  ASSERT_EQ(run_hunt("run " + kArena + " --set max_steps=30 --quiet --out " + x).status, 0);
  ASSERT_EQ(run_hunt("view " + x + " --quiet").status, 0);
  const std::string html = slurp(d / "x/view.html");
  for (const char* file : {"viewer/assets/run.js", "viewer/assets/view.css"}) {
    const std::string asset = slurp(fs::path(source_dir()) / file);
    ASSERT_GT(asset.size(), 100u) << file;
    EXPECT_NE(html.find(asset), std::string::npos)
        << file << " is not embedded as it is in the repository";
  }
  // Nothing to fetch: no script or style from elsewhere, no link off the page.
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("url(http"), std::string::npos);
  std::smatch m;
  const std::regex href(R"((href|src)\s*=\s*"(https?:)?//)");
  EXPECT_FALSE(std::regex_search(html, m, href)) << m.str();
  const auto data = page_data(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["kept"].size(), 31u);
  EXPECT_EQ(data["columns"][0], "step");
  EXPECT_FALSE(data["sensors"].get<bool>());
}

// Each step the page holds is the draw list of the frames (render::draw_scene), as the SVG
// backend writes it: the page's static part, agents and overlays, header and legend, in order,
// are to_svg's elements.
TEST(View, EveryStepIsTheFramesDrawListAsSvg) {
  TempDir d;
  const std::string x = (d / "x").string();
  ASSERT_EQ(
      run_hunt("run " + kArena + " --set max_steps=40 --quiet --trace-sensors --out " + x).status,
      0);
  ASSERT_EQ(run_hunt("view " + x + " --quiet --overlay sensors,ideal,leader,rod").status, 0);
  const auto data = page_data(slurp(d / "x/view.html"));
  ASSERT_TRUE(data.is_object());
  ASSERT_EQ(data["chunks"].size(), 1u);
  const auto chunk = nlohmann::json::parse(inflate(unbase64(data["chunks"][0].get<std::string>())));
  ASSERT_EQ(chunk["s"].size(), 41u);
  EXPECT_EQ(data["statics"].size(), 1u);  // a walled world: one view, its walls stored once

  const hunt::WorldSpec spec =
      hunt::load_world_file((d / "x/world.yaml").string(), {}, hunt::strategy_catalog());
  hunt::render::SceneOptions opt;
  opt.overlays = hunt::render::parse_overlays("sensors,ideal,leader,rod");
  hunt::physics::Box2dWorld physics(spec);
  hunt::TraceReader reader((d / "x/trace.csv").string());
  std::vector<hunt::TraceRow> rows;
  std::string stat, legend;
  int k = 0;
  while (reader.next_step(rows)) {
    hunt::render::SceneFrame f = hunt::scene_frame_from_rows(spec, rows);
    if (k == 40) f.outcome = hunt::Outcome::Timeout;
    // The sensors overlay scans at the drawn pose, as the frame pipeline does.
    for (int i = 0; i < physics.agent_count(); ++i) physics.teleport(i, f.agents[i].pose.p);
    for (int i = 0; i < physics.agent_count(); ++i)
      f.agents[i].scan = physics.scan(i, f.agents[i].pose.heading);
    const auto& e = chunk["s"][k];
    // Each step's view, and with it the static part, the page stores once.
    int vi = 0;
    for (const auto& vo : data["view_of"])
      if (vo[0].get<int>() <= k) vi = vo[1].get<int>();
    stat = data["statics"][vi].get<std::string>();
    if (!e[2].is_null()) legend = e[2].get<std::string>();
    std::string page = stat;
    std::replace(page.begin(), page.end(), '\f', '\n');
    page += e[0].get<std::string>() + e[1].get<std::string>() + legend;
    const hunt::render::DrawList dl = hunt::render::draw_scene(spec, f, opt);
    EXPECT_EQ(element_lines(page), drawn_elements(hunt::render::to_svg(dl))) << "step " << k;
    EXPECT_NE(e[1].get<std::string>().find("step " + std::to_string(k) + " "), std::string::npos)
        << k;
    ++k;
  }
  EXPECT_EQ(k, 41);
}

// A world without bounds: the view follows the agents, so every step has a static part of
// its own; the obstacles are stored once (in the first step's view), not in every step's.
TEST(View, AMovingViewStoresTheObstaclesOnce) {
  TempDir d;
  const std::string x = (d / "x").string();
  ASSERT_EQ(run_hunt("run " + world("bcsla_sim2_env1.yaml") + " --set max_steps=400 -q --out " + x)
                .status,
            0);
  ASSERT_EQ(run_hunt("view " + x + " --quiet").status, 0);
  const auto data = page_data(slurp(d / "x/view.html"));
  ASSERT_TRUE(data.is_object());
  EXPECT_TRUE(data["statics"].is_null());
  ASSERT_TRUE(data["obstacles"].is_object());
  const hunt::WorldSpec spec =
      hunt::load_world_file((d / "x/world.yaml").string(), {}, hunt::strategy_catalog());
  // The first step's obstacles, as draw_scene draws them.
  hunt::TraceReader reader((d / "x/trace.csv").string());
  std::vector<hunt::TraceRow> rows;
  ASSERT_TRUE(reader.next_step(rows));
  const hunt::render::SceneFrame f = hunt::scene_frame_from_rows(spec, rows);
  const hunt::render::DrawList dl = hunt::render::draw_scene(spec, f, hunt::render::SceneOptions{});
  const hunt::ScenePieces p = hunt::scene_pieces(dl, hunt::ObstaclesApart::Keep);
  EXPECT_EQ(data["obstacles"]["svg"].get<std::string>(), p.obstacles);
  EXPECT_EQ(element_lines(p.obstacles).size(), spec.obstacles.size());
  EXPECT_EQ(element_lines(p.static_part + p.obstacles).size(),
            element_lines(hunt::scene_pieces(dl).static_part).size());
  // No step stores them again: the static parts are the frame and grid only.
  size_t statics = 0;
  for (const auto& c : data["chunks"]) {
    const auto chunk = nlohmann::json::parse(inflate(unbase64(c.get<std::string>())));
    for (const auto& e : chunk["s"])
      if (e.size() > 4 && e[4].is_string()) {
        ++statics;
        EXPECT_EQ(e[4].get<std::string>().find("<circle"), std::string::npos);
      }
  }
  EXPECT_GT(statics, 1u);
}

TEST(View, ScenePiecesSplitTheDrawListByItsMarks) {
  const hunt::WorldSpec spec = hunt::load_world_file(kArena, {}, hunt::strategy_catalog());
  hunt::render::SceneFrame f = hunt::render::initial_frame(spec);
  f.leader = 2;
  hunt::render::SceneOptions opt;
  opt.overlays = hunt::render::parse_overlays("leader,ideal");
  const hunt::render::DrawList dl = hunt::render::draw_scene(spec, f, opt);
  const hunt::ScenePieces p = hunt::scene_pieces(dl);
  ASSERT_TRUE(p.clip.has_value());
  std::string all = p.static_part;
  std::replace(all.begin(), all.end(), '\f', '\n');
  all += p.dynamic + p.header + p.legend;
  EXPECT_EQ(element_lines(all), drawn_elements(hunt::render::to_svg(dl)));
  // One group per agent, with its index, and the leader's ring in its own toggled group.
  for (int a = 0; a < 5; ++a)
    EXPECT_NE(p.dynamic.find("<g class=\"ag\" data-a=\"" + std::to_string(a) + "\">"),
              std::string::npos)
        << a;
  EXPECT_NE(p.dynamic.find("<g class=\"ov-leader\" data-a=\"1\">"), std::string::npos);
  EXPECT_NE(p.header.find("step 0"), std::string::npos);
  EXPECT_EQ(p.static_part.find("step 0"), std::string::npos);
}

TEST(View, BatchPageListsEveryPointAndLinksTheEpisodesPages) {
  TempDir d;
  const fs::path sweep = d / "s.yaml";
  spit(sweep, "name: t\nworld: " + kArena +
                  "\nset: [max_steps=40]\ngrid:\n  team.params.tau_deg: [5, 20]\n"
                  "  evader.pose: [[4, 4, 180], [0, 5, 90]]\nseeds: [3]\n");
  const std::string b = (d / "b").string();
  ASSERT_EQ(run_hunt("batch " + sweep.string() + " --traces --quiet --jobs 2 --out " + b).status,
            0);
  const Proc p = run_hunt("view " + b);
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(p.out.find("4 grid points"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("4 episode pages"), std::string::npos) << p.out;
  const std::string html = slurp(d / "b/view.html");
  for (int pt = 0; pt < 4; ++pt) {
    EXPECT_NE(html.find("<tr data-point=\"" + std::to_string(pt) + "\">"), std::string::npos) << pt;
    const std::string ep = "traces/p" + std::to_string(pt) + "_s3/view.html";
    EXPECT_NE(html.find("href=\"" + ep + "\""), std::string::npos) << ep;
    EXPECT_TRUE(fs::is_regular_file(d / "b" / ep)) << ep;
  }
  EXPECT_NE(html.find("data-column=\"capture_rate\""), std::string::npos);
  EXPECT_NE(html.find("against <code>evader.pose</code>"), std::string::npos);

  // --no-episodes: the batch page only.
  for (int pt = 0; pt < 4; ++pt)
    fs::remove(d / "b" / ("traces/p" + std::to_string(pt) + "_s3/view.html"));
  ASSERT_EQ(run_hunt("view " + b + " --no-episodes --quiet").status, 0);
  EXPECT_FALSE(fs::exists(d / "b/traces/p0_s3/view.html"));

  // An aggregate.csv without km_median_steps (an older batch): the page says so.
  const std::string agg = slurp(d / "b/aggregate.csv");
  std::stringstream ss(agg);
  std::string line, out;
  std::vector<int> keep;
  bool header = true;
  while (std::getline(ss, line)) {
    std::vector<std::string> f;
    // The values hold commas inside quotes: cut at the known columns by name instead.
    if (header) {
      const size_t at = line.find(",distinct");
      out += line.substr(0, at) + "\n";
      keep.push_back(static_cast<int>(std::count(line.begin(), line.begin() + at, ',')));
      header = false;
      continue;
    }
    // The first `keep[0]` commas outside quotes.
    int commas = 0;
    bool q = false;
    size_t i = 0;
    for (; i < line.size(); ++i) {
      if (line[i] == '"') q = !q;
      if (line[i] == ',' && !q && ++commas > keep[0]) break;
    }
    out += line.substr(0, i) + "\n";
  }
  spit(d / "b/aggregate.csv", out);
  ASSERT_EQ(run_hunt("view " + b + " --no-episodes --quiet").status, 0);
  EXPECT_NE(slurp(d / "b/view.html").find("aggregate.csv has no km_median_steps column"),
            std::string::npos);
}
