// The hidden names that outputs are prepared under (output/temp_file.h: DIR/.NAME.TAG.PID.XXXXXX).
// The pid says which process a leftover belongs to: a run killed with SIGKILL cannot remove
// its own, so the next command that locks DIR removes those of processes that are gone.
#pragma once

#include <optional>
#include <string>
#include <sys/types.h>

#include "output/temp_file.h"

namespace hunt {

class OutputLock;

// The pid in a temporary's file name (not a path), or nothing if it is not one of ours.
std::optional<pid_t> temp_owner(const std::string& filename);
// Removes DIR's temporaries (files and staging directories) whose process has ended; with
// `recursive`, also those in DIR's subdirectories (`hunt batch --traces`: traces/p0_s1/...).
// The lock proves no other hunt command is preparing outputs in DIR. Returns how many it removed.
int remove_stale_temps(const OutputLock& lock, bool recursive = false);

}  // namespace hunt
