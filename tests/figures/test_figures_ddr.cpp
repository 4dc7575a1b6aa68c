// the DDR paper's figures (ddr-fig3 … ddr-fig25) read back from their draw lists: the axes are
// recovered from the tick labels the figure itself prints, the curves are found by the colour
// their legend entry shows, and what they draw is compared with strategies/ddr/analysis.h and
// with the shipped runs' trace columns (the in-process run of figures/figure_run.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "figures/figure.h"
#include "figures/figure_run.h"
#include "render/svg_backend.h"
#include "figure_test_helpers.h"
#include "render/render_test_helpers.h"
#include "strategies/ddr/analysis.h"
#include "strategies/ddr/bounded.h"

using namespace hunt;
using namespace hunt_test;
namespace fs = std::filesystem;
using render::DrawList;

namespace {

hunt::figures::Context ctx() { return figure_context(); }

DrawList make(const std::string& id) {
  const figures::Figure* f = figures::registry().find(id);
  if (!f) throw std::runtime_error("no figure " + id);
  return f->make(ctx());
}

const figures::FigureRun& run_of(int sim) {
  return figures::shipped_run(ctx(), sim == 1 ? "ddr_decrease.yaml" : "ddr_increase.yaml", {}, 1);
}

ddr::Bounds paper_bounds() {
  const WorldSpec w = figures::load_shipped_world(ctx(), "ddr_decrease.yaml");
  return {w.robots.at(0).v_max, w.evader.v_max, w.robots.at(0).b};
}

// A tick label's value: "1.5", "−0.2", "0", "π", "−3π/4", "5π/12". Anything else is not a tick.
std::optional<double> tick_value(std::string s) {
  const std::string minus = "\u2212";
  double sign = 1;
  if (s.rfind(minus, 0) == 0) sign = -1, s = s.substr(minus.size());
  const size_t pi = s.find("π");
  if (pi == std::string::npos) {
    if (s.empty() || s.find_first_not_of("0123456789.") != std::string::npos) return std::nullopt;
    return sign * std::stod(s);
  }
  const std::string a = s.substr(0, pi), rest = s.substr(pi + std::string("π").size());
  if (a.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  double den = 1;
  if (!rest.empty()) {
    if (rest[0] != '/' || rest.size() < 2 ||
        rest.find_first_not_of("0123456789", 1) != std::string::npos)
      return std::nullopt;
    den = std::stod(rest.substr(1));
  }
  return sign * (a.empty() ? 1.0 : std::stod(a)) * kPi / den;
}

// pixel = a + b·value on each axis, from the two tick labels furthest apart (tick labels sit
// within a pixel of their tick).
struct Axes {
  double ax = 0, bx = 1, ay = 0, by = 1;
  Vec2 to_px(const Vec2& d) const { return {ax + bx * d.x(), ay + by * d.y()}; }
  Vec2 to_data(const Vec2& p) const { return {(p.x() - ax) / bx, (p.y() - ay) / by}; }
  double px_x(double n) const { return n / std::abs(bx); }  // n pixels in data units
  double px_y(double n) const { return n / std::abs(by); }
};

Axes axes_of(const DrawList& d) {
  std::vector<std::pair<double, double>> xs, ys;  // (value, pixel)
  for (const auto& it : d.items())
    if (const auto* t = std::get_if<render::TextItem>(&it)) {
      if (t->style.rotation != 0.0) continue;
      const auto v = tick_value(t->text);
      if (!v) continue;
      if (t->style.anchor == render::Anchor::Center && t->style.valign == render::VAlign::Top)
        xs.emplace_back(*v, t->pos.x());
      if (t->style.anchor == render::Anchor::Right && t->style.valign == render::VAlign::Middle)
        ys.emplace_back(*v, t->pos.y());
    }
  EXPECT_GE(xs.size(), 2u);
  EXPECT_GE(ys.size(), 2u);
  Axes a;
  if (xs.size() < 2 || ys.size() < 2) return a;
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  a.bx = (xs.back().second - xs.front().second) / (xs.back().first - xs.front().first);
  a.ax = xs.front().second - a.bx * xs.front().first;
  // The y tick label sits at the tick's pixel row; the x tick label 8 px below the axis, at
  // the tick's column. (Plot::draw: ax.x0 − 8 and ax.y1 + 8.)
  a.by = (ys.back().second - ys.front().second) / (ys.back().first - ys.front().first);
  a.ay = ys.front().second - a.by * ys.front().first;
  return a;
}

// The colour of a legend entry's sample: the item drawn just before its label.
std::optional<render::Color> legend_color(const DrawList& d, const std::string& label) {
  const auto& items = d.items();
  for (size_t i = 0; i < items.size(); ++i) {
    const auto* t = std::get_if<render::TextItem>(&items[i]);
    if (!t || t->text != label || t->style.anchor != render::Anchor::Left) continue;
    for (size_t j = i; j-- > 0;) {
      if (const auto* l = std::get_if<render::PolylineItem>(&items[j])) return l->stroke.color;
      if (const auto* p = std::get_if<render::PolygonItem>(&items[j]); p && p->fill)
        return *p->fill;
      if (const auto* c = std::get_if<render::CircleItem>(&items[j]); c && c->fill) return *c->fill;
    }
  }
  ADD_FAILURE() << "no legend entry '" << label << "'";
  return std::nullopt;
}

std::vector<const render::PolylineItem*> polylines(const DrawList& d, const render::Color& c) {
  std::vector<const render::PolylineItem*> out;
  for (const auto& it : d.items())
    if (const auto* l = std::get_if<render::PolylineItem>(&it); l && l->stroke.color == c)
      out.push_back(l);
  return out;
}

// The data points of the longest polyline drawn in the colour of legend entry `label`.
std::vector<Vec2> curve(const DrawList& d, const Axes& a, const std::string& label) {
  const auto c = legend_color(d, label);
  if (!c) return {};
  const render::PolylineItem* best = nullptr;
  for (const auto* l : polylines(d, *c))
    if (!best || l->pts.size() > best->pts.size()) best = l;
  std::vector<Vec2> out;
  if (best)
    for (const auto& p : best->pts) out.push_back(a.to_data(p));
  return out;
}

bool inside_even_odd(const std::vector<std::vector<Vec2>>& rings, const Vec2& p) {
  bool in = false;
  for (const auto& r : rings)
    for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
      if ((r[i].y() > p.y()) != (r[j].y() > p.y()) &&
          p.x() < (r[j].x() - r[i].x()) * (p.y() - r[i].y()) / (r[j].y() - r[i].y()) + r[i].x())
        in = !in;
  return in;
}

std::vector<const render::PathItem*> paths(const DrawList& d) {
  std::vector<const render::PathItem*> out;
  for (const auto& it : d.items())
    if (const auto* p = std::get_if<render::PathItem>(&it)) out.push_back(p);
  return out;
}

// The title: the topmost bold text.
std::string title_of(const DrawList& d) {
  const render::TextItem* top = nullptr;
  for (const auto& it : d.items())
    if (const auto* t = std::get_if<render::TextItem>(&it);
        t && t->style.bold && (!top || t->pos.y() < top->pos.y()))
      top = t;
  return top ? top->text : "";
}

// The run's column `name` for `agent` as (time, value), finite values only.
std::vector<Vec2> run_column(const figures::FigureRun& r, const std::string& name, int agent) {
  std::vector<Vec2> out;
  for (const auto& q : r.series(name, agent))
    if (std::isfinite(q.y())) out.push_back(q);
  return out;
}

// Every drawn vertex is within `tol` pixels (on both axes) of a point of `data`, and the
// extremes of `data` are drawn (within `tol` pixels): a curve of the data, spikes included.
void expect_draws(const std::vector<Vec2>& drawn, const std::vector<Vec2>& data, const Axes& a,
                  double tol = 2.0) {
  ASSERT_GE(drawn.size(), 100u);
  ASSERT_FALSE(data.empty());
  const double tt = a.px_x(tol), tv = a.px_y(tol);
  size_t bad = 0;
  for (const auto& v : drawn) {
    auto it = std::lower_bound(data.begin(), data.end(), v.x() - tt,
                               [](const Vec2& q, double t) { return q.x() < t; });
    bool ok = false;
    for (; it != data.end() && it->x() <= v.x() + tt && !ok; ++it)
      ok = std::abs(it->y() - v.y()) <= tv;
    if (!ok && ++bad <= 3)
      ADD_FAILURE() << "drawn (" << v.x() << ", " << v.y() << ") is not in the run";
  }
  EXPECT_EQ(bad, 0u);
  auto lo = [](const std::vector<Vec2>& s) {
    return std::min_element(s.begin(), s.end(),
                            [](const Vec2& p, const Vec2& q) { return p.y() < q.y(); })
        ->y();
  };
  auto hi = [](const std::vector<Vec2>& s) {
    return std::max_element(s.begin(), s.end(),
                            [](const Vec2& p, const Vec2& q) { return p.y() < q.y(); })
        ->y();
  };
  EXPECT_NEAR(lo(drawn), lo(data), tv);
  EXPECT_NEAR(hi(drawn), hi(data), tv);
  EXPECT_NEAR(drawn.front().x(), data.front().x(), tt);
  EXPECT_NEAR(drawn.back().x(), data.back().x(), tt);
  EXPECT_NEAR(drawn.back().y(), data.back().y(), tv);
}

std::string fig_id(int n) { return "ddr-fig" + std::to_string(n); }

}  // namespace

TEST(DdrFigures, RegisteredInThePapersOrderAfterFig2) {
  std::vector<std::string> ids;
  for (const auto& f : figures::registry().all())
    if (f.id.rfind("ddr-", 0) == 0) ids.push_back(f.id);
  std::vector<std::string> want = {"ddr-fig2", "ddr-fig3", "ddr-fig4"};
  for (int n = 8; n <= 25; ++n) want.push_back(fig_id(n));
  EXPECT_EQ(ids, want);
  for (const auto& f : figures::registry().all())
    if (f.id.rfind("ddr-fig", 0) == 0) {
      EXPECT_NE(f.caption.text(ctx()).find("Fig. " + f.id.substr(7) + ":"), std::string::npos)
          << f.id;
    }
}

// The shading: two filled regions; every point away from M = 0 lies in exactly one of them,
// the reddish one exactly where analysis' M(L, δ) > 0.
TEST(DdrFigures, SignRegionsAgreeWithM) {
  const ddr::Bounds k = paper_bounds();
  struct Case {
    int fig;
    double unit;  // radians per plotted δ unit
    double L1, d0, d1;
  };
  for (const Case& c :
       {Case{3, 1.0, 6.0, -kPi, kPi}, Case{4, 1.0, 6.0, 0.0, kPi / 2},
        Case{8, kPi / 180, 2.5, -10.0, 90.0}, Case{17, kPi / 180, 3.5, -10.0, 90.0}}) {
    SCOPED_TRACE(fig_id(c.fig));
    const DrawList d = make(fig_id(c.fig));
    const Axes a = axes_of(d);
    const auto ps = paths(d);
    ASSERT_EQ(ps.size(), 2u);
    const bool first_red = ps[0]->fill.r > ps[0]->fill.b;
    ASSERT_NE(first_red, ps[1]->fill.r > ps[1]->fill.b);  // one reddish, one bluish
    const render::PathItem* pos = first_red ? ps[0] : ps[1];
    const render::PathItem* neg = first_red ? ps[1] : ps[0];
    int n_pos = 0, n_neg = 0;
    for (int i = 1; i < 60; ++i)
      for (int j = 1; j < 60; ++j) {
        const double L = c.L1 * i / 60, dl = c.d0 + (c.d1 - c.d0) * j / 60;
        const double m = ddr::M(L, dl * c.unit, k);
        if (std::abs(m) < 0.04) continue;
        const Vec2 px = a.to_px({L, dl});
        const bool in_pos = inside_even_odd(pos->rings, px),
                   in_neg = inside_even_odd(neg->rings, px);
        EXPECT_NE(in_pos, in_neg) << "L = " << L << ", δ = " << dl;
        EXPECT_EQ(in_pos, m > 0) << "L = " << L << ", δ = " << dl << ", M = " << m;
        (m > 0 ? n_pos : n_neg)++;
      }
    EXPECT_GT(n_pos, 100);
    EXPECT_GT(n_neg, 100);
    if (c.fig != 3) {  // fig. 3's regions are labelled in the plot, the others in the legend
      const auto lp = legend_color(d, "M > 0: the OA breaks tracking");
      ASSERT_TRUE(lp.has_value());
      EXPECT_EQ(*lp, pos->fill);
    }
  }
}

// The thick M = 0 curves: on M = 0 to within a pixel, starting at L_o* (eq. 32, δ* = 0), in
// every quadrant of Fig. 3 and the first of Fig. 4.
TEST(DdrFigures, ZeroCurvesLieOnMZeroAndStartAtLoStar) {
  const ddr::Bounds k = paper_bounds();
  const DrawList d4 = make("ddr-fig4");
  const auto zero = legend_color(d4, "M(L, δ) = 0: δ = δ^*(L) (Lemma 1)");
  ASSERT_TRUE(zero.has_value());
  for (int fig : {3, 4}) {
    SCOPED_TRACE(fig_id(fig));
    const DrawList d = make(fig_id(fig));
    const Axes a = axes_of(d);
    std::vector<std::vector<Vec2>> lines;
    for (const auto* l : polylines(d, *zero))
      if (l->pts.size() > 100 && l->stroke.width >= 2.5) {
        lines.emplace_back();
        for (const auto& p : l->pts) lines.back().push_back(a.to_data(p));
      }
    ASSERT_EQ(lines.size(), fig == 3 ? 4u : 1u);
    std::vector<double> mid_delta;
    for (const auto& line : lines) {
      double Lmin = 1e9;
      for (const auto& q : line) {
        EXPECT_NEAR(ddr::M(q.x(), q.y(), k), 0.0, 0.03) << "(" << q.x() << ", " << q.y() << ")";
        Lmin = std::min(Lmin, q.x());
      }
      EXPECT_NEAR(Lmin, ddr::L_o_star(k), a.px_x(2.0));
      mid_delta.push_back(line[line.size() / 2].y());
    }
    // One branch per quadrant: δ*, −δ*, π − δ*, −π + δ*.
    std::sort(mid_delta.begin(), mid_delta.end());
    if (fig == 3) {
      EXPECT_LT(mid_delta[0], -kPi / 2);
      EXPECT_TRUE(mid_delta[1] > -kPi / 2 && mid_delta[1] < 0);
      EXPECT_TRUE(mid_delta[2] > 0 && mid_delta[2] < kPi / 2);
      EXPECT_GT(mid_delta[3], kPi / 2);
    } else {
      EXPECT_TRUE(mid_delta[0] > 0 && mid_delta[0] < ddr::delta_star_limit(k));
    }
  }
}

// Figs 8 and 17: from (2, 40°) to the goal band, inside M < 0 all the way, ending where the run
// ends.
TEST(DdrFigures, LDeltaTrajectoriesRunFromTheStartIntoTheGoalBand) {
  const ddr::Bounds k = paper_bounds();
  for (int sim : {1, 2}) {
    SCOPED_TRACE("Simulation " + std::to_string(sim));
    const DrawList d = make(fig_id(sim == 1 ? 8 : 17));
    const Axes a = axes_of(d);
    const auto traj = curve(d, a, "trajectory (L(t), δ(t))");
    ASSERT_GE(traj.size(), 50u);
    const auto& r = run_of(sim);
    const auto p = ddr::BoundedParams::from(r.spec.team.params);
    EXPECT_NEAR(traj.front().x(), 2.0, a.px_x(1.5));
    EXPECT_NEAR(traj.front().y(), 40.0, a.px_y(1.5));
    EXPECT_NEAR(traj.back().x(), p.L_goal, p.epsilon);
    EXPECT_NEAR(traj.back().x(), run_column(r, "L", 0).back().y(), a.px_x(1.5));
    EXPECT_NEAR(traj.back().y(), 0.0, a.px_y(1.5));
    for (const auto& q : traj) EXPECT_LT(ddr::M(q.x(), deg2rad(q.y()), k), 0.0);
    // L_B* (thick, dashed): a vertical line at analysis' L_B* (eq. 36, Remark 1's L_o).
    const double LB = ddr::L_B_star(k, p.epsilon);
    char lb[32];
    std::snprintf(lb, sizeof lb, "%.2f", LB);
    const auto cb = legend_color(d, std::string("L_B^* = L_o + ε = ") + lb + " m");
    ASSERT_TRUE(cb.has_value());
    int lines = 0;
    for (const auto* l : polylines(d, *cb))
      if (l->stroke.width >= 2.5 && l->pts.size() == 2 && l->pts[0].x() == l->pts[1].x()) {
        EXPECT_NEAR(a.to_data(l->pts[0]).x(), LB, a.px_x(1.5));
        EXPECT_FALSE(l->stroke.dash.empty());
        ++lines;
      }
    EXPECT_EQ(lines, 1);
  }
}

// Figs 10–16 and 19–25 draw the run's columns: L, the evader's u1 and u2, u3, u4, φ', δ.
TEST(DdrFigures, TimeSeriesAreTheRunsColumnsWithTheirExtremes) {
  struct Case {
    int offset;  // from the sim's first figure
    const char* label1;
    const char* label2;
    const char* column;
    bool evader;
  };
  const Case cases[] = {
      {2, "L(t)", "L(t)", "L", false},
      {3, "u_1(t), the OA's command", "u_1(t), the OA's command", "oa_u1", true},
      {4, "u_2(t), the OA's command (u_2^* of eq. 19 in step (i))", "", "oa_u2", true},
      {5, "u_3(t): u_3^* (eq. 16) in step (i), −V_p^{max} (backwards) in step (ii)",
       "u_3(t): u_3^* (eq. 16) in step (i), +V_p^{max} in step (ii)", "u3", false},
      {6, "u_4(t)", "u_4(t)", "u4", false},
      {7, "φ'(t): eq. 17 in step (i), 0 on the straight sub-motions",
       "φ'(t): eq. 17 in step (i), 0 on the straight sub-motions", "phi_dot", false},
      {8, "δ(t)", "δ(t)", "delta", false},
  };
  for (int sim : {1, 2}) {
    const auto& r = run_of(sim);
    const int evader = static_cast<int>(r.spec.robots.size());
    for (const Case& c : cases) {
      const std::string label = sim == 1 ? c.label1 : c.label2;
      if (label.empty())
        continue;  // Simulation 2 plots u2 in (−180°, 180°], not the column's range
      const int fig = (sim == 1 ? 8 : 17) + c.offset;
      SCOPED_TRACE(fig_id(fig) + " " + c.column);
      const DrawList d = make(fig_id(fig));
      const Axes a = axes_of(d);
      expect_draws(curve(d, a, label), run_column(r, c.column, c.evader ? evader : 0), a);
    }
  }
  // Simulation 1's L(t): 2 m while the DDR aligns, then down to the run's final L.
  const DrawList d = make("ddr-fig10");
  const Axes a = axes_of(d);
  const auto L = curve(d, a, "L(t)");
  ASSERT_FALSE(L.empty());
  EXPECT_NEAR(L.front().y(), 2.0, a.px_y(1.0));
  EXPECT_NEAR(L.back().y(), 1.25, 0.2);
}

// After the first step (i) the DDR never re-aligns: u4 is exactly 0 from the end of the
// alignment to the goal, in the run and in Figs 14 and 23, where every drawn vertex after the
// alignment lies on the u4 = 0 line (pixel for pixel). The thinning for drawing still keeps
// every tick's extremes: no tick's u4 lies outside what is drawn within a pixel and a half of
// its time. No re-alignment note is drawn.
TEST(DdrFigures, U4IsZeroFromTheFirstAlignmentToTheGoal) {
  for (int sim : {1, 2}) {
    SCOPED_TRACE("Simulation " + std::to_string(sim));
    const auto& r = run_of(sim);
    const auto t_align = r.result.fact("align_time");
    ASSERT_TRUE(t_align);
    const int c4 = r.column("u4");
    size_t after = 0;
    for (const auto& st : r.steps) {
      if (st.frame.step == 0) continue;
      if (st.frame.time <= *t_align + 0.5 * r.spec.dt) {
        EXPECT_EQ(st.frame.agents[0].state, "align") << st.frame.step;
        continue;
      }
      ++after;
      EXPECT_NE(st.frame.agents[0].state, "align") << st.frame.step;
      if (st.extra[0][c4] != 0.0)
        ADD_FAILURE() << "u4 = " << st.extra[0][c4] << " at step " << st.frame.step;
    }
    ASSERT_GT(after, 10000u);  // step (ii) lasts thousands of ticks, to the goal
    EXPECT_EQ(r.result.outcome, Outcome::GoalReached);

    const DrawList d = make(fig_id(sim == 1 ? 14 : 23));
    const Axes a = axes_of(d);
    const auto c = legend_color(d, "u_4(t)");
    ASSERT_TRUE(c.has_value());
    const render::PolylineItem* u4 = nullptr;
    for (const auto* l : polylines(d, *c))
      if (!u4 || l->pts.size() > u4->pts.size()) u4 = l;
    ASSERT_NE(u4, nullptr);
    // The u4 = 0 reference line: the one horizontal grey line.
    std::optional<double> zero_y;
    for (const auto* l : polylines(d, render::Color::rgb(0x999999)))
      if (l->pts.size() == 2 && l->pts[0].y() == l->pts[1].y()) zero_y = l->pts[0].y();
    ASSERT_TRUE(zero_y);
    EXPECT_NEAR(a.to_data({0, *zero_y}).y(), 0.0, a.px_y(0.5));
    size_t on_zero = 0;
    for (const auto& p : u4->pts) {
      if (a.to_data(p).x() <= *t_align + a.px_x(1.0)) continue;
      EXPECT_EQ(p.y(), *zero_y) << "t = " << a.to_data(p).x() << ", u4 = " << a.to_data(p).y();
      ++on_zero;
    }
    EXPECT_GE(on_zero, 100u);
    EXPECT_NEAR(a.to_data(u4->pts.back()).x(), r.steps.back().frame.time, a.px_x(1.0));
    // Every tick within what is drawn around its time.
    std::vector<Vec2> drawn;
    for (const auto& p : u4->pts) drawn.push_back(a.to_data(p));
    std::sort(drawn.begin(), drawn.end(),
              [](const Vec2& p, const Vec2& q) { return p.x() < q.x(); });
    const double tt = a.px_x(1.5), tv = a.px_y(1.0);
    size_t outside = 0;
    for (const auto& q : run_column(r, "u4", 0)) {
      auto it = std::lower_bound(drawn.begin(), drawn.end(), q.x() - tt,
                                 [](const Vec2& p, double t) { return p.x() < t; });
      double lo = 1e300, hi = -1e300;
      for (; it != drawn.end() && it->x() <= q.x() + tt; ++it)
        lo = std::min(lo, it->y()), hi = std::max(hi, it->y());
      if ((q.y() < lo - tv || q.y() > hi + tv) && ++outside <= 3)
        ADD_FAILURE() << "tick t = " << q.x() << ", u4 = " << q.y() << " outside the drawn [" << lo
                      << ", " << hi << "]";
    }
    EXPECT_EQ(outside, 0u);
    for (const auto& it : d.items())
      if (const auto* t = std::get_if<render::TextItem>(&it)) {
        EXPECT_EQ(t->text.find("re-alignment"), std::string::npos) << t->text;
      }
  }
}

// Figs 9 and 18: the paths start at the world's poses and end at the run's, one unit is as
// long on both axes, and the DDR glyphs point along θ_p: 40° at the start, along the rod
// (from the OA to the DDR, δ = 0) at the end.
TEST(DdrFigures, EuclideanTrajectoriesStartAtTheWorldPosesWithEqualAspect) {
  for (int sim : {1, 2}) {
    SCOPED_TRACE("Simulation " + std::to_string(sim));
    const auto& r = run_of(sim);
    const DrawList d = make(fig_id(sim == 1 ? 9 : 18));
    const Axes a = axes_of(d);
    EXPECT_NEAR(std::abs(a.bx), std::abs(a.by), 0.01 * std::abs(a.bx));
    const auto ddr_path = curve(d, a, "DDR (pursuer) path");
    const auto oa_path = curve(d, a, "OA (evader) path");
    ASSERT_GE(ddr_path.size(), 20u);
    ASSERT_GE(oa_path.size(), 20u);
    const double tol = a.px_x(1.5);
    EXPECT_NEAR((ddr_path.front() - Vec2(3, 0)).norm(), 0.0, tol);
    EXPECT_NEAR((oa_path.front() - Vec2(1, 0)).norm(), 0.0, tol);
    const auto& last = r.steps.back().frame;
    EXPECT_NEAR((ddr_path.back() - last.agents[0].pose.p).norm(), 0.0, tol);
    EXPECT_NEAR((oa_path.back() - last.agents[1].pose.p).norm(), 0.0, tol);

    // The pose glyphs: triangles in the legend's colour; heading = tip − mid-base.
    const auto glyph = legend_color(d, "DDR pose: triangle along its heading θ_p");
    ASSERT_TRUE(glyph.has_value());
    struct G {
      Vec2 at;
      double heading;
    };
    std::vector<G> gs;
    for (const auto& it : d.items())
      if (const auto* p = std::get_if<render::PolygonItem>(&it);
          p && p->fill && *p->fill == *glyph && p->stroke) {
        if (p->pts.size() != 3) continue;
        const Vec2 tip = p->pts[0], base = (p->pts[1] + p->pts[2]) / 2;
        const Vec2 u = tip - base;
        gs.push_back({a.to_data(base + u * (6.0 / 17.0)), std::atan2(-u.y(), u.x())});
      }
    ASSERT_GE(gs.size(), 15u);
    auto nearest = [&](const Vec2& q) {
      return *std::min_element(gs.begin(), gs.end(), [&](const G& x, const G& y) {
        return (x.at - q).norm() < (y.at - q).norm();
      });
    };
    const G first = nearest({3, 0});
    EXPECT_NEAR((first.at - Vec2(3, 0)).norm(), 0.0, 2 * tol);
    EXPECT_NEAR(rad2deg(wrap_pi(first.heading - deg2rad(40.0))), 0.0, 1.0);
    const G end = nearest(last.agents[0].pose.p);
    const double rod =
        std::atan2(end.at.y() - last.agents[1].pose.p.y(), end.at.x() - last.agents[1].pose.p.x());
    EXPECT_NEAR(rad2deg(wrap_pi(end.heading - rod)), 0.0, 2.0);
  }
}

TEST(DdrFigures, EachFigureNamesItsSimulationAndTheTwoSimulationsDiffer) {
  for (int i = 0; i < 9; ++i) {
    SCOPED_TRACE(fig_id(8 + i) + " / " + fig_id(17 + i));
    const DrawList a = make(fig_id(8 + i)), b = make(fig_id(17 + i));
    EXPECT_EQ(title_of(a).rfind("Simulation 1 (L_G = 1.25 m)", 0), 0u) << title_of(a);
    EXPECT_EQ(title_of(b).rfind("Simulation 2 (L_G = 3.00 m)", 0), 0u) << title_of(b);
    EXPECT_NE(render::to_svg(a), render::to_svg(b));
  }
}

// Figs 10 and 19 label the band entry and the end with the times the ddr block gives
// (band_time, goal_time): a row's strategy columns are of the state at the start of its tick,
// one dt before the row's time, and are plotted there (once, the legend said 3.6792 s where
// summary.json said 3.6791). The L beside them is the block's too (L_band_entry, L_final).
TEST(DdrFigures, LTimeLabelsAreTheDdrBlocksTimes) {
  const auto four = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    return std::string(buf);
  };
  for (int sim : {1, 2}) {
    SCOPED_TRACE("Simulation " + std::to_string(sim));
    const auto& r = run_of(sim);
    const auto band = r.result.fact("band_time"), L_band = r.result.fact("L_band_entry");
    const auto goal = r.result.fact("goal_time"), L_final = r.result.fact("L_final");
    ASSERT_TRUE(band && L_band && goal && L_final);
    const DrawList d = make(fig_id(sim == 1 ? 10 : 19));
    std::vector<std::string> texts;
    for (const auto& it : d.items())
      if (const auto* t = std::get_if<render::TextItem>(&it)) texts.push_back(t->text);
    const auto has = [&texts](const std::string& s) {
      return std::find(texts.begin(), texts.end(), s) != texts.end();
    };
    const std::string band_label =
        "band L_G ± ε reached: t = " + four(*band) + " s, L = " + four(*L_band) + " m";
    EXPECT_TRUE(has(band_label)) << band_label;
    const std::string end_label = "end: t = " + four(*goal) + " s, L = " + four(*L_final) + " m";
    EXPECT_TRUE(has(end_label)) << end_label;
  }
}
