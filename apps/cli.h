// The `hunt` command line. Exit status: 0 success (a timeout is a
// result), 2 bad input or options (nothing written), 1 internal failure.
#pragma once

#include <string>
#include <vector>

namespace hunt {

int hunt_main(int argc, char** argv);

// The plugins of a command: HUNT_PLUGINS' colon-separated paths (`env`, may be null; empty
// entries skipped), then --plugin's, in order. Throws UsageError naming the entry and the reason.
void load_command_plugins(const char* env, const std::vector<std::string>& given);

}  // namespace hunt
