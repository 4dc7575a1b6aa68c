// The page of one run (`hunt view DIR` on a `hunt run` directory): see view_page.h.
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <stdexcept>

#include "hunt/errors.h"
#include "recording/fan_reader.h"
#include "recording/fan_writer.h"
#include "recording/shapes_reader.h"
#include "recording/trace_reader.h"
#include "viewer/view_assets.h"
#include "viewer/view_page.h"
#include "output/regular_file.h"
#include "hunt/results_table.h"
#include "hunt/limits.h"
#include "hunt/world_loader.h"
#include "physics/box2d_world.h"
#include "render/plot.h"
#include "render/robot_colors.h"
#include "render/svg_backend.h"
#include "io/recorded_world.h"

namespace hunt {

namespace fs = std::filesystem;
using nlohmann::json;

// ---- helpers shared by both pages ----

std::string base64(const std::string& in) {
  static const char* const k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  const auto* b = reinterpret_cast<const unsigned char*>(in.data());
  for (; i + 2 < in.size(); i += 3) {
    const uint32_t v = (b[i] << 16) | (b[i + 1] << 8) | b[i + 2];
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += k[v & 63];
  }
  if (i + 1 == in.size()) {
    const uint32_t v = b[i] << 16;
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == in.size()) {
    const uint32_t v = (b[i] << 16) | (b[i + 1] << 8);
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string zlib_compress(const std::string& text) {
  uLongf n = compressBound(static_cast<uLong>(text.size()));
  std::string out(n, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &n,
                reinterpret_cast<const Bytef*>(text.data()), static_cast<uLong>(text.size()),
                6) != Z_OK)
    throw std::runtime_error("zlib: cannot compress the page's data");
  out.resize(n);
  return out;
}

std::string fill_template(std::string tpl,
                          const std::vector<std::pair<std::string, std::string>>& values) {
  std::string out;
  out.reserve(tpl.size() + 1024);
  size_t i = 0;
  while (i < tpl.size()) {
    const size_t a = tpl.find("{{", i);
    if (a == std::string::npos) break;
    const size_t b = tpl.find("}}", a + 2);
    if (b == std::string::npos) break;
    const std::string name = tpl.substr(a + 2, b - a - 2);
    const auto it =
        std::find_if(values.begin(), values.end(), [&](const auto& v) { return v.first == name; });
    out.append(tpl, i, a - i);
    if (it != values.end())
      out += it->second;
    else
      out.append(tpl, a, b + 2 - a);
    i = b + 2;
  }
  out.append(tpl, i, std::string::npos);
  return out;
}

std::string page_head(const std::string& csp_meta, const std::string& title_html) {
  return fill_template(view_assets::kHeadHtml,
                       {{"CSP", csp_meta}, {"TITLE", title_html}, {"CSS", view_assets::kViewCss}});
}

// ---- the run directory ----

namespace {

json read_json_file(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(p, ec))) return nullptr;
  // A FIFO or device in its place is refused without blocking or reading it.
  const std::string text = read_regular_file_or_throw(p, p.filename().string(), uint64_t{64} << 20);
  try {
    return json::parse(text);
  } catch (const std::exception&) {
    return nullptr;
  }
}

std::optional<Outcome> outcome_from(const std::string& s) {
  for (Outcome o : {Outcome::Running, Outcome::Captured, Outcome::Timeout, Outcome::GoalReached,
                    Outcome::Escaped})
    if (s == to_string(o)) return o;
  return std::nullopt;
}

// The summary fields a page uses, each checked against its type before it reaches the page:
// one that does not fit (a capture_step holding markup, an outcome hunt never writes) is left
// out, with a note naming it, and never shown.
void check_summary_fields(json& summary, const fs::path& file, std::vector<std::string>& notes) {
  if (summary.is_null()) return;
  if (!summary.is_object()) {
    notes.push_back(file.string() + " is not a JSON object; left out of the page");
    summary = nullptr;
    return;
  }
  struct Field {
    const char* name;
    const char* type;
    bool (*fits)(const json&);
  };
  const Field fields[] = {
      {"outcome", "one of hunt's outcomes",
       [](const json& v) { return v.is_string() && outcome_from(v.get<std::string>()); }},
      {"capture_step", "a whole number or null",
       [](const json& v) { return v.is_null() || v.is_number_unsigned(); }},
      {"steps", "a whole number", [](const json& v) { return v.is_number_unsigned(); }},
      {"seed", "a whole number", [](const json& v) { return v.is_number_unsigned(); }},
      {"world_file", "a string", [](const json& v) { return v.is_string(); }},
  };
  for (const Field& f : fields) {
    const auto it = summary.find(f.name);
    if (it == summary.end() || f.fits(*it)) continue;
    notes.push_back(file.string() + ": " + f.name + " is not " + f.type + "; left out of the page");
    summary.erase(it);
  }
}

}  // namespace

