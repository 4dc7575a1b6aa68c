// The page of a batch directory (`hunt view DIR` where DIR has results.csv / aggregate.csv):
// the aggregate table (sortable), capture rate and Kaplan–Meier median steps against each grid
// key, and links to the episodes' pages where `hunt batch --traces` kept their traces.
// Columns are found by their header names, so older or newer aggregate.csv files work; a
// column that is not there is left out with a note.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "hunt/errors.h"
#include "viewer/view_assets.h"
#include "viewer/view_batch.h"
#include "output/regular_file.h"
#include "hunt/results_table.h"
#include "experiments/sweep_identity.h"

#include <limits>
#include "viewer/view_page.h"
#include "render/plot.h"
#include "render/svg_backend.h"

namespace hunt {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::vector<std::string>> read_csv_file(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(p, ec))) return rows;
  // A FIFO or device in its place is refused without blocking or reading it.
  const std::string s = read_regular_file_or_throw(p, p.filename().string());
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (quoted) {
      if (c == '"' && i + 1 < s.size() && s[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      row.push_back(std::move(field));
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < s.size() && s[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        row.push_back(std::move(field));
        rows.push_back(std::move(row));
      }
      row.clear();
      field.clear();
      any = false;
    } else {
      field += c;
      any = true;
    }
  }
  // A last line without its line end is torn (an interrupted append): left out.
  return rows;
}

