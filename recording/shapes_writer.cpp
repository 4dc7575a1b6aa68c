#include "recording/shapes_writer.h"

#include <cstdlib>

#include "engine/number_format.h"
#include "recording/csv_text.h"

namespace hunt {

double shape_number(double v) { return std::strtod(fmt_double12(v).c_str(), nullptr); }

ShapesWriter::ShapesWriter(std::filesystem::path file, ByteBudget* budget)
    : file_(std::move(file), "step,shape,x,y,radius,x2,y2,label", "the shapes", budget) {}

void ShapesWriter::record(const WorldSpec&, const SimState& state, const TickRecord& tick) {
  if (!tick.team || (tick.team->circles.empty() && tick.team->lines.empty())) return;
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
  file_.append(line_);  // bounded like a trace (recording/step_csv.h)
}

void ShapesWriter::finish() { file_.finish(); }

void ShapesWriter::commit() { file_.commit(); }

}  // namespace hunt
