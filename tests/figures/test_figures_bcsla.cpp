// bcsla figures: Fig. 2 draws the strategy's own angular matching, Figs. 5a–d are the
// moments of Simulation 1 the captions name, taken from the run (not fixed step numbers), in
// step order, with captions that tell what the run does there.
#include <gtest/gtest.h>

#include <algorithm>

#include "figures/figure.h"
#include "figures/figure_run.h"
#include "figure_test_helpers.h"
#include "render/render_test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

hunt::figures::Context ctx() { return figure_context(); }

std::vector<std::string> texts(const hunt::render::DrawList& list) {
  std::vector<std::string> out;
  for (const auto& item : list.items())
    if (const auto* t = std::get_if<hunt::render::TextItem>(&item)) out.push_back(t->text);
  return out;
}

bool has_text_starting(const hunt::render::DrawList& list, const std::string& prefix) {
  for (const auto& t : texts(list))
    if (t.rfind(prefix, 0) == 0) return true;
  return false;
}

int block_int(const hunt::figures::FigureRun& run, const std::string& key) {
  const std::optional<double> v = run.result.fact(key);
  if (!v) ADD_FAILURE() << "no " << key;
  return v ? static_cast<int>(*v) : -1;
}

std::string caption(const std::string& id) {
  const auto* f = hunt::figures::registry().find(id);
  if (!f) throw std::runtime_error("no figure " + id);
  return f->caption.text(ctx());
}

hunt::render::DrawList make(const std::string& id) {
  const auto* f = hunt::figures::registry().find(id);
  if (!f) throw std::runtime_error("no figure " + id);
  return f->make(ctx());
}

}  // namespace

TEST(BcslaFigures, Fig2LabelsBothAssignmentsAndTheLeadersMoves) {
  const auto list = make("bcsla-fig2");
  const auto t = texts(list);
  for (const char* letter : {"a", "b", "c", "d", "e"})
    EXPECT_NE(std::find(t.begin(), t.end(), letter), t.end()) << letter;
  // The orderly leader (2) moves every robot less than leader 1: 4.97 m against 3.43 m for
  // the five robots at 3 m, 30° apart, on r_s = 2.
  EXPECT_TRUE(has_text_starting(list, "ID 1 as the leader (×): largest move 4.97 m"));
  EXPECT_TRUE(has_text_starting(list, "ID 2 as the leader (+): largest move 3.43 m"));
}

