// A Recorder that hands every record to two others, in order: lets a run keep its trace
// writer (or frames recorder) and add an observer such as RunLogRecorder without either
// knowing about the other.
#pragma once

#include "engine/simulation.h"

namespace hunt {

class ChainRecorder final : public Recorder {
 public:
  // Either may be null (then only the other is called). Both must outlive the chain.
  ChainRecorder(Recorder* first, Recorder* second) : first_(first), second_(second) {}
  void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) override {
    if (first_) first_->record(spec, state, tick);
    if (second_) second_->record(spec, state, tick);
  }

 private:
  Recorder* first_;
  Recorder* second_;
};

}  // namespace hunt