namespace {

int column_of(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

std::optional<double> number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Plain text for a plot label: the plot's sub/superscript markup escaped (text.h).
std::string plain(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

struct Point {
  int index = 0;
  std::vector<std::string> keys;   // values of the grid keys
  std::vector<std::string> cells;  // the whole aggregate row
};

// One plot of `column` against grid key `k`, a series per combination of the other keys.
std::string hex_of(const render::Color& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(std::lround(c.r * 255)),
                static_cast<int>(std::lround(c.g * 255)), static_cast<int>(std::lround(c.b * 255)));
  return buf;
}

struct KeyPlot {
  std::string svg;                       // empty: no values
  std::pair<double, double> ylim{0, 0};  // the y range drawn (every value and interval in it)
  std::string legend;                    // HTML, below the plot (a legend inside would hide points)
  bool bars = false;                     // intervals drawn
  std::string note;
};

KeyPlot key_plot(const std::vector<std::string>& keys, size_t k, const std::vector<Point>& points,
                 int col, const std::string& ylabel, int lo_col, int hi_col, bool rate) {
  KeyPlot out;
  std::string* note = &out.note;  // set when not every combination is drawn
  std::vector<std::string> xs;    // the key's values in grid order
  for (const auto& p : points)
    if (std::find(xs.begin(), xs.end(), p.keys[k]) == xs.end()) xs.push_back(p.keys[k]);
  bool numeric = true;
  for (const auto& x : xs) numeric = numeric && number(x).has_value();
  auto xpos = [&](const std::string& v) {
    return numeric ? *number(v)
                   : static_cast<double>(std::find(xs.begin(), xs.end(), v) - xs.begin());
  };
  std::vector<std::string> groups;
  std::map<std::string, std::vector<const Point*>> by_group;
  for (const auto& p : points) {
    std::string g;
    for (size_t j = 0; j < keys.size(); ++j)
      if (j != k) g += (g.empty() ? "" : ", ") + keys[j] + "=" + p.keys[j];
    if (!by_group.count(g)) groups.push_back(g);
    by_group[g].push_back(&p);
  }
  const size_t kMaxSeries = 10;
  if (groups.size() > kMaxSeries && note)
    *note = "the first " + std::to_string(kMaxSeries) + " of " + std::to_string(groups.size()) +
            " combinations of the other keys are drawn";
  render::Plot plot;
  plot.xlabel = plain(keys[k]);
  plot.ylabel = plain(ylabel);
  plot.font_size = 12;
  plot.legend = render::LegendPos::None;
  plot.xticks.reset();
  if (!numeric) {
    std::vector<std::pair<double, std::string>> ticks;
    for (size_t i = 0; i < xs.size(); ++i) ticks.emplace_back(static_cast<double>(i), plain(xs[i]));
    plot.xticks = ticks;
    plot.xlim = std::make_pair(-0.5, xs.size() - 0.5);
  }
  bool any = false;
  struct Bar {
    double x, lo, hi;
    render::Color c;
  };
  std::vector<Bar> bars;
  // The y range holds every value and every interval drawn (a range fitted to the points
  // alone cut the 95% intervals off the panel).
  double ymin = std::numeric_limits<double>::infinity(), ymax = -ymin;
  for (size_t g = 0; g < groups.size() && g < kMaxSeries; ++g) {
    render::Series s;
    s.label = plain(groups[g]);
    s.color = render::series_color(static_cast<int>(g));
    if (groups.size() > 1)
      out.legend +=
          "<span class=\"lg\"><span class=\"chip\" style=\"background:" + hex_of(s.color) +
          "\"></span>" + html_escape(groups[g]) + "</span>";
    s.marker = render::Marker::Circle;
    s.marker_size = 6;
    // Values of a categorical key (team.strategy) are not a scale: points, no line between
    // them, and each series a little aside so that equal values do not hide each other.
    s.width = numeric ? 1.5 : 0.0;
    const size_t drawn = std::min(groups.size(), kMaxSeries);
    const double aside = numeric || drawn < 2 ? 0.0 : (g - (drawn - 1) / 2.0) * 0.3 / drawn;
    for (const Point* p : by_group[groups[g]]) {
      const auto y = col >= 0 && col < static_cast<int>(p->cells.size()) ? number(p->cells[col])
                                                                         : std::nullopt;
      const double x = xpos(p->keys[k]) + aside;
      if (y) {
        ymin = std::min(ymin, *y);
        ymax = std::max(ymax, *y);
      }
      s.points.emplace_back(x, y ? *y : std::nan(""));
      any = any || y.has_value();
      if (y && lo_col >= 0 && hi_col >= 0 && lo_col < static_cast<int>(p->cells.size()) &&
          hi_col < static_cast<int>(p->cells.size())) {
        const auto lo = number(p->cells[lo_col]), hi = number(p->cells[hi_col]);
        if (lo && hi) {
          bars.push_back({x, *lo, *hi, s.color});
          ymin = std::min(ymin, *lo);
          ymax = std::max(ymax, *hi);
        }
      }
    }
    plot.add(std::move(s));
  }
  if (!any) return out;
  if (rate) {
    plot.ylim = std::make_pair(-0.03, 1.08);
  } else {
    const double pad = std::max(0.05 * (ymax - ymin), 1e-9 + 0.05 * std::abs(ymax));
    plot.ylim = std::make_pair(ymin - pad, ymax + pad);
  }
  out.ylim = *plot.ylim;
  out.bars = !bars.empty();
  if (!bars.empty())
    plot.extras.push_back([bars](render::DrawList& d, const std::function<Vec2(const Vec2&)>& map) {
      for (const Bar& b : bars) {
        const Vec2 a = map({b.x, b.lo}), c = map({b.x, b.hi});
        const render::Stroke st(b.c.with_alpha(0.6f), 1.2);
        d.line(a, c, st);
        d.line(a + Vec2(-4, 0), a + Vec2(4, 0), st);
        d.line(c + Vec2(-4, 0), c + Vec2(4, 0), st);
      }
    });
  out.svg = render::to_svg(render::plot_figure(plot, 520, 320));
  if (out.svg.rfind("<?xml", 0) == 0) out.svg.erase(0, out.svg.find('\n') + 1);
  return out;
}

}  // namespace

std::vector<BatchEpisode> batch_episodes(const fs::path& dir) {
  std::vector<BatchEpisode> out;
  // The one results.csv reader (hunt/results_table.h): a row that breaks its schema
  // is an error here as in hunt stats.
  std::error_code ec;
  ResultsTable table;
  if (fs::exists(fs::symlink_status(dir / "results.csv", ec)))
    table = read_results_table(read_regular_file_or_throw(dir / "results.csv", "results.csv"),
                               (dir / "results.csv").string());
  if (!fs::is_directory(dir / "traces", ec)) return out;
  static const std::regex re(R"(p(\d+)_s(\d+))");
  for (const auto& e : fs::directory_iterator(dir / "traces", ec)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (!e.is_directory() || !std::regex_match(name, m, re)) continue;
    if (!fs::is_regular_file(e.path() / "trace.csv")) continue;
    BatchEpisode ep;
    ep.dir = e.path();
    uint64_t point = 0;
    // A name hunt batch never writes (a leading zero, a point past int) is refused by name.
    if (!parse_count(m[1].str(), point) || !parse_count(m[2].str(), ep.seed) ||
        point > static_cast<uint64_t>(std::numeric_limits<int>::max()))
      throw UsageError(e.path().string() +
                       ": not an episode folder hunt batch writes (traces/p<point>_s<seed>, "
                       "whole numbers without leading zeros)");
    ep.point = static_cast<int>(point);
    for (const auto& row : table.episodes) {
      if (row.point != point || row.seed != ep.seed) continue;
      for (size_t k = 0; k < table.key_names.size(); ++k)
        ep.sets.push_back(table.key_names[k] + "=" + row.keys[k]);
      ep.outcome = row.outcome;
      ep.steps = std::to_string(static_cast<uint64_t>(row.steps));
      break;
    }
    out.push_back(std::move(ep));
  }
  std::sort(out.begin(), out.end(), [](const BatchEpisode& a, const BatchEpisode& b) {
    return std::tie(a.point, a.seed) < std::tie(b.point, b.seed);
  });
  return out;
}

std::string batch_page_html(const fs::path& dir, BatchPageStats* stats) {
  if (!fs::is_regular_file(dir / "aggregate.csv"))
    throw UsageError(dir.string() + ": results.csv but no aggregate.csv (`hunt stats " +
                     dir.string() + "` writes it from results.csv)");
  const auto agg = read_csv_file(dir / "aggregate.csv");
  if (agg.empty()) throw UsageError((dir / "aggregate.csv").string() + ": empty");
  const std::vector<std::string>& head = agg[0];
  const int cpoint = column_of(head, "point");
  if (cpoint != 0)
    throw UsageError((dir / "aggregate.csv").string() +
                     ": not a hunt aggregate.csv (no `point` column first)");
  int cruns = column_of(head, "runs");
  if (cruns < 0)
    throw UsageError((dir / "aggregate.csv").string() +
                     ": not a hunt aggregate.csv (no `runs` column)");
  std::vector<std::string> keys(head.begin() + 1, head.begin() + cruns);
  std::vector<Point> points;
  for (size_t i = 1; i < agg.size(); ++i) {
    if (agg[i].size() != head.size()) continue;
    Point p;
    p.index = std::atoi(agg[i][0].c_str());
    p.keys.assign(agg[i].begin() + 1, agg[i].begin() + cruns);
    p.cells = agg[i];
    points.push_back(std::move(p));
  }
  const std::vector<BatchEpisode> episodes = batch_episodes(dir);
  std::map<int, std::vector<const BatchEpisode*>> eps_of;
  for (const auto& e : episodes) eps_of[e.point].push_back(&e);

  // The table.
  std::string table = "<table id=\"agg\" class=\"sortable\"><thead><tr>";
  // The episodes' links right after the grid keys, where they are seen without scrolling.
  const size_t eps_at = static_cast<size_t>(cruns);
  for (size_t c = 0; c < head.size(); ++c) {
    if (c == eps_at && !episodes.empty()) table += "<th class=\"nosort\">episodes</th>";
    table += "<th data-col=\"" + std::to_string(c) + "\" title=\"sort by " + html_escape(head[c]) +
             "\">" + html_escape(head[c]) + "</th>";
  }
  table += "</tr></thead><tbody>\n";
  int linked = 0;
  for (const auto& p : points) {
    table += "<tr data-point=\"" + std::to_string(p.index) + "\">";
    for (size_t c = 0; c < p.cells.size(); ++c) {
      if (c == eps_at && !episodes.empty()) {
        table += "<td class=\"eps\">";
        for (const BatchEpisode* e : eps_of[p.index]) {
          const std::string href = "traces/" + e->dir.filename().string() + "/view.html";
          table += "<a href=\"" + html_escape(href) + "\" title=\"" +
                   html_escape(e->outcome + ", " + e->steps + " steps") + "\" class=\"ep " +
                   html_escape(e->outcome) + "\">s" + std::to_string(e->seed) + "</a> ";
          ++linked;
        }
        table += "</td>";
      }
      const std::string& v = p.cells[c];
      const auto num = number(v);
      std::string shown = v;
      if (num && v.size() > 8 && std::floor(*num) != *num) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.4g", *num);
        shown = buf;
      }
      table += "<td" + std::string(num ? " class=\"num\"" : "") + " data-col=\"" +
               std::to_string(c) + "\" data-v=\"" + html_escape(v) + "\"" +
               (shown != v ? " title=\"" + html_escape(v) + "\"" : std::string()) + ">" +
               html_escape(shown) + "</td>";
    }
    table += "</tr>\n";
  }
  table += "</tbody></table>";

