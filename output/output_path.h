// Output paths are built from a directory and one plain name: a name that is empty, ".",
// "..", or holds a '/' (a world named "../../etc") would put a file outside the directory the
// user chose, so it is refused (exit 2). The world loader refuses such names too; this is the
// second line, where the paths are made.
#pragma once

#include <filesystem>
#include <string>

namespace hunt {

// Whether `name` is one path component that stays in its directory.
bool plain_path_name(const std::string& name);
// DIR/NAME; UsageError naming `what` (e.g. "world name") unless NAME is plain.
std::filesystem::path output_child(const std::filesystem::path& dir, const std::string& name,
                                   const std::string& what);

}  // namespace hunt
