// The hidden names outputs are prepared under: DIR/.NAME.tmp.hunt-TOKEN-XXXXXX (a file) and
// DIR/.NAME.staging.hunt-TOKEN-XXXXXX (a directory). TOKEN is this process's random token
// (16 hex digits, drawn once per process), XXXXXX is random per temporary; each is created with
// O_CREAT|O_EXCL (or mkdirat) relative to the folder's descriptor, so a name planted in advance
// or a symlink is never written through.
//
// A name alone proves nothing (a user may call a file `.notes.tmp.999999`, a world may be named
// `.r.tmp.999999`): a temporary is removed after a crash only when the manifest of a dead
// writer (output/output_lock.h) names its token and its folder.
#pragma once

#include <string>

namespace hunt {

class OutputDir;

// This process's token (a fork gets a new one).
const std::string& temp_token();
// Whether FILENAME (not a path) is a temporary made with TOKEN.
bool is_temp_of(const std::string& filename, const std::string& token);

// A new temporary file for NAME in DIR, noted in DIR's lock's manifest: returns its descriptor
// (O_WRONLY, the mode creat() would give) and puts its name in `temp_name`. OutputFaultError
// when it cannot be made.
int make_temp_file(const OutputDir& dir, const std::string& name, std::string& temp_name);
// A new staging directory for NAME in DIR, noted the same way; returns its name.
std::string make_temp_dir(const OutputDir& dir, const std::string& name);
// Removes NAME in the folder DIR_FD and, for a directory, all it holds, following no link
// (a link inside is removed, never what it names). Returns whether NAME is gone.
bool remove_tree_at(int dir_fd, const std::string& name);
// Removes the temporaries made with TOKEN in the folder BELOW (a relative path, "" or "." for
// ROOT_FD itself, walked without following links). Returns how many it removed.
int remove_temps_of(int root_fd, const std::string& below, const std::string& token);

}  // namespace hunt
