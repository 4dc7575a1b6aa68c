// Reads a saved trace.csv (recording/trace_writer.h) back, one step's rows at a time, without
// loading the whole file. Every row must have as many columns as the header; a header that
// ends with s0..s8 (`hunt run --trace-sensors`) has sensor columns, each a non-negative number
// (or all nine empty). Every number must be finite and float-representable, integers in
// range, steps increasing; a TraceError names file:line and the column otherwise.
#pragma once

#include <array>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hunt/geometry.h"
#include "hunt/sensing.h"
#include "hunt/world_spec.h"
#include "recording/scene_frame.h"

namespace hunt {

// A trace.csv that cannot be read or does not match its world (bad input: exit status 2).
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TraceRow {
  int step = 0;
  double time = 0;
  int agent = 0;
  bool evader = false;
  double x = 0, y = 0;
  double heading_deg = 0;
  std::string state;
  int leader = 0;  // 0: none
  std::optional<Vec2> ideal;
  bool failed = false;
  std::vector<std::string> extra;  // the strategy columns, as text
  // s0..s8 (`hunt run --trace-sensors`) when the trace has them and the row fills them.
  std::optional<std::array<double, kSectors>> sensors;
  std::string line;  // the row as the file has it (without the line end)
};

class TraceReader {
 public:
  // Throws TraceError when the file cannot be read or its header is not a trace's.
  explicit TraceReader(const std::string& path);
  // The next step's rows (one per agent, in file order); false at the end. Throws
  // TraceError naming the line on a malformed row.
  bool next_step(std::vector<TraceRow>& rows);
  // The strategies' columns (the sensor columns s0..s8 are not among them).
  const std::vector<std::string>& extra_columns() const { return extra_; }
  // The header ends with s0..s8.
  bool has_sensors() const { return sensors_; }
  // Every column name of the header, in order.
  const std::vector<std::string>& columns() const { return header_; }

 private:
  bool read_row(TraceRow& r);
  std::ifstream in_;
  std::string path_;
  std::vector<std::string> extra_;
  std::vector<std::string> header_;
  size_t columns_ = 0;
  bool sensors_ = false;
  std::optional<TraceRow> lookahead_;
  long line_ = 0;
  int last_step_ = 0;  // the step of the row read last
};

// One step's rows as a scene frame (radii, ranges and kinematics from the spec). Throws
// TraceError when the rows do not match the world's agents.
SceneFrame scene_frame_from_rows(const WorldSpec& spec, const std::vector<TraceRow>& rows);

}  // namespace hunt
