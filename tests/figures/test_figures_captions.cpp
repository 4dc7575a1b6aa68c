// The captions of the figures of runs are written from the runs: every number a caption of
// the BCSLA paper's Fig. 5 or of lilcs states is a fact of its run (a step where a robot's state
// changes, the capture, a failure, the teleport, a summary fact, the step the figure shows) or
// of its world (robot ids, the arena, the teleport point, a distance at the start) — none is
// left from an older run. The DDR captions state the runs' alignment time and controls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "figures/figure.h"
#include "figures/figure_run.h"
#include "figure_test_helpers.h"
#include "render/render_test_helpers.h"

using namespace hunt;
using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

hunt::figures::Context ctx() { return figure_context(); }

const hunt::figures::Figure& figure(const std::string& id) { return figure_by_id(id); }

// The steps a caption of `run` may name, computed here from the frames and the summary: 0,
// the last step, the first and last step of every stretch of one state of every robot, the
// capture, the world's failures and events, and the summary's *_at facts.
std::set<int> fact_steps(const figures::FigureRun& run) {
  std::set<int> f = {0, run.steps.back().frame.step};
  const size_t n = run.spec.robots.size();
  for (size_t i = 0; i < n; ++i) {
    std::string prev;
    int prev_step = -1;
    for (const auto& s : run.steps) {
      const auto& a = s.frame.agents[i];
      const std::string st = a.failed ? "failed" : a.state;
      if (st != prev) {
        f.insert(s.frame.step);
        if (prev_step >= 0) f.insert(prev_step);
      }
      prev = st;
      prev_step = s.frame.step;
    }
  }
  if (run.result.capture_step) f.insert(*run.result.capture_step);
  for (const auto& r : run.spec.robots)
    if (r.fail_at) f.insert(*r.fail_at);
  for (const auto& e : run.spec.events) f.insert(e.at);
  if (run.result.block)
    for (const auto& key : {"first_seen_at", "first_surround_at", "first_catch_at"})
      if (const auto v = run.result.fact(key)) f.insert(static_cast<int>(*v));
  return f;
}

// The scene header's "step N …" of a snapshot figure.
std::optional<int> header_step(const render::DrawList& d) {
  static const std::regex re("^step ([0-9]+) ");
  std::smatch m;
  for (const auto& it : d.items())
    if (const auto* t = std::get_if<render::TextItem>(&it); t && std::regex_search(t->text, m, re))
      return std::stoi(m[1]);
  return std::nullopt;
}

// The numbers after "step" / "steps" ("step 8", "steps 11 and 1", "steps 51–70").
std::vector<int> step_numbers(const std::string& c) {
  static const std::regex re("steps? ([0-9]+(?:(?:, | and |–)[0-9]+)*)");
  static const std::regex num("[0-9]+");
  std::vector<int> out;
  for (std::sregex_iterator it(c.begin(), c.end(), re), end; it != end; ++it) {
    const std::string g = (*it)[1];
    for (std::sregex_iterator jt(g.begin(), g.end(), num); jt != end; ++jt)
      out.push_back(std::stoi(jt->str()));
  }
  return out;
}

// Every number of a caption, as written: "8", "4.4", "−2". The head ("LILCS paper, Fig. 4(a):"),
// world file names and markup names with an index (ts_1, S_{max}, P_1) are not numbers of
// the run.
std::vector<std::string> all_numbers(std::string c) {
  c = std::regex_replace(c, std::regex("^[A-Z]+ paper, Fig\\. [0-9]+(\\([a-d]\\))?: "), "");
  c = std::regex_replace(c, std::regex("worlds/[A-Za-z0-9_]+\\.yaml"), "");
  c = std::regex_replace(c, std::regex("[A-Za-z]+_(\\{[^}]*\\}|[A-Za-z0-9]+)"), "");
  static const std::regex num("(−|-)?[0-9]+(\\.[0-9]+)?");
  std::vector<std::string> out;
  for (std::sregex_iterator it(c.begin(), c.end(), num), end; it != end; ++it)
    out.push_back(it->str());
  return out;
}

std::string short_num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  std::string s = buf;
  if (s[0] == '-') s = "−" + s.substr(1);
  return s;
}

struct Case {
  const char* id;
  const char* world;
};

const Case kCases[] = {
    {"bcsla-fig5a", "bcsla_sim1.yaml"}, {"bcsla-fig5b", "bcsla_sim1.yaml"},
    {"bcsla-fig5c", "bcsla_sim1.yaml"}, {"bcsla-fig5d", "bcsla_sim1.yaml"},
    {"lilcs-fig1", "lilcs_sim1.yaml"},  {"lilcs-fig2", "lilcs_sim1.yaml"},
    {"lilcs-fig3", "lilcs_sim2.yaml"},  {"lilcs-fig4a", "lilcs_sim3.yaml"},
    {"lilcs-fig4b", "lilcs_sim3.yaml"}, {"lilcs-fig4c", "lilcs_sim3.yaml"},
    {"lilcs-fig4d", "lilcs_sim3.yaml"}, {"lilcs-fig5", "lilcs_sim3.yaml"},
};

}  // namespace

