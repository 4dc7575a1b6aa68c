// What the run page shows of a strategy's thinking and its robots, and the batch page's plots:
// each robot's identity colour (render/robot_colors.h), every state entry as an event, what each
// sector hit, the fan from fan.csv, units on the DDR plots; the sweep's name as the batch
// page's title, y ranges that hold the 95% intervals, and a categorical key drawn as points.
// The browser side is tests/browser/view_test.mjs.
#include <gtest/gtest.h>
#include <zlib.h>

#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "render/draw_list.h"
#include "render/robot_colors.h"
#include "render/svg_backend.h"
#include "test_helpers.h"
#include "viewer/view_page.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

std::string unbase64(const std::string& in) {
  std::string out;
  int val = 0, bits = -8;
  for (unsigned char c : in) {
    int d = -1;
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
      continue;
    val = (val << 6) + d;
    bits += 6;
    if (bits >= 0) {
      out.push_back(static_cast<char>((val >> bits) & 0xff));
      bits -= 8;
    }
  }
  return out;
}

std::string inflate(const std::string& z) {
  std::string out(64 << 20, '\0');
  uLongf n = out.size();
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data()), &n,
                       reinterpret_cast<const Bytef*>(z.data()), z.size()),
            Z_OK);
  out.resize(n);
  return out;
}

nlohmann::json chunk(const nlohmann::json& data, size_t i) {
  return nlohmann::json::parse(inflate(unbase64(data["chunks"][i].get<std::string>())));
}

nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script id=\"hunt-data\" type=\"application/json\">";
  const size_t a = html.find(open), b = html.find("</script>", a);
  if (a == std::string::npos || b == std::string::npos) return nullptr;
  nlohmann::json d = nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
  // What grows with the run comes compressed (`bulk`: kept, views, view_of, trails).
  if (d.contains("bulk")) {
    d.update(nlohmann::json::parse(inflate(unbase64(d["bulk"].get<std::string>()))));
    d.erase("bulk");
  }
  return d;
}

}  // namespace

TEST(ViewDebugging, ABcslaRunsPageColoursItsRobotsAndListsEveryStateEntry) {
  TempDir d;
  const std::string x = (d / "x").string();
  ASSERT_EQ(
      run_hunt("run " + world("bcsla_sim1.yaml") + " --trace-sensors --quiet --out " + x).status,
      0);
  ASSERT_TRUE(fs::exists(d / "x/fan.csv"));
  const Proc v = run_hunt("view " + x);
  ASSERT_EQ(v.status, 0) << v.out;
  EXPECT_EQ(v.out.find("fan overlay"), std::string::npos) << v.out;  // no note: it is drawn
  const auto data = page_data(slurp(d / "x/view.html"));
  ASSERT_TRUE(data.is_object());
  // The identity colours are robot_hex's; the evader keeps its red.
  const auto& agents = data["agents"];
  ASSERT_EQ(agents.size(), 5u);  // four robots, the evader
  for (size_t a = 0; a + 1 < agents.size(); ++a) {
    const std::string hex = hunt::render::robot_hex(agents[a]["id"].get<int>());
    EXPECT_EQ(agents[a]["color"], hex) << a;
    // Its trail in that colour.
    bool found = false;
    for (const auto& t : data["trails"])
      if (t["a"] == a)
        found = t["svg"].get<std::string>().find("stroke=\"" + hex + "\"") != std::string::npos;
    EXPECT_TRUE(found) << "robot " << a << "'s trail is not " << hex;
  }
  EXPECT_EQ(agents.back()["color"], "#e41a1c");
  // Every overlay the live frames draw is offered, the fan from fan.csv among them.
  std::vector<std::string> offered;
  for (const auto& o : data["overlays"]) offered.push_back(o["name"]);
  EXPECT_EQ(offered, (std::vector<std::string>{"trails", "leader", "ideal", "sensors", "circles",
                                               "fan", "rod"}));
  const auto c0 = chunk(data, 0);
  EXPECT_NE(c0["s"][200][0].get<std::string>().find("class=\"ov-fan\""), std::string::npos);
  // What each sector hit: nine letters per agent and step, beside the rows.
  ASSERT_TRUE(c0["hits"].is_string());
  const std::string hits = c0["hits"];
  EXPECT_EQ(hits.size(), c0["s"].size() * 5 * 9);
  EXPECT_EQ(hits.find_first_not_of(".wore"), std::string::npos);
  EXPECT_NE(hits.find('w'), std::string::npos);
  EXPECT_NE(hits.find('r'), std::string::npos);
  // Every state entry is an event, the sightings (first and again) named as such.
  std::map<std::string, int> kinds;
  std::set<std::string> entered;
  for (const auto& e : data["events"]) {
    ++kinds[e["kind"].get<std::string>()];
    if (e.contains("state")) entered.insert(e["state"].get<std::string>());
  }
  EXPECT_GT(kinds["state"], 5) << data["events"].dump();
  // The three robots working at step 1149 see T there, lose it (predict, then search) and
  // see it again at step 1718 before catch (robot 4 failed at step 420).
  EXPECT_EQ(kinds["seen"], 3);
  EXPECT_EQ(kinds["resight"], 3);
  for (const char* s : {"search", "surround", "predict", "catch"})
    EXPECT_TRUE(entered.count(s)) << s;
}

