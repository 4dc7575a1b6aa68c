#include "apps/trace_reader.h"

#include <cstdlib>
#include <stdexcept>

namespace hunt {

namespace {

const char* const kColumns[] = {"step", "time", "agent", "role", "x", "y", "heading", "state",
                                "leader", "ideal_x", "ideal_y", "failed"};
constexpr size_t kFixed = sizeof kColumns / sizeof kColumns[0];

void split(const std::string& line, std::vector<std::string>& out) {
  out.clear();
  size_t i = 0;
  for (;;) {
    const size_t j = line.find(',', i);
    out.push_back(line.substr(i, j == std::string::npos ? std::string::npos : j - i));
    if (j == std::string::npos) break;
    i = j + 1;
  }
}

double number(const std::string& s, bool& ok) {
  if (s.empty()) {
    ok = false;
    return 0;
  }
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) ok = false;
  return v;
}

}  // namespace

TraceReader::TraceReader(const std::string& path) : in_(path), path_(path) {
  if (!in_) throw TraceError("cannot read " + path);
  std::string header;
  if (!std::getline(in_, header)) throw TraceError(path + ": empty file");
  ++line_;
  if (!header.empty() && header.back() == '\r') header.pop_back();
  std::vector<std::string> cols;
  split(header, cols);
  bool ok = cols.size() >= kFixed;
  for (size_t i = 0; ok && i < kFixed; ++i) ok = cols[i] == kColumns[i];
  if (!ok) throw TraceError(path + ": not a hunt trace.csv (unexpected header)");
  columns_ = cols.size();
  header_ = cols;
  size_t extra_end = cols.size();
  if (cols.size() >= kFixed + kSectors) {
    sensors_ = true;
    for (int t = 0; sensors_ && t < kSectors; ++t)
      sensors_ = cols[cols.size() - kSectors + t] == "s" + std::to_string(t);
    if (sensors_) extra_end -= kSectors;
  }
  extra_.assign(cols.begin() + kFixed, cols.begin() + static_cast<long>(extra_end));
}

bool TraceReader::read_row(TraceRow& r) {
  std::string line;
  if (!std::getline(in_, line)) return false;
  ++line_;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.empty()) return read_row(r);
  std::vector<std::string> c;
  split(line, c);
  const std::string where = path_ + ":" + std::to_string(line_) + ": ";
  if (c.size() < kFixed) throw TraceError(where + "too few columns");
  if (c.size() != columns_)
    throw TraceError(where + std::to_string(c.size()) + " columns, the header has " +
                     std::to_string(columns_));
  bool ok = true;
  r.step = static_cast<int>(number(c[0], ok));
  r.time = number(c[1], ok);
  r.agent = static_cast<int>(number(c[2], ok));
  r.evader = c[3] == "evader";
  if (!r.evader && c[3] != "robot") ok = false;
  r.x = number(c[4], ok);
  r.y = number(c[5], ok);
  r.heading_deg = number(c[6], ok);
  r.state = c[7];
  bool lok = true;
  r.leader = c[8].empty() ? 0 : static_cast<int>(number(c[8], lok));
  ok = ok && lok;
  r.ideal.reset();
  if (!c[9].empty() || !c[10].empty()) {
    bool iok = true;
    const double ix = number(c[9], iok), iy = number(c[10], iok);
    if (!iok) ok = false;
    r.ideal = Vec2(ix, iy);
  }
  r.failed = c[11] == "1";
  r.line = line;
  const size_t extra_end = sensors_ ? c.size() - kSectors : c.size();
  r.extra.assign(c.begin() + kFixed, c.begin() + static_cast<long>(extra_end));
  r.sensors.reset();
  if (sensors_) {
    size_t empty = 0;
    for (int t = 0; t < kSectors; ++t) empty += c[extra_end + t].empty();
    if (empty != static_cast<size_t>(kSectors)) {  // all nine empty: no readings on this row
      std::array<double, kSectors> s{};
      for (int t = 0; t < kSectors; ++t) {
        bool sok = true;
        s[t] = number(c[extra_end + t], sok);
        if (!sok || !(s[t] >= 0.0)) ok = false;
      }
      r.sensors = s;
    }
  }
  if (!ok) throw TraceError(where + "malformed row");
  return true;
}

bool TraceReader::next_step(std::vector<TraceRow>& rows) {
  rows.clear();
  if (!lookahead_) {
    TraceRow r;
    if (!read_row(r)) return false;
    lookahead_ = std::move(r);
  }
  const int step = lookahead_->step;
  rows.push_back(std::move(*lookahead_));
  lookahead_.reset();
  for (;;) {
    TraceRow r;
    if (!read_row(r)) break;
    if (r.step != step) {
      lookahead_ = std::move(r);
      break;
    }
    rows.push_back(std::move(r));
  }
  return true;
}

render::SceneFrame scene_frame_from_rows(const WorldSpec& spec, const std::vector<TraceRow>& rows) {
  const size_t n = spec.robots.size();
  if (rows.size() != n + 1)
    throw TraceError("trace step " + (rows.empty() ? std::string("?") : std::to_string(rows[0].step)) +
                             ": " + std::to_string(rows.size()) + " rows, the world has " +
                             std::to_string(n + 1) + " agents");
  render::SceneFrame f;
  f.step = rows[0].step;
  f.time = rows[0].time;
  for (size_t i = 0; i <= n; ++i) {
    const TraceRow& r = rows[i];
    const AgentSpec& a = i < n ? spec.robots[i] : spec.evader;
    if (r.evader != (i == n) || r.agent != a.id)
      throw TraceError("trace step " + std::to_string(f.step) + ": agent " +
                               std::to_string(r.agent) + " does not match the world");
    render::SceneAgent g;
    g.id = a.id;
    g.evader = i == n;
    g.pose.p = Vec2(r.x, r.y);
    g.pose.heading = deg2rad(r.heading_deg);
    g.radius = a.radius;
    g.sensing_range = a.sensing_range;
    g.kinematics = a.kinematics;
    g.b = a.b;
    g.failed = r.failed;
    g.state = r.state;
    g.ideal = r.ideal;
    if (!g.evader && r.leader > 0) f.leader = r.leader;
    f.agents.push_back(std::move(g));
  }
  return f;
}

}  // namespace hunt
