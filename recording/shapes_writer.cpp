#include "recording/shapes_writer.h"

#include <cstdlib>

#include "engine/number_format.h"
#include "hunt/errors.h"
#include "recording/csv_text.h"
#include "recording/trace_budget.h"

namespace hunt {

double shape_number(double v) { return std::strtod(fmt_double12(v).c_str(), nullptr); }

ShapesWriter::ShapesWriter(const OutputDir& dir, ByteBudget* budget)
    : dir_(dir), path_(dir.path_of("shapes.csv")), budget_(budget) {
  dir.require_file_slot("shapes.csv");  // a link or directory there: refused before the run
}

void ShapesWriter::record(const WorldSpec&, const SimState& state, const TickRecord& tick) {
  if (!tick.team || (tick.team->circles.empty() && tick.team->lines.empty())) return;
  if (!file_) {
    file_ = std::make_unique<AtomicFile>(dir_, "shapes.csv");
    const std::string header = "step,shape,x,y,radius,x2,y2,label\n";
    if (budget_) budget_->take(header.size(), path_.string());
    file_->write(header);
  }
  line_.clear();
  const std::string step = std::to_string(state.tick);
  for (const DebugCircle& c : tick.team->circles) {
    line_ += step + ",circle,";
    append_double12(line_, c.center.x());
    line_ += ',';
    append_double12(line_, c.center.y());
    line_ += ',';
    append_double12(line_, c.radius);
    line_ += ",,,";
    line_ += csv_field(c.label);
    line_ += '\n';
  }
  for (const DebugLine& l : tick.team->lines) {
    line_ += step + ",line,";
    append_double12(line_, l.from.x());
    line_ += ',';
    append_double12(line_, l.from.y());
    line_ += ",,";
    append_double12(line_, l.to.x());
    line_ += ',';
    append_double12(line_, l.to.y());
    line_ += ',';
    line_ += csv_field(l.label);
    line_ += '\n';
  }
  // Bounded like a trace: the cap of one (recording/trace_budget.h), and the command's budget.
  if (file_->bytes() + line_.size() > kMaxTraceBytes)
    throw UsageError(path_.string() + ": the shapes reached the limit of " +
                     std::to_string(kMaxTraceBytes) + " bytes; the run was stopped");
  if (budget_) budget_->take(line_.size(), path_.string());
  file_->write(line_);
}

void ShapesWriter::finish() {
  if (file_) file_->finish();
}

void ShapesWriter::commit() {
  if (file_) {
    file_->commit();
    return;
  }
  dir_.remove_file("shapes.csv", "the earlier run's shapes (this run drew none)");
}

void ShapesWriter::add_to(OutputSet& set) {
  if (file_)
    set.add(*file_);
  else
    set.remove("shapes.csv");
}

}  // namespace hunt
