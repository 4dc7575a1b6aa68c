// Seed 000 figures: Fig. 2 draws the strategy's own angular matching, Figs. 5a–d are the
// moments of Simulation 1 the captions name, taken from the run (not fixed step numbers).
#include <gtest/gtest.h>

#include "apps/figures/figure.h"
#include "apps/figures/figure_run.h"
#include "render_test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

hunt::figures::Context ctx() {
  hunt::figures::Context c;
  c.worlds = fs::path(source_dir()) / "worlds";
  return c;
}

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

TEST(BcslaFigures, Fig5ShowsTheMomentsOfSimulation1) {
  const auto& run = hunt::figures::shipped_run(ctx(), "bcsla_sim1.yaml");
  ASSERT_EQ(run.result.outcome, hunt::Outcome::Captured);
  const int seen = block_int(run, "first_seen_at");
  int fail = -1;
  for (const auto& r : run.spec.robots)
    if (r.fail_at) fail = *r.fail_at;
  ASSERT_GT(fail, seen);
  ASSERT_GT(run.result.steps, fail + 20);
  EXPECT_TRUE(has_text_starting(make("bcsla-fig5a"), "step 0 "));
  EXPECT_TRUE(has_text_starting(make("bcsla-fig5b"), "step " + std::to_string(seen) + " "));
  EXPECT_TRUE(has_text_starting(make("bcsla-fig5c"), "step " + std::to_string(fail + 20) + " "));
  EXPECT_TRUE(has_text_starting(make("bcsla-fig5d"), "step " + std::to_string(run.result.steps) + " "));
  // At (b) a robot is surrounding (the team has seen T); at (c) robot 4 is failed; (d) is
  // the captured last step.
  const auto& b = run.at_step(seen).frame;
  EXPECT_NE(b.agents[0].state, "search");
  EXPECT_TRUE(run.at_step(fail + 20).frame.agents[3].failed);
  EXPECT_FALSE(run.at_step(seen).frame.agents[3].failed);
  ASSERT_TRUE(run.steps.back().frame.outcome);
  EXPECT_EQ(*run.steps.back().frame.outcome, hunt::Outcome::Captured);
}
