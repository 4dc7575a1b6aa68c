// ddr (differential-drive tracking) figures.
//
// Figs 3–4: the sign of M(L, δ) (eq. 28 for every δ) with its zero curves δ*(L)
// (Lemma 1) and the reference values L_o* (eq. 32), Remark 1's L_o = b and δ*_∞ = acos ρ
// (eq. 35). Figs 8–16 (Simulation 1, worlds/ddr_decrease.yaml) and 17–25 (Simulation 2,
// worlds/ddr_increase.yaml), in the paper's order: the (L, δ) trajectory, the Euclidean
// trajectories, then L, u1, u2, u3, u4, φ', δ over time. Every formula comes from
// strategies/ddr/analysis.h; the runs are the shipped worlds, each run once per process at
// full resolution (kEvery = 1) and thinned for drawing so that one-tick events survive. The
// captions of Figs 8–25 are written from the runs (the alignment time, the controls after it).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "figures/figure.h"
#include "figures/figure_run.h"
#include "render/plot.h"
#include "render/scene.h"
#include "strategies/ddr/analysis.h"
#include "strategies/ddr/bounded.h"

namespace hunt::figures {

using render::Anchor;
using render::Color;
using render::DrawList;
using render::LegendPos;
using render::Plot;
using render::Stroke;
using render::TextStyle;
using render::VAlign;

namespace {

// Fig. 2: the control space of eq. 14, |u4| ≤ (V_p − |u3|)/b, a rhombus with vertices
// (±V_p, 0) and (0, ±V_p/b); drawn for V_p = 1 m/s, b = 1 m.
DrawList fig2(const Context&) {
  const double vp = 1.0, b = 1.0;
  Plot p;
  p.title = "Control space: |u_4| ≤ (V_p − |u_3|) / b   (V_p = 1 m/s, b = 1 m)";
  p.xlabel = "u_3 (m/s)";
  p.ylabel = "u_4 (rad/s)";
  p.xlim = std::make_pair(-1.4, 1.4);
  p.ylim = std::make_pair(-1.4, 1.4);
  p.equal_aspect = true;
  p.legend = render::LegendPos::TopRight;
  const std::vector<Vec2> rhombus = {{vp, 0}, {0, vp / b}, {-vp, 0}, {0, -vp / b}};
  p.regions.push_back({{rhombus}, Color::rgb(0xcfe1f3), "feasible (u_3, u_4)", true});
  p.refs.push_back({true, 0.0, "", Stroke(Color::rgb(0x888888), 1.0)});
  p.refs.push_back({false, 0.0, "", Stroke(Color::rgb(0x888888), 1.0)});
  render::Series edge;
  edge.label = "|u_4| = (V_p − |u_3|) / b";
  edge.points = {rhombus[0], rhombus[1], rhombus[2], rhombus[3], rhombus[0]};
  edge.color = Color::rgb(0x1f4e79);
  edge.width = 2.4;
  p.add(edge);
  render::Series vertices;
  vertices.points = rhombus;
  vertices.color = Color::rgb(0x1f4e79);
  vertices.width = 0;
  vertices.marker = render::Marker::Circle;
  vertices.marker_size = 8;
  p.add(vertices);
  TextStyle ts;
  ts.size = 13;
  ts.color = Color::rgb(0x1f4e79);
  ts.valign = render::VAlign::Bottom;
  p.texts.push_back({{vp + 0.03, 0.05}, "V_p", ts});
  p.texts.push_back({{0.05, vp / b + 0.04}, "V_p / b", ts});
  ts.anchor = render::Anchor::Right;
  p.texts.push_back({{-vp - 0.03, 0.05}, "−V_p", ts});
  ts.anchor = render::Anchor::Left;
  ts.valign = render::VAlign::Top;
  p.texts.push_back({{0.05, -vp / b - 0.04}, "−V_p / b", ts});
  return render::plot_figure(p, 760, 720);
}

// ---------------------------------------------------------------------------------------
// Shared pieces.

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Every tick is kept: the runs are ~40k ticks, and a one-tick event (the first tick of step
// (ii), a re-alignment between sub-motions should the DDR ever need one) would fall between
// the samples of any coarser grid.
constexpr int kEvery = 1;

const Color kInk = Color::rgb(0x222222);
const Color kPositive = Color::rgb(0xf4c7c0);  // M > 0: the OA wins
const Color kNegative = Color::rgb(0xd3e4f3);  // M < 0: the DDR tracks
const Color kZeroCurve = Color::rgb(0x111111);
const Color kDdr = Color::rgb(0x1f4e79);
const Color kDdrPose = Color::rgb(0x9cc3e6);
const Color kGoal = Color::rgb(0x2a8a3e);
const Color kRef = Color::rgb(0x666666);
const Color kBound = Color::rgb(0xd9822b);

std::string fmt(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

// The shortest form with up to four significant digits ("1", "0.5774", "60").
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  std::string s = buf;
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

// "0", "π/4", "−3π/4", "π": the label of num·π/den.
std::string pi_label(int num, int den) {
  if (num == 0) return "0";
  const int g = std::gcd(std::abs(num), den);
  const int a = std::abs(num) / g, d = den / g;
  std::string s = num < 0 ? "\u2212" : "";
  if (a != 1) s += std::to_string(a);
  s += "π";
  if (d != 1) s += "/" + std::to_string(d);
  return s;
}

// Ticks at the multiples of π/den inside [lo, hi] (radians).
std::vector<std::pair<double, std::string>> pi_ticks(double lo, double hi, int den) {
  std::vector<std::pair<double, std::string>> t;
  for (int k = static_cast<int>(std::ceil(lo * den / kPi - 1e-9));
       k <= static_cast<int>(std::floor(hi * den / kPi + 1e-9)); ++k)
    t.emplace_back(k * kPi / den, pi_label(k, den));
  return t;
}

ddr::Bounds bounds_of(const WorldSpec& w) {
  return {w.robots.at(0).v_max, w.evader.v_max, w.robots.at(0).b};
}

std::string bounds_text(const ddr::Bounds& k) {
  return "V_p = " + fmt(k.V_p, 1) + " m/s, V_e = " + fmt(k.V_e, 1) + " m/s, b = " + fmt(k.b, 1) +
         " m";
}

// M sampled for shading: a Grid over [0, L_max] × [d0, d1] (δ in the plot's unit, `unit`
// radians per plot unit). L is kept off 0, where b/L is infinite.
render::Grid M_grid(const ddr::Bounds& k, double L_max, double d0, double d1, double unit, int nx,
                    int ny, double sign) {
  return render::Grid::sample(0.0, L_max, nx, d0, d1, ny, [&](double L, double d) {
    return sign * ddr::M(std::max(L, 1e-9), d * unit, k);
  });
}

// The shaded M > 0 and M < 0 regions.
void add_sign_regions(Plot& p, const ddr::Bounds& k, double L_max, double d0, double d1,
                      double unit, int nx, int ny, const std::string& pos_label,
                      const std::string& neg_label) {
  p.regions.push_back({render::region_rings(M_grid(k, L_max, d0, d1, unit, nx, ny, 1.0)), kPositive,
                       pos_label, true});
  p.regions.push_back({render::region_rings(M_grid(k, L_max, d0, d1, unit, nx, ny, -1.0)),
                       kNegative, neg_label, true});
}

// The M = 0 curves inside [d0, d1]: δ = c + s·δ*(L) for the branches (c, s) of every
// quadrant, sampled from L_o* (where δ* = 0, Lemma 1) to L_max. In the plot's unit.
void add_zero_curves(Plot& p, const ddr::Bounds& k, double L_max, double d0, double d1, double unit,
                     double width, const std::string& label) {
  const double Lo = ddr::L_o_star(k);
  const int n = 600;
  std::vector<std::vector<Vec2>> lines;
  const double branches[4][2] = {{0, 1}, {0, -1}, {kPi, -1}, {-kPi, 1}};
  for (const auto& br : branches) {
    std::vector<Vec2> line;
    for (int i = 0; i <= n; ++i) {
      const double L = Lo + (L_max - Lo) * i / n;
      const double ds = i == 0 ? 0.0 : ddr::delta_star_closed(L, k);
      line.emplace_back(L, (br[0] + br[1] * ds) / unit);
    }
    const double margin = 1e-6 * (d1 - d0);
    const bool visible = std::any_of(line.begin(), line.end(), [&](const Vec2& q) {
      return q.y() > d0 + margin && q.y() < d1 - margin;
    });
    if (visible) lines.push_back(std::move(line));
  }
  p.contours.push_back({std::move(lines), Stroke(kZeroCurve, width), label});
}

TextStyle label_style(double size, const Color& c, Anchor a = Anchor::Center,
                      VAlign v = VAlign::Middle, bool bold = false) {
  TextStyle s;
  s.size = size;
  s.color = c;
  s.anchor = a;
  s.valign = v;
  s.bold = bold;
  return s;
}

// A point series drawn as markers only.
render::Series marker(const std::string& label, std::vector<Vec2> pts, render::Marker m,
                      const Color& c, double size) {
  render::Series s;
  s.label = label;
  s.points = std::move(pts);
  s.marker = m;
  s.marker_size = size;
  s.color = c;
  s.width = 0;
  return s;
}

// A line series.
render::Series line(const std::string& label, std::vector<Vec2> pts, const Color& c, double w = 2.0,
                    std::vector<double> dash = {}) {
  render::Series s;
  s.label = label;
  s.points = std::move(pts);
  s.color = c;
  s.width = w;
  s.dash = std::move(dash);
  return s;
}

// Keeps the look of a time series at plot resolution: in each of `bins` equal time bins the
// first, lowest, highest and last point, in time order, so a one-tick spike survives.
// Non-finite points (step 0 has no decision) are dropped.
std::vector<Vec2> envelope(const std::vector<Vec2>& pts, int bins = 1500) {
  std::vector<Vec2> in;
  for (const auto& q : pts)
    if (std::isfinite(q.x()) && std::isfinite(q.y())) in.push_back(q);
  if (in.size() <= static_cast<size_t>(4 * bins)) return in;
  const double t0 = in.front().x(), t1 = in.back().x();
  const double w = (t1 - t0) / bins;
  std::vector<Vec2> out;
  size_t i = 0;
  while (i < in.size()) {
    const int b = std::min(bins - 1, static_cast<int>((in[i].x() - t0) / w));
    size_t j = i, lo = i, hi = i;
    while (j < in.size() && std::min(bins - 1, static_cast<int>((in[j].x() - t0) / w)) == b) {
      if (in[j].y() < in[lo].y()) lo = j;
      if (in[j].y() > in[hi].y()) hi = j;
      ++j;
    }
    std::vector<size_t> keep = {i, lo, hi, j - 1};
    std::sort(keep.begin(), keep.end());
    keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    for (size_t k : keep) out.push_back(in[k]);
    i = j;
  }
  return out;
}

// Thins a path: a point is kept when it is more than `tol` (in units of the axis spans sx,
// sy) from the last kept one; the first and the last are always kept.
std::vector<Vec2> thin_path(const std::vector<Vec2>& pts, double sx, double sy, double tol = 1e-3) {
  std::vector<Vec2> out;
  for (size_t i = 0; i < pts.size(); ++i) {
    const Vec2& q = pts[i];
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) continue;
    if (out.empty() || i + 1 == pts.size() ||
        std::hypot((q.x() - out.back().x()) / sx, (q.y() - out.back().y()) / sy) > tol)
      out.push_back(q);
  }
  return out;
}

// An arrow head drawn in pixels at data point `at`, pointing like the data direction `dir`.
void arrow_at(DrawList& d, const std::function<Vec2(const Vec2&)>& px, const Vec2& at,
              const Vec2& dir, const Color& c, double size) {
  const Vec2 a = px(at), b = px(at + dir * 1e-3);
  const Vec2 u = (b - a).normalized(), n(-u.y(), u.x());
  const Vec2 tip = a + u * (size * 0.5), base = a - u * (size * 0.5);
  d.polygon({tip, base + n * (size * 0.38), base - n * (size * 0.38)}, c);
}

// ---------------------------------------------------------------------------------------
// Figs 3 and 4: the sign regions of M(L, δ).

// Fig. 3: δ ∈ [−π, π]. M > 0 (the OA can break constant-distance tracking) in bands about
// δ = ±π/2 and for every δ when L < L_o*; M < 0 (the DDR tracks) about δ = 0 and δ = ±π.
DrawList fig3(const Context& ctx) {
  const ddr::Bounds k = bounds_of(load_shipped_world(ctx, "ddr_decrease.yaml"));
  const double L_max = 6.0, Lo = ddr::L_o_star(k), Lo_eff = ddr::L_o_eff(k);
  const double dinf = ddr::delta_star_limit(k);
  Plot p;
  p.title = "Sign of M(L, δ) in the (L, δ) space, δ ∈ [−π, π]   (" + bounds_text(k) + ")";
  p.xlabel = "L: inter-player distance (m)";
  p.ylabel = "δ = θ_p − φ (rad)";
  p.xlim = std::make_pair(0.0, L_max);
  p.ylim = std::make_pair(-kPi, kPi);
  p.yticks = pi_ticks(-kPi, kPi, 4);
  p.legend = LegendPos::None;
  add_sign_regions(p, k, L_max, -kPi, kPi, 1.0, 481, 481, "M > 0", "M < 0");
  add_zero_curves(p, k, L_max, -kPi, kPi, 1.0, 3.0, "");
  const Stroke asym(kRef, 1.0, {3, 4});
  for (double v : {dinf, -dinf, kPi - dinf, dinf - kPi}) p.refs.push_back({false, v, "", asym});
  p.refs.push_back({true, Lo, "", Stroke(kInk, 1.6, {8, 5})});
  p.refs.push_back({true, Lo_eff, "", Stroke(kInk, 1.2, {2, 4})});

  const TextStyle big = label_style(15, Color::rgb(0x8a2b1f), Anchor::Center, VAlign::Middle, true);
  const TextStyle big_neg = label_style(15, kDdr, Anchor::Center, VAlign::Middle, true);
  const double xl = 3.9;
  p.texts.push_back({{xl, kPi / 2}, "M > 0: the OA breaks tracking", big});
  p.texts.push_back({{xl, -kPi / 2}, "M > 0: the OA breaks tracking", big});
  p.texts.push_back({{xl, 0.0}, "M < 0: the DDR tracks (δ ≈ 0)", big_neg});
  p.texts.push_back({{xl, kPi - 0.22}, "M < 0: the DDR tracks (δ ≈ π)", big_neg});
  p.texts.push_back({{xl, -kPi + 0.22}, "M < 0: the DDR tracks (δ ≈ −π)", big_neg});
  TextStyle left_of = label_style(12.5, kInk, Anchor::Center, VAlign::Bottom);
  left_of.rotation = kPi / 2;  // reads upwards; VAlign::Bottom puts it left of the line
  TextStyle right_of = left_of;
  right_of.valign = VAlign::Top;
  p.texts.push_back({{Lo - 0.02, 1.75}, "L_o^* = " + fmt(Lo, 3) + " m (eq. 32)", left_of});
  p.texts.push_back(
      {{Lo_eff + 0.02, 1.75}, "L_o = max(L_o^*, b) = " + num(Lo_eff) + " m (Remark 1)", right_of});
  TextStyle strip = label_style(12.5, Color::rgb(0x8a2b1f));
  strip.rotation = kPi / 2;
  p.texts.push_back({{Lo / 2, -1.3}, "M > 0 for every δ when L < L_o^*", strip});
  // The zero curves, labelled on their M < 0 side; the asymptotes on theirs.
  const double Lc = 5.2, ds = ddr::delta_star_closed(Lc, k);
  const TextStyle below = label_style(12.5, kInk, Anchor::Center, VAlign::Top, true);
  const TextStyle above = label_style(12.5, kInk, Anchor::Center, VAlign::Bottom, true);
  p.texts.push_back({{Lc, ds - 0.06}, "δ^*(L)", below});
  p.texts.push_back({{Lc, -ds + 0.06}, "−δ^*(L)", above});
  p.texts.push_back({{Lc, kPi - ds + 0.06}, "π − δ^*(L)", above});
  p.texts.push_back({{Lc, -kPi + ds - 0.06}, "−π + δ^*(L)", below});
  const TextStyle a_up = label_style(11.5, Color::rgb(0x555555), Anchor::Right, VAlign::Bottom);
  const TextStyle a_dn = label_style(11.5, Color::rgb(0x555555), Anchor::Right, VAlign::Top);
  auto deg = [](double r) { return num(rad2deg(r)) + "°"; };
  p.texts.push_back(
      {{L_max - 0.08, dinf + 0.03}, "δ^*(∞) = acos ρ = " + deg(dinf) + " (eq. 35)", a_up});
  p.texts.push_back({{L_max - 0.08, kPi - dinf - 0.03}, "π − acos ρ = " + deg(kPi - dinf), a_dn});
  p.texts.push_back({{L_max - 0.08, -dinf - 0.03}, "−acos ρ = " + deg(-dinf), a_dn});
  p.texts.push_back({{L_max - 0.08, dinf - kPi + 0.03}, "−π + acos ρ = " + deg(dinf - kPi), a_up});
  return render::plot_figure(p, 900, 680);
}

// Fig. 4: the detail δ ∈ [0, π/2]: M > 0 above the curve δ*(L), M < 0 below it.
DrawList fig4(const Context& ctx) {
  const ddr::Bounds k = bounds_of(load_shipped_world(ctx, "ddr_decrease.yaml"));
  const double L_max = 6.0, Lo = ddr::L_o_star(k), Lo_eff = ddr::L_o_eff(k);
  const double dinf = ddr::delta_star_limit(k);
  Plot p;
  p.title = "Detail of the sign of M(L, δ) for δ ∈ [0, π/2]   (" + bounds_text(k) + ")";
  p.xlabel = "L: inter-player distance (m)";
  p.ylabel = "δ = θ_p − φ (rad)";
  p.xlim = std::make_pair(0.0, L_max);
  p.ylim = std::make_pair(0.0, kPi / 2);
  p.yticks = pi_ticks(0.0, kPi / 2, 12);
  p.legend = LegendPos::TopRight;
  add_sign_regions(p, k, L_max, 0.0, kPi / 2, 1.0, 481, 321, "M > 0: the OA breaks tracking",
                   "M < 0: the DDR tracks");
  add_zero_curves(p, k, L_max, 0.0, kPi / 2, 1.0, 3.0, "M(L, δ) = 0: δ = δ^*(L) (Lemma 1)");
  p.refs.push_back({false, dinf, "δ^*(∞) = acos ρ = " + num(rad2deg(dinf)) + "° (eq. 35)",
                    Stroke(kRef, 1.2, {3, 4})});
  p.refs.push_back({true, Lo, "L_o^* = " + fmt(Lo, 3) + " m (eq. 32)", Stroke(kInk, 1.6, {8, 5})});
  p.refs.push_back({true, Lo_eff, "L_o = max(L_o^*, b) = " + num(Lo_eff) + " m (Remark 1)",
                    Stroke(kInk, 1.2, {2, 4})});
  // Where both simulations start: (L_I, δ_I) = (2, 40°).
  const double LI = 2.0, dI = deg2rad(40.0);
  p.add(marker("start of Simulations 1 and 2: M(2, 40°) = " + fmt(ddr::M(LI, dI, k), 3), {{LI, dI}},
               render::Marker::Circle, kDdr, 9));
  const double ds1 = ddr::delta_star_closed(Lo_eff, k);
  p.add(marker("δ^*(L_o) = " + fmt(rad2deg(ds1), 1) + "°", {{Lo_eff, ds1}}, render::Marker::Diamond,
               kZeroCurve, 9));
  const TextStyle big = label_style(16, Color::rgb(0x8a2b1f), Anchor::Center, VAlign::Middle, true);
  p.texts.push_back({{1.9, 1.16}, "M > 0: the OA breaks tracking", big});
  p.texts.push_back({{3.9, 0.42},
                     "M < 0: the DDR tracks",
                     label_style(16, kDdr, Anchor::Center, VAlign::Middle, true)});
  p.texts.push_back({{4.6, ddr::delta_star_closed(4.6, k) + 0.04},
                     "δ^*(L)",
                     label_style(14, kZeroCurve, Anchor::Right, VAlign::Bottom, true)});
  return render::plot_figure(p, 860, 600);
}

// ---------------------------------------------------------------------------------------
// Figs 8–25: the two simulations.

struct SimInfo {
  int number = 1;
  const char* file = "";
  const char* what = "";  // "decrease" / "increase"
  int first_fig = 8;      // the paper's number of the (L, δ) figure
};
constexpr SimInfo kSim1{1, "ddr_decrease.yaml", "the DDR decreases L", 8};
constexpr SimInfo kSim2{2, "ddr_increase.yaml", "the DDR increases L", 17};

// One simulation's run and the analysis values its figures mark.
struct Sim {
  SimInfo info;
  const FigureRun* run = nullptr;
  ddr::Bounds k;
  ddr::BoundedParams params;
  double L_B = 0;                 // L_B* (eq. 36's, with Remark 1 as the run uses it)
  std::optional<double> t_align;  // end of the first step (i)
  double t_end = 0;
  std::string title;          // "Simulation 1 (L_G = 1.25 m)"
  int robot = 0, evader = 1;  // agent indices
};

Sim load_sim(const Context& ctx, const SimInfo& info) {
  Sim s;
  s.info = info;
  s.run = &shipped_run(ctx, info.file, {}, kEvery);
  s.k = bounds_of(s.run->spec);
  s.params = ddr::BoundedParams::from(s.run->spec.team.params);
  s.L_B = ddr::L_B_star(s.k, s.params.epsilon, s.params.remark1_clamp);
  s.t_align = s.run->result.fact("align_time");
  s.t_end = s.run->steps.empty() ? 0.0 : s.run->steps.back().frame.time;
  s.title =
      "Simulation " + std::to_string(info.number) + " (L_G = " + fmt(s.params.L_goal, 2) + " m)";
  s.evader = static_cast<int>(s.run->spec.robots.size());
  return s;
}

// (time, value) of a column, non-finite values dropped. A row's positions are the state at
// the end of its tick, its strategy columns what the tick's decision saw and did at its start
// (L, δ, φ, M of the state then; the controls from then on): one dt before the row's time. So
// a column is placed at the start of its tick, the time of the state it describes, which is
// the time the ddr block gives (align_time, band_time, goal_time).
std::vector<Vec2> column(const Sim& s, const std::string& name, int agent) {
  std::vector<Vec2> out;
  for (const auto& q : s.run->series(name, agent))
    if (std::isfinite(q.y())) out.emplace_back(q.x() - s.run->spec.dt, q.y());
  return out;
}

// L(t): the column, then the state the run ends in. A strategy that reaches its goal ends the
// episode in a decision no row records (the loop records before it decides), so the last row's
// L is a tick early; the ddr block's goal_time and L_final are the end state's.
std::vector<Vec2> L_series(const Sim& s) {
  std::vector<Vec2> L = column(s, "L", s.robot);
  const auto t = s.run->result.fact("goal_time"), L_end = s.run->result.fact("L_final");
  if (t && L_end && (L.empty() || *t > L.back().x() + 0.5 * s.run->spec.dt))
    L.emplace_back(*t, *L_end);
  return L;
}

// The (L, δ) trajectory (δ in degrees), one point per decision.
std::vector<Vec2> L_delta_path(const Sim& s) {
  const auto L = s.run->series("L", s.robot), d = s.run->series("delta", s.robot);
  std::vector<Vec2> out;
  for (size_t i = 0; i < L.size(); ++i)
    if (std::isfinite(L[i].y()) && std::isfinite(d[i].y())) out.emplace_back(L[i].y(), d[i].y());
  return out;
}

// Fig. 8 / 17: the system trajectory in (L, δ) over the sign regions of M, with the M = 0
// curve, L_B (dashed) and the goal band L_G ± ε.
DrawList trajectory_L_delta(const Context& ctx, const SimInfo& info) {
  const Sim s = load_sim(ctx, info);
  const auto path = L_delta_path(s);
  const double LG = s.params.L_goal, eps = s.params.epsilon;
  double Lhi = LG + eps;
  for (const auto& q : path) Lhi = std::max(Lhi, q.x());
  const double L_max = std::ceil((Lhi + 0.25) * 2.0) / 2.0;
  const double d0 = -10.0, d1 = 90.0;
  const double unit = kPi / 180.0;
  Plot p;
  p.title = s.title + ": trajectory in (L, δ) — " + info.what;
  p.xlabel = "L: inter-player distance (m)";
  p.ylabel = "δ = θ_p − φ (°)";
  p.xlim = std::make_pair(0.0, L_max);
  p.ylim = std::make_pair(d0, d1);
  std::vector<std::pair<double, std::string>> yt;
  for (int v = -10; v <= 90; v += 10) yt.emplace_back(v, fmt(v, 0));
  p.yticks = yt;
  p.legend = LegendPos::TopRight;
  add_sign_regions(p, s.k, L_max, d0, d1, unit, 401, 401, "M > 0: the OA breaks tracking",
                   "M < 0: the DDR tracks");
  add_zero_curves(p, s.k, L_max, d0, d1, unit, 3.0, "M(L, δ) = 0: δ = ±δ^*(L) (Lemma 1)");
  p.refs.push_back(
      {true, s.L_B, "L_B^* = L_o + ε = " + fmt(s.L_B, 2) + " m", Stroke(kInk, 3.0, {10, 6})});
  p.refs.push_back({true, LG, "L_G = " + fmt(LG, 2) + " m", Stroke(kGoal, 1.6)});
  p.refs.push_back(
      {true, LG - eps, "L_G ± ε (ε = " + fmt(eps, 2) + " m)", Stroke(kGoal, 1.2, {4, 4})});
  p.refs.push_back({true, LG + eps, "", Stroke(kGoal, 1.2, {4, 4})});

  render::Series traj;
  traj.label = "trajectory (L(t), δ(t))";
  traj.points = thin_path(path, L_max, d1 - d0, 5e-4);
  traj.color = kDdr;
  traj.width = 1.8;
  p.add(traj);
  if (!path.empty()) {
    const Vec2 a = path.front(), b = path.back();
    p.add(marker("start (" + fmt(a.x(), 2) + ", " + fmt(a.y(), 0) + "°)", {a},
                 render::Marker::Circle, kDdr, 10));
    p.add(
        marker("end (" + fmt(b.x(), 4) + ", " + fmt(std::abs(b.y()) < 5e-3 ? 0.0 : b.y(), 2) + "°)",
               {b}, render::Marker::Square, kDdr, 10));
    // Direction marks: halfway through the alignment and halfway through step (ii).
    size_t i_align = path.size() / 2;
    for (size_t i = 1; i < path.size(); ++i)
      if (std::abs(path[i].y()) < 0.05) {
        i_align = i;
        break;
      }
    std::vector<std::pair<Vec2, Vec2>> heads;
    const size_t ia = i_align / 2;
    if (ia + 1 < path.size()) heads.push_back({path[ia], path[ia + 1] - path[ia]});
    const size_t ib = (i_align + path.size()) / 2;
    if (ib + 1 < path.size() && ib > i_align) {
      const Vec2 mid(0.5 * (path[i_align].x() + path.back().x()), 0.0);
      heads.push_back({mid, path.back() - path[i_align]});
    }
    p.extras.push_back([heads](DrawList& d, const std::function<Vec2(const Vec2&)>& px) {
      for (const auto& [at, dir] : heads)
        if (dir.norm() > 0) arrow_at(d, px, at, dir, kDdr, 13);
    });
  }
  const TextStyle pos = label_style(14, Color::rgb(0x8a2b1f), Anchor::Center, VAlign::Middle, true);
  p.texts.push_back({{0.3, 62.0}, "M > 0", pos});
  p.texts.push_back(
      {{0.86 * L_max, 14.0}, "M < 0", label_style(14, kDdr, Anchor::Center, VAlign::Middle, true)});
  return render::plot_figure(p, 880, 620);
}

// Fig. 9 / 18: both players in the plane, with the DDR heading θ_p, the OA's motion direction
// u2 and the rod drawn every `dt_mark` seconds.
DrawList trajectories_xy(const Context& ctx, const SimInfo& info) {
  const Sim s = load_sim(ctx, info);
  const double dt_mark = 0.2;
  const int cu2 = s.run->column("oa_u2");
  std::vector<Vec2> ddr_path, oa_path;
  struct Mark {
    Vec2 p, e;
    double heading, u2;
  };
  std::vector<Mark> marks;
  double next = 0.0;
  for (size_t i = 0; i < s.run->steps.size(); ++i) {
    const FigureStep& st = s.run->steps[i];
    const Vec2 p = st.frame.agents.at(s.robot).pose.p, e = st.frame.agents.at(s.evader).pose.p;
    ddr_path.push_back(p);
    oa_path.push_back(e);
    // The evader's command of the tick that starts here is recorded with the next step.
    const double u2 =
        i + 1 < s.run->steps.size() ? s.run->steps[i + 1].extra.at(s.evader)[cu2] : kNaN;
    if (st.frame.time + 1e-9 >= next) {
      marks.push_back({p, e, st.frame.agents.at(s.robot).pose.heading, deg2rad(u2)});
      next += dt_mark;
    }
  }
  std::optional<Vec2> switch_p;
  if (s.t_align)
    for (const auto& st : s.run->steps)
      if (st.frame.time + 1e-9 >= *s.t_align) {
        switch_p = st.frame.agents.at(s.robot).pose.p;
        break;
      }

  Plot p;
  p.title = s.title + ": trajectories of the players — " + info.what;
  p.xlabel = "x (m)";
  p.ylabel = "y (m)";
  p.equal_aspect = true;
  p.legend = LegendPos::TopRight;
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto* path : {&ddr_path, &oa_path})
    for (const auto& q : *path) {
      x0 = std::min(x0, q.x());
      x1 = std::max(x1, q.x());
      y0 = std::min(y0, q.y());
      y1 = std::max(y1, q.y());
    }
  // Room for the legend in the top-right corner, which both simulations leave empty.
  p.xlim = std::make_pair(x0 - 0.3, x1 + 0.5);
  p.ylim = std::make_pair(y0 - 0.3, y1 + 0.45);
  const double sx = x1 - x0, sy = y1 - y0;

  render::Series rods;
  rods.label = "rod, every " + fmt(dt_mark, 1) + " s";
  rods.color = Color::rgb(0xb4b4b4);
  rods.width = 1.0;
  for (const auto& m : marks) {
    rods.points.push_back(m.p);
    rods.points.push_back(m.e);
    rods.points.emplace_back(kNaN, kNaN);
  }
  p.add(rods);
  p.add(line("DDR (pursuer) path", thin_path(ddr_path, sx, sy, 1e-3), kDdr, 2.0));
  p.add(line("OA (evader) path", thin_path(oa_path, sx, sy, 1e-3), render::kEvaderColor, 2.0));
  // Legend samples for the pose glyphs drawn by the extra below.
  p.add(marker("DDR pose: triangle along its heading θ_p", {}, render::Marker::Triangle, kDdrPose,
               11));
  p.add(line("OA motion direction u_2", {}, render::kEvaderColor, 1.4));
  if (!ddr_path.empty()) {
    p.add(marker("start", {ddr_path.front(), oa_path.front()}, render::Marker::Circle, kInk, 11));
    p.add(marker("end", {ddr_path.back(), oa_path.back()}, render::Marker::Square, kInk, 11));
  }
  if (switch_p)
    p.add(marker("DDR aligned: step (ii) begins", {}, render::Marker::Diamond, kGoal, 12));
  p.extras.push_back([marks, switch_p](DrawList& d, const std::function<Vec2(const Vec2&)>& px) {
    for (const auto& m : marks) {
      // The DDR: an isosceles triangle, tip along θ_p, centred on the robot.
      const Vec2 a = px(m.p);
      const Vec2 u = (px(m.p + unit(m.heading) * 1e-3) - a).normalized(), n(-u.y(), u.x());
      d.polygon({a + u * 11.0, a - u * 6.0 + n * 5.5, a - u * 6.0 - n * 5.5}, kDdrPose,
                Stroke(kDdr, 1.2));
      // The OA: a dot and its direction of motion.
      const Vec2 b = px(m.e);
      d.circle(b, 3.2, render::kEvaderColor);
      if (std::isfinite(m.u2)) {
        const Vec2 v = (px(m.e + unit(m.u2) * 1e-3) - b).normalized();
        d.arrow(b, b + v * 20.0, Stroke(render::kEvaderColor, 1.4), 7, 5);
      }
    }
    if (switch_p) {  // on top of the pose glyphs
      const Vec2 c = px(*switch_p);
      d.polygon({c + Vec2(0, -8), c + Vec2(6.5, 0), c + Vec2(0, 8), c + Vec2(-6.5, 0)}, kGoal,
                Stroke(kGoal.mix(render::colors::black, 0.35f), 1.0));
    }
  });
  const TextStyle lab = label_style(12.5, kInk, Anchor::Center, VAlign::Top);
  if (!ddr_path.empty()) {
    p.texts.push_back(
        {ddr_path.front() + Vec2(0.09, 0.0),
         "DDR (" + fmt(ddr_path.front().x(), 0) + ", " + fmt(ddr_path.front().y(), 0) + ")",
         label_style(12.5, kInk, Anchor::Left, VAlign::Middle)});
    p.texts.push_back(
        {oa_path.front() - Vec2(0.0, 0.1),
         "OA (" + fmt(oa_path.front().x(), 0) + ", " + fmt(oa_path.front().y(), 0) + ")", lab});
  }
  // The figure's height follows the data's aspect (about 912 px of axes width at 1000 px).
  const int W = 1000;
  const double aspect = (p.ylim->second - p.ylim->first) / (p.xlim->second - p.xlim->first);
  const int H = std::clamp(static_cast<int>(std::lround(912.0 * aspect + 76.0)), 360, 1000);
  return render::plot_figure(p, W, H);
}

// A time plot of one simulation: title, axes, the end of the first step (i) marked.
Plot time_plot(const Sim& s, const std::string& what, const std::string& ylabel) {
  Plot p;
  p.title = s.title + ": " + what;
  p.xlabel = "t (s)";
  p.ylabel = ylabel;
  p.xlim = std::make_pair(0.0, std::ceil(s.t_end * 2.0 + 1e-9) / 2.0);
  if (s.t_align)
    p.refs.push_back({true, *s.t_align, "end of step (i), t = " + fmt(*s.t_align, 4) + " s",
                      Stroke(Color::rgb(0x888888), 1.2, {2, 4})});
  return p;
}

constexpr int kTimeW = 860, kTimeH = 540;

// Sets the y range so that every series and horizontal reference line fits between a band at
// the top for the step (i) / step (ii) labels and a band at the bottom for the legend (which
// then covers no data), and places the labels.
// With `reserve` false the legend sits over empty space the caller knows of (no band).
void finish_time_plot(Plot& p, const Sim& s, bool legend_right,
                      std::optional<double> include = std::nullopt, bool reserve = true) {
  double lo = 1e300, hi = -1e300;
  auto take = [&](double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  };
  for (const auto& ser : p.series)
    for (const auto& q : ser.points) take(q.y());
  for (const auto& r : p.refs)
    if (!r.vertical) take(r.value);
  if (include) take(*include);
  if (!(hi >= lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  int rows = 0;
  for (const auto& ser : p.series) rows += !ser.label.empty();
  for (const auto& r : p.refs) rows += !r.label.empty();
  const double fs = p.font_size;
  const double axes_h = kTimeH - fs * 2.2 - fs * 3.4;
  const double top = 0.06 * axes_h + fs * 2.0;
  const double bottom = reserve ? fs * 0.84 + fs * 1.45 * rows + 18 + 0.04 * axes_h : 0.0;
  const double span = (hi - lo) / std::max(0.3, 1.0 - (top + bottom) / axes_h);
  const double y0 = lo - span * bottom / axes_h, y1 = hi + span * top / axes_h;
  p.ylim = std::make_pair(y0, y1);
  p.legend = legend_right ? LegendPos::BottomRight : LegendPos::BottomLeft;
  if (s.t_align) {
    const double y = y1 - 0.035 * (y1 - y0);
    TextStyle st = label_style(12.5, Color::rgb(0x555555), Anchor::Right, VAlign::Top);
    p.texts.push_back({{*s.t_align - 0.04, y}, "step (i): align at constant L", st});
    st.anchor = Anchor::Left;
    p.texts.push_back({{*s.t_align + 0.04, y}, "step (ii): sub-motions toward L_G", st});
  }
}

// Ticks after the first step (i) where the DDR re-aligned (state "align" again). The shipped
// runs have none (u4 = 0 from the alignment to the goal, as in the paper); should a change of
// the engine bring them back, the u3 and u4 plots say how many.
std::vector<double> realign_times(const Sim& s) {
  std::vector<double> t;
  if (!s.t_align) return t;
  const double dt = s.run->spec.dt;
  for (const auto& st : s.run->steps)  // a row's state is its tick's decision, at its start
    if (st.frame.time - dt > *s.t_align + dt && st.frame.agents.at(s.robot).state == "align")
      t.push_back(st.frame.time - dt);
  return t;
}

// A note on the one-tick re-alignments, pointing at the first one.
void note_realignments(Plot& p, const Sim& s, double y) {
  const auto t = realign_times(s);
  if (t.empty()) return;
  TextStyle st = label_style(12, Color::rgb(0x555555), Anchor::Left, VAlign::Middle);
  p.texts.push_back({{t.front() + 0.04, y},
                     std::to_string(t.size()) + " one-tick re-alignments (" +
                         fmt(s.run->spec.dt * 1e3, 1) + " ms each)",
                     st});
}

// Fig. 10 / 19: L(t), constant during the alignment, then moving to L_G in sub-motions.
DrawList time_L(const Context& ctx, const SimInfo& info) {
  const Sim s = load_sim(ctx, info);
  const auto L = L_series(s);
  const double LG = s.params.L_goal, eps = s.params.epsilon;
  Plot p = time_plot(s, "inter-player distance L(t) — " + std::string(info.what), "L (m)");
  p.refs.push_back({false, LG, "L_G = " + fmt(LG, 2) + " m", Stroke(kGoal, 1.6)});
  p.refs.push_back(
      {false, LG - eps, "L_G ± ε (ε = " + fmt(eps, 2) + " m)", Stroke(kGoal, 1.2, {4, 4})});
  p.refs.push_back({false, LG + eps, "", Stroke(kGoal, 1.2, {4, 4})});
  p.add(line("L(t)", envelope(L), kDdr, 2.2));
  for (const auto& q : L)
    if (std::abs(q.y() - LG) <= eps) {
      p.add(marker("band L_G ± ε reached: t = " + fmt(q.x(), 4) + " s, L = " + fmt(q.y(), 4) + " m",
                   {q}, render::Marker::Diamond, kGoal, 10));
      break;
    }
  if (!L.empty())
    p.add(marker("end: t = " + fmt(L.back().x(), 4) + " s, L = " + fmt(L.back().y(), 4) + " m",
                 {L.back()}, render::Marker::Square, kDdr, 9));
  finish_time_plot(p, s, false);
  return render::plot_figure(p, kTimeW, kTimeH);
}

// Fig. 11 / 20: the OA's speed u1(t), as it commands it.
DrawList time_u1(const Context& ctx, const SimInfo& info) {
  const Sim s = load_sim(ctx, info);
  const auto u1 = column(s, "oa_u1", s.evader);
  Plot p = time_plot(s, "the evader's speed u_1(t)", "u_1 (m/s)");
  p.refs.push_back(
      {false, s.k.V_e, "V_e^{max} = " + fmt(s.k.V_e, 2) + " m/s", Stroke(kBound, 1.4, {6, 4})});
  p.add(line("u_1(t), the OA's command", envelope(u1), render::kEvaderColor, 2.2));
  finish_time_plot(p, s, true, 0.0, false);  // the legend goes below u1 = V_e
  return render::plot_figure(p, kTimeW, kTimeH);
}

// Fig. 12 / 21: the OA's direction u2(t): eq. 19's u2* during the alignment, then radial
// (φ + π away in Simulation 1, φ toward in Simulation 2). Angles in [0°, 360°) for
// Simulation 1 and in (−180°, 180°] for Simulation 2, where u2 = φ < 0.
DrawList time_u2(const Context& ctx, const SimInfo& info) {
  const Sim s = load_sim(ctx, info);
  const bool away = info.number == 1;
  auto wrap = [away](double deg) {
    return rad2deg(away ? wrap_2pi(deg2rad(deg)) : wrap_pi(deg2rad(deg)));
  };
  std::vector<Vec2> u2, radial;
  for (const auto& q : column(s, "oa_u2", s.evader)) u2.emplace_back(q.x(), wrap(q.y()));
  for (const auto& q : column(s, "phi", s.robot))
    radial.emplace_back(q.x(), wrap(q.y() + (away ? 180.0 : 0.0)));
  Plot p = time_plot(s, "the evader's direction u_2(t)", "u_2 (°)");
  p.add(line(away ? "φ(t) + 180°: directly away from the DDR" : "φ(t): directly toward the DDR",
             envelope(radial), Color::rgb(0x7f7f7f), 1.4, {7, 5}));
  p.add(line("u_2(t), the OA's command (u_2^* of eq. 19 in step (i))", envelope(u2),
             render::kEvaderColor, 2.2));
  if (away)
    p.refs.push_back(
        {false, 90.0, "90° (the paper: u_2 approaches π/2)", Stroke(kRef, 1.0, {2, 3})});
  finish_time_plot(p, s, true);
  return render::plot_figure(p, kTimeW, kTimeH);
}

// Fig. 13 / 22: the DDR's speed u3(t): u3* (eq. 16) during the alignment, then ±V_p.
DrawList time_u3(const Context& ctx, const SimInfo& info) {
  const Sim s = load_sim(ctx, info);
  const auto u3 = envelope(column(s, "u3", s.robot));
  Plot p = time_plot(s, "the DDR's speed u_3(t)", "u_3 (m/s)");
  p.refs.push_back(
      {false, s.k.V_p, "±V_p^{max} = ±" + fmt(s.k.V_p, 1) + " m/s", Stroke(kBound, 1.4, {6, 4})});
  p.refs.push_back({false, -s.k.V_p, "", Stroke(kBound, 1.4, {6, 4})});
  p.refs.push_back({false, 0.0, "", Stroke(Color::rgb(0x999999), 1.0)});
  // Step (ii)'s speed as the run has it (its last tick; the caption says whether every tick).
  const auto after = column(s, "u3", s.robot);
  const double v = after.empty() ? 0.0 : after.back().y();
  const std::string tail = std::abs(std::abs(v) - s.k.V_p) < 1e-12
                               ? (v < 0 ? "−V_p^{max} (backwards)" : "+V_p^{max}")
                               : fmt(v, 2) + " m/s";
  p.add(line("u_3(t): u_3^* (eq. 16) in step (i), " + tail + " in step (ii)", u3, kDdr, 2.0));
  finish_time_plot(p, s, true);
  note_realignments(p, s, info.number == 1 ? -0.25 : 0.25);
  return render::plot_figure(p, kTimeW, kTimeH);
}

// Fig. 14 / 23: the DDR's turn rate u4(t) and its bound (eq. 14) at the current u3.
DrawList time_u4(const Context& ctx, const SimInfo& info) {
  const Sim s = load_sim(ctx, info);
  const auto u3 = column(s, "u3", s.robot);
  const auto u4 = envelope(column(s, "u4", s.robot));
  std::vector<Vec2> hi, lo;
  for (const auto& q : u3) {
    const double m = ddr::max_turn_rate(q.y(), s.k.V_p, s.k.b);
    hi.emplace_back(q.x(), m);
    lo.emplace_back(q.x(), -m);
  }
  Plot p = time_plot(s, "the DDR's turn rate u_4(t)", "u_4 (rad/s)");
  p.refs.push_back({false, 0.0, "", Stroke(Color::rgb(0x999999), 1.0)});
  p.add(line("±(V_p − |u_3(t)|)/b: the bound of eq. 14", envelope(hi), kBound, 1.4, {6, 4}));
  p.add(line("", envelope(lo), kBound, 1.4, {6, 4}));
  p.add(line("u_4(t)", u4, kDdr, 2.0));
  finish_time_plot(p, s, false);
  note_realignments(p, s, p.ylim->first + 0.1 * (p.ylim->second - p.ylim->first));
  return render::plot_figure(p, kTimeW, kTimeH);
}

// Fig. 15 / 24: the rod rate φ'(t) the DDR's controls predict (eq. 17 in step (i)).
DrawList time_phi_dot(const Context& ctx, const SimInfo& info) {
  const Sim s = load_sim(ctx, info);
  const auto pd = envelope(column(s, "phi_dot", s.robot));
  Plot p = time_plot(s, "the rod's rate φ'(t)", "φ' (rad/s)");
  p.refs.push_back({false, 0.0, "", Stroke(Color::rgb(0x999999), 1.0)});
  p.add(line("φ'(t): eq. 17 in step (i), 0 on the straight sub-motions", pd, kDdr, 2.0));
  finish_time_plot(p, s, true);
  return render::plot_figure(p, kTimeW, kTimeH);
}

// Fig. 16 / 25: δ(t), with the M = 0 boundary δ*(L(t)) it stays below.
DrawList time_delta(const Context& ctx, const SimInfo& info) {
  const Sim s = load_sim(ctx, info);
  const auto d = column(s, "delta", s.robot);
  std::vector<Vec2> ds;
  for (const auto& q : column(s, "L", s.robot))
    ds.emplace_back(q.x(), rad2deg(ddr::delta_star_closed(q.y(), s.k)));
  Plot p = time_plot(s, "the heading-to-rod angle δ(t)", "δ = θ_p − φ (°)");
  p.refs.push_back({false, 0.0, "", Stroke(Color::rgb(0x999999), 1.0)});
  p.add(line("δ^*(L(t)): M = 0 at the current L (Lemma 1)", envelope(ds), kZeroCurve, 1.6, {7, 5}));
  p.add(line("δ(t)", envelope(d), kDdr, 2.2));
  finish_time_plot(p, s, true);
  return render::plot_figure(p, kTimeW, kTimeH);
}

// ---------------------------------------------------------------------------------------
// Captions of Figs 8–25, written from the runs.

// The values of a column after the first step (i) (the ticks of step (ii), the first
// decided at align_time), as (t, value).
std::vector<Vec2> after_alignment(const Sim& s, const std::string& name, int agent) {
  std::vector<Vec2> out;
  const double t0 = s.t_align.value_or(0.0) - 0.5 * s.run->spec.dt;
  for (const auto& q : column(s, name, agent))
    if (q.x() > t0) out.push_back(q);
  return out;
}

// "t = 2.5791 s": a time to the tick (0.1 ms), as the plots label it.
std::string seconds(double t) { return "t = " + fmt(t, 4) + " s"; }

// "Simulation 1 (L = 2 → L_G = 1.25 m)".
std::string sim_text(const Sim& s) {
  const auto L = column(s, "L", s.robot);
  return "Simulation " + std::to_string(s.info.number) +
         " (L = " + (L.empty() ? std::string("?") : num(L.front().y())) +
         " → L_G = " + num(s.params.L_goal) + " m)";
}

std::string align_text(const Sim& s) {
  return s.t_align ? " (until " + seconds(*s.t_align) + ")" : std::string();
}

std::string cap_L_delta(const Sim& s) {
  const auto path = L_delta_path(s);
  std::string c = "the trajectory in (L, δ)";
  if (!path.empty())
    c += " from (" + num(path.front().x()) + ", " + fmt(path.front().y(), 0) + "°) to (" +
         num(path.back().x()) + ", " + fmt(path.back().y(), 0) + "°)";
  return c +
         " over the sign regions of M, with the thick M = 0 curve, L_B (thick dashed) and L_G ± ε.";
}

std::string cap_xy(const Sim& s) {
  const auto u3 = after_alignment(s, "u3", s.robot);
  const auto L = column(s, "L", s.robot);
  std::string c =
      "the players' trajectories in the plane, sub-sampled every 0.2 s: the DDR's heading θ_p, the "
      "OA's "
      "direction u_2 and the rod; the DDR aligns";
  if (!u3.empty() && !L.empty()) {
    const bool back = u3.back().y() < 0, closer = L.back().y() < L.front().y();
    c += ", then " + std::string(back ? "backs" : "drives forward") +
         (closer ? " toward" : " away from") + " the OA (L from " + num(L.front().y()) + " to " +
         num(L.back().y()) + " m)";
  }
  return c + ".";
}

std::string cap_L(const Sim& s) {
  const auto L = L_series(s);
  if (L.empty()) return "L(t).";
  double drift = 0;
  for (const auto& q : L)
    if (!s.t_align || q.x() <= *s.t_align) drift = std::max(drift, std::abs(q.y() - L.front().y()));
  std::string c =
      "L(t): " +
      std::string(drift < 1e-3 ? "constant" : "within " + num(drift) + " m of its start") +
      " while the DDR aligns" + align_text(s) + ", then " +
      (L.back().y() < L.front().y() ? "decreasing" : "increasing") + " to L_G";
  if (const auto n = s.run->result.fact("submotions"))
    c += " in " + std::to_string(static_cast<int>(*n)) + " sub-motions";
  return c + " (L = " + num(L.back().y()) + " m at " + seconds(L.back().x()) + ").";
}

std::string cap_u1(const Sim& s) {
  const auto u1 = column(s, "oa_u1", s.evader);
  double lo = 1e300, hi = -1e300;
  for (const auto& q : u1) lo = std::min(lo, q.y()), hi = std::max(hi, q.y());
  if (u1.empty()) return "the evader's speed u_1(t).";
  if (lo == hi && lo == s.k.V_e) return "the evader's speed u_1(t), always V_e^{max}.";
  return "the evader's speed u_1(t), between " + num(lo) + " and " + num(hi) +
         " m/s (V_e^{max} = " + num(s.k.V_e) + " m/s).";
}

std::string cap_u2(const Sim& s) {
  // After the alignment: u2 against the rod's direction φ (both in degrees in the trace).
  const auto u2 = after_alignment(s, "oa_u2", s.evader), phi = after_alignment(s, "phi", s.robot);
  double away = 0, toward = 0;
  for (size_t i = 0; i < std::min(u2.size(), phi.size()); ++i) {
    away = std::max(away, std::abs(rad2deg(wrap_pi(deg2rad(u2[i].y() - phi[i].y() - 180.0)))));
    toward = std::max(toward, std::abs(rad2deg(wrap_pi(deg2rad(u2[i].y() - phi[i].y())))));
  }
  std::string c =
      "the evader's direction u_2(t): u_2^* (eq. 19) while the DDR aligns" + align_text(s);
  if (u2.empty()) return c + ".";
  if (away < 1.0) return c + ", then φ + π (directly away from the DDR).";
  if (toward < 1.0) return c + ", then φ (directly toward the DDR).";
  return c + ", then within " + num(std::min(away, toward)) + "° of " +
         (away < toward ? "φ + π." : "φ.");
}

std::string realign_text(const Sim& s) {
  const size_t n = realign_times(s).size();
  return n == 0 ? std::string()
                : "; " + std::to_string(n) + " one-tick re-alignment" + (n == 1 ? "" : "s") +
                      " between sub-motions";
}

std::string cap_u3(const Sim& s) {
  const auto u3 = after_alignment(s, "u3", s.robot);
  std::string c = "the DDR's speed u_3(t): u_3^* (eq. 16) while aligning" + align_text(s);
  if (u3.empty()) return c + ".";
  const double v = u3.back().y();
  size_t other = 0;
  for (const auto& q : u3) other += q.y() != v;
  const std::string bound = std::abs(std::abs(v) - s.k.V_p) < 1e-12
                                ? std::string(v < 0 ? "−V_p^{max} (backwards)" : "+V_p^{max}")
                                : num(v) + " m/s";
  c += ", then " + bound;
  c += other == 0 ? " at every tick to the goal (" + seconds(u3.back().x()) + ")"
                  : " (" + std::to_string(other) + " ticks of step (ii) differ)";
  return c + realign_text(s) + ".";
}

std::string cap_u4(const Sim& s) {
  const auto u4 = after_alignment(s, "u4", s.robot);
  std::string c = "the DDR's turn rate u_4(t) against the bound (V_p − |u_3|)/b of eq. 14";
  if (u4.empty()) return c + ".";
  size_t nonzero = 0;
  for (const auto& q : u4) nonzero += q.y() != 0.0;
  if (nonzero == 0 && realign_times(s).empty())
    return c + "; exactly 0 from the end of the alignment" +
           (s.t_align ? " (" + seconds(*s.t_align) + ")" : std::string()) + " to the goal (" +
           seconds(u4.back().x()) + "), as in the paper: the DDR never re-aligns.";
  return c + "; 0 once parallel, apart from " + std::to_string(nonzero) + " ticks of step (ii)" +
         realign_text(s) + ".";
}

std::string cap_phi_dot(const Sim& s) {
  const auto pd = after_alignment(s, "phi_dot", s.robot);
  std::string c = std::string("the rod rate φ'(t)") +
                  (s.info.number == 2 ? " (the paper's caption; its text says φ)" : "") +
                  ": eq. 17 while aligning" + align_text(s);
  if (pd.size() < 2) return c + ".";
  double m = 0;
  for (size_t i = 1; i < pd.size(); ++i) m = std::max(m, std::abs(pd[i].y()));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", m);
  std::string e = buf;  // "1.5e-05" -> "1.5·10^{-5}"
  const size_t x = e.find('e');
  if (x != std::string::npos)
    e = e.substr(0, x) + "·10^{" + std::to_string(std::stoi(e.substr(x + 1))) + "}";
  return c + ", " + fmt(pd.front().y(), 3) + " rad/s at the first tick of step (ii), then |φ'| ≤ " +
         e + " rad/s on the straight sub-motions.";
}

std::string cap_delta(const Sim& s) {
  const auto d = column(s, "delta", s.robot), L = column(s, "L", s.robot);
  if (d.empty()) return "δ(t).";
  size_t above = 0;
  for (size_t i = 0; i < std::min(d.size(), L.size()); ++i)
    above += std::abs(d[i].y()) >= rad2deg(ddr::delta_star_closed(L[i].y(), s.k));
  return "δ(t) from " + fmt(d.front().y(), 0) + "° to " + fmt(d.back().y(), 3) + "°, " +
         (above == 0 ? std::string("below") : "at " + std::to_string(above) + " ticks not below") +
         " the M = 0 boundary δ^*(L(t)).";
}

template <DrawList (*F)(const Context&, const SimInfo&), const SimInfo& S>
DrawList sim_fig(const Context& ctx) {
  return F(ctx, S);
}

}  // namespace

void add_ddr_figures(Registry& r) {
  r.add({"ddr-fig2",
         "DDR paper, Fig. 2: the DDR's control space (eq. 14), |u_4| ≤ (V_p − |u_3|)/b — a rhombus "
         "with vertices (±V_p, 0) and (0, ±V_p/b), here for V_p = 1 m/s and b = 1 m.",
         fig2});
  r.add({"ddr-fig3",
         "DDR paper, Fig. 3: the sign of M(L, δ) (eq. 28 with |sin δ|, |cos δ|) for δ ∈ [−π, π]: "
         "shaded M > 0 (the OA can break constant-distance tracking) and M < 0 (the DDR tracks), "
         "the thick curves M = 0 (±δ^*(L), ±(π − δ^*(L))), L_o^* (eq. 32), Remark 1's L_o = b and "
         "the asymptotes acos ρ (eq. 35); V_p = 1 m/s, V_e = 0.5 m/s, b = 1 m.",
         fig3});
  r.add(
      {"ddr-fig4",
       "DDR paper, Fig. 4: detail of Fig. 3 for δ ∈ [0, π/2]: M > 0 above the curve δ^*(L), M < 0 "
       "below it; δ^*(L_o^*) = 0 and δ^*(L) → acos ρ; the simulations' start (2, 40°) is marked.",
       fig4});
  struct Entry {
    DrawList (*make)(const Context&);
    std::string (*caption)(const Sim&);
  };
  const auto add_sim = [&r](const SimInfo& info, const Entry(&entries)[9]) {
    for (int i = 0; i < 9; ++i)
      r.add({"ddr-fig" + std::to_string(info.first_fig + i),
             {"DDR paper, Fig. " + std::to_string(info.first_fig + i) + ": ",
              [info, cap = entries[i].caption](const Context& c) {
                const Sim s = load_sim(c, info);
                return sim_text(s) + ", " + cap(s);
              }},
             entries[i].make});
  };
  const Entry sim1[9] = {
      {sim_fig<trajectory_L_delta, kSim1>, cap_L_delta},
      {sim_fig<trajectories_xy, kSim1>, cap_xy},
      {sim_fig<time_L, kSim1>, cap_L},
      {sim_fig<time_u1, kSim1>, cap_u1},
      {sim_fig<time_u2, kSim1>, cap_u2},
      {sim_fig<time_u3, kSim1>, cap_u3},
      {sim_fig<time_u4, kSim1>, cap_u4},
      {sim_fig<time_phi_dot, kSim1>, cap_phi_dot},
      {sim_fig<time_delta, kSim1>, cap_delta},
  };
  add_sim(kSim1, sim1);
  const Entry sim2[9] = {
      {sim_fig<trajectory_L_delta, kSim2>, cap_L_delta},
      {sim_fig<trajectories_xy, kSim2>, cap_xy},
      {sim_fig<time_L, kSim2>, cap_L},
      {sim_fig<time_u1, kSim2>, cap_u1},
      {sim_fig<time_u2, kSim2>, cap_u2},
      {sim_fig<time_u3, kSim2>, cap_u3},
      {sim_fig<time_u4, kSim2>, cap_u4},
      {sim_fig<time_phi_dot, kSim2>, cap_phi_dot},
      {sim_fig<time_delta, kSim2>, cap_delta},
  };
  add_sim(kSim2, sim2);
}

}  // namespace hunt::figures
