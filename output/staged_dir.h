// A directory of outputs (frames) built under a hidden name beside its target and switched
// in only when whole: an interrupted or failing render leaves the earlier frames as they were.
//
// The staging directory is DIR/.NAME.staging.PID.XXXXXX (mkdtemp; output/temp_names.h), removed
// by the destructor unless committed, by the SIGINT/SIGTERM handler while it lives, and by the
// next run into DIR after a SIGKILL.
#pragma once

#include <string>

#include "output/signal_cleanup.h"

namespace hunt {

class StagedDir {
 public:
  // Creates the staging directory beside `target` (whose parent must exist). Throws
  // UsageError naming the parent when it cannot.
  explicit StagedDir(std::string target);
  ~StagedDir();
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  const std::string& path() const { return staging_; }  // where to write
  const std::string& target() const { return target_; }

  // Puts the staged files in target's place. A target holding only files named like `keep`
  // matches (the frames of an earlier render) is exchanged whole (renameat2 RENAME_EXCHANGE)
  // and the earlier one removed; a missing target is a plain rename. A target with other
  // files too (a --out the user also keeps other things in) keeps those: only its files
  // matching `keep` are replaced, one by one. Throws std::runtime_error.
  void commit(const std::string& keep_regex);

 private:
  std::string target_, staging_;
  bool committed_ = false;
  TempRegistration registration_;
};

}  // namespace hunt
