// Simulation.render(): the scene of `hunt run --frames` (render/scene.h) at the current state,
// rasterised by the GL backend, as an H×W×3 uint8 array (rows top-down).
#pragma once

#include <pybind11/numpy.h>

#include <string>
#include <vector>

#include "hunt/episode.h"

namespace hunt::python {

class LastTick;

// `last`: the last tick's decisions and the paths so far (states, ideal points, circles,
// trails), or null. `overlays`: names of render::Overlays ("sensors", "ideal", ..., or "all").
// Throws ValueError for an unknown name or a side outside 16..8192.
pybind11::array_t<uint8_t> render_frame(const WorldSpec& spec, const Episode& episode,
                                        const LastTick* last, int width, int height,
                                        const std::vector<std::string>& overlays);

}  // namespace hunt::python