TEST(FigureCaptions, EveryStepNumberIsAFactOfTheRun) {
  for (const Case& k : kCases) {
    SCOPED_TRACE(k.id);
    const figures::Figure& f = figure(k.id);
    EXPECT_TRUE(f.caption.written_from_runs());
    const figures::FigureRun& run = figures::shipped_run(ctx(), k.world);
    std::set<int> facts = fact_steps(run);
    if (const auto s = header_step(f.make(ctx()))) facts.insert(*s);  // the step the snapshot shows
    const std::string c = f.caption.text(ctx());
    const auto steps = step_numbers(c);
    EXPECT_FALSE(steps.empty()) << c;
    for (int s : steps)
      EXPECT_TRUE(facts.count(s)) << "step " << s << " is no fact of the run: " << c;
  }
}

TEST(FigureCaptions, EveryNumberComesFromTheRunOrItsWorld) {
  for (const Case& k : kCases) {
    SCOPED_TRACE(k.id);
    const figures::Figure& f = figure(k.id);
    const figures::FigureRun& run = figures::shipped_run(ctx(), k.world);
    std::set<std::string> allowed;
    for (int s : fact_steps(run)) allowed.insert(std::to_string(s));
    if (const auto s = header_step(f.make(ctx()))) allowed.insert(std::to_string(*s));
    for (const auto& r : run.spec.robots) allowed.insert(std::to_string(r.id));
    // The world: the arena's size, the sensing range, the teleport point, distances at the
    // start beyond the sensing range; m_state's levels 1–4 (Fig. 2's legend).
    if (run.spec.bounds) {
      allowed.insert(short_num(run.spec.bounds->xmax - run.spec.bounds->xmin));
      allowed.insert(short_num(run.spec.bounds->ymax - run.spec.bounds->ymin));
    }
    allowed.insert(short_num(run.spec.robots.front().sensing_range));
    for (const auto& e : run.spec.events)
      if (e.kind == Event::Kind::TeleportEvader)
        allowed.insert(short_num(e.position.x())), allowed.insert(short_num(e.position.y()));
    for (const auto& r : run.spec.robots) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.1f", (r.pose.p - run.spec.evader.pose.p).norm());
      allowed.insert(buf);
    }
    if (std::string(k.id) == "lilcs-fig2")
      for (const char* lv : {"1", "2", "3", "4"}) allowed.insert(lv);
    const std::string c = f.caption.text(ctx());
    for (const auto& n : all_numbers(c))
      EXPECT_TRUE(allowed.count(n)) << "'" << n << "' is not the run's: " << c;
  }
}

// The captions hunt figures prints and writes are those of the runs it draws: the caption of a
// figure made with a context is written from that context's worlds.
TEST(FigureCaptions, CaptionsFollowTheContextFiguresAreMadeWith) {
  const figures::Figure& f = figure("lilcs-fig4d");
  (void)f.make(ctx());
  EXPECT_EQ(static_cast<std::string>(f.caption), f.caption.text(ctx()));
  const figures::FigureRun& run = figures::shipped_run(ctx(), "lilcs_sim3.yaml");
  EXPECT_NE(static_cast<std::string>(f.caption).find("at step " +
                                                     std::to_string(*run.result.capture_step)),
            std::string::npos);
  // A caption that cannot be written says why, after its head.
  figures::Context none;
  none.worlds = "/nonexistent-worlds";
  const std::string broken = f.caption.text(none);
  EXPECT_EQ(
      broken.rfind("LILCS paper, Fig. 4(d): (this caption is written from the shipped run", 0), 0u)
      << broken;
}

// The DDR's u3 and u4 captions: the run's alignment time, and what the controls do after it.
TEST(FigureCaptions, DdrControlCaptionsStateTheRunsAlignment) {
  for (int sim : {1, 2}) {
    SCOPED_TRACE("Simulation " + std::to_string(sim));
    const figures::FigureRun& run =
        figures::shipped_run(ctx(), sim == 1 ? "ddr_decrease.yaml" : "ddr_increase.yaml", {}, 1);
    const auto t = run.result.fact("align_time");
    ASSERT_TRUE(t);
    char at[32];
    std::snprintf(at, sizeof at, "t = %.4f s", *t);
    const std::string u3 =
        figure("ddr-fig" + std::to_string(sim == 1 ? 13 : 22)).caption.text(ctx());
    const std::string u4 =
        figure("ddr-fig" + std::to_string(sim == 1 ? 14 : 23)).caption.text(ctx());
    EXPECT_NE(u3.find(std::string("while aligning (until ") + at + ")"), std::string::npos) << u3;
    EXPECT_NE(u3.find(sim == 1 ? "then −V_p^{max} (backwards) at every tick to the goal"
                               : "then +V_p^{max} at every tick to the goal"),
              std::string::npos)
        << u3;
    EXPECT_NE(u4.find(std::string("exactly 0 from the end of the alignment (") + at + ")"),
              std::string::npos)
        << u4;
    for (const std::string& c : {u3, u4}) EXPECT_EQ(c.find("one-tick"), std::string::npos) << c;
  }
}
