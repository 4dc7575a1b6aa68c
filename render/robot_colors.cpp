#include "render/robot_colors.h"

#include <cstdio>

namespace hunt::render {

namespace {
// ColorBrewer "Dark2" and "Set1" colours, dark enough to read as thin trails and text on white,
// none of them the evader's red; ids 1–5 (the papers' teams) get the five most distinct, and
// the pink that reads as red beside the evader's trail comes late.
const uint32_t kRobotPalette[] = {0x666666, 0x1b9e77, 0xd95f02, 0x7570b3, 0x377eb8,
                                  0xa6761d, 0xe6ab02, 0x66a61e, 0xe7298a, 0x984ea3};
constexpr int kSize = sizeof kRobotPalette / sizeof kRobotPalette[0];
}  // namespace

uint32_t robot_rgb(int id) { return kRobotPalette[((id % kSize) + kSize) % kSize]; }
Color robot_color(int id) { return Color::rgb(robot_rgb(id)); }
int robot_palette_size() { return kSize; }

std::string robot_hex(int id) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%06x", static_cast<unsigned>(robot_rgb(id)));
  return buf;
}

}  // namespace hunt::render