// Figs. 5a–d are the run's moments in step order — the start, 20 steps after robot 4 fails,
// the first sighting and the capture, whatever order the run has them in — and each caption
// tells what the run does there.
TEST(BcslaFigures, Fig5ShowsTheMomentsOfSimulation1InStepOrder) {
  const auto& run = hunt::figures::shipped_run(ctx(), "bcsla_sim1.yaml");
  ASSERT_EQ(run.result.outcome, hunt::Outcome::Captured);
  const int seen = block_int(run, "first_seen_at");
  int fail = -1, failed_index = -1;
  for (size_t i = 0; i < run.spec.robots.size(); ++i)
    if (run.spec.robots[i].fail_at)
      fail = *run.spec.robots[i].fail_at, failed_index = static_cast<int>(i);
  ASSERT_GE(failed_index, 0);
  const int failed_id = run.spec.robots[failed_index].id;
  ASSERT_GT(run.result.steps, fail + 20);
  std::vector<int> want = {0, fail + 20, seen, run.result.steps};
  std::sort(want.begin(), want.end());
  std::vector<std::string> captions;
  for (int i = 0; i < 4; ++i) {
    const std::string id = std::string("bcsla-fig5") + static_cast<char>('a' + i);
    SCOPED_TRACE(id);
    EXPECT_TRUE(has_text_starting(make(id), "step " + std::to_string(want[i]) + " "));
    captions.push_back(caption(id));
    EXPECT_NE(captions.back().find("at step " + std::to_string(want[i]) + " — "), std::string::npos)
        << captions.back();
  }
  EXPECT_EQ(std::adjacent_find(want.begin(), want.end()), want.end());  // four distinct moments
  auto panel_of = [&](int step) {
    return static_cast<size_t>(std::find(want.begin(), want.end(), step) - want.begin());
  };
  // The failure: robot 4 is failed 20 steps later, not before; the caption says what the team
  // was doing when it failed, and, when that is not the pursuit, that the paper has it there.
  EXPECT_TRUE(run.at_step(fail + 20).frame.agents[failed_index].failed);
  EXPECT_FALSE(run.at_step(fail - 1).frame.agents[failed_index].failed);
  const std::string& cf = captions[panel_of(fail + 20)];
  EXPECT_NE(
      cf.find("robot " + std::to_string(failed_id) + " fails at step " + std::to_string(fail)),
      std::string::npos)
      << cf;
  bool pursuit = false;
  for (size_t i = 0; i < run.spec.robots.size(); ++i)
    if (static_cast<int>(i) != failed_index) {
      const std::string st = run.at_step(fail).frame.agents[i].state;
      pursuit = pursuit || st == "surround" || st == "catch";
    }
  if (pursuit) {
    EXPECT_NE(cf.find("re-adjust"), std::string::npos) << cf;
  } else {
    EXPECT_LT(fail, seen);
    EXPECT_NE(cf.find("while the team is still searching"), std::string::npos) << cf;
    EXPECT_NE(cf.find("T is first seen only at step " + std::to_string(seen)), std::string::npos)
        << cf;
    EXPECT_NE(cf.find("The paper narrates this failure during the pursuit"), std::string::npos)
        << cf;
    EXPECT_EQ(cf.find("the others re-adjust on"), std::string::npos)
        << cf;  // only as the paper's story
    EXPECT_TRUE(has_text_starting(
        make(std::string("bcsla-fig5") + static_cast<char>('a' + panel_of(fail + 20))),
        "Simulation 1 (" + std::string(1, static_cast<char>('a' + panel_of(fail + 20))) +
            "): robot " + std::to_string(failed_id) + " has failed, the team still searches"));
  }
  // The first sighting: the team leaves the search at that step, not before.
  EXPECT_NE(run.at_step(seen).frame.agents[0].state, "search");
  EXPECT_EQ(run.at_step(seen - 1).frame.agents[0].state, "search");
  EXPECT_NE(captions[panel_of(seen)].find("find T at step " + std::to_string(seen)),
            std::string::npos)
      << captions[panel_of(seen)];
  // The capture: the last step, captured, and its caption says so.
  ASSERT_TRUE(run.steps.back().frame.outcome);
  EXPECT_EQ(*run.steps.back().frame.outcome, hunt::Outcome::Captured);
  EXPECT_NE(captions[3].find("T is captured at step " + std::to_string(*run.result.capture_step)),
            std::string::npos)
      << captions[3];
}

// Every scene figure of both papers has a scale bar in metres (in the legend layer, whose
// only lines it draws, with its "N m" label), draws T at the evader, and its legend says T is
// the evader.
TEST(SceneFigures, HaveAScaleBarAndTAtTheEvader) {
  for (const char* id : {"bcsla-fig5a", "bcsla-fig5b", "bcsla-fig5c", "bcsla-fig5d", "lilcs-fig4a",
                         "lilcs-fig4b", "lilcs-fig4c", "lilcs-fig4d"}) {
    SCOPED_TRACE(id);
    const auto list = make(id);
    bool bar_text = false, bar_line = false, t = false, legend = false;
    for (size_t i = 0; i < list.items().size(); ++i) {
      const auto& item = list.items()[i];
      const bool scale = list.mark_of(i).layer == "legend";
      if (const auto* x = std::get_if<hunt::render::TextItem>(&item)) {
        bar_text = bar_text || (scale && x->text.size() > 2 &&
                                x->text.compare(x->text.size() - 2, 2, " m") == 0);
        t = t || x->text == "T";
        legend = legend || x->text.rfind("T: the evader", 0) == 0;
      }
      bar_line = bar_line || (scale && std::holds_alternative<hunt::render::PolylineItem>(item));
    }
    EXPECT_TRUE(bar_text && bar_line) << "no scale bar";
    EXPECT_TRUE(t) << "no T at the evader";
    EXPECT_TRUE(legend) << "the legend does not say T is the evader";
  }
}
