// The global state of an environment's episode (ParallelEnv.state(), state_space: what a
// centralised critic sees): per agent, robots in file order then the evader, its x, y, cos and
// sin of its heading and whether it has failed, then the ticks done. Positions lie in the
// world's bounds; a world without walls gets the box its agents can reach in max_steps ticks
// from where they start. Values are clipped into the bounds; normalize maps positions and the
// tick to [-1, 1] and [0, 1].
#pragma once

#include <string>
#include <vector>

#include "hunt/sim_state.h"
#include "hunt/world_spec.h"

namespace hunt::python {

class GlobalState {
 public:
  GlobalState(const WorldSpec& spec, bool normalize);
  int size() const { return static_cast<int>(low_.size()); }
  const std::vector<float>& low() const { return low_; }
  const std::vector<float>& high() const { return high_; }
  const std::vector<std::string>& labels() const { return labels_; }
  void fill(const SimState& state, int horizon, float* out) const;

 private:
  bool normalize_ = false;
  Bounds box_;
  std::vector<float> low_, high_;
  std::vector<std::string> labels_;
};

}  // namespace hunt::python
