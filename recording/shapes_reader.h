// Reads shapes.csv (recording/shapes_writer.h) back, step by step, for `hunt view` and
// `hunt render`. A run directory without the file drew no shape. Every row must have eight
// fields, a known shape, finite numbers (a radius >= 0) and steps that do not decrease; a
// TraceError names file:line otherwise.
#pragma once

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "hunt/decision.h"
#include "recording/scene_frame.h"

namespace hunt {

class ShapesReader {
 public:
  // `path` may not exist (then no step has shapes). Throws TraceError for a file that exists
  // but cannot be read or has another header.
  explicit ShapesReader(const std::string& path);
  bool present() const { return present_; }
  // Sets frame.circles and frame.lines to the shapes of frame.step. Call with steps in
  // increasing order; the rows of steps passed over are skipped.
  void fill(SceneFrame& frame);

 private:
  struct Row {
    int step = 0;
    bool circle = true;
    Vec2 a = Vec2::Zero(), b = Vec2::Zero();
    double radius = 0.0;
    std::string label;
  };
  bool read(Row& r);

  std::ifstream in_;
  std::string path_;
  bool present_ = false;
  long line_ = 1;
  int last_step_ = -1;
  std::optional<Row> next_;
};

}  // namespace hunt
