#include "render/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <tuple>

#include "render/text.h"

namespace hunt::render {

double nice_step(double span, int target) {
  if (!(span > 0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double m = f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10;
  return m * mag;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> t;
  if (!(hi > lo)) return t;
  const double step = nice_step(hi - lo, target);
  const double eps = step * 1e-9;
  for (long long k = static_cast<long long>(std::ceil((lo - eps) / step));
       k * step <= hi + eps && t.size() < 1000; ++k)
    t.push_back(std::abs(k * step) < eps ? 0.0 : k * step);
  return t;
}

std::string tick_label(double v, double step) {
  const int dec = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", dec, std::abs(v));
  std::string s = buf;
  bool zero = true;
  for (char c : s) zero = zero && (c == '0' || c == '.');
  if (v < 0 && !zero) s = "\u2212" + s;  // a real minus sign
  return s;
}

Color series_color(int i) {
  static const uint32_t tab[] = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd,
                                 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};
  return Color::rgb(tab[((i % 10) + 10) % 10]);
}

Grid Grid::sample(double x0, double x1, int nx, double y0, double y1, int ny,
                  const std::function<double(double, double)>& f) {
  Grid g;
  g.x0 = x0;
  g.x1 = x1;
  g.y0 = y0;
  g.y1 = y1;
  g.nx = std::max(2, nx);
  g.ny = std::max(2, ny);
  g.v.resize(static_cast<size_t>(g.nx) * g.ny);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) g.v[static_cast<size_t>(j) * g.nx + i] = f(g.x(i), g.y(j));
  return g;
}

namespace {

// Marching squares over explicit coordinate arrays (xs: nx, ys: ny), values row-major.
std::vector<std::vector<Vec2>> march(const std::vector<double>& xs, const std::vector<double>& ys,
                                     const std::function<double(int, int)>& val, double level) {
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  // Edge keys: (dir, i, j): dir 0 = horizontal edge (i,j)-(i+1,j), 1 = vertical (i,j)-(i,j+1).
  using Key = std::tuple<int, int, int>;
  std::map<Key, Vec2> point;
  std::map<Key, std::vector<Key>> adj;
  auto inside = [&](int i, int j) {
    const double v = val(i, j);
    return std::isfinite(v) && v > level;
  };
  auto crossing = [&](const Key& k) -> Vec2 {
    const auto [dir, i, j] = k;
    const int i2 = dir == 0 ? i + 1 : i, j2 = dir == 0 ? j : j + 1;
    double a = val(i, j), b = val(i2, j2);
    if (!std::isfinite(a)) a = level - 1;
    if (!std::isfinite(b)) b = level - 1;
    double t = std::abs(b - a) > 1e-300 ? (level - a) / (b - a) : 0.5;
    t = std::clamp(t, 0.0, 1.0);
    return {xs[i] + (xs[i2] - xs[i]) * t, ys[j] + (ys[j2] - ys[j]) * t};
  };
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int c = (inside(i, j) ? 1 : 0) | (inside(i + 1, j) ? 2 : 0) |
                    (inside(i + 1, j + 1) ? 4 : 0) | (inside(i, j + 1) ? 8 : 0);
      if (c == 0 || c == 15) continue;
      const Key e[4] = {
          {0, i, j}, {1, i + 1, j}, {0, i, j + 1}, {1, i, j}};  // bottom right top left
      std::vector<std::pair<int, int>> segs;
      const double centre = (val(i, j) + val(i + 1, j) + val(i + 1, j + 1) + val(i, j + 1)) / 4;
      const bool cin = std::isfinite(centre) && centre > level;
      switch (c) {
        case 1:
          segs = {{3, 0}};
          break;
        case 2:
          segs = {{0, 1}};
          break;
        case 3:
          segs = {{3, 1}};
          break;
        case 4:
          segs = {{1, 2}};
          break;
        case 5:
          segs = cin ? std::vector<std::pair<int, int>>{{0, 1}, {2, 3}}
                     : std::vector<std::pair<int, int>>{{3, 0}, {1, 2}};
          break;
        case 6:
          segs = {{0, 2}};
          break;
        case 7:
          segs = {{3, 2}};
          break;
        case 8:
          segs = {{2, 3}};
          break;
        case 9:
          segs = {{0, 2}};
          break;
        case 10:
          segs = cin ? std::vector<std::pair<int, int>>{{3, 0}, {1, 2}}
                     : std::vector<std::pair<int, int>>{{0, 1}, {2, 3}};
          break;
        case 11:
          segs = {{1, 2}};
          break;
        case 12:
          segs = {{1, 3}};
          break;
        case 13:
          segs = {{0, 1}};
          break;
        case 14:
          segs = {{3, 0}};
          break;
        default:
          break;
      }
      for (auto [a, b] : segs) {
        for (const Key& k : {e[a], e[b]})
          if (!point.count(k)) point[k] = crossing(k);
        adj[e[a]].push_back(e[b]);
        adj[e[b]].push_back(e[a]);
      }
    }
  // Stitch: open chains from degree-1 keys first, then cycles.
  std::vector<std::vector<Vec2>> lines;
  auto take_edge = [&](const Key& a, const Key& b) {
    auto& va = adj[a];
    auto it = std::find(va.begin(), va.end(), b);
    if (it == va.end()) return false;
    va.erase(it);
    auto& vb = adj[b];
    auto jt = std::find(vb.begin(), vb.end(), a);
    if (jt != vb.end()) vb.erase(jt);
    return true;
  };
  auto walk = [&](Key start) {
    std::vector<Vec2> pts{point[start]};
    Key cur = start;
    while (!adj[cur].empty()) {
      const Key next = adj[cur].front();
      take_edge(cur, next);
      const Vec2& p = point[next];
      if ((p - pts.back()).norm() > 1e-12) pts.push_back(p);
      cur = next;
      if (cur == start) break;
    }
    if (pts.size() >= 2) lines.push_back(std::move(pts));
  };
  for (auto& [k, v] : adj)
    if (v.size() == 1) walk(k);
  for (auto& [k, v] : adj)
    while (!v.empty()) walk(k);
  return lines;
}

}  // namespace

