// One colour per robot, by its id: the same in frames, the scene figures and the viewer (the
// page takes its palette from here), so a reader follows one robot across all three. The fill
// of a robot's disc stays its state's colour (scene.h state_color); this colour is its identity
// (trail, outline, label). The evader keeps its own red (#e41a1c), which no robot uses.
#pragma once

#include <cstdint>
#include <string>

#include "render/draw_list.h"

namespace hunt::render {

// Robot `id`'s colour, as 0xrrggbb; ids past the palette's length wrap around.
uint32_t robot_rgb(int id);
Color robot_color(int id);
// How many distinct colours the palette has (ids that far apart share one).
int robot_palette_size();
// "#rrggbb" for a page or an SVG.
std::string robot_hex(int id);

}  // namespace hunt::render