RunDir load_run_dir(const fs::path& dir, const std::vector<std::string>& fallback_sets,
                    std::optional<uint64_t> fallback_seed,
                    const std::vector<fs::path>& world_search) {
  RunDir r;
  r.dir = dir;
  if (!fs::is_regular_file(dir / "trace.csv"))
    throw UsageError(dir.string() +
                     ": no trace.csv here (expected the output directory of `hunt run`, "
                     "or of `hunt batch` with results.csv and aggregate.csv)");
  r.summary = read_json_file(dir / "summary.json");
  check_summary_fields(r.summary, dir / "summary.json", r.notes);
  if (fs::is_regular_file(dir / "world.yaml")) {
    r.spec = load_recorded_world((dir / "world.yaml").string(), {});
    return r;
  }
  if (!(r.summary.is_object() && r.summary.contains("world_file") &&
        r.summary["world_file"].is_string()))
    throw UsageError(dir.string() + ": no world.yaml and no summary.json naming the world");
  const std::string wf = r.summary["world_file"].get<std::string>();
  fs::path found;
  std::vector<fs::path> tries{fs::path(wf)};
  for (const auto& base : world_search) tries.push_back(base / wf);
  for (const auto& t : tries)
    if (fs::is_regular_file(t)) {
      found = t;
      break;
    }
  if (found.empty())
    throw UsageError(dir.string() + ": no world.yaml, and the world summary.json names (" + wf +
                     ") is not found");
  r.spec = load_recorded_world(found.string(), fallback_sets);
  if (fallback_seed)
    r.spec.seed = *fallback_seed;
  else if (r.summary.contains("seed") && r.summary["seed"].is_number_unsigned())
    r.spec.seed = r.summary["seed"].get<uint64_t>();
  r.notes.push_back(dir.string() + " has no world.yaml; drawn with " + found.string() +
                    (fallback_sets.empty()
                         ? std::string(" (overrides given to that run with --set are not known)")
                         : " and its grid point's keys (the sweep's own `set:` is not known)"));
  return r;
}

// ---- the pieces of a scene's draw list ----

namespace {

// The centre of a closed polyline whose points all lie on one circle (a dashed circle as
// DrawList::circle makes it), else nothing.
std::optional<Vec2> circle_centre(const std::vector<Vec2>& p) {
  if (p.size() < 9 || p.front() != p.back()) return std::nullopt;
  Vec2 c = Vec2::Zero();
  for (size_t i = 0; i + 1 < p.size(); ++i) c += p[i];
  c /= static_cast<double>(p.size() - 1);
  const double r = (p.front() - c).norm();
  if (!(r > 0.5)) return std::nullopt;
  for (const Vec2& q : p)
    if (std::abs((q - c).norm() - r) > 1e-6 * r) return std::nullopt;
  return c;
}

}  // namespace

ScenePieces scene_pieces(const render::DrawList& list, ObstaclesApart obstacles, bool fan_apart,
                         CircleDefs* circles) {
  ScenePieces p;
  std::string pre, inside;
  std::string open_key;
  int depth = 0;
  auto close = [&] {
    if (!open_key.empty()) p.dynamic += "</g>\n";
    open_key.clear();
  };
  const auto& items = list.items();
  for (size_t i = 0; i < items.size(); ++i) {
    const render::Item& it = items[i];
    if (const auto* cp = std::get_if<render::ClipPush>(&it)) {
      if (!p.clip) p.clip = cp->rect;
      ++depth;
      continue;
    }
    if (std::holds_alternative<render::ClipPop>(it)) {
      depth = std::max(0, depth - 1);
      continue;
    }
    const render::DrawList::Mark m = list.mark_of(i);
    if (m.layer == "obstacles" && obstacles != ObstaclesApart::Inline) {
      if (obstacles == ObstaclesApart::Keep) p.obstacles += render::svg_element(it);
    } else if (m.layer == "static" || m.layer == "obstacles" || m.layer.empty()) {
      (depth == 0 ? pre : inside) += render::svg_element(it);
    } else if (m.layer == "header") {
      p.header += render::svg_element(it);
    } else if (m.layer == "legend") {
      p.legend += render::svg_element(it);
    } else if (m.layer == "trails") {
      // drawn once from the last step (run_page_html)
    } else {
      const std::string key = m.layer + "#" + std::to_string(m.agent);
      if (key != open_key) {
        close();
        open_key = key;
        p.dynamic +=
            "<g class=\"" + std::string(m.layer == "agent" ? "ag" : "ov-" + m.layer) + "\"" +
            (m.agent >= 0 ? " data-a=\"" + std::to_string(m.agent) + "\"" : std::string()) + ">\n";
      }
      if (fan_apart && m.layer == "fan") {
        if (const auto* pl = std::get_if<render::PolylineItem>(&it)) p.fan.push_back(*pl);
        continue;
      }
      if (circles && m.layer == "circles")
        if (const auto* pl = std::get_if<render::PolylineItem>(&it))
          if (const auto c = circle_centre(pl->pts)) {
            render::PolylineItem about = *pl;
            for (Vec2& q : about.pts) q -= *c;
            const std::string key = render::svg_element(render::Item(about));
            auto [at, fresh] = circles->index.emplace(key, static_cast<int>(circles->svg.size()));
            if (fresh)
              circles->svg.push_back(render::svg_element(
                  render::Item(std::move(about)), " id=\"hc" + std::to_string(at->second) + "\""));
            p.dynamic += "<use href=\"#hc" + std::to_string(at->second) + "\" x=\"" +
                         render::svg_num(c->x()) + "\" y=\"" + render::svg_num(c->y()) + "\"/>\n";
            continue;
          }
      p.dynamic += render::svg_element(it);
    }
  }
  close();
  // The part outside the clip (the world frame) and the part inside (grid, walls, obstacles),
  // split by a form feed, which SVG text never holds.
  p.static_part = pre + "\f" + inside;
  return p;
}

