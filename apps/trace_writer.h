// trace.csv (interface.md §3): one row per agent per tick, header first:
// step,time,agent,role,x,y,heading,state,leader,ideal_x,ideal_y,failed[,extra...]
// Angles are written in degrees, like the world files.
#pragma once

#include <string>
#include <vector>

#include "apps/atomic_file.h"
#include "core/simulation.h"

namespace hunt {

class TraceWriter final : public Recorder {
 public:
  // Streams rows into `file` (not yet committed). Extra columns: the team strategy's,
  // then the evader strategy's.
  TraceWriter(AtomicFile& file, std::vector<std::string> team_columns,
              std::vector<std::string> evader_columns);
  void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) override;

 private:
  AtomicFile& file_;
  std::vector<std::string> team_columns_, evader_columns_;
  std::string line_;
};

}  // namespace hunt