std::vector<std::vector<Vec2>> contour_lines(const Grid& g, double level) {
  std::vector<double> xs(g.nx), ys(g.ny);
  for (int i = 0; i < g.nx; ++i) xs[i] = g.x(i);
  for (int j = 0; j < g.ny; ++j) ys[j] = g.y(j);
  return march(
      xs, ys, [&](int i, int j) { return g.at(i, j); }, level);
}

std::vector<std::vector<Vec2>> region_rings(const Grid& g, double level) {
  // Pad with an outside border of zero-width cells at the grid's own edges, so every line
  // closes along the boundary.
  std::vector<double> xs(g.nx + 2), ys(g.ny + 2);
  xs[0] = g.x0;
  xs[g.nx + 1] = g.x1;
  ys[0] = g.y0;
  ys[g.ny + 1] = g.y1;
  for (int i = 0; i < g.nx; ++i) xs[i + 1] = g.x(i);
  for (int j = 0; j < g.ny; ++j) ys[j + 1] = g.y(j);
  const double out = -std::numeric_limits<double>::infinity();
  auto rings = march(
      xs, ys,
      [&](int i, int j) {
        if (i == 0 || j == 0 || i == g.nx + 1 || j == g.ny + 1) return out;
        return g.at(i - 1, j - 1);
      },
      level);
  for (auto& r : rings)
    if (r.size() > 2 && (r.front() - r.back()).norm() < 1e-12) r.pop_back();
  return rings;
}

void draw_marker(DrawList& d, Marker m, const Vec2& p, double s, const Color& c) {
  const double h = s / 2;
  const Stroke edge(c.mix(colors::black, 0.35f), 1.0);
  switch (m) {
    case Marker::None:
      break;
    case Marker::Circle:
      d.circle(p, h, c, edge);
      break;
    case Marker::Square:
      d.polygon({p + Vec2(-h, -h), p + Vec2(h, -h), p + Vec2(h, h), p + Vec2(-h, h)}, c, edge);
      break;
    case Marker::Triangle:
      d.polygon({p + Vec2(0, -h * 1.15), p + Vec2(h, h * 0.85), p + Vec2(-h, h * 0.85)}, c, edge);
      break;
    case Marker::Diamond:
      d.polygon({p + Vec2(0, -h * 1.2), p + Vec2(h, 0), p + Vec2(0, h * 1.2), p + Vec2(-h, 0)}, c,
                edge);
      break;
    case Marker::Cross:
      d.line(p + Vec2(-h, -h), p + Vec2(h, h), Stroke(c, 1.8));
      d.line(p + Vec2(-h, h), p + Vec2(h, -h), Stroke(c, 1.8));
      break;
    case Marker::Plus:
      d.line(p + Vec2(-h, 0), p + Vec2(h, 0), Stroke(c, 1.8));
      d.line(p + Vec2(0, -h), p + Vec2(0, h), Stroke(c, 1.8));
      break;
  }
}