// ---- the run page ----

namespace {

const std::set<std::string> kOnTarget = {"pursue", "surround", "catch"};

std::string hex_color(const render::Color& c) {
  auto b = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", b(c.r), b(c.g), b(c.b));
  return buf;
}

double round_to(double v, double q) { return std::round(v / q) * q; }

// What a sector reading hit, as one letter for the page (run.js names it): wall, obstacle,
// robot, evader, or '.' for nothing.
char hit_letter(const SectorReading& s) {
  if (!s.hit) return '.';
  switch (s.what) {
    case HitKind::Wall:
      return 'w';
    case HitKind::Obstacle:
      return 'o';
    case HitKind::Robot:
      return 'r';
    case HitKind::Evader:
      return 'e';
    case HitKind::None:
      break;
  }
  return '.';
}

double parse_or_nan(const std::string& s) {
  if (s.empty()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() ? v : std::nan("");
}

struct Span {
  int state = 0, from = 0, to = 0;
};

// The time plots of a DDR run: L, δ, u1..u4 as the trace has them.
struct PlotSpec {
  std::string column, title, unit;
  int index = -1;  // in TraceRow::extra
  std::vector<Vec2> points;
};

// Keeps, per horizontal bin, the first, lowest, highest and last point, so a spike one
// sample wide still shows.
std::vector<Vec2> thin(const std::vector<Vec2>& pts, double t0, double t1, int bins) {
  if (static_cast<int>(pts.size()) <= 4 * bins || t1 <= t0) return pts;
  std::vector<Vec2> out;
  int cur = -1;
  size_t first = 0, lo = 0, hi = 0, last = 0;
  auto flush = [&] {
    if (cur < 0) return;
    std::vector<size_t> idx{first, lo, hi, last};
    std::sort(idx.begin(), idx.end());
    idx.erase(std::unique(idx.begin(), idx.end()), idx.end());
    for (size_t i : idx) out.push_back(pts[i]);
  };
  for (size_t i = 0; i < pts.size(); ++i) {
    const int b = std::clamp(static_cast<int>((pts[i].x() - t0) / (t1 - t0) * bins), 0, bins - 1);
    const double v = pts[i].y();
    if (b != cur || std::isnan(v) != std::isnan(pts[last].y())) {
      flush();
      cur = b;
      first = lo = hi = last = i;
      continue;
    }
    last = i;
    if (!std::isnan(v)) {
      if (v < pts[lo].y()) lo = i;
      if (v > pts[hi].y()) hi = i;
    }
  }
  flush();
  return out;
}

json make_plot(const PlotSpec& ps, double t0, double t1) {
  const int W = 420, H = 180;
  double lo = 1e300, hi = -1e300;
  for (const auto& p : ps.points)
    if (std::isfinite(p.y())) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
  if (lo > hi) lo = -1, hi = 1;
  // A flat series (up to rounding noise) is shown flat, not its last bits magnified.
  const double mid = (lo + hi) / 2, mag = std::max(std::abs(mid), 1e-3);
  if (hi - lo < 1e-9 * mag) lo = mid - 0.05 * mag, hi = mid + 0.05 * mag;
  const double pad = 0.06 * (hi - lo);
  render::Plot plot;
  plot.title = ps.title;
  plot.xlabel = "t (s)";
  plot.ylabel = ps.title + " (" + ps.unit + ")";
  plot.legend = render::LegendPos::None;
  plot.font_size = 11;
  if (t1 <= t0) t1 = t0 + 1;
  plot.xlim = std::make_pair(t0, t1);
  plot.ylim = std::make_pair(lo - pad, hi + pad);
  render::Series s;
  s.points = thin(ps.points, t0, t1, 2 * W);
  s.width = 1.3;
  s.color = render::Color::rgb(0x1f77b4);
  plot.add(std::move(s));
  Vec2 a(0, 0), b(0, 0);
  plot.extras.push_back([&](render::DrawList&, const std::function<Vec2(const Vec2&)>& map) {
    a = map({t0, lo - pad});
    b = map({t1, hi + pad});
  });
  std::string svg = render::to_svg(render::plot_figure(plot, W, H));
  if (svg.rfind("<?xml", 0) == 0) svg.erase(0, svg.find('\n') + 1);
  return json{{"column", ps.column}, {"svg", svg},  {"t0", t0},    {"t1", t1},
              {"x0", a.x()},         {"x1", b.x()}, {"y0", b.y()}, {"y1", a.y()}};
}

const char* kind_name(Kinematics k) { return to_string(k); }

// Steps in the trace, in order, with what the timeline and the trails need.
struct TraceFacts {
  std::vector<int> steps;  // by ordinal
  std::vector<std::string> state_names;
  std::vector<std::vector<Span>> spans;  // per agent
  json events = json::array();
  std::vector<TraceRow> last_rows;
  render::Trails trails;  // every step, as the frame pipeline keeps them
  std::vector<std::string> columns, extra;
  bool sensors = false;
  std::vector<PlotSpec> plots;
  std::vector<Vec2> origins;   // by ordinal: the pixel of the world origin
  std::vector<double> scales;  // by ordinal: the view's pixels per world unit
};

TraceFacts read_facts(const RunDir& run, const render::SceneOptions& opt) {
  TraceFacts f;
  const WorldSpec& spec = run.spec;
  const size_t n = spec.robots.size();
  TraceReader reader((run.dir / "trace.csv").string());
  f.columns = reader.columns();
  f.extra = reader.extra_columns();
  f.sensors = reader.has_sensors();
  const bool ddr = std::find(f.extra.begin(), f.extra.end(), "L") != f.extra.end() &&
                   std::find(f.extra.begin(), f.extra.end(), "delta") != f.extra.end();
  if (ddr) {
    // Each with the unit its trace column is in (docs/results-ddr.md): angles in degrees.
    struct Want {
      const char *column, *title, *unit;
    };
    const Want want[] = {{"L", "L", "m"},    {"delta", "δ", "°"},  {"u1", "u_1", "m/s"},
                         {"u2", "u_2", "°"}, {"u3", "u_3", "m/s"}, {"u4", "u_4", "rad/s"}};
    for (const Want& w : want) {
      const auto it = std::find(f.extra.begin(), f.extra.end(), w.column);
      if (it != f.extra.end())
        f.plots.push_back({w.column, w.title, w.unit, static_cast<int>(it - f.extra.begin()), {}});
    }
  }
  std::map<std::string, int> state_index;
  f.spans.assign(n + 1, {});
  std::vector<int> failed_at(n + 1, -1), seen_at(n + 1, -1);
  int leader = 0;
  std::vector<TraceRow> rows;
  while (reader.next_step(rows)) {
    const render::SceneFrame frame = scene_frame_from_rows(spec, rows);
    const int step = frame.step;
    f.steps.push_back(step);
    f.trails.add(frame);
    const render::View view = render::scene_view(spec, frame, opt);
    f.origins.push_back(view.to_px({0, 0}));
    f.scales.push_back(view.scale());
    for (size_t a = 0; a <= n; ++a) {
      const TraceRow& r = rows[a];
      auto [it, fresh] = state_index.emplace(r.state, static_cast<int>(f.state_names.size()));
      if (fresh) f.state_names.push_back(r.state);
      auto& sp = f.spans[a];
      const bool entered = sp.empty() || sp.back().state != it->second;
      const std::string was = sp.empty() ? std::string() : f.state_names[sp.back().state];
      if (!entered)
        sp.back().to = step;
      else
        sp.push_back({it->second, step, step});
      // Every state entry of a robot after its first decision (the timeline's bands show
      // them; the events list names each): a sighting, a re-sighting, catch, predict, a
      // search again. Leaving `start` (step 0's name, before any decision) is not one.
      if (a < n && entered && !was.empty() && was != "start" && !r.failed) {
        const std::string who = "robot " + std::to_string(r.agent);
        const bool on = kOnTarget.count(r.state) > 0, was_on = kOnTarget.count(was) > 0;
        if (on && !was_on && seen_at[a] >= 0)
          f.events.push_back({{"step", step},
                              {"kind", "resight"},
                              {"agent", a},
                              {"state", r.state},
                              {"text", who + " has T again (" + r.state + ", was " + was + ")"}});
        else if (!(on && !was_on))
          f.events.push_back({{"step", step},
                              {"kind", "state"},
                              {"agent", a},
                              {"state", r.state},
                              {"text", who + ": " + was + " → " + r.state}});
      }
      if (a < n && r.failed && failed_at[a] < 0) {
        failed_at[a] = step;
        f.events.push_back({{"step", step},
                            {"kind", "fail"},
                            {"agent", a},
                            {"text", "robot " + std::to_string(r.agent) + " fails"}});
      }
      if (a < n && step > 0 && seen_at[a] < 0 && kOnTarget.count(r.state)) {
        seen_at[a] = step;
        f.events.push_back(
            {{"step", step},
             {"kind", "seen"},
             {"agent", a},
             {"state", r.state},
             {"text", "robot " + std::to_string(r.agent) + " has T (" + r.state + ")"}});
      }
    }
    if (frame.leader != leader) {
      const std::string text = frame.leader == 0 ? "no leader (was " + std::to_string(leader) + ")"
                               : leader == 0     ? "leader: robot " + std::to_string(frame.leader)
                                             : "leader: robot " + std::to_string(leader) + " → " +
                                                   std::to_string(frame.leader);
      f.events.push_back({{"step", step}, {"kind", "leader"}, {"agent", -1}, {"text", text}});
      leader = frame.leader;
    }
    for (auto& ps : f.plots)
      if (ps.index >= 0 && ps.index < static_cast<int>(rows[0].extra.size()))
        ps.points.emplace_back(rows[0].time, parse_or_nan(rows[0].extra[ps.index]));
    f.last_rows = rows;
  }
  if (f.steps.empty()) throw UsageError((run.dir / "trace.csv").string() + ": no rows");
  // The team's first sighting: the summary's when a strategy reports one, else the first robot's.
  int team_seen = -1;
  std::string seen_src;
  if (run.summary.is_object())
    for (const auto& [k, v] : run.summary.items())
      if (v.is_object() && v.contains("first_seen_at") && v["first_seen_at"].is_number_integer()) {
        team_seen = v["first_seen_at"].get<int>();
        seen_src = k + ".first_seen_at";
      }
  if (team_seen < 0)
    for (int s : seen_at)
      if (s >= 0 && (team_seen < 0 || s < team_seen)) team_seen = s;
  if (team_seen >= 0)
    f.events.push_back(
        {{"step", team_seen},
         {"kind", "team_seen"},
         {"agent", -1},
         {"text", "T first seen" + (seen_src.empty() ? std::string() : " (" + seen_src + ")")}});
  for (const Event& e : spec.events)
    if (e.kind == Event::Kind::TeleportEvader && e.at <= f.steps.back()) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "evader moved by hand to (%g, %g)", e.position.x(),
                    e.position.y());
      f.events.push_back(
          {{"step", e.at}, {"kind", "teleport"}, {"agent", static_cast<int>(n)}, {"text", buf}});
    }
  std::string outcome;
  if (run.summary.is_object() && run.summary.contains("outcome") &&
      run.summary["outcome"].is_string())
    outcome = run.summary["outcome"].get<std::string>();
  if (run.summary.is_object() && run.summary.contains("capture_step") &&
      run.summary["capture_step"].is_number_integer())
    f.events.push_back({{"step", run.summary["capture_step"].get<int>()},
                        {"kind", "capture"},
                        {"agent", -1},
                        {"text", "captured"}});
  else if (!outcome.empty())
    f.events.push_back({{"step", f.steps.back()},
                        {"kind", "end"},
                        {"agent", -1},
                        {"text", "the run ends: " + outcome}});
  std::stable_sort(f.events.begin(), f.events.end(), [](const json& a, const json& b) {
    return a["step"].get<int>() < b["step"].get<int>();
  });
  return f;
}

