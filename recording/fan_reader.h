// Reads fan.csv (recording/fan_writer.h) back, step by step, for `hunt view` and `hunt render`.
// A run directory without the file had no evader directions. Every row must have two fields, a
// step larger than the row before's, and directions that are whole numbers in [-18000, 18000]
// (a run A:D:N staying in that range, 1 <= N); a TraceError names file:line otherwise.
#pragma once

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "recording/scene_frame.h"

namespace hunt {

class FanReader {
 public:
  // `path` may not exist (then no step has directions). Throws TraceError for a file that
  // exists but cannot be read or has another header.
  explicit FanReader(const std::string& path);
  bool present() const { return present_; }
  // Sets frame.evader_directions to those of frame.step. Call with steps in increasing order;
  // the rows of steps passed over are skipped.
  void fill(SceneFrame& frame);

 private:
  struct Row {
    int step = 0;
    std::vector<int> centidegrees;
  };
  bool read(Row& r);

  std::ifstream in_;
  std::string path_;
  bool present_ = false;
  long line_ = 1;
  int last_step_ = -1;
  std::optional<Row> next_;
};

// The `directions` field of a fan.csv row as whole hundredths of a degree; throws
// TraceError, prefixed by `where`, when it is not one.
std::vector<int> parse_fan_text(const std::string& text, const std::string& where);

}  // namespace hunt
