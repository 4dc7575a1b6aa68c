// fan.csv: the evader's feasible candidate directions (EvaderDecision::directions, the `fan`
// overlay), so that `hunt view` and `hunt render` draw the fan from the run directory as
// `hunt run --frames` draws it live. One row per step whose evader gave directions, header
// first:
//   step,directions
// `directions` lists world angles in whole hundredths of a degree, wrapped to [-18000, 18000],
// separated by spaces; a run of evenly spaced ones is written A:D:N (N angles A, A+D, …), so a
// step of the papers' 24 candidates is a few bytes, not 24 numbers. A hundredth of a degree
// moves the end of a fan line by less than the SVG's 0.01 px; live frames draw the angles as
// this file holds them (fan_as_recorded), so both paths draw the same fan. The file exists only
// when some step had directions.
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

// Each direction (radians) as fan.csv holds it: whole hundredths of a degree in [-18000, 18000].
std::vector<int> fan_centidegrees(const std::vector<double>& directions);
// The directions drawn from them (radians): what the live frames and the file's reader draw.
std::vector<double> fan_radians(const std::vector<int>& centidegrees);
inline std::vector<double> fan_as_recorded(const std::vector<double>& directions) {
  return fan_radians(fan_centidegrees(directions));
}
// The `directions` field of one row ("" for none).
std::string fan_text(const std::vector<int>& centidegrees);

class FanWriter final : public Recorder {
 public:
  // `file`: DIR/fan.csv; `budget` (may be null) is charged for every row before it is written.
  // The temporary file is made at the first row.
  FanWriter(std::filesystem::path file, ByteBudget* budget);
  void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) override;
  // Written whole (nothing when no step had directions).
  void finish();
  // Renames it into place; when this run had no directions, takes away an earlier run's file,
  // which would describe another episode.
  void commit();

 private:
  StepCsvWriter file_;
  std::string line_;
};

}  // namespace hunt
