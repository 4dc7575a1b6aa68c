#include "output/staged_dir.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <regex>
#include <vector>

#include "hunt/errors.h"
#include "output/output_fault.h"
#include "output/temp_names.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {

fs::path without_trailing_slash(fs::path p) {
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

OutputDir parent_dir(const std::string& target) {
  const fs::path t = without_trailing_slash(target);
  return OutputDir::open(t.has_parent_path() ? t.parent_path() : fs::path("."), false);
}

}  // namespace

StagedDir::StagedDir(const OutputDir& parent, std::string name)
    : target_(parent.path_of(name).string()), name_(std::move(name)) {
  parent.require_dir_slot(name_);
  parent_fd_ = ::fcntl(parent.fd(), F_DUPFD_CLOEXEC, 0);
  if (parent_fd_ < 0) throw_output_fault(target_, "cannot hold its directory open", errno);
  staging_ = make_temp_dir(parent, name_);
  staging_path_ = parent.path_of(staging_).string();
  registration_ = TempRegistration(staging_path_, TempRegistration::Kind::Directory);
}

StagedDir::StagedDir(std::string target)
    : StagedDir(parent_dir(target), without_trailing_slash(target).filename().string()) {
  target_ = without_trailing_slash(target).string();
}

StagedDir::~StagedDir() {
  if (!committed_) remove_tree_at(parent_fd_, staging_);
  if (parent_fd_ >= 0) ::close(parent_fd_);
}

bool StagedDir::switchable_whole(const std::string& keep_regex) const {
  struct stat st {};
  if (::fstatat(parent_fd_, name_.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return true;
  if (!S_ISDIR(st.st_mode)) return false;
  const std::regex keep(keep_regex);
  std::vector<DirEntry> names;
  if (!dir_entries_at(parent_fd_, name_, names)) return false;
  for (const DirEntry& e : names)
    if (!e.regular || !std::regex_match(e.name, keep)) return false;
  return true;
}

void StagedDir::switched() {
  committed_ = true;
  remove_tree_at(parent_fd_, staging_);  // the earlier frames, if they were exchanged
  registration_ = TempRegistration();
}

void StagedDir::commit(const std::string& keep_regex) {
  if (committed_) return;
  struct stat st {};
  const bool there = ::fstatat(parent_fd_, name_.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
  if (there && S_ISLNK(st.st_mode)) throw UsageError(link_refusal(target_));
  if (there && !S_ISDIR(st.st_mode))
    throw UsageError(target_ +
                     ": is a file, where hunt writes a directory of frames; it was "
                     "not replaced");
  if (!there) {
    if (::renameat2(parent_fd_, staging_.c_str(), parent_fd_, name_.c_str(), RENAME_NOREPLACE) != 0)
      throw_output_fault(target_, "cannot be renamed into place", errno);
    switched();
    return;
  }
  if (switchable_whole(keep_regex)) {
    // One step: every reader sees the whole earlier set or the whole new one.
    if (::renameat2(parent_fd_, staging_.c_str(), parent_fd_, name_.c_str(), RENAME_EXCHANGE) != 0)
      throw_output_fault(target_, "cannot be exchanged into place", errno);
    switched();
    return;
  }
  const std::regex keep(keep_regex);
  const int target_fd =
      ::openat(parent_fd_, name_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  const int staging_fd =
      ::openat(parent_fd_, staging_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  struct Closer {
    int a, b;
    ~Closer() {
      if (a >= 0) ::close(a);
      if (b >= 0) ::close(b);
    }
  } closer{target_fd, staging_fd};
  if (target_fd < 0 || staging_fd < 0) throw_output_fault(target_, "cannot be opened", errno);
  std::vector<DirEntry> old, fresh;
  dir_entries_at(parent_fd_, name_, old);
  for (const DirEntry& e : old)
    if (std::regex_match(e.name, keep)) ::unlinkat(target_fd, e.name.c_str(), 0);
  dir_entries_at(parent_fd_, staging_, fresh);
  for (const DirEntry& e : fresh)
    if (::renameat(staging_fd, e.name.c_str(), target_fd, e.name.c_str()) != 0)
      throw_output_fault(fs::path(target_) / e.name, "cannot be renamed into place", errno);
  switched();
}

}  // namespace hunt
