#include "output/staged_dir.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <vector>

#include "hunt/errors.h"
#include "output/temp_names.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {

fs::path without_trailing_slash(fs::path p) {
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

}  // namespace

StagedDir::StagedDir(std::string target) : target_(without_trailing_slash(target).string()) {
  // A target that is a symlink to a directory (frames kept on another disk) is staged beside
  // the directory it names: renames cannot cross filesystems, and the link stays as it is.
  std::error_code ec;
  if (fs::is_symlink(target_, ec) && fs::is_directory(target_, ec)) {
    const fs::path real = fs::canonical(target_, ec);
    if (!ec) target_ = real.string();
  }
  std::string templ = temp_template(target_, "staging");
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (!::mkdtemp(buf.data())) {
    std::string dir = fs::path(target_).parent_path().string();
    if (dir.empty()) dir = ".";
    throw UsageError(dir + ": cannot create a directory in this output directory (for " + target_ +
                     ": " + std::strerror(errno) + ")");
  }
  staging_ = buf.data();
  ::chmod(staging_.c_str(), 0777 & ~process_umask());  // mkdtemp made it 0700
  registration_ = TempRegistration(staging_, TempRegistration::Kind::Directory);
}

StagedDir::~StagedDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedDir::commit(const std::string& keep_regex) {
  if (committed_) return;
  const std::regex keep(keep_regex);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target_, ec);
  if (!fs::exists(st)) {
    if (std::rename(staging_.c_str(), target_.c_str()) != 0) fail("cannot rename into", target_);
    committed_ = true;
    registration_ = TempRegistration();
    return;
  }
  if (!fs::is_directory(st)) {
    errno = ENOTDIR;
    fail("cannot replace", target_);
  }
  bool only_ours = true;
  for (const auto& e : fs::directory_iterator(target_, ec))
    if (!std::regex_match(e.path().filename().string(), keep) || !e.is_regular_file())
      only_ours = false;
  if (ec) fail("cannot read", target_);
  if (only_ours) {
    // One step: every reader sees the whole earlier set or the whole new one.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0)
      fail("cannot exchange into", target_);
    committed_ = true;
    fs::remove_all(staging_, ec);  // now the earlier set
    registration_ = TempRegistration();
    return;
  }
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(target_, ec))
    if (std::regex_match(e.path().filename().string(), keep)) old.push_back(e.path());
  for (const auto& p : old) fs::remove(p, ec);
  for (const auto& e : fs::directory_iterator(staging_, ec)) {
    const fs::path to = fs::path(target_) / e.path().filename();
    if (std::rename(e.path().c_str(), to.c_str()) != 0) fail("cannot rename into", to.string());
  }
  committed_ = true;
  fs::remove_all(staging_, ec);
  registration_ = TempRegistration();
}

}  // namespace hunt
