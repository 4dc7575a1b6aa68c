// Seed 001 (LILCS) figures. None is registered yet: lilcs-fig1 (the initial environment of
// Simulation 1) comes with its world file; the state plots and trajectories with the strategy.
#include "apps/figures/figure.h"

namespace hunt::figures {

void add_lilcs_figures(Registry& r) { (void)r; }

}  // namespace hunt::figures
