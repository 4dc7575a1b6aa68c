// The hidden names that outputs are prepared under before they are renamed into place:
// DIR/.NAME.TAG.PID.XXXXXX (TAG: tmp for a file, staging for a directory; XXXXXX: random,
// made by mkostemp/mkdtemp, which create with O_EXCL and so never follow a planted symlink).
// The pid says which process a leftover belongs to: a run killed with SIGKILL cannot remove
// its own, so the next command that locks DIR removes those of processes that are gone.
#pragma once

#include <optional>
#include <string>
#include <sys/types.h>

namespace hunt {

class OutputLock;

// The mkostemp/mkdtemp template for a temporary of `target` in target's directory.
std::string temp_template(const std::string& target, const char* tag);
// The process's umask: mkostemp and mkdtemp create 0600 and 0700, and an output gets the mode
// a plain creat() or mkdir() would give it.
mode_t process_umask();
// The pid in a temporary's file name (not a path), or nothing if it is not one of ours.
std::optional<pid_t> temp_owner(const std::string& filename);
// Removes DIR's temporaries (files and staging directories) whose process has ended; with
// `recursive`, also those in DIR's subdirectories (`hunt batch --traces`: traces/p0_s1/...).
// The lock proves no other hunt command is preparing outputs in DIR. Returns how many it removed.
int remove_stale_temps(const OutputLock& lock, bool recursive = false);

}  // namespace hunt
