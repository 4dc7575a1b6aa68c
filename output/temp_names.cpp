#include "output/temp_names.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <regex>
#include <vector>

#include "output/output_lock.h"

namespace hunt {

namespace fs = std::filesystem;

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
    for (auto it = fs::recursive_directory_iterator(
             dir, fs::directory_options::skip_permission_denied, ec);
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
