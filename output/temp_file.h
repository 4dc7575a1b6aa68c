// How an output is prepared before it is renamed into place: under the hidden name
// DIR/.NAME.TAG.hunt-TOKEN-XXXXXX (output/temp_names.h; TAG: tmp for a file, staging for a
// directory; XXXXXX: random, made by mkostemp/mkdtemp or by openat/mkdirat with O_EXCL, which
// never follow a planted symlink), with the mode a plain creat() or mkdir() would give it.
#pragma once

#include <string>
#include <sys/types.h>

namespace hunt {

// The mkostemp/mkdtemp template for a temporary of `target` in target's directory.
std::string temp_template(const std::string& target, const char* tag);
// The process's umask, read once before main: mkostemp and mkdtemp create 0600 and 0700.
mode_t process_umask();

}  // namespace hunt
