// An advisory lock on an output directory, held for as long as a command writes there: two
// `hunt` processes writing into one directory would interleave their files (a summary of one
// seed beside the trace of another, a shard's rows lost). The lock is flock(2) on DIR/.hunt.lock,
// so it is released by the kernel however the holder ends, SIGKILL included, and a lock file
// left by a killed run never blocks the next one. A holder that ends normally removes it.
//
// A directory is locked by at most one OutputLock at a time, also within one process (flock
// locks belong to the open file, not to the process): a command that calls another on the same
// directory passes its lock down rather than acquiring it twice.
#pragma once

#include <string>

namespace hunt {

class OutputLock {
 public:
  // Locks DIR (which must exist) without waiting. Throws UsageError (exit 2) naming DIR when
  // another writer holds it, or when DIR cannot be written (read-only, no permission).
  static OutputLock acquire(const std::string& dir);

  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();  // removes the lock file and releases the lock

  const std::string& dir() const { return dir_; }

  // The lock file's name inside a locked directory.
  static constexpr const char* kFileName = ".hunt.lock";

 private:
  OutputLock(std::string dir, std::string path, int fd)
      : dir_(std::move(dir)), path_(std::move(path)), fd_(fd) {}
  void release();
  std::string dir_, path_;
  int fd_ = -1;
};

}  // namespace hunt
