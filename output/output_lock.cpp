#include "output/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "hunt/errors.h"

namespace hunt {

OutputLock OutputLock::acquire(const std::string& dir) {
  const std::string path = (dir.empty() ? std::string(".") : dir) + "/" + kFileName;
  // A directory the lock file could be made in but nothing else (read-only, no permission) is
  // refused here too, naming it, rather than failing later at the first output.
  if (::access(dir.empty() ? "." : dir.c_str(), W_OK | X_OK) != 0)
    throw UsageError(dir + ": cannot write in this output directory: " + std::strerror(errno));
  for (int attempt = 0;; ++attempt) {
    // O_NOFOLLOW: a symlink planted at the lock name is refused, never used to create a file
    // elsewhere. O_CLOEXEC: a child (ffmpeg) must not keep the lock after this process ends.
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0)
      throw UsageError(dir + ": cannot write in this output directory (" + path + ": " +
                       std::strerror(errno) + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      ::close(fd);
      if (e == EWOULDBLOCK)
        throw UsageError(dir + ": another hunt command is writing into this output directory (" +
                         path + " is locked); wait for it or choose another --out");
      throw UsageError(dir + ": cannot lock the output directory (" + path + ": " +
                       std::strerror(e) + ")");
    }
    // The holder removes the file as it lets go: a lock won on a file no longer at `path` is
    // worth nothing (a third process may have made and locked a new one), so try again.
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::lstat(path.c_str(), &named) == 0 &&
        held.st_dev == named.st_dev && held.st_ino == named.st_ino)
      return OutputLock(dir, path, fd);
    ::close(fd);
    if (attempt == 100)
      throw UsageError(dir + ": cannot lock the output directory (" + path + " keeps changing)");
  }
}

OutputLock::OutputLock(OutputLock&& other) noexcept
    : dir_(std::move(other.dir_)),
      path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)) {}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    release();
    dir_ = std::move(other.dir_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

void OutputLock::release() {
  if (fd_ < 0) return;
  // Removed while still held (see acquire), so a clean run leaves no .hunt.lock behind.
  ::unlink(path_.c_str());
  ::close(fd_);  // closing the descriptor releases the flock
  fd_ = -1;
}

OutputLock::~OutputLock() { release(); }

}  // namespace hunt
