// shapes.csv: the debug geometry a team strategy drew (TeamDecision::circles and ::lines), so
// that `hunt view` and `hunt render` redraw the `circles` overlay from the run directory as
// `hunt run --frames` draws it live. One row per shape per step, header first:
//   step,shape,x,y,radius,x2,y2,label
// shape is `circle` (x, y, radius; x2, y2 empty) or `line` (x, y to x2, y2; radius empty);
// numbers to twelve significant digits (as trace.csv's ideal points), the label quoted as CSV
// when it holds a comma or a quote. The file exists only when some step drew a shape.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/simulation.h"
#include "output/byte_budget.h"
#include "recording/step_csv.h"

namespace hunt {

// A coordinate or radius as shapes.csv holds it (what live frames draw, so they equal the
// frames drawn again from the file).
double shape_number(double v);

class ShapesWriter final : public Recorder {
 public:
  // `file`: DIR/shapes.csv; `budget` (may be null) is charged for every row before it is
  // written. The temporary file is made at the first shape.
  ShapesWriter(std::filesystem::path file, ByteBudget* budget);
  void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) override;
  // Written whole (nothing when no shape was drawn).
  void finish();
  // Renames it into place; when this run drew no shape, takes away an earlier run's file,
  // which would describe another episode.
  void commit();

 private:
  StepCsvWriter file_;
  std::string line_;
};

}  // namespace hunt
