#include "render/robot_colors.h"

#include <cstdio>

namespace hunt::render {

namespace {
// ColorBrewer "Dark2" then "Set1"'s blue, purple and brown: dark enough to read as thin trails
// and text on white, and none of them the evader's red.
const uint32_t kRobotPalette[] = {0x1b9e77, 0xd95f02, 0x7570b3, 0xe7298a, 0x66a61e,
                                  0xe6ab02, 0xa6761d, 0x666666, 0x377eb8, 0x984ea3};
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