TEST(ViewDebugging, DdrPlotsHaveUnitsOnTheirAxes) {
  TempDir d;
  const std::string x = (d / "x").string();
  ASSERT_EQ(
      run_hunt("run " + world("ddr_decrease.yaml") + " --set max_steps=200 --quiet --out " + x)
          .status,
      0);
  ASSERT_EQ(run_hunt("view " + x + " --quiet").status, 0);
  const auto data = page_data(slurp(d / "x/view.html"));
  std::map<std::string, std::string> unit = {{"L", "(m)"},  {"delta", "(°)"}, {"u1", "(m/s)"},
                                             {"u2", "(°)"}, {"u3", "(m/s)"},  {"u4", "(rad/s)"}};
  ASSERT_EQ(data["plots"].size(), 6u);
  for (const auto& p : data["plots"]) {
    const std::string svg = p["svg"], col = p["column"];
    EXPECT_NE(svg.find(unit[col]), std::string::npos) << col << " has no unit " << unit[col];
    EXPECT_NE(svg.find("t (s)"), std::string::npos) << col;
  }
}

TEST(ViewDebugging, BatchPageIsTitledByTheSweepAndItsRangesHoldTheIntervals) {
  TempDir d;
  const fs::path sweep = d / "s.yaml";
  spit(sweep, "name: the-sweep\nworld: " + world("greedy_arena.yaml") +
                  "\nset: [max_steps=2000]\ngrid:\n  team.params.tau_deg: [5, 20]\n"
                  "  team.strategy: [greedy, bcsla]\nseeds: {from: 1, count: 8}\n");
  const std::string b = (d / "folder").string();
  ASSERT_EQ(run_hunt("batch " + sweep.string() + " --quiet --jobs 2 --out " + b).status, 0);
  const Proc p = run_hunt("view " + b);
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(p.out.find("0.0 MB"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find(" kB)"), std::string::npos) << p.out;
  const std::string html = slurp(d / "folder/view.html");
  EXPECT_NE(html.find("<title>the-sweep</title>"), std::string::npos);
  EXPECT_NE(html.find("<h1 id=\"title\">the-sweep</h1>"), std::string::npos);
  // The median plots' y ranges against the intervals aggregate.csv gives.
  const std::string agg = slurp(d / "folder/aggregate.csv");
  std::vector<std::vector<std::string>> rows;
  {
    std::stringstream ss(agg);
    std::string line;
    while (std::getline(ss, line)) {
      std::vector<std::string> f;
      std::string cell;
      bool q = false;
      for (char c : line) {
        if (c == '"')
          q = !q;
        else if (c == ',' && !q)
          f.push_back(std::exchange(cell, ""));
        else
          cell += c;
      }
      f.push_back(cell);
      rows.push_back(f);
    }
  }
  const auto col = [&](const char* name) {
    return static_cast<size_t>(std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin());
  };
  const size_t lo = col("km_median_ci95_low"), hi = col("km_median_ci95_high");
  ASSERT_LT(hi, rows[0].size());
  double vmin = 1e300, vmax = -1e300;
  for (size_t r = 1; r < rows.size(); ++r)
    for (size_t c : {lo, hi})
      if (!rows[r][c].empty()) {
        vmin = std::min(vmin, std::stod(rows[r][c]));
        vmax = std::max(vmax, std::stod(rows[r][c]));
      }
  ASSERT_LT(vmin, vmax) << "no intervals to check";
  std::regex fig(
      R"re(data-column="km_median_steps" data-key="([^"]+)" data-ylim="([-\d.e]+) ([-\d.e]+)")re");
  int figures = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), fig); it != std::sregex_iterator();
       ++it) {
    ++figures;
    EXPECT_LE(std::stod((*it)[2]), vmin) << (*it)[1];
    EXPECT_GE(std::stod((*it)[3]), vmax) << (*it)[1];
  }
  EXPECT_EQ(figures, 2);
  // A categorical key (team.strategy): its series are points, no line joins them. The plot
  // against the numeric key has its lines (a polyline per series).
  const auto figure_of = [&](const std::string& column, const std::string& key) {
    const size_t a = html.find("data-column=\"" + column + "\" data-key=\"" + key + "\"");
    return a == std::string::npos ? std::string() : html.substr(a, html.find("</figure>", a) - a);
  };
  const std::string cat = figure_of("capture_rate", "team.strategy");
  const std::string num = figure_of("capture_rate", "team.params.tau_deg");
  ASSERT_FALSE(cat.empty());
  ASSERT_FALSE(num.empty());
  const auto lines_of = [](const std::string& svg, const std::string& colour) {
    size_t n = 0;
    for (size_t at = svg.find("<polyline"); at != std::string::npos;
         at = svg.find("<polyline", at + 1)) {
      // The series' line: its colour at full opacity (an interval bar is the same colour at 0.6).
      const std::string el = svg.substr(at, svg.find('>', at) - at);
      n += el.find("stroke=\"" + colour + "\"") != std::string::npos &&
           el.find("stroke-opacity") == std::string::npos;
    }
    return n;
  };
  const std::string c0 = "#1f77b4";  // render::series_color(0)
  EXPECT_EQ(lines_of(cat, c0), 0u);
  EXPECT_GE(lines_of(num, c0), 1u);
}

