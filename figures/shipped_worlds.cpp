#include "figures/shipped_worlds.h"

#include <dlfcn.h>

#include <cstdlib>
#include <string>

#ifndef HUNT_BUILD_DIR
#error "HUNT_BUILD_DIR, HUNT_SOURCE_DIR and HUNT_DATA_FROM_BIN are set by CMakeLists.txt"
#endif

namespace hunt::figures {

namespace fs = std::filesystem;

namespace {

// The file holding this code: the hunt binary, or the Python module that links the command line.
fs::path this_object() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&default_worlds), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  const fs::path p = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : p;
}

bool inside(const fs::path& file, const fs::path& dir) {
  const auto rel = file.lexically_relative(dir);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

fs::path default_worlds() {
  if (const char* env = std::getenv("HUNT_WORLDS"); env && *env) return env;
  const fs::path self = this_object();
  if (self.empty()) return {};
  std::error_code ec;
  const fs::path installed = self.parent_path() / HUNT_DATA_FROM_BIN / "worlds";
  if (fs::is_directory(installed, ec)) return installed.lexically_normal();
  const fs::path build = fs::weakly_canonical(HUNT_BUILD_DIR, ec);
  if (!ec && inside(self, build) && fs::is_directory(fs::path(HUNT_SOURCE_DIR) / "worlds", ec))
    return fs::path(HUNT_SOURCE_DIR) / "worlds";
  return {};
}

}  // namespace hunt::figures