namespace {

void extend(double& lo, double& hi, double v) {
  if (!std::isfinite(v)) return;
  lo = std::min(lo, v);
  hi = std::max(hi, v);
}

}  // namespace

void Plot::draw(DrawList& d, const Rect& area) const {
  Font& font = default_font();
  const double fs = font_size;
  const Color ink = Color::rgb(0x222222);

  // ---- data ranges ----
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : series)
    for (const auto& p : s.points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      extend(x0, x1, p.x());
      extend(y0, y1, p.y());
    }
  for (const auto& r : regions)
    for (const auto& ring : r.rings)
      for (const auto& p : ring) {
        extend(x0, x1, p.x());
        extend(y0, y1, p.y());
      }
  for (const auto& c : contours)
    for (const auto& l : c.lines)
      for (const auto& p : l) {
        extend(x0, x1, p.x());
        extend(y0, y1, p.y());
      }
  for (const auto& r : refs) {
    if (r.vertical)
      extend(x0, x1, r.value);
    else
      extend(y0, y1, r.value);
  }
  if (x0 > x1) x0 = 0, x1 = 1;
  if (y0 > y1) y0 = 0, y1 = 1;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  if (!xlim) {
    const double m = (x1 - x0) * 0.04;
    x0 -= m;
    x1 += m;
  } else {
    x0 = xlim->first;
    x1 = xlim->second;
  }
  if (!ylim) {
    const double m = (y1 - y0) * 0.05;
    y0 -= m;
    y1 += m;
  } else {
    y0 = ylim->first;
    y1 = ylim->second;
  }

  // ---- ticks ----
  TextStyle tick_style;
  tick_style.size = fs * 0.9;
  tick_style.color = ink;
  auto make_ticks = [&](const std::optional<std::vector<std::pair<double, std::string>>>& given,
                        double lo, double hi, int target) {
    std::vector<std::pair<double, std::string>> t;
    if (given) {
      for (const auto& g : *given)
        if (g.first >= lo - 1e-12 * (hi - lo) && g.first <= hi + 1e-12 * (hi - lo)) t.push_back(g);
      return t;
    }
    const double step = nice_step(hi - lo, target);
    for (double v : nice_ticks(lo, hi, target)) t.emplace_back(v, tick_label(v, step));
    return t;
  };
  const int xt_target = std::max(3, static_cast<int>(area.width() / 110));
  const int yt_target = std::max(3, static_cast<int>(area.height() / 80));
  const auto yt = make_ticks(yticks, y0, y1, yt_target);
  double ytw = 0;
  for (const auto& t : yt) ytw = std::max(ytw, font.measure(t.second, tick_style));

  // ---- layout ----
  const double top = area.y0 + (title.empty() ? fs * 0.8 : fs * 2.2);
  const double left = area.x0 + (ylabel.empty() ? 0 : fs * 1.9) + ytw + fs * 0.9;
  const double bottom = area.y1 - (xlabel.empty() ? 0 : fs * 1.7) - fs * 1.7;
  const double right = area.x1 - fs * 1.2;
  Rect ax{std::floor(left) + 0.5, std::floor(top) + 0.5, std::floor(right) + 0.5,
          std::floor(bottom) + 0.5};
  if (equal_aspect) {
    const double sx = ax.width() / (x1 - x0), sy = ax.height() / (y1 - y0);
    if (sx > sy) {
      const double w = sy * (x1 - x0), c = (ax.x0 + ax.x1) / 2;
      ax.x0 = std::floor(c - w / 2) + 0.5;
      ax.x1 = std::floor(c + w / 2) + 0.5;
    } else {
      const double h = sx * (y1 - y0), c = (ax.y0 + ax.y1) / 2;
      ax.y0 = std::floor(c - h / 2) + 0.5;
      ax.y1 = std::floor(c + h / 2) + 0.5;
    }
  }
  const double X0 = x0, X1 = x1, Y0 = y0, Y1 = y1;
  auto px = [ax, X0, X1, Y0, Y1](const Vec2& p) {
    return Vec2(ax.x0 + (p.x() - X0) / (X1 - X0) * ax.width(),
                ax.y1 - (p.y() - Y0) / (Y1 - Y0) * ax.height());
  };
  const auto xt = make_ticks(xticks, x0, x1, xt_target);

  // ---- axes background, grid ----
  d.rect(ax, colors::white, std::nullopt);
  if (grid) {
    const Stroke gs(Color::rgb(0xe6e6e6), 1.0);
    for (const auto& t : xt) {
      const double x = std::floor(px({t.first, 0}).x()) + 0.5;
      d.line({x, ax.y0}, {x, ax.y1}, gs);
    }
    for (const auto& t : yt) {
      const double y = std::floor(px({0, t.first}).y()) + 0.5;
      d.line({ax.x0, y}, {ax.x1, y}, gs);
    }
  }

  // ---- content, clipped to the axes ----
  d.push_clip({ax.x0 - 0.5, ax.y0 - 0.5, ax.x1 + 0.5, ax.y1 + 0.5});
  for (const auto& r : regions) {
    std::vector<std::vector<Vec2>> rings;
    for (const auto& ring : r.rings) {
      std::vector<Vec2> pr;
      for (const auto& p : ring) pr.push_back(px(p));
      rings.push_back(std::move(pr));
    }
    if (r.outline)
      for (const auto& ring : rings) d.polyline(ring, Stroke(r.color, 1.0), true);
    d.fill_path(std::move(rings), r.color);
  }
  for (const auto& c : contours)
    for (const auto& l : c.lines) {
      std::vector<Vec2> pl;
      for (const auto& p : l) pl.push_back(px(p));
      d.polyline(std::move(pl), c.stroke);
    }
  for (const auto& r : refs) {
    if (r.vertical) {
      const double x = px({r.value, 0}).x();
      d.line({x, ax.y0}, {x, ax.y1}, r.stroke);
    } else {
      const double y = px({0, r.value}).y();
      d.line({ax.x0, y}, {ax.x1, y}, r.stroke);
    }
  }
  for (const auto& s : series) {
    if (s.width > 0) {
      std::vector<Vec2> run;
      auto flush = [&] {
        if (run.size() >= 2) d.polyline(run, Stroke(s.color, s.width, s.dash));
        run.clear();
      };
      for (size_t i = 0; i < s.points.size(); ++i) {
        const Vec2& p = s.points[i];
        if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
          flush();
          continue;
        }
        if (s.step && !run.empty()) {
          const Vec2 prev = px(s.points[i - 1]);
          run.push_back({px(p).x(), prev.y()});
        }
        run.push_back(px(p));
      }
      flush();
    }
    if (s.marker != Marker::None) {
      // Marked, so a test can count the points a panel really draws (kMarkersLayer).
      d.mark(kMarkersLayer + title, static_cast<int>(&s - series.data()));
      for (const auto& p : s.points)
        if (std::isfinite(p.x()) && std::isfinite(p.y()))
          draw_marker(d, s.marker, px(p), s.marker_size, s.color);
      d.mark(kPlotLayer + title);
    }
  }
  const std::function<Vec2(const Vec2&)> to_px = px;
  for (const auto& e : extras) e(d, to_px);
  for (const auto& t : texts) d.text(px(t.at), t.text, t.style);
  d.pop_clip();

  // ---- frame, ticks, labels ----
  d.rect(ax, std::nullopt, Stroke(ink, 1.0));
  TextStyle xs = tick_style;
  xs.anchor = Anchor::Center;
  xs.valign = VAlign::Top;
  for (const auto& t : xt) {
    const double x = std::floor(px({t.first, 0}).x()) + 0.5;
    d.line({x, ax.y1}, {x, ax.y1 + 5}, Stroke(ink, 1.0));
    d.text({x, ax.y1 + 8}, t.second, xs);
  }
  TextStyle ys = tick_style;
  ys.anchor = Anchor::Right;
  ys.valign = VAlign::Middle;
  for (const auto& t : yt) {
    const double y = std::floor(px({0, t.first}).y()) + 0.5;
    d.line({ax.x0 - 5, y}, {ax.x0, y}, Stroke(ink, 1.0));
    d.text({ax.x0 - 8, y}, t.second, ys);
  }
  if (!xlabel.empty()) {
    TextStyle s;
    s.size = fs;
    s.color = ink;
    s.anchor = Anchor::Center;
    s.valign = VAlign::Bottom;
    d.text({(ax.x0 + ax.x1) / 2, area.y1 - fs * 0.35}, xlabel, s);
  }
  if (!ylabel.empty()) {
    TextStyle s;
    s.size = fs;
    s.color = ink;
    s.anchor = Anchor::Center;
    s.valign = VAlign::Top;
    s.rotation = kPi / 2;
    d.text({area.x0 + fs * 0.45, (ax.y0 + ax.y1) / 2}, ylabel, s);
  }
  if (!title.empty()) {
    TextStyle s;
    s.size = fs * 1.1;
    s.bold = true;
    s.color = ink;
    s.anchor = Anchor::Center;
    s.valign = VAlign::Middle;
    d.text({(ax.x0 + ax.x1) / 2, area.y0 + fs * 1.05}, title, s);
  }

  // ---- legend ----
  if (legend == LegendPos::None) return;
  struct Entry {
    int kind;  // 0 series, 1 region, 2 contour, 3 ref
    size_t i;
    std::string text;
  };
  std::vector<Entry> entries;
  for (size_t i = 0; i < regions.size(); ++i)
    if (!regions[i].label.empty()) entries.push_back({1, i, regions[i].label});
  for (size_t i = 0; i < contours.size(); ++i)
    if (!contours[i].label.empty()) entries.push_back({2, i, contours[i].label});
  for (size_t i = 0; i < series.size(); ++i)
    if (!series[i].label.empty()) entries.push_back({0, i, series[i].label});
  for (size_t i = 0; i < refs.size(); ++i)
    if (!refs[i].label.empty()) entries.push_back({3, i, refs[i].label});
  if (entries.empty()) return;
  TextStyle ls;
  ls.size = fs * 0.9;
  ls.color = ink;
  ls.valign = VAlign::Middle;
  double tw = 0;
  for (const auto& e : entries) tw = std::max(tw, font.measure(e.text, ls));
  const double row = fs * 1.45, sample = fs * 2.4, pad = fs * 0.6;
  const double bw = pad * 2 + sample + fs * 0.5 + tw, bh = pad * 1.4 + row * entries.size();
  const bool r = legend == LegendPos::TopRight || legend == LegendPos::BottomRight;
  const bool t = legend == LegendPos::TopRight || legend == LegendPos::TopLeft;
  const double bx = r ? ax.x1 - 8 - bw : ax.x0 + 8, by = t ? ax.y0 + 8 : ax.y1 - 8 - bh;
  d.rect({std::floor(bx) + 0.5, std::floor(by) + 0.5, std::floor(bx + bw) + 0.5,
          std::floor(by + bh) + 0.5},
         colors::white.with_alpha(0.92f), Stroke(Color::rgb(0xbbbbbb), 1.0));
  for (size_t k = 0; k < entries.size(); ++k) {
    const Entry& e = entries[k];
    const double y = by + pad * 0.7 + row * (k + 0.5);
    const double sx0 = bx + pad, sx1 = bx + pad + sample;
    if (e.kind == 0) {
      const Series& s = series[e.i];
      if (s.width > 0) d.line({sx0, y}, {sx1, y}, Stroke(s.color, s.width, s.dash));
      if (s.marker != Marker::None)
        draw_marker(d, s.marker, {(sx0 + sx1) / 2, y}, s.marker_size, s.color);
    } else if (e.kind == 1) {
      d.rect({sx0, y - fs * 0.45, sx1, y + fs * 0.45}, regions[e.i].color,
             Stroke(regions[e.i].color.mix(colors::black, 0.25f), 1.0));
    } else if (e.kind == 2) {
      d.line({sx0, y}, {sx1, y}, contours[e.i].stroke);
    } else {
      d.line({sx0, y}, {sx1, y}, refs[e.i].stroke);
    }
    d.text({sx1 + fs * 0.5, y}, e.text, ls);
  }
}

DrawList plot_figure(const Plot& p, int width, int height) {
  DrawList d(width, height, colors::white);
  p.draw(d, {0, 0, static_cast<double>(width), static_cast<double>(height)});
  return d;
}

}  // namespace hunt::render