TEST(ViewDebugging, DashedCirclesAreDrawnOnceAndPlacedPerStep) {
  // A circles overlay's dashed circle (hundreds of points) is stored once about the origin;
  // each step places it with a <use>, at the circle's centre: the same points within the
  // SVG's rounding. A dashed line stays as it is.
  hunt::render::DrawList d(400, 400);
  d.mark("circles");
  const hunt::render::Stroke dashed(hunt::render::Color::rgb(0x555555), 1.2, {6, 4});
  d.stroke_circle({123.456, 78.9}, 40, dashed);
  d.line({0, 0}, {10, 10}, dashed);
  d.mark("circles");
  d.stroke_circle({300.5, 200.25}, 40, dashed);  // the same circle elsewhere: the same def
  hunt::CircleDefs defs;
  const hunt::ScenePieces p = hunt::scene_pieces(d, hunt::ObstaclesApart::Inline, false, &defs);
  ASSERT_EQ(defs.svg.size(), 1u);
  EXPECT_NE(p.dynamic.find("<use href=\"#hc0\" x=\"123.46\" y=\"78.9\"/>"), std::string::npos)
      << p.dynamic;
  EXPECT_NE(p.dynamic.find("<use href=\"#hc0\" x=\"300.5\" y=\"200.25\"/>"), std::string::npos);
  EXPECT_NE(p.dynamic.find("<polyline points=\"0,0 10,10\""), std::string::npos) << p.dynamic;
  EXPECT_NE(defs.svg[0].find(" id=\"hc0\""), std::string::npos);
  // The def's points, moved to the first centre, are the circle's own.
  const std::string own = hunt::render::svg_element(d.items()[0]);
  const auto numbers = [](const std::string& svg) {
    const size_t a = svg.find("points=\"") + 8;
    std::vector<double> v;
    std::stringstream ss(svg.substr(a, svg.find('"', a) - a));
    std::string xy;
    while (ss >> xy) {
      v.push_back(std::stod(xy.substr(0, xy.find(','))));
      v.push_back(std::stod(xy.substr(xy.find(',') + 1)));
    }
    return v;
  };
  const std::vector<double> a = numbers(own), b = numbers(defs.svg[0]);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 40u);
  for (size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a[i], b[i] + (i % 2 ? 78.9 : 123.456), 0.011) << i;
}
