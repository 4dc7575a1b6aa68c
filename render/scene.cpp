#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/plot.h"
#include "render/robot_colors.h"
#include "render/text.h"

namespace hunt::render {

const Color kEvaderColor = Color::rgb(0xe41a1c);
const Color kFailedColor = Color::rgb(0xb8b8b8);
const Color kObstacleColor = Color::rgb(0x8d99a6);

namespace {

const char* const kOverlayNames[] = {"sensors", "ideal",  "circles", "leader",
                                     "fan",     "trails", "rod"};

bool* overlay_field(Overlays& o, const std::string& n) {
  if (n == "sensors") return &o.sensors;
  if (n == "ideal") return &o.ideal;
  if (n == "circles") return &o.circles;
  if (n == "leader") return &o.leader;
  if (n == "fan") return &o.fan;
  if (n == "trails") return &o.trails;
  if (n == "rod") return &o.rod;
  return nullptr;
}

struct Named {
  const char* name;
  uint32_t rgb;
};
// The hunting papers' states, then the DDR's (its robot's and its evaders'), each named so
// that no two share a colour (the hash palette below gave `optimal` and `approach` one), and
// none a colour of that palette, which other names get.
const Named kStatePalette[] = {
    {"search", 0x1f77b4},  {"pursue", 0xff7f0e},    {"surround", 0x2ca02c}, {"catch", 0x9467bd},
    {"predict", 0x8c564b}, {"idle", 0x17becf},      {"start", 0x7f9fbf},    {"align", 0x5254a3},
    {"hold", 0x8ca252},    {"approach", 0xe7ba52},  {"retreat", 0xd6616b},  {"optimal", 0x843c39},
    {"flee", 0xa55194},    {"adversary", 0x6b6ecf}, {"random", 0x9c9ede},   {"blind", 0x636363},
};
const uint32_t kExtraPalette[] = {0xe377c2, 0xbcbd22, 0x393b79, 0x637939, 0x8c6d31,
                                  0x7b4173, 0x3182bd, 0x31a354, 0x756bb1, 0xe6550d};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

Color darker(const Color& c, float t = 0.45f) { return c.mix(colors::black, t); }

// Ramer–Douglas–Peucker: drops points closer than `tol` px to the simplified line.
void rdp(const std::vector<Vec2>& p, size_t a, size_t b, double tol, std::vector<char>& keep) {
  if (b <= a + 1) return;
  const Vec2 d = p[b] - p[a];
  const double len = d.norm();
  double worst = -1;
  size_t at = a;
  for (size_t i = a + 1; i < b; ++i) {
    const double e = len > 1e-12 ? std::abs(cross(d, p[i] - p[a])) / len : (p[i] - p[a]).norm();
    if (e > worst) {
      worst = e;
      at = i;
    }
  }
  if (worst > tol) {
    keep[at] = 1;
    rdp(p, a, at, tol, keep);
    rdp(p, at, b, tol, keep);
  }
}

std::vector<Vec2> simplify_polyline(const std::vector<Vec2>& p, double tol) {
  if (p.size() < 3) return p;
  // Split into chunks so a long path does not recurse deeply.
  std::vector<char> keep(p.size(), 0);
  const size_t chunk = 256;
  for (size_t a = 0; a + 1 < p.size(); a += chunk) {
    const size_t b = std::min(p.size() - 1, a + chunk);
    keep[a] = keep[b] = 1;
    rdp(p, a, b, tol, keep);
  }
  std::vector<Vec2> out;
  for (size_t i = 0; i < p.size(); ++i)
    if (keep[i]) out.push_back(p[i]);
  return out;
}

}  // namespace

std::string overlay_names() {
  std::string s;
  for (const char* n : kOverlayNames) s += (s.empty() ? "" : ",") + std::string(n);
  return s;
}

Overlays parse_overlays(const std::string& list) {
  Overlays o;
  size_t i = 0;
  while (i <= list.size()) {
    size_t j = list.find(',', i);
    if (j == std::string::npos) j = list.size();
    std::string n = list.substr(i, j - i);
    n.erase(0, n.find_first_not_of(' '));
    n.erase(n.find_last_not_of(' ') + 1);
    if (n == "all") {
      for (const char* k : kOverlayNames) *overlay_field(o, k) = true;
    } else if (n == "none" || n.empty()) {
      // nothing
    } else if (bool* f = overlay_field(o, n)) {
      *f = true;
    } else {
      throw std::invalid_argument("unknown overlay '" + n + "' (valid: " + overlay_names() +
                                  ", all, none)");
    }
    i = j + 1;
  }
  return o;
}

Color state_color(const std::string& state) {
  if (state == "failed") return kFailedColor;
  for (const Named& n : kStatePalette)
    if (state == n.name) return Color::rgb(n.rgb);
  uint32_t h = 2166136261u;  // FNV-1a
  for (unsigned char c : state) h = (h ^ c) * 16777619u;
  return Color::rgb(kExtraPalette[h % (sizeof kExtraPalette / sizeof kExtraPalette[0])]);
}

SceneFrame initial_frame(const WorldSpec& spec) {
  SceneFrame f;
  auto agent = [](const AgentSpec& a, bool evader) {
    SceneAgent s;
    s.id = a.id;
    s.evader = evader;
    s.pose = a.pose;
    s.body() = a.body();
    s.state = "start";
    return s;
  };
  for (const auto& r : spec.robots) f.agents.push_back(agent(r, false));
  f.agents.push_back(agent(spec.evader, true));
  return f;
}

void Trails::add(const SceneFrame& f) {
  if (paths_.size() < f.agents.size()) paths_.resize(f.agents.size());
  for (size_t i = 0; i < f.agents.size(); ++i) paths_[i].push_back(f.agents[i].pose.p);
}

View scene_view(const WorldSpec& spec, const SceneFrame& frame, const SceneOptions& opt) {
  const double k = std::clamp(std::min(opt.width, opt.height) / 800.0, 0.6, 2.5);
  const double header = opt.header ? std::round(30 * k) : 0;
  const double legend = opt.legend ? std::round(28 * k) : 0;
  const Rect vp{6 * k, header + 4 * k, opt.width - 6 * k, opt.height - legend - 4 * k};
  Bounds b;
  if (opt.view) {
    b = *opt.view;
  } else if (spec.bounds) {
    b = *spec.bounds;
    const double m = 0.02 * std::max(b.xmax - b.xmin, b.ymax - b.ymin);
    b = {b.xmin - m, b.ymin - m, b.xmax + m, b.ymax + m};
  } else {
    // Around the agents' starting poses (obstacles are drawn where they are): the sensing
    // range, clamped to 2..6, plus 2 on every side, and at least 10 × 10.
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300, range = 0.0;
    std::vector<const AgentSpec*> all;
    for (const auto& r : spec.robots) all.push_back(&r);
    all.push_back(&spec.evader);
    for (const AgentSpec* a : all) {
      const double r = a->radius + a->b;
      x0 = std::min(x0, a->pose.p.x() - r);
      y0 = std::min(y0, a->pose.p.y() - r);
      x1 = std::max(x1, a->pose.p.x() + r);
      y1 = std::max(y1, a->pose.p.y() + r);
      range = std::max(range, a->sensing_range);
    }
    const double m = std::clamp(range, 2.0, 6.0) + 2.0;
    b = {x0 - m, y0 - m, x1 + m, y1 + m};
    const double w = std::max(b.xmax - b.xmin, 10.0), h = std::max(b.ymax - b.ymin, 10.0);
    Vec2 c((b.xmin + b.xmax) / 2, (b.ymin + b.ymax) / 2);
    bool inside = true;
    Vec2 centroid = Vec2::Zero();
    for (const auto& a : frame.agents) {
      centroid += a.pose.p;
      inside = inside && std::abs(a.pose.p.x() - c.x()) < w / 2 - a.radius &&
               std::abs(a.pose.p.y() - c.y()) < h / 2 - a.radius;
    }
    if (!inside && !frame.agents.empty()) c = centroid / static_cast<double>(frame.agents.size());
    b = {c.x() - w / 2, c.y() - h / 2, c.x() + w / 2, c.y() + h / 2};
  }
  return View(b.xmin, b.ymin, b.xmax, b.ymax, vp);
}

DrawList draw_scene(const WorldSpec& spec, const SceneFrame& frame, const SceneOptions& opt,
                    const Trails* trails) {
  DrawList d(opt.width, opt.height, colors::white);
  const double k = std::clamp(std::min(opt.width, opt.height) / 800.0, 0.6, 2.5);
  const View view = scene_view(spec, frame, opt);
  const Rect vp = view.viewport();
  const Overlays& ov = opt.overlays;
  const Color ink = Color::rgb(0x222222);

  // ---- world area ----
  d.mark("static");  // what depends on the view only: frame, grid, walls (and the obstacles)
  d.rect({std::floor(vp.x0) + 0.5, std::floor(vp.y0) + 0.5, std::floor(vp.x1) + 0.5,
          std::floor(vp.y1) + 0.5},
         std::nullopt, Stroke(Color::rgb(0xd0d0d0), 1.0));
  d.push_clip(vp);
  if (opt.grid) {
    const Vec2 w0 = view.to_world({vp.x0, vp.y1}), w1 = view.to_world({vp.x1, vp.y0});
    const double step = nice_step(std::max(w1.x() - w0.x(), w1.y() - w0.y()), 12);
    const Stroke gs(Color::rgb(0xebebeb), 1.0);
    for (double x : nice_ticks(w0.x(), w1.x(), static_cast<int>((w1.x() - w0.x()) / step))) {
      const double px = std::floor(view.to_px({x, 0}).x()) + 0.5;
      d.line({px, vp.y0}, {px, vp.y1}, gs);
    }
    for (double y : nice_ticks(w0.y(), w1.y(), static_cast<int>((w1.y() - w0.y()) / step))) {
      const double py = std::floor(view.to_px({0, y}).y()) + 0.5;
      d.line({vp.x0, py}, {vp.x1, py}, gs);
    }
  }
  if (spec.bounds) {
    const Bounds& b = *spec.bounds;
    const Vec2 a = view.to_px({b.xmin, b.ymax}), c = view.to_px({b.xmax, b.ymin});
    const double wt = std::max(2.0, 3 * k);
    d.rect({a.x() - wt / 2, a.y() - wt / 2, c.x() + wt / 2, c.y() + wt / 2}, std::nullopt,
           Stroke(Color::rgb(0x4a4a4a), wt));
  }
  // Obstacles apart from the rest of the static part: a page whose view only moves stores
  // them once and shifts them (hunt view).
  d.mark("obstacles");
  for (const auto& o : spec.obstacles) {
    const Stroke os(darker(kObstacleColor, 0.4f), 1.0);
    if (o.kind == Obstacle::Kind::Circle) {
      d.circle(view.to_px(o.center), view.len(o.radius), kObstacleColor, os);
    } else {
      std::vector<Vec2> pts;
      for (const auto& p : o.points) pts.push_back(view.to_px(p));
      d.polygon(std::move(pts), kObstacleColor, os);
    }
  }

  auto agent_color = [](const SceneAgent& a) {
    return a.evader ? kEvaderColor : a.failed ? kFailedColor : state_color(a.state);
  };
  auto rpx = [&](const SceneAgent& a) { return std::max(2.5, view.len(a.radius)); };

  // ---- overlays under the agents ----
  if (ov.trails && trails) {
    for (size_t i = 0; i < trails->paths().size() && i < frame.agents.size(); ++i) {
      const auto& path = trails->paths()[i];
      std::vector<Vec2> px;
      px.reserve(path.size());
      for (const Vec2& w : path) px.push_back(view.to_px(w));
      std::vector<Vec2> pts = simplify_polyline(px, 0.4);
      const SceneAgent& a = frame.agents[i];
      // Each robot's trail in its own colour (robot_colors.h), as in the viewer.
      const Color c =
          a.evader ? kEvaderColor.with_alpha(0.55f) : robot_color(a.id).with_alpha(0.7f);
      d.mark("trails", static_cast<int>(i));
      d.polyline(std::move(pts), Stroke(c, std::max(1.0, 1.4 * k)));
    }
  }
  if (ov.sensors) {
    for (const auto& a : frame.agents) {
      if (!a.scan || a.failed) continue;
      d.mark("sensors", static_cast<int>(&a - frame.agents.data()));
      const Vec2 c = view.to_px(a.pose.p);
      const double range_px = view.len(a.scan->range);
      for (int t = 0; t < kSectors; ++t) {
        const SectorReading& s = a.scan->sectors[t];
        const double lo = a.pose.heading + sector_lo(t), hi = a.pose.heading + sector_hi(t);
        if (s.hit) {
          const Color fc = s.what == HitKind::Evader  ? Color::rgb(0xe41a1c, 0.22f)
                           : s.what == HitKind::Robot ? Color::rgb(0x1f77b4, 0.20f)
                                                      : Color::rgb(0xff9f1c, 0.25f);
          d.wedge(c, 0, view.len(s.distance), lo, hi, fc, Stroke(fc.with_alpha(0.7f), 0.8));
          if (range_px >= 90 && view.len(s.distance) >= 14) {
            const double mid = (lo + hi) / 2;
            const double rr = view.len(s.distance) + 9 * k;
            TextStyle ts;
            ts.size = 9 * k;
            ts.anchor = Anchor::Center;
            ts.valign = VAlign::Middle;
            ts.color = Color::rgb(0x444444);
            ts.markup = false;
            d.text(c + Vec2(std::cos(mid), -std::sin(mid)) * rr, fmt("%.2f", s.distance), ts);
          }
        } else {
          d.wedge(c, 0, range_px, lo, hi, std::nullopt, Stroke(Color::rgb(0x7f7f7f, 0.3f), 0.7));
        }
      }
    }
  }
  if (ov.circles) {
    d.mark("circles");
    const Stroke dashed(Color::rgb(0x555555), 1.2 * k, {6 * k, 4 * k});
    // A label ending up-left of `at` (px), on a white box so it reads over trails and the
    // grid; up-left, where it stays clear of the agents' labels (up-right of each disc).
    auto label = [&](const Vec2& at, const std::string& text) {
      if (text.empty()) return;
      TextStyle ts;
      ts.size = 14 * k;
      ts.bold = true;
      ts.anchor = Anchor::Right;
      ts.valign = VAlign::Bottom;
      ts.color = Color::rgb(0x333333);
      const double w = default_font().measure(text, ts), h = 15 * k;
      const Vec2 base(at.x() - 2 * k, at.y() - 2 * k);
      d.rect({base.x() - w - 2 * k, base.y() - h - 1 * k, base.x() + 2 * k, base.y() + 1 * k},
             colors::white.with_alpha(0.85f), std::nullopt);
      d.text(base, text, ts);
    };
    for (const auto& ci : frame.circles) {
      const Vec2 c = view.to_px(ci.center);
      const double r = view.len(ci.radius);
      d.stroke_circle(c, r, dashed);
      label(c + r * Vec2(-std::sqrt(0.5), -std::sqrt(0.5)), ci.label);
    }
    for (const auto& li : frame.lines) {
      const Vec2 a = view.to_px(li.from), b = view.to_px(li.to);
      d.line(a, b, dashed);
      label(0.5 * (a + b), li.label);
    }
  }
  if (ov.fan && !frame.agents.empty() && frame.agents.back().evader) {
    const SceneAgent& e = frame.agents.back();
    d.mark("fan", static_cast<int>(frame.agents.size()) - 1);
    const Vec2 c = view.to_px(e.pose.p);
    const double r0 = rpx(e), r1 = r0 + std::max(view.len(3 * e.radius), 22 * k);
    for (double dir : frame.evader_directions) {
      const Vec2 u(std::cos(dir), -std::sin(dir));
      d.line(c + u * r0, c + u * r1, Stroke(Color::rgb(0x2ca02c, 0.85f), 1.3 * k));
    }
  }
  if (ov.ideal) {
    for (const auto& a : frame.agents) {
      if (!a.ideal || a.evader || a.failed) continue;
      d.mark("ideal", static_cast<int>(&a - frame.agents.data()));
      const Vec2 p = view.to_px(a.pose.p), q = view.to_px(*a.ideal);
      const Color c = darker(agent_color(a), 0.2f);
      d.line(p, q, Stroke(c.with_alpha(0.85f), 1.2 * k, {4 * k, 3 * k}));
      const double s = 4.5 * k;
      d.line(q + Vec2(-s, -s), q + Vec2(s, s), Stroke(c, 1.8 * k));
      d.line(q + Vec2(-s, s), q + Vec2(s, -s), Stroke(c, 1.8 * k));
    }
  }
  if (ov.rod) {
    const SceneAgent* ev =
        !frame.agents.empty() && frame.agents.back().evader ? &frame.agents.back() : nullptr;
    for (const auto& a : frame.agents) {
      if (a.evader || a.kinematics != Kinematics::Differential) continue;
      d.mark("rod", static_cast<int>(&a - frame.agents.data()));
      const Vec2 p = view.to_px(a.pose.p);
      const Color rc = Color::rgb(0x6a3d9a);
      if (ev) {
        const Vec2 q = view.to_px(ev->pose.p);
        d.line(p, q, Stroke(rc.with_alpha(0.8f), 1.5 * k, {7 * k, 4 * k}));
        TextStyle ts;
        ts.size = 11 * k;
        ts.anchor = Anchor::Center;
        ts.valign = VAlign::Middle;
        ts.color = rc;
        ts.markup = false;
        // Beside the rod's middle, on its upper side, clear of both bodies.
        Vec2 nrm = q - p;
        nrm = nrm.norm() > 1e-9 ? Vec2(Vec2(-nrm.y(), nrm.x()) / nrm.norm()) : Vec2(0, -1);
        if (nrm.y() > 0) nrm = -nrm;
        d.text((p + q) / 2 + nrm * (14 * k), "L = " + fmt("%.3f", (ev->pose.p - a.pose.p).norm()),
               ts);
      }
      const Vec2 h(std::cos(a.pose.heading), -std::sin(a.pose.heading));
      const Vec2 n(-h.y(), h.x());
      if (a.b > 0) {  // the axle with its two wheels
        const double bp = view.len(a.b), wl = std::max(4.0, view.len(0.3 * a.b));
        d.line(p - n * bp, p + n * bp, Stroke(Color::rgb(0x333333), 2 * k));
        for (double s : {-1.0, 1.0})
          d.line(p + n * (s * bp) - h * wl, p + n * (s * bp) + h * wl,
                 Stroke(Color::rgb(0x111111), 4 * k));
      }
      d.arrow(p, p + h * std::max(36 * k, view.len(0.6 * std::max(a.b, a.radius * 3))),
              Stroke(rc, 2 * k), 9 * k, 7 * k);
    }
  }

  // ---- agents ----
  for (const auto& a : frame.agents) {
    d.mark("agent", static_cast<int>(&a - frame.agents.data()));
    const Vec2 c = view.to_px(a.pose.p);
    const double r = rpx(a);
    const Color fill = agent_color(a);
    // A robot's outline and id are its identity colour (robot_colors.h); the fill its state.
    const Color edge = a.evader   ? Color::rgb(0x7a0000)
                       : a.failed ? Color::rgb(0x8a8a8a)
                                  : robot_color(a.id);
    d.circle(c, r, fill,
             Stroke(edge, a.evader || a.failed ? std::max(1.0, 1.2 * k) : std::max(1.8, 2.2 * k)));
    const Vec2 u(std::cos(a.pose.heading), -std::sin(a.pose.heading));
    if (!a.failed)
      d.line(c + u * (0.4 * r), c + u * (r + 3 * k),
             Stroke(a.evader ? Color::rgb(0x7a0000) : ink, std::max(1.2, 0.22 * r)));
    {
      // The robot's id, or T for the evader (the papers' target), up and right of the disc.
      TextStyle ts;
      ts.size = (a.evader ? 13 : 11) * k;
      ts.bold = true;
      ts.color = a.evader   ? Color::rgb(0xa00000)
                 : a.failed ? Color::rgb(0x777777)
                            : robot_color(a.id).mix(colors::black, 0.2f);
      ts.markup = false;
      ts.valign = VAlign::Bottom;
      d.text(c + Vec2(r * 0.75 + 1.5 * k, -r * 0.75 - 1 * k), a.evader ? "T" : std::to_string(a.id),
             ts);
    }
    if (ov.leader && !a.evader && a.id == frame.leader && frame.leader > 0) {
      d.mark("leader", static_cast<int>(&a - frame.agents.data()));
      d.stroke_circle(c, r + 4 * k, Stroke(Color::rgb(0xe6a800), 2.5 * k));
    }
  }
  d.mark("static");
  d.pop_clip();

  // ---- header ----
  d.mark("header");
  if (opt.header) {
    TextStyle ts;
    ts.size = 15 * k;
    ts.bold = true;
    ts.valign = VAlign::Middle;
    ts.markup = false;
    const double y = std::round(15 * k) + 2 * k;
    d.text({8 * k, y}, opt.title.empty() ? spec.name : opt.title, ts);
    ts.bold = false;
    ts.size = 13 * k;
    ts.anchor = Anchor::Right;
    std::string right =
        "step " + std::to_string(frame.step) + "   t = " + fmt("%.6g", frame.time) + " s";
    if (frame.outcome) right += "   " + std::string(to_string(*frame.outcome));
    d.text({opt.width - 8 * k, y}, right, ts);
  }
  // ---- legend ----
  d.mark("legend");
  if (opt.legend) {
    struct Entry {
      Color fill;
      Color edge;
      std::string text;
      bool ring = false;
    };
    std::vector<Entry> entries;
    auto have = [&](const std::string& s) {
      for (const auto& e : entries)
        if (e.text == s) return true;
      return false;
    };
    for (const auto& a : frame.agents)
      if (!a.evader && !a.failed && !have(a.state))
        entries.push_back({state_color(a.state), ink, a.state});
    bool any_failed = false;
    for (const auto& a : frame.agents) any_failed = any_failed || (!a.evader && a.failed);
    if (any_failed) entries.push_back({kFailedColor, Color::rgb(0x8a8a8a), "failed"});
    if (!frame.agents.empty() && frame.agents.back().evader) {
      const auto& e = frame.agents.back();
      entries.push_back({kEvaderColor, Color::rgb(0x7a0000),
                         "T: the evader" + (e.state.empty() ? "" : " (" + e.state + ")")});
    }
    if (ov.leader && frame.leader > 0)
      entries.push_back({colors::transparent, Color::rgb(0xe6a800), "leader", true});
    TextStyle ts;
    ts.size = 12 * k;
    ts.valign = VAlign::Middle;
    ts.markup = false;
    ts.color = ink;
    const double y = opt.height - std::round(14 * k);
    double x = 10 * k;
    for (const auto& e : entries) {
      const double r = 5.5 * k;
      if (e.ring)
        d.stroke_circle({x + r, y}, r, Stroke(e.edge, 2.2 * k));
      else
        d.circle({x + r, y}, r, e.fill, Stroke(e.edge, 1.0 * k));
      x += 2 * r + 5 * k;
      d.text({x, y}, e.text, ts);
      x += default_font().measure(e.text, ts) + 16 * k;
    }
    // The scale bar, right-aligned in the legend row: a 1-2-5 length near a sixth of the view.
    const double len = nice_step(view.to_world({vp.x1, 0}).x() - view.to_world({vp.x0, 0}).x(), 6);
    const std::string what = tick_label(len, len) + " m";
    const double bar = view.len(len);
    const double x1 = opt.width - 10 * k, x0 = x1 - bar;
    // Part of the legend layer: the legend's only lines, so a reader of marks finds it there.
    const Stroke sb(ink, std::max(1.5, 2 * k));
    d.line({x0, y}, {x1, y}, sb);
    d.line({x0, y - 5 * k}, {x0, y + 5 * k}, sb);
    d.line({x1, y - 5 * k}, {x1, y + 5 * k}, sb);
    TextStyle ss = ts;
    ss.anchor = Anchor::Right;
    d.text({x0 - 6 * k, y}, what, ss);
  }
  return d;
}

}  // namespace hunt::render
