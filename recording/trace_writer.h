// trace.csv (README.md): one row per agent per tick, header first:
// step,time,agent,role,x,y,heading,state,leader,ideal_x,ideal_y,failed[,extra...][,s0..s8]
// Angles are written in degrees, like the world files.
//
// With sensor columns (`hunt run --trace-sensors`) every row ends with the nine sector
// readings s0..s8 of that agent at that row's positions: Physics::scan(i, heading) on the
// live physics world at record time, so the distances are what `hunt probe --step K` prints
// for step K. Robot rows and the evader row are filled; a failed robot is a frozen body and
// its readings are what it would sense from where it stopped. Without them the file is
// exactly what it always was.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "output/byte_budget.h"
#include "output/atomic_file.h"
#include "engine/simulation.h"

namespace hunt {

// The sensor column names: s0..s8.
std::vector<std::string> sensor_columns();

class TraceWriter final : public Recorder {
 public:
  // Streams rows into `file` (not yet committed). Extra columns: the team strategy's,
  // then the evader strategy's, then s0..s8 when `sensors` is true (set_physics must then
  // be called before the first record).
  TraceWriter(AtomicFile& file, std::vector<std::string> team_columns,
              std::vector<std::string> evader_columns, bool sensors = false);
  // The physics world the sensor columns are scanned in (must outlive the recording).
  void set_physics(const Physics* physics) { physics_ = physics; }
  // The most bytes the file may reach (recording/trace_budget.h): a row past it throws UsageError
  // instead of filling the disk, should rows be wider than their bound (a long state name).
  void set_byte_limit(uint64_t limit) { limit_ = limit; }
  // The budget the command's outputs share (output/byte_budget.h): every row is charged to it
  // before it is written, the header when this is called.
  void set_budget(ByteBudget* budget);
  void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) override;

 private:
  AtomicFile& file_;
  std::vector<std::string> team_columns_, evader_columns_;
  bool sensors_ = false;
  const Physics* physics_ = nullptr;
  uint64_t limit_ = UINT64_MAX;
  ByteBudget* budget_ = nullptr;
  std::string line_;  // the tick's rows
  std::string head_, leader_;
};

}  // namespace hunt
