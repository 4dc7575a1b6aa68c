#include "output/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <utility>

#include "hunt/errors.h"
#include "output/output_dir.h"
#include "output/output_fault.h"
#include "output/temp_names.h"

namespace hunt {

namespace {

std::string read_fd(int fd) {
  std::string text;
  char buf[4096];
  off_t at = 0;
  for (;;) {
    const ssize_t n = ::pread(fd, buf, sizeof buf, at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<size_t>(n));
    at += n;
    if (text.size() > (size_t{64} << 20)) break;  // not a manifest hunt wrote
  }
  return text;
}

bool write_all(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// The temporaries a killed writer's manifest names: "token T" then "dir REL" lines.
int remove_manifest_temps(int dir_fd, const std::string& manifest) {
  std::istringstream in(manifest);
  std::string line, token;
  int removed = 0;
  while (std::getline(in, line)) {
    if (line.rfind("token ", 0) == 0) {
      token = line.substr(6);
      if (token.size() != 16 || token.find_first_not_of("0123456789abcdef") != std::string::npos)
        token.clear();  // not a token hunt made: its names are no proof of anything
    } else if (line.rfind("dir ", 0) == 0 && !token.empty()) {
      removed += remove_temps_of(dir_fd, line.substr(4), token);
    }
  }
  return removed;
}

}  // namespace

OutputLock OutputLock::acquire(const std::string& dir, Mode mode) {
  const OutputDir d = OutputDir::open(dir, false);
  return acquire(d, mode);
}

OutputLock OutputLock::acquire(const OutputDir& d, Mode mode) {
  const std::string dir = d.path().string();
  const std::string path = (dir.empty() ? std::string(".") : dir) + "/" + kFileName;
  const bool writer = mode == Mode::Write;
  // A directory the lock file could be made in but nothing else (read-only, no permission) is
  // refused here too, naming it, rather than failing later at the first output.
  const bool writable = ::faccessat(d.fd(), ".", W_OK | X_OK, AT_EACCESS) == 0 ||
                        ::faccessat(d.fd(), ".", W_OK | X_OK, 0) == 0;
  if (writer && !writable)
    throw UsageError(dir + ": cannot write in this output directory: " + std::strerror(errno));
  const int dir_fd = ::fcntl(d.fd(), F_DUPFD_CLOEXEC, 0);
  if (dir_fd < 0) throw UsageError(dir + ": cannot lock the output directory");
  for (int attempt = 0;; ++attempt) {
    // O_NOFOLLOW: a symlink planted at the lock name is refused, never used to create a file
    // elsewhere. O_CLOEXEC: a child (ffmpeg) must not keep the lock after this process ends.
    const int fd =
        writable ? ::openat(dir_fd, kFileName, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644)
                 : ::openat(dir_fd, kFileName, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
      const int e = errno;
      if (!writer && !writable && e == ENOENT)
        return OutputLock(dir, dir_fd, -1, mode);  // nobody can be writing where no lock is
      ::close(dir_fd);
      if (e == ENOSPC || e == EDQUOT) throw_output_fault(path, "cannot create the lock file", e);
      throw UsageError(dir + ": cannot " + (writer ? "write in" : "lock") +
                       " this output directory (" + path + ": " + std::strerror(e) + ")");
    }
    if (::flock(fd, (writer ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
      const int e = errno;
      // Who holds it: readers only, if a shared lock can be had beside them.
      const bool readers = writer && e == EWOULDBLOCK && ::flock(fd, LOCK_SH | LOCK_NB) == 0;
      ::close(fd);
      ::close(dir_fd);
      if (readers)
        throw UsageError(dir + ": another hunt command is reading this output directory (" + path +
                         " is locked); wait for it or choose another --out");
      if (e == EWOULDBLOCK)
        throw UsageError(dir + ": another hunt command is writing into this output directory (" +
                         path + " is locked); wait for it" +
                         (writer ? " or choose another --out" : " to finish before reading it"));
      throw UsageError(dir + ": cannot lock the output directory (" + path + ": " +
                       std::strerror(e) + ")");
    }
    // The holder removes the file as it lets go: a lock won on a file no longer at `path` is
    // worth nothing (a third process may have made and locked a new one), so try again.
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::fstatat(dir_fd, kFileName, &named, AT_SYMLINK_NOFOLLOW) == 0 &&
        held.st_dev == named.st_dev && held.st_ino == named.st_ino) {
      OutputLock lock(dir, dir_fd, fd, mode);
      if (writer) {
        // A manifest here is a killed writer's (one that ended well removed the file): its
        // temporaries go, then this writer's manifest replaces it.
        lock.stale_removed_ = remove_manifest_temps(dir_fd, read_fd(fd));
        if (::ftruncate(fd, 0) != 0 || ::lseek(fd, 0, SEEK_SET) != 0 ||
            !write_all(fd, "token " + temp_token() + "\n"))
          throw_output_fault(path, "cannot write the lock file's manifest", errno);
      }
      return lock;
    }
    ::close(fd);
    if (attempt == 100) {
      ::close(dir_fd);
      throw UsageError(dir + ": cannot lock the output directory (" + path + " keeps changing)");
    }
  }
}

void OutputLock::note_temps_in(const std::string& below) const {
  if (fd_ < 0 || mode_ != Mode::Write) return;
  std::lock_guard<std::mutex> g(manifest_->mu);
  const std::string rel = below.empty() ? "." : below;
  if (!manifest_->noted.insert(rel).second) return;
  // Noted before the first temporary there exists: a SIGKILL in between leaves nothing unnamed.
  if (!write_all(fd_, "dir " + rel + "\n") || ::fdatasync(fd_) != 0) {
    manifest_->noted.erase(rel);
    throw_output_fault(dir_ + "/" + kFileName, "cannot write the lock file's manifest", errno);
  }
}

OutputLock::OutputLock(OutputLock&& other) noexcept
    : dir_(std::move(other.dir_)),
      dir_fd_(std::exchange(other.dir_fd_, -1)),
      fd_(std::exchange(other.fd_, -1)),
      mode_(other.mode_),
      stale_removed_(other.stale_removed_),
      manifest_(std::move(other.manifest_)) {}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    release();
    dir_ = std::move(other.dir_);
    dir_fd_ = std::exchange(other.dir_fd_, -1);
    fd_ = std::exchange(other.fd_, -1);
    mode_ = other.mode_;
    stale_removed_ = other.stale_removed_;
    manifest_ = std::move(other.manifest_);
  }
  return *this;
}

void OutputLock::release() {
  if (fd_ >= 0) {
    // Removed while still held exclusively (see acquire), so a clean run leaves no .hunt.lock
    // behind; the last reader out removes it too (if it can have the lock alone).
    // A reader leaves a file that holds a killed writer's manifest for the next writer.
    struct stat st {};
    if (mode_ == Mode::Write ||
        (::fstat(fd_, &st) == 0 && st.st_size == 0 && ::flock(fd_, LOCK_EX | LOCK_NB) == 0))
      ::unlinkat(dir_fd_, kFileName, 0);
    ::close(fd_);  // closing the descriptor releases the flock
    fd_ = -1;
  }
  if (dir_fd_ >= 0) ::close(dir_fd_);
  dir_fd_ = -1;
}

OutputLock::~OutputLock() { release(); }

}  // namespace hunt
