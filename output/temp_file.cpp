#include "output/temp_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "output/temp_names.h"

namespace hunt {

namespace {
// Read once, before main, while the process has one thread (umask() sets it to read it, and
// frames are written from several threads).
const mode_t g_umask = [] {
  const mode_t m = ::umask(022);
  ::umask(m);
  return m;
}();
}  // namespace

mode_t process_umask() { return g_umask; }

std::string temp_template(const std::string& target, const char* tag) {
  std::filesystem::path p(target);
  if (p.filename().empty()) p = p.parent_path();  // "frames/" is the directory frames
  const std::string name =
      "." + p.filename().string() + "." + tag + ".hunt-" + temp_token() + "-XXXXXX";
  return (p.parent_path() / name).string();
}

}  // namespace hunt
