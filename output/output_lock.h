// An advisory lock on an output directory, held for as long as a command writes or reads there:
// two `hunt` processes writing into one directory would interleave their files (a summary of one
// seed beside the trace of another, a shard's rows lost), and a reader (stats, view, render,
// figures) would see a writer's half-switched set. The lock is flock(2) on DIR/.hunt.lock, so
// it is released by the kernel however the holder ends, SIGKILL included, and a lock file left
// by a killed run never blocks the next one. Writers hold it exclusively, readers shared: any
// number of readers together, never beside a writer.
//
// The lock file is also the manifest of a writer's temporaries: the writer notes in it the
// random token its temporary names carry (output/temp_names.h) and every folder below DIR it
// makes one in. A writer that ends normally removes the file; one that was killed leaves it,
// and the next writer, holding the lock exclusively (so the one that wrote the manifest is
// gone), removes exactly those temporaries: names carrying that token, in those folders, and
// nothing else (never a user's `.notes.tmp.999999`, and no search of the whole tree).
//
// A directory is locked by at most one OutputLock at a time, also within one process (flock
// locks belong to the open file, not to the process): a command that calls another on the same
// directory passes its lock down rather than acquiring it twice.
#pragma once

#include <memory>
#include <mutex>
#include <set>
#include <string>

namespace hunt {

class OutputDir;

class OutputLock {
 public:
  enum class Mode { Write, Read };

  // Locks DIR (which must exist) without waiting, and as a writer removes the temporaries a
  // killed writer's manifest names. Throws UsageError (exit 2) naming DIR when a writer holds
  // it (or, for a writer, any reader), or when a writer cannot write there (read-only, no
  // permission). A reader of a directory it cannot write in goes without the lock (no lock
  // file can be made there).
  static OutputLock acquire(const OutputDir& dir, Mode mode = Mode::Write);
  static OutputLock acquire(const std::string& dir, Mode mode = Mode::Write);

  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();  // a writer removes the lock file; the lock is released

  const std::string& dir() const { return dir_; }
  // Temporaries a killed writer left that acquire() removed.
  int stale_removed() const { return stale_removed_; }

  // Notes in the manifest that temporaries are made in `below` (a folder below DIR, "" for DIR
  // itself), once per folder. Thread-safe. Throws OutputFaultError when it cannot be written.
  void note_temps_in(const std::string& below) const;

  // The lock file's name inside a locked directory.
  static constexpr const char* kFileName = ".hunt.lock";

 private:
  struct Manifest {
    std::mutex mu;
    std::set<std::string> noted;
  };
  OutputLock(std::string dir, int dir_fd, int fd, Mode mode)
      : dir_(std::move(dir)),
        dir_fd_(dir_fd),
        fd_(fd),
        mode_(mode),
        manifest_(std::make_unique<Manifest>()) {}
  void release();
  std::string dir_;
  int dir_fd_ = -1, fd_ = -1;
  Mode mode_ = Mode::Write;
  int stale_removed_ = 0;
  std::unique_ptr<Manifest> manifest_;
};

}  // namespace hunt
