// The missing directories on the way to an output directory, made by a run and taken away again
// if it fails before its outputs are in place, so that a refused run leaves nothing behind.
#pragma once

#include <filesystem>
#include <system_error>
#include <vector>

namespace hunt {

// Records the missing directories on the way to `dir` (deepest first); they are removed on
// destruction unless keep() was called. A directory that is not empty (someone else wrote
// there) stays.
class MadeDirs {
 public:
  explicit MadeDirs(const std::filesystem::path& dir) {
    std::error_code ec;
    for (std::filesystem::path p = dir; !p.empty() && !std::filesystem::exists(p, ec);
         p = p.parent_path()) {
      made_.push_back(p);
      if (p == p.parent_path()) break;
    }
  }
  MadeDirs(const MadeDirs&) = delete;
  MadeDirs& operator=(const MadeDirs&) = delete;
  ~MadeDirs() {
    std::error_code ec;
    for (const auto& p : made_)
      if (!std::filesystem::remove(p, ec)) break;
  }
  void keep() { made_.clear(); }

 private:
  std::vector<std::filesystem::path> made_;
};

}  // namespace hunt
