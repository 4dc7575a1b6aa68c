#include "recording/trace_writer.h"

#include <charconv>
#include <stdexcept>

#include "hunt/errors.h"
#include "engine/number_format.h"

namespace hunt {

std::vector<std::string> sensor_columns() {
  std::vector<std::string> c;
  for (int t = 0; t < kSectors; ++t) c.push_back("s" + std::to_string(t));
  return c;
}

TraceWriter::TraceWriter(AtomicFile& file, std::vector<std::string> team_columns,
                         std::vector<std::string> evader_columns, bool sensors)
    : file_(file),
      team_columns_(std::move(team_columns)),
      evader_columns_(std::move(evader_columns)),
      sensors_(sensors) {
  std::string h = "step,time,agent,role,x,y,heading,state,leader,ideal_x,ideal_y,failed";
  for (const auto& c : team_columns_) h += "," + c;
  for (const auto& c : evader_columns_) h += "," + c;
  if (sensors_)
    for (const auto& c : sensor_columns()) h += "," + c;
  h += "\n";
  file_.write(h);
}

void TraceWriter::set_budget(ByteBudget* budget) {
  budget_ = budget;
  if (budget_) budget_->take(file_.bytes(), file_.path());
}

namespace {

void append_int(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

void TraceWriter::record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) {
  if (sensors_ && !physics_)
    throw std::logic_error("TraceWriter: sensor columns without a physics world");
  const int n = static_cast<int>(spec.robots.size());
  // What every row of the tick starts with: "step,time," — step × dt to twelve digits: 0.3,
  // not the 0.30000000000000004 that 3 × 0.1 is in binary.
  head_.clear();
  append_int(head_, state.tick);
  head_ += ',';
  append_double12(head_, state.tick * spec.dt);
  head_ += ',';
  leader_.clear();
  if (tick.team && tick.team->leader > 0) append_int(leader_, tick.team->leader);
  // The tick's rows go out in one write; each is checked against the limit and charged to
  // the budget before it joins them, as if written alone.
  line_.clear();
  for (int i = 0; i <= n; ++i) {
    const size_t row = line_.size();
    const AgentState& s = state.agents[i];
    const bool robot = i < n;
    line_ += head_;
    append_int(line_, s.id);
    line_ += robot ? ",robot," : ",evader,";
    append_float(line_, s.pose.p.x());
    line_ += ',';
    append_float(line_, s.pose.p.y());
    line_ += ',';
    append_double12(line_, rad2deg(s.pose.heading));
    line_ += ',';
    const AgentDecision* d = robot ? tick.robot[i] : nullptr;
    if (robot) {
      if (s.failed)
        line_ += "failed";
      else if (d)
        line_ += d->state;
      else if (tick.team)
        line_ += "idle";
      else
        line_ += "start";
    } else {
      line_ += tick.evader ? tick.evader->state : "start";
    }
    line_ += ',';
    if (robot) line_ += leader_;
    line_ += ',';
    if (d && d->ideal) {
      append_double12(line_, d->ideal->x());
      line_ += ',';
      append_double12(line_, d->ideal->y());
    } else {
      line_ += ',';
    }
    line_ += s.failed ? ",1" : ",0";
    for (size_t c = 0; c < team_columns_.size(); ++c) {
      line_ += ',';
      if (d && c < d->extra.size()) append_double(line_, d->extra[c]);
    }
    for (size_t c = 0; c < evader_columns_.size(); ++c) {
      line_ += ',';
      if (!robot && tick.evader && c < tick.evader->extra.size())
        append_double(line_, tick.evader->extra[c]);
    }
    if (sensors_) {
      const SectorScan scan = physics_->scan(i, s.pose.heading);
      for (const SectorReading& r : scan.sectors) {
        line_ += ',';
        append_double(line_, r.distance);
      }
    }
    line_ += '\n';
    const size_t bytes = line_.size() - row;
    if (file_.bytes() + line_.size() > limit_)
      throw UsageError(
          file_.path() + ": the trace reached its limit of " + std::to_string(limit_) +
          " bytes (the free space when the run began, at most the cap); the run was stopped");
    if (budget_) budget_->take(bytes, file_.path());
  }
  file_.write(line_);
}

}  // namespace hunt