  // The plots.
  const int crate = column_of(head, "capture_rate"), clo = column_of(head, "capture_ci95_low"),
            chi = column_of(head, "capture_ci95_high"), csucc = column_of(head, "success_rate"),
            ckm = column_of(head, "km_median_steps"), ckmlo = column_of(head, "km_median_ci95_low"),
            ckmhi = column_of(head, "km_median_ci95_high"), cgoal = column_of(head, "goal_reached");
  bool goals = false;
  if (cgoal >= 0)
    for (const auto& p : points) goals = goals || number(p.cells[cgoal]).value_or(0) > 0;
  std::string plots;
  for (size_t k = 0; k < keys.size(); ++k) {
    plots += "<section class=\"keyplots\"><h3>against <code>" + html_escape(keys[k]) +
             "</code></h3><div class=\"row\">";
    auto one = [&](int col, const std::string& label, int lo, int hi, bool rate,
                   const std::string& missing) {
      const KeyPlot kp = col >= 0 ? key_plot(keys, k, points, col, label, lo, hi, rate) : KeyPlot{};
      plots += "<figure class=\"plot\" data-column=\"" + html_escape(label) + "\" data-key=\"" +
               html_escape(keys[k]) + "\"" +
               (kp.svg.empty() ? std::string()
                               : " data-ylim=\"" + render::svg_num(kp.ylim.first) + " " +
                                     render::svg_num(kp.ylim.second) + "\"") +
               ">";
      if (!kp.svg.empty())
        plots += kp.svg;
      else
        plots += "<p class=\"missing\">" +
                 html_escape(col < 0 ? missing : "no values of " + label + " (none reached)") +
                 "</p>";
      if (!kp.svg.empty() && !kp.legend.empty())
        plots += "<div class=\"plot-legend\">" + kp.legend + "</div>";
      plots += "<figcaption>" + html_escape(label) + (kp.note.empty() ? "" : " — " + kp.note) +
               (kp.bars ? "; bars: the 95% intervals aggregate.csv gives" : "") +
               "</figcaption></figure>";
    };
    one(crate, "capture_rate", clo, chi, true, "aggregate.csv has no capture_rate column");
    if (goals) one(csucc, "success_rate", -1, -1, true, "aggregate.csv has no success_rate column");
    one(ckm, "km_median_steps", ckmlo, ckmhi, false,
        "aggregate.csv has no km_median_steps column (`hunt stats DIR` adds it)");
    plots += "</div></section>\n";
  }
  if (keys.empty())
    plots = "<p class=\"missing\">This sweep has no grid keys (a single point).</p>";

