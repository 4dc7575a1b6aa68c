#include "output/output_fault.h"

#include <cerrno>
#include <cstring>

namespace hunt {

std::string output_fault_text(int err, bool creating) {
  const std::string sys = std::string(" (") + std::strerror(err) + ")";
  switch (err) {
    case ENOSPC:
      return creating ? "no room for a new file: the filesystem is out of inodes or space" + sys
                      : "the disk is full" + sys;
    case EDQUOT:
      return "over the disk quota" + sys;
    case EROFS:
      return "the filesystem is read-only" + sys;
    case EFBIG:
      return "the file is larger than this process or filesystem may write" + sys;
    case EIO:
      return "the device reported an input/output error" + sys;
    default:
      return std::strerror(err);
  }
}

void throw_output_fault(const std::filesystem::path& path, const std::string& doing, int err) {
  const bool creating = doing.find("create") != std::string::npos;
  throw OutputFaultError(path.string() + ": " + doing + ": " + output_fault_text(err, creating) +
                         "; the command was stopped and the earlier outputs are kept");
}

}  // namespace hunt