// How much of each trail (the last step's polyline) is drawn at each ordinal, in px.
std::vector<std::vector<float>> reveal_lengths(const render::Trails& trails,
                                               const render::View& view,
                                               const std::vector<std::vector<Vec2>>& polylines) {
  std::vector<std::vector<float>> out(polylines.size());
  for (size_t a = 0; a < polylines.size() && a < trails.paths().size(); ++a) {
    const auto& P = polylines[a];
    const auto& path = trails.paths()[a];
    out[a].assign(path.size(), 0.0f);
    if (P.size() < 2) continue;
    std::vector<double> C(P.size(), 0.0);
    for (size_t j = 1; j < P.size(); ++j) C[j] = C[j - 1] + (P[j] - P[j - 1]).norm();
    size_t j = 0;  // last polyline vertex at or before this ordinal
    for (size_t r = 0; r < path.size(); ++r) {
      const Vec2 q = view.to_px(path[r]);
      while (j + 1 < P.size() && q == P[j + 1]) ++j;
      double L = C[j];
      if (j + 1 < P.size()) L += std::min((q - P[j]).norm(), C[j + 1] - C[j]);
      out[a][r] = static_cast<float>(L);
    }
    // The polyline's last vertex is the last point: all of it at the last step.
    out[a].back() = static_cast<float>(C.back());
  }
  return out;
}

}  // namespace

