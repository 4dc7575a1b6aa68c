// How an output is prepared before it is renamed into place: under the hidden name
// DIR/.NAME.TAG.PID.XXXXXX (TAG: tmp for a file, staging for a directory; XXXXXX: random, made
// by mkostemp/mkdtemp, which create with O_EXCL and so never follow a planted symlink), with
// the mode a plain creat() or mkdir() would give it. Every layer that writes files (render's
// PNGs and SVGs, sim's outputs) uses these, so the next command cleans any leftover
// (output/temp_names.h).
#pragma once

#include <string>
#include <sys/types.h>

namespace hunt {

// The mkostemp/mkdtemp template for a temporary of `target` in target's directory.
std::string temp_template(const std::string& target, const char* tag);
// The process's umask, read once before main: mkostemp and mkdtemp create 0600 and 0700.
mode_t process_umask();

}  // namespace hunt
