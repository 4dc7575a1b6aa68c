// An output folder held by its descriptor: everything hunt writes or reads back under --out goes
// through one, so no link planted inside the folder is ever followed. The folder itself is the
// user's choice (`--out` may name a link, or pass through one); below it, every child is opened
// relative to the folder's descriptor with no-follow semantics (openat O_NOFOLLOW, mkdirat,
// fstatat AT_SYMLINK_NOFOLLOW, renameat, unlinkat), and a link hunt did not make is refused,
// naming it (UsageError: exit 2, nothing written). Without this, a link at o/traces, o/frames or
// o/results.csv sent a batch's traces, a run's frames or --resume's appended rows elsewhere.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "output/regular_file.h"

namespace hunt {

class OutputLock;

class OutputDir {
 public:
  // What a name in the folder is, not following a link.
  enum class Kind { Missing, File, Directory, Link, Other };

  // DIR, made with its missing parents when `create` (the path the user gave is followed).
  // UsageError naming DIR when it cannot be made or opened, or is not a directory.
  static OutputDir open(const std::filesystem::path& dir, bool create);
  // The child directory NAME (one plain path component), made when missing and `create`.
  // UsageError naming it when it is a link, a file or anything but a directory.
  OutputDir sub(const std::string& name, bool create) const;

  OutputDir(OutputDir&& o) noexcept;
  OutputDir& operator=(OutputDir&& o) noexcept;
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  ~OutputDir();

  int fd() const { return fd_; }
  const std::filesystem::path& path() const { return path_; }  // for messages and ffmpeg
  std::filesystem::path path_of(const std::string& name) const { return path_ / name; }

  // The lock whose manifest records the temporaries made here (output/output_lock.h), and
  // where this folder is below the locked one ("" for the locked folder itself).
  void attach(const OutputLock& lock) { lock_ = &lock; }
  // Temporaries made here are not noted (inside a staging folder, which goes whole).
  void detach() { lock_ = nullptr; }
  const OutputLock* lock() const { return lock_; }
  const std::string& below_lock() const { return rel_; }

  Kind kind(const std::string& name) const;
  bool exists(const std::string& name) const { return kind(name) != Kind::Missing; }
  // UsageError naming NAME unless it is missing or a regular file: where an output file is
  // about to be made, a link, a directory or a FIFO is refused before anything is written.
  void require_file_slot(const std::string& name) const;
  // UsageError naming NAME when it is a link (an input read back by a library that opens it by
  // path: a trace, shapes.csv, world.yaml).
  void refuse_link(const std::string& name) const;
  // Whether both name the same directory.
  bool same_as(const OutputDir& other) const;
  // The same for a directory of outputs (frames): missing or a directory.
  void require_dir_slot(const std::string& name) const;

  // The whole of NAME, a regular file of at most `max_bytes` (opened O_NOFOLLOW|O_NONBLOCK and
  // fstat'ed: a link, FIFO or device is refused without blocking). UsageError
  // "DIR/NAME: PROBLEM, not a WHAT".
  std::string read_file(const std::string& name, const std::string& what,
                        uint64_t max_bytes = kMaxReadBackBytes) const;
  // A descriptor for appending to the regular file NAME (O_NOFOLLOW); UsageError as above.
  int open_append(const std::string& name, const std::string& what) const;
  // Cuts the regular file NAME to `size` bytes (through a no-follow descriptor).
  void truncate_file(const std::string& name, uint64_t size) const;
  // Removes the file NAME if it is there (unlinkat: a link is removed, never what it names).
  // UsageError naming it when it cannot be.
  void remove_file(const std::string& name, const std::string& why) const;

 private:
  OutputDir(int fd, std::filesystem::path path, const OutputLock* lock, std::string rel)
      : fd_(fd), path_(std::move(path)), lock_(lock), rel_(std::move(rel)) {}
  int fd_ = -1;
  std::filesystem::path path_;
  const OutputLock* lock_ = nullptr;
  std::string rel_;
};

// The entries of the folder NAME in DIR_FD (opened without following a link; "." for DIR_FD
// itself), each with whether it is a regular file; false when it cannot be read.
struct DirEntry {
  std::string name;
  bool regular = false;
};
bool dir_entries_at(int dir_fd, const std::string& name, std::vector<DirEntry>& out);

// "DIR/NAME: is a symbolic link; hunt follows no link inside an output directory (…)": the
// refusal every no-follow open gives.
std::string link_refusal(const std::filesystem::path& where);

}  // namespace hunt