std::string run_page_html(const RunDir& run, const ViewSettings& settings_in, RunPageStats* stats) {
  const WorldSpec& spec = run.spec;
  ViewSettings settings = settings_in;
  const size_t n = spec.robots.size();
  if (settings.shown_auto) {
    settings.shown = render::Overlays{};
    settings.shown.trails = settings.shown.leader = true;
    for (const auto& r : spec.robots)
      settings.shown.rod = settings.shown.rod || r.kinematics == Kinematics::Differential;
  }
  const fs::path trace_path = run.dir / "trace.csv";
  // The strategy's circles and lines, when it drew any (shapes.csv, recording/shapes_writer.h),
  // and the evader's candidate directions, when it gave any (fan.csv, recording/fan_writer.h).
  std::optional<ShapesReader> shapes;
  std::optional<FanReader> fan;
  try {
    shapes.emplace((run.dir / "shapes.csv").string());
    fan.emplace((run.dir / "fan.csv").string());
  } catch (const TraceError& e) {
    throw UsageError(e.what());
  }
  if (!shapes->present()) settings.overlays.circles = settings.shown.circles = false;
  if (!fan->present()) settings.overlays.fan = settings.shown.fan = false;

  render::SceneOptions opt;
  opt.width = settings.width;
  opt.height = settings.height;
  opt.overlays = settings.overlays;

  TraceFacts facts;
  try {
    facts = read_facts(run, opt);
  } catch (const TraceError& e) {
    throw UsageError(e.what());
  }
  const int nsteps = static_cast<int>(facts.steps.size());
  const int every =
      settings.every > 0
          ? settings.every
          : std::max(1, (nsteps + settings.max_kept - 1) / std::max(1, settings.max_kept));
  auto kept_at = [&](int ord) { return facts.steps[ord] % every == 0 || ord == nsteps - 1; };
  // The static part (frame, grid, walls, obstacles) depends on the view only. A world with
  // bounds has one view, so its static part is stored once; an unbounded world whose view
  // follows the agents step by step stores it in the chunks instead, when it changes.
  size_t distinct_views = 0;
  {
    std::set<std::pair<double, double>> seen;
    for (int o = 0; o < nsteps; ++o)
      if (kept_at(o))
        seen.emplace(round_to(facts.origins[o].x(), 1e-6), round_to(facts.origins[o].y(), 1e-6));
    distinct_views = seen.size();
  }
  const bool statics_once = distinct_views <= 32;
  // A view that follows the agents keeps its scale (render::scene_view) and only moves: the
  // obstacles, most of a cluttered world's static part, are then stored once, in the first
  // kept step's view, and shifted to each step's (as the trails are) instead of per step.
  bool obstacles_once = !statics_once && !spec.obstacles.empty();
  for (int o = 0; o < nsteps && obstacles_once; ++o)
    obstacles_once = !kept_at(o) || facts.scales[o] == facts.scales.front();

  std::optional<Outcome> outcome;
  if (run.summary.is_object() && run.summary.contains("outcome") &&
      run.summary["outcome"].is_string())
    outcome = outcome_from(run.summary["outcome"].get<std::string>());

  // The trails: the last step's polylines, drawn once.
  render::SceneFrame last = scene_frame_from_rows(spec, facts.last_rows);
  last.outcome = outcome;
  const render::View last_view = render::scene_view(spec, last, opt);
  json trails = json::array();
  std::vector<std::vector<float>> reveal;
  if (settings.overlays.trails) {
    render::SceneOptions topt = opt;
    topt.overlays = render::Overlays{};
    topt.overlays.trails = true;
    const render::DrawList tl = render::draw_scene(spec, last, topt, &facts.trails);
    std::vector<std::vector<Vec2>> polylines(n + 1);
    for (size_t i = 0; i < tl.items().size(); ++i) {
      const auto m = tl.mark_of(i);
      const auto* pl = std::get_if<render::PolylineItem>(&tl.items()[i]);
      if (m.layer != "trails" || !pl || m.agent < 0 || m.agent > static_cast<int>(n)) continue;
      polylines[m.agent] = pl->pts;
      double len = 0;
      for (size_t j = 1; j < pl->pts.size(); ++j) len += (pl->pts[j] - pl->pts[j - 1]).norm();
      // A robot's trail in its own colour (render/robot_colors.h), at the draw list's opacity:
      // the colour that names the robot in the timeline and the agent panel too.
      render::PolylineItem item = *pl;
      if (m.agent < static_cast<int>(n))
        item.stroke.color =
            render::robot_color(spec.robots[m.agent].id).with_alpha(pl->stroke.color.a);
      trails.push_back({{"a", m.agent},
                        {"svg", render::svg_element(render::Item(std::move(item)),
                                                    " data-a=\"" + std::to_string(m.agent) + "\"")},
                        {"len", round_to(len, 0.01)}});
    }
    reveal = reveal_lengths(facts.trails, last_view, polylines);
  }

  // Pass 2: the kept steps' pictures and rows, in compressed chunks.
  // Also for a trace with readings: the agent panel names what each sector hit, measured as
  // the wedges are, at the drawn pose.
  std::unique_ptr<physics::Box2dWorld> physics;
  if (settings.overlays.sensors || facts.sensors)
    physics = std::make_unique<physics::Box2dWorld>(spec);
  // The views, each with its static part (frame, grid, walls, obstacles: a function of the
  // view alone), stored once each.
  json views = json::array(), statics = json::array();
  std::map<std::string, int> view_index;
  json view_of = json::array();  // [kept index, view index] where it changes
  std::vector<int> kept_steps;
  std::vector<std::string> chunks;
  json entries = json::array();
  std::string rows_text;
  std::string hits_text;  // per kept step and agent, nine letters (hit_letter)
  int chunk_first = 0;
  std::string prev_legend, prev_static;
  std::optional<render::Rect> clip;
  json obstacles = nullptr;                               // {svg, origin} when stored once
  std::map<double, std::pair<double, double>> fan_radii;  // view scale -> fan line from, to (px)
  std::string fan_line;  // a fan line's SVG element, its points "@"
  CircleDefs circle_defs;
  int last_view_idx = -1;
  auto flush = [&] {
    if (entries.empty()) return;
    json c = {{"first", chunk_first}, {"s", entries}, {"rows", rows_text}};
    if (physics && facts.sensors) c["hits"] = hits_text;
    chunks.push_back(base64(zlib_compress(c.dump(-1, ' ', false, json::error_handler_t::replace))));
    entries = json::array();
    rows_text.clear();
    hits_text.clear();
    chunk_first = static_cast<int>(kept_steps.size());
    prev_legend.clear();
    prev_static.clear();
  };
  try {
    TraceReader reader(trace_path.string());
    std::vector<TraceRow> rows;
    int ord = -1;
    while (reader.next_step(rows)) {
      ++ord;
      if (!kept_at(ord)) continue;
      render::SceneFrame frame = scene_frame_from_rows(spec, rows);
      if (ord == nsteps - 1) frame.outcome = outcome;
      if (settings.overlays.circles) shapes->fill(frame);
      if (settings.overlays.fan) fan->fill(frame);
      if (physics) {
        const int na = std::min<int>(physics->agent_count(), static_cast<int>(frame.agents.size()));
        for (int i = 0; i < na; ++i) physics->teleport(i, frame.agents[i].pose.p);
        for (int i = 0; i < na; ++i)
          frame.agents[i].scan = physics->scan(i, frame.agents[i].pose.heading);
      }
      const render::DrawList dl = render::draw_scene(spec, frame, opt, nullptr);
      ScenePieces pc = scene_pieces(dl,
                                    !obstacles_once       ? ObstaclesApart::Inline
                                    : obstacles.is_null() ? ObstaclesApart::Keep
                                                          : ObstaclesApart::Drop,
                                    /*fan_apart=*/true, &circle_defs);
      if (!clip) clip = pc.clip;
      const render::View v = render::scene_view(spec, frame, opt);
      const Vec2 o = v.to_px({0, 0});
      if (obstacles_once && obstacles.is_null())
        obstacles = {{"svg", std::move(pc.obstacles)},
                     {"origin", {round_to(o.x(), 1e-3), round_to(o.y(), 1e-3)}}};
      auto [vit, fresh] = view_index.emplace(
          pc.static_part + "\f" + render::svg_num(o.x()) + "," + render::svg_num(o.y()),
          static_cast<int>(views.size()));
      if (fresh) {
        // To 1e-3 px (the elements' own coordinates have 0.01): a view that follows the
        // agents has one per step.
        views.push_back({v.scale(), round_to(o.x(), 1e-3), round_to(o.y(), 1e-3)});
        if (statics_once) statics.push_back(pc.static_part);
      }
      if (vit->second != last_view_idx) {
        view_of.push_back({static_cast<int>(kept_steps.size()), vit->second});
        last_view_idx = vit->second;
      }
      json e = json::array();
      e.push_back(std::move(pc.dynamic));
      e.push_back(std::move(pc.header));
      e.push_back(pc.legend == prev_legend ? json(nullptr) : json(pc.legend));
      json lens = json::array();
      for (size_t a = 0; a < reveal.size(); ++a)
        lens.push_back(reveal[a].empty() ? 0.0 : round_to(reveal[a][ord], 0.1));
      e.push_back(std::move(lens));
      if (!statics_once) {
        e.push_back(pc.static_part == prev_static ? json(nullptr) : json(pc.static_part));
        prev_static = std::move(pc.static_part);
      } else {
        e.push_back(nullptr);
      }
      // The fan as fan.csv has it: the page draws a line per direction, from the evader's
      // disc out, at the radii the draw list drew them (one pair per view scale).
      if (!pc.fan.empty() && !frame.agents.empty()) {
        const Vec2 c = v.to_px(frame.agents.back().pose.p);
        const auto& first = pc.fan.front().pts;
        if (!fan_radii.count(v.scale()) && first.size() == 2)
          fan_radii[v.scale()] = {(first[0] - c).norm(), (first[1] - c).norm()};
        if (fan_line.empty()) {
          fan_line = render::svg_element(render::Item(pc.fan.front()));
          const size_t a = fan_line.find(" points=\"") + 9, b = fan_line.find('"', a);
          fan_line.replace(a, b - a, "@");
        }
        e.push_back(fan_text(fan_centidegrees(frame.evader_directions)));
      }
      prev_legend = std::move(pc.legend);
      entries.push_back(std::move(e));
      for (const auto& r : rows) rows_text += r.line + "\n";
      if (physics && facts.sensors)
        for (const auto& a : frame.agents)
          for (int t = 0; t < kSectors; ++t)
            hits_text += a.scan ? hit_letter(a.scan->sectors[t]) : '.';
      kept_steps.push_back(frame.step);
      if (static_cast<int>(entries.size()) >= settings.chunk_steps) flush();
    }
  } catch (const TraceError& e) {
    throw UsageError(e.what());
  }
  flush();

  // PNG frames beside the run (named by step): the page links the current step's.
  json frames = nullptr;
  {
    std::error_code ec;
    const fs::path fd = run.dir / "frames";
    if (fs::is_directory(fd, ec)) {
      static const std::regex re(R"(frame_(\d{6,})\.png)");
      std::vector<int> fsteps;
      size_t digits = 6;
      for (const auto& de : fs::directory_iterator(fd, ec)) {
        std::smatch m;
        const std::string name = de.path().filename().string();
        if (std::regex_match(name, m, re)) {
          // The step of a frame hunt wrote is at most kMaxSteps: a longer number is not ours.
          uint64_t step = 0;
          const std::string number = m[1].str();  // zero-padded to six or more
          const size_t nz = number.find_first_not_of('0');
          if (!parse_count(nz == std::string::npos ? "0" : number.substr(nz), step) ||
              step > static_cast<uint64_t>(limits::kMaxSteps))
            throw UsageError(de.path().string() +
                             ": not a frame hunt writes (frame_<step>.png with a step of at most " +
                             std::to_string(limits::kMaxSteps) + ")");
          fsteps.push_back(static_cast<int>(step));
          digits = m[1].str().size();
        }
      }
      std::sort(fsteps.begin(), fsteps.end());
      if (!fsteps.empty()) frames = {{"dir", "frames"}, {"digits", digits}, {"steps", fsteps}};
    }
  }

  json agents = json::array();
  for (size_t i = 0; i <= n; ++i) {
    const AgentSpec& a = i < n ? spec.robots[i] : spec.evader;
    agents.push_back({{"id", a.id},
                      {"evader", i == n},
                      {"label", i == n ? std::string("evader") : "robot " + std::to_string(a.id)},
                      {"radius", a.radius},
                      {"range", a.sensing_range},
                      // Its identity colour (render/robot_colors.h); the evader keeps its red.
                      {"color", i == n ? hex_color(render::kEvaderColor) : render::robot_hex(a.id)},
                      {"kinematics", kind_name(a.kinematics)}});
  }
  json states = json::array();
  for (const auto& s : facts.state_names) states.push_back({s, hex_color(render::state_color(s))});
  json spans = json::array();
  for (const auto& sp : facts.spans) {
    json a = json::array();
    for (const auto& s : sp) a.push_back({s.state, s.from, s.to});
    spans.push_back(std::move(a));
  }
  json overlays = json::array();
  const std::pair<const char*, bool render::Overlays::*> ov[] = {
      {"trails", &render::Overlays::trails},   {"leader", &render::Overlays::leader},
      {"ideal", &render::Overlays::ideal},     {"sensors", &render::Overlays::sensors},
      {"circles", &render::Overlays::circles}, {"fan", &render::Overlays::fan},
      {"rod", &render::Overlays::rod}};
  for (const auto& [name, field] : ov)
    if (settings.overlays.*field)
      overlays.push_back({{"name", name}, {"on", settings.shown.*field}});
  json plots = json::array();
  for (const auto& ps : facts.plots)
    plots.push_back(make_plot(ps, ps.points.empty() ? 0.0 : ps.points.front().x(),
                              ps.points.empty() ? 1.0 : ps.points.back().x()));

  auto sget = [&](const char* k) -> json {
    return run.summary.is_object() && run.summary.contains(k) ? run.summary[k] : json(nullptr);
  };
  const std::string title =
      spec.name + " — " + fs::absolute(run.dir).lexically_normal().filename().string();
  json meta = {
      {"version", 1},
      {"title", title},
      {"world", spec.name},
      {"strategy", spec.team.name},
      {"evader_strategy", spec.evader_strategy.name},
      {"seed", spec.seed},
      {"dt", spec.dt},
      {"outcome", sget("outcome")},
      {"capture_step", sget("capture_step")},
      {"steps_total", nsteps},
      {"last_step", facts.steps.back()},
      {"every", every},

      {"width", settings.width},
      {"height", settings.height},
      {"clip", clip ? render::svg_clip_def(*clip, "vclip") : std::string()},
      {"circle_defs", circle_defs.svg},

      {"statics", statics_once ? statics : json(nullptr)},
      {"obstacles", obstacles},

      {"agents", agents},
      {"columns", facts.columns},
      {"sensors", facts.sensors},
      {"states", states},
      {"spans", spans},
      {"events", facts.events},
      {"overlays", overlays},

      {"plots", plots},
      {"frames", frames},
      {"chunk_steps", settings.chunk_steps},
      {"chunks", chunks},
  };
  if (!fan_line.empty()) {
    json radii = json::array();
    for (const auto& [scale, r] : fan_radii) radii.push_back({scale, r.first, r.second});
    meta["fan"] = {{"line", fan_line}, {"radii", radii}};
  } else {
    meta["fan"] = nullptr;
  }
  // The trails are drawn in the last step's view; other views shift them.
  {
    const Vec2 o = last_view.to_px({0, 0});
    meta["trail_origin"] = {o.x(), o.y()};
  }
  std::string note;
  if (settings_in.overlays.circles && !shapes->present())
    note = "This run's strategy drew no circles or lines (the run directory has no shapes.csv).";
  if (settings_in.overlays.fan && !fan->present())
    note += std::string(note.empty() ? "" : " ") +
            "This run's evader gave no candidate directions (the run directory has no fan.csv).";
  meta["note"] = note;

  // What grows with the run, one value or more per kept step, compressed as a chunk is (the
  // page inflates it first): the kept steps, the views and where each starts, the trails.
  {
    const json bulk = {
        {"kept", kept_steps}, {"views", views}, {"view_of", view_of}, {"trails", trails}};
    meta["bulk"] = base64(zlib_compress(bulk.dump(-1, ' ', false, json::error_handler_t::replace)));
  }
  std::string html = fill_template(
      view_assets::kRunHtml,
      {{"HEAD", page_head(page_csp_meta({"\n" + std::string(view_assets::kRunJs) + "\n"}),
                          html_escape(title))},
       {"TITLE", html_escape(title)},
       {"DATA", json_island(meta)},
       {"JS", view_assets::kRunJs}});
  if (stats) {
    stats->steps = nsteps;
    stats->kept = static_cast<int>(kept_steps.size());
    stats->every = every;
    stats->chunks = static_cast<int>(chunks.size());
    stats->bytes = html.size();
  }
  return html;
}

}  // namespace hunt
