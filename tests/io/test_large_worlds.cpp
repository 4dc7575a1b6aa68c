// Worlds of up to kMaxRobots robots: they load (the placement checks use a grid, not pairs),
// and every placement error names the offender the pairwise rule names: the first robot in
// file order that overlaps, and the lowest-numbered robot or obstacle it overlaps.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "hunt/errors.h"
#include "hunt/limits.h"
#include "hunt/world_loader.h"
#include "strategies/catalog.h"

namespace hunt {
namespace {

// n robots on a lattice of spacing 1 (radius 0.2) in a square arena, an evader in a corner.
std::string lattice(size_t n, const std::string& extra_robots = "",
                    const std::string& obstacles = "") {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::string t = "name: lattice\nbounds: [-2, -2, " + std::to_string(side + 4) + ", " +
                  std::to_string(side + 4) + "]\n" + obstacles + "robots:\n";
  for (size_t i = 0; i < n; ++i)
    t += "  - {id: " + std::to_string(i + 1) + ", pose: [" + std::to_string(i % side) + ", " +
         std::to_string(i / side) + ", 0]}\n";
  t += extra_robots;
  t += "evader: {pose: [" + std::to_string(side + 2) + ", " + std::to_string(side + 2) +
       ", 0], strategy: safety-motion}\nteam: {strategy: greedy}\n";
  return t;
}

std::string refusal(const std::string& text) {
  try {
    (void)load_world_text(text, "w.yaml", {}, strategy_catalog());
  } catch (const InputError& e) {
    return e.key() + ": " + e.problem();
  }
  return "";
}

TEST(LargeWorlds, AWorldOfTheMostRobotsLoads) {
  const WorldSpec w =
      load_world_text(lattice(limits::kMaxRobots), "w.yaml", {}, strategy_catalog());
  EXPECT_EQ(w.robots.size(), limits::kMaxRobots);
  EXPECT_GE(limits::kMaxRobots, 100'000u);
}

TEST(LargeWorlds, AnOverlapNamesTheFirstRobotItOverlaps) {
  // A wide robot between the lattice points (3, 0) and (4, 0) overlaps both (robots[3] and
  // robots[4], ids 4 and 5): the lower is named, as the pairwise rule does.
  const std::string extra = "  - {id: 90001, pose: [3.5, 0, 0], radius: 0.6}\n";
  const std::string msg = refusal(lattice(400, extra));
  EXPECT_EQ(msg.rfind("robots[400].pose: robot 90001 overlaps robot 4: centres 0.5 apart", 0), 0u)
      << msg;
  // The first robot in file order that overlaps is the one reported.
  const std::string two =
      "  - {id: 90001, pose: [10.5, 10.5, 0]}\n"
      "  - {id: 90002, pose: [10.5, 10.7, 0]}\n"
      "  - {id: 90003, pose: [3.1, 0, 0]}\n";
  const std::string msg2 = refusal(lattice(400, two));
  EXPECT_EQ(msg2.rfind("robots[401].pose: robot 90002 overlaps robot 90001:", 0), 0u) << msg2;
}

TEST(LargeWorlds, AnObstacleOverlapNamesTheLowestObstacle) {
  const std::string obstacles =
      "obstacles:\n  - circle: {center: [30.5, 30.5], radius: 0.2}\n"
      "  - circle: {center: [5.5, 0], radius: 0.4}\n  - box: {center: [5.5, 0], size: [0.6, "
      "0.2]}\n";
  const std::string msg = refusal(lattice(2000, "", obstacles));
  EXPECT_NE(msg.find("robot 6 overlaps obstacles[1] (circle)"), std::string::npos) << msg;
}

TEST(LargeWorlds, ADuplicateIdNamesItsFirstUse) {
  const std::string msg = refusal(lattice(3000, "  - {id: 1234, pose: [80, 80, 0]}\n"));
  EXPECT_NE(msg.find("duplicate robot id 1234 (also robots[1233])"), std::string::npos) << msg;
}

TEST(LargeWorlds, ATeleportOntoAStartNamesTheFirstRobotThere) {
  std::string t = lattice(5000);
  t += "events:\n  - {at: 3, teleport_evader: [10.3, 10]}\n";
  const std::string msg = refusal(t);
  EXPECT_NE(msg.find("teleport target overlaps robot"), std::string::npos) << msg;
  // (10, 10) is robot 10·71 + 10 + 1 = 721 on the 71-wide lattice.
  EXPECT_NE(msg.find("overlaps robot 721 "), std::string::npos) << msg;
}

}  // namespace
}  // namespace hunt
