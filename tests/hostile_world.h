// The valid world the hostile-input suites start from (tests/io/test_hostile_worlds.cpp reads it
// in process, tests/apps/test_hostile_cli.cpp through the `hunt` binary), and the same world with
// one line replaced: a case names the line it breaks, so its line:column is known.
#pragma once

#include <string>

namespace hunt_test {

inline constexpr const char* kHostileWorld =
    "name: hostile\n"                            // 1
    "bounds: [-10, -10, 10, 10]\n"               // 2
    "obstacles:\n"                               // 3
    "  - box: {center: [5, 5], size: [1, 1]}\n"  // 4
    "robots:\n"                                  // 5
    "  - {id: 1, pose: [-5, -5, 0]}\n"           // 6
    "  - {id: 2, pose: [-5, 5, 0]}\n"            // 7
    "evader:\n"                                  // 8
    "  pose: [0, 0, 0]\n"                        // 9
    "  strategy: safety-motion\n"                // 10
    "team:\n"                                    // 11
    "  strategy: greedy\n";                      // 12

// kHostileWorld with line `line` (1-based) replaced by `text` (which may hold more lines).
inline std::string hostile_world_with_line(int line, const std::string& text) {
  std::string out;
  const std::string base = kHostileWorld;
  int n = 1;
  for (size_t i = 0; i < base.size();) {
    const size_t j = base.find('\n', i);
    out += n++ == line ? text : base.substr(i, j - i);
    out += '\n';
    i = j + 1;
  }
  return out;
}

}  // namespace hunt_test
