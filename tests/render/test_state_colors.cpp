// Distinct states are drawn in distinct colours: every state a built-in strategy names (the
// hunting papers' robots and evaders, the DDR's robot and evaders) has a colour of its own, and
// none is the evader's red or a failed robot's grey.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "render/scene.h"

using namespace hunt::render;

TEST(StateColors, EveryBuiltInStateHasAColourOfItsOwn) {
  const char* const states[] = {"search",  "pursue",    "surround", "catch",
                                "predict", "idle",      "start",                // hunting
                                "flee",    "turn",      "static",               // evaders
                                "align",   "hold",      "approach", "retreat",  // DDR robot
                                "optimal", "adversary", "random",   "blind"};   // DDR evaders
  std::map<std::string, std::string> by_colour;
  for (const char* s : states) {
    const Color c = state_color(s);
    const std::string key =
        std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b);
    const auto [it, fresh] = by_colour.emplace(key, s);
    EXPECT_TRUE(fresh) << s << " and " << it->second << " share a colour";
    EXPECT_FALSE(c == kEvaderColor) << s;
    EXPECT_FALSE(c == kFailedColor) << s;
  }
  // A name of the second palette's (a plugin's, a Python strategy's) never takes a named one's.
  for (const char* other : {"ring", "chase", "wait", "slot", "s1", "s2", "hunt", "x"}) {
    for (const char* s : states) {
      if (state_color(s) == state_color(other)) {
        EXPECT_TRUE(std::string(s) == "turn" || std::string(s) == "static")
            << other << " takes " << s << "'s colour";
      }
    }
  }
  // optimal and approach, which once shared an olive.
  EXPECT_FALSE(state_color("optimal") == state_color("approach"));
}
