// A directory of outputs (frames) built under a hidden name beside its target and switched
// in only when whole: an interrupted or failing render leaves the earlier frames as they were.
//
// The staging directory is PARENT/.NAME.staging.hunt-TOKEN-XXXXXX (output/temp_names.h), made
// with mkdirat in the parent's descriptor, removed by the destructor unless committed, by the
// SIGINT/SIGTERM handler while it lives, and by the next writer into PARENT after a SIGKILL
// (the lock's manifest names it). A link at the target's name is refused, never followed: the
// frames are not written into whatever it names.
#pragma once

#include <string>

#include "output/output_dir.h"
#include "output/signal_cleanup.h"

namespace hunt {

class StagedDir {
 public:
  // The staging directory for NAME in PARENT (which must outlive it). Throws UsageError naming
  // the target when it is a link or a file, OutputFaultError when it cannot be made.
  StagedDir(const OutputDir& parent, std::string name);
  // TARGET's parent opened as the user named it.
  explicit StagedDir(std::string target);
  ~StagedDir();
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  const std::string& path() const { return staging_path_; }  // where to write
  const std::string& target() const { return target_; }
  const std::string& name() const { return name_; }
  const std::string& staging_name() const { return staging_; }
  int parent_fd() const { return parent_fd_; }

  // Whether the target can be switched in one step: missing, or a directory holding only files
  // named like `keep` matches (the frames of an earlier render).
  bool switchable_whole(const std::string& keep_regex) const;
  // Puts the staged files in target's place: in one step when switchable_whole() (the earlier
  // one removed after), else (a --out the user also keeps other things in) only its files
  // matching `keep` are replaced, one by one. Throws UsageError / OutputFaultError.
  void commit(const std::string& keep_regex);
  // The set switch (output/output_set.h) moved it into place; `old` names what now holds the
  // earlier frames (removed here), empty when there were none.
  void switched();

 private:
  int parent_fd_ = -1;
  std::string target_, name_, staging_, staging_path_;
  bool committed_ = false;
  TempRegistration registration_;
};

}  // namespace hunt
