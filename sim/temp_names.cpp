#include "sim/temp_names.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <regex>
#include <vector>

#include "sim/output_lock.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {
// Read once, before main, while the process has one thread (umask() sets it to read it).
const mode_t g_umask = [] {
  const mode_t m = ::umask(022);
  ::umask(m);
  return m;
}();
}  // namespace

mode_t process_umask() { return g_umask; }

std::string temp_template(const std::string& target, const char* tag) {
  fs::path p(target);
  if (p.filename().empty()) p = p.parent_path();  // "frames/" is the directory frames
  const std::string name = "." + p.filename().string() + "." + tag + "." + std::to_string(::getpid()) + ".XXXXXX";
  return (p.parent_path() / name).string();
}

std::optional<pid_t> temp_owner(const std::string& filename) {
  // The random part is optional: earlier versions named temporaries .NAME.tmp.PID.
  static const std::regex re(R"(\..+\.(tmp|staging)\.([0-9]{1,9})(\.[A-Za-z0-9]{6})?)");
  std::smatch m;
  if (!std::regex_match(filename, m, re)) return std::nullopt;
  return static_cast<pid_t>(std::stol(m[2].str()));
}

int remove_stale_temps(const OutputLock& lock, bool recursive) {
  const fs::path dir = lock.dir().empty() ? "." : lock.dir();
  std::error_code ec;
  std::vector<fs::path> stale;
  auto consider = [&](const fs::directory_entry& e) {
    const std::optional<pid_t> pid = temp_owner(e.path().filename().string());
    if (!pid) return false;
    // Alive (or not ours to signal): leave it. Only a process that is gone is stale.
    if (*pid != ::getpid() && ::kill(*pid, 0) != 0 && errno == ESRCH) stale.push_back(e.path());
    return true;
  };
  if (recursive) {
    for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (consider(*it)) it.disable_recursion_pending();  // a staging directory goes whole
  } else {
    for (const auto& e : fs::directory_iterator(dir, ec)) consider(e);
  }
  int removed = 0;
  for (const auto& p : stale) {
    std::error_code rec;
    // remove_all removes a symlink itself, never what it points to.
    if (fs::remove_all(p, rec) > 0 && !rec) ++removed;
  }
  return removed;
}

}  // namespace hunt