  size_t episodes_run = 0;
  {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(dir / "results.csv", ec)))
      episodes_run =
          read_results_table(read_regular_file_or_throw(dir / "results.csv", "results.csv"),
                             (dir / "results.csv").string())
              .episodes.size();
  }
  // The title: the sweep's `name:` (sweep.json), else the folder's name (a hunt from before
  // sweep.json held it).
  std::string name = fs::absolute(dir).lexically_normal().filename().string();
  {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(dir / "sweep.json", ec))) {
      const SweepIdentity id = read_sweep_json(dir / "sweep.json");
      if (!id.name.empty()) name = id.name;
    }
  }
  std::string info = std::to_string(points.size()) + " grid points, " +
                     std::to_string(episodes_run) + " episodes in results.csv";
  if (!episodes.empty())
    info += ", " + std::to_string(episodes.size()) + " with traces (linked per point)";
  else
    info +=
        "; no traces kept (`hunt batch --traces` keeps them, and `hunt view` then makes their "
        "pages)";
  std::string html = fill_template(
      view_assets::kBatchHtml,
      {{"HEAD", page_head(page_csp_meta({"\n" + std::string(view_assets::kBatchJs) + "\n"}),
                          html_escape(name))},
       {"TITLE", html_escape(name)},
       {"INFO", html_escape(info)},
       {"TABLE", table},
       {"PLOTS", plots},
       {"JS", view_assets::kBatchJs}});
  if (stats) {
    stats->points = static_cast<int>(points.size());
    stats->episodes_linked = linked;
  }
  return html;
}

}  // namespace hunt
