#include "recording/trace_reader.h"

#include "output/regular_file.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace hunt {

namespace {

const char* const kColumns[] = {"step",    "time",  "agent",  "role",    "x",       "y",
                                "heading", "state", "leader", "ideal_x", "ideal_y", "failed"};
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

// Every number a trace holds is a float-representable finite value (the writer writes
// doubles of positions Box2D keeps in float): anything else is a damaged file.
constexpr double kMaxTraceValue = std::numeric_limits<float>::max();

// A cell of a row, parsed: errors name the file:line and the column.
class Cells {
 public:
  Cells(const std::vector<std::string>& c, const std::vector<std::string>& header,
        std::string where)
      : c_(c), header_(header), where_(std::move(where)) {}

  [[noreturn]] void fail(size_t i, const std::string& problem) const {
    throw TraceError(where_ + "column '" + header_[i] + "': " + problem);
  }
  double number(size_t i) const {
    const std::string& t = c_[i];
    if (t.empty()) fail(i, "empty, expected a number");
    // The cell as messages quote it, appended rather than a chain of +: GCC 12 warns falsely
    // about the inlined chain (-Warray-bounds on char_traits::copy, GCC bug 105651).
    const auto quoted = [&t](const char* problem) {
      std::string m = "'";
      m.append(t, 0, t.size() <= 40 ? t.size() : 37);
      if (t.size() > 40) m += "...";
      m += "' ";
      m += problem;
      return m;
    };
    double v = 0;
    const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
    if (res.ec == std::errc::result_out_of_range) fail(i, quoted("is out of the float range"));
    if (res.ec != std::errc() || res.ptr != t.data() + t.size()) fail(i, quoted("is not a number"));
    if (!std::isfinite(v)) fail(i, quoted("is not finite"));
    if (std::abs(v) > kMaxTraceValue) fail(i, quoted("is out of the float range"));
    return v;
  }

  // A whole number in [lo, hi], range-checked before the conversion to int.
  int integer(size_t i, int lo, int hi) const {
    const double v = number(i);
    if (v != std::floor(v)) fail(i, "'" + c_[i].substr(0, 40) + "' is not a whole number");
    if (v < lo || v > hi)
      fail(i, "'" + c_[i].substr(0, 40) + "' is out of range [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
    return static_cast<int>(v);
  }

 private:
  const std::vector<std::string>& c_;
  const std::vector<std::string>& header_;
  std::string where_;
};

}  // namespace

namespace {

// A FIFO or device planted as a trace would block the open or never end: refused first.
const std::string& regular_trace(const std::string& path) {
  if (auto p = regular_file_problem(path, kMaxReadBackBytes); p && p->rfind("cannot", 0) != 0)
    throw TraceError(path + ": " + *p + ", not a trace");
  return path;
}

}  // namespace

TraceReader::TraceReader(const std::string& path) : in_(regular_trace(path)), path_(path) {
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
  // Blank lines are skipped, in a loop: however many there are (a recursion per line overflowed
  // the stack, found by fuzz/trace_reader_fuzz.cpp).
  do {
    if (!std::getline(in_, line)) return false;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
  } while (line.empty());
  std::vector<std::string> c;
  split(line, c);
  const std::string where = path_ + ":" + std::to_string(line_) + ": ";
  if (c.size() < kFixed) throw TraceError(where + "too few columns");
  if (c.size() != columns_)
    throw TraceError(where + std::to_string(c.size()) + " columns, the header has " +
                     std::to_string(columns_));
  const Cells cells(c, header_, where);
  r.step = cells.integer(0, 0, std::numeric_limits<int>::max());
  // Rows come in steps, each step's rows together, steps increasing.
  if (r.step < last_step_)
    cells.fail(0, "step " + std::to_string(r.step) + " after step " + std::to_string(last_step_) +
                      " (steps must increase)");
  last_step_ = r.step;
  r.time = cells.number(1);
  r.agent = cells.integer(2, 0, std::numeric_limits<int>::max());
  r.evader = c[3] == "evader";
  if (!r.evader && c[3] != "robot")
    cells.fail(3, "'" + c[3].substr(0, 40) + "', expected robot or evader");
  r.x = cells.number(4);
  r.y = cells.number(5);
  r.heading_deg = cells.number(6);
  r.state = c[7];
  r.leader = c[8].empty() ? 0 : cells.integer(8, 0, std::numeric_limits<int>::max());
  r.ideal.reset();
  if (!c[9].empty() || !c[10].empty()) r.ideal = Vec2(cells.number(9), cells.number(10));
  if (c[11] != "0" && c[11] != "1")
    cells.fail(11, "'" + c[11].substr(0, 40) + "', expected 0 or 1");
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
        s[t] = cells.number(extra_end + t);
        if (!(s[t] >= 0.0)) cells.fail(extra_end + t, "a sensor reading must be >= 0");
      }
      r.sensors = s;
    }
  }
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

SceneFrame scene_frame_from_rows(const WorldSpec& spec, const std::vector<TraceRow>& rows) {
  const size_t n = spec.robots.size();
  if (rows.size() != n + 1)
    throw TraceError(
        "trace step " + (rows.empty() ? std::string("?") : std::to_string(rows[0].step)) + ": " +
        std::to_string(rows.size()) + " rows, the world has " + std::to_string(n + 1) + " agents");
  SceneFrame f;
  f.step = rows[0].step;
  f.time = rows[0].time;
  for (size_t i = 0; i <= n; ++i) {
    const TraceRow& r = rows[i];
    const AgentSpec& a = i < n ? spec.robots[i] : spec.evader;
    if (r.evader != (i == n) || r.agent != a.id)
      throw TraceError("trace step " + std::to_string(f.step) + ": agent " +
                       std::to_string(r.agent) + " does not match the world");
    SceneAgent g;
    g.id = a.id;
    g.evader = i == n;
    g.pose.p = Vec2(r.x, r.y);
    g.pose.heading = deg2rad(r.heading_deg);
    g.body() = a.body();
    g.failed = r.failed;
    g.state = r.state;
    g.ideal = r.ideal;
    if (!g.evader && r.leader > 0) f.leader = r.leader;
    f.agents.push_back(std::move(g));
  }
  return f;
}

}  // namespace hunt
