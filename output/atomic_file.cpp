#include "output/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "hunt/errors.h"
#include "output/output_fault.h"
#include "output/temp_names.h"

namespace hunt {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(const OutputDir& dir, std::string name)
    : path_(dir.path_of(name).string()), dir_path_(dir.path().string()), name_(std::move(name)) {
  dir.require_file_slot(name_);
  dir_fd_ = ::fcntl(dir.fd(), F_DUPFD_CLOEXEC, 0);
  if (dir_fd_ < 0) throw_output_fault(path_, "cannot hold its directory open", errno);
  std::string tmp;
  const int fd = make_temp_file(dir, name_, tmp);
  tmp_ = tmp;
  registration_ = TempRegistration(temp_path());
  f_ = ::fdopen(fd, "wb");
  if (!f_) {
    ::close(fd);
    ::unlinkat(dir_fd_, tmp_.c_str(), 0);
    throw_output_fault(path_, "cannot open its temporary file", errno);
  }
}

namespace {
OutputDir parent_of(const std::string& path) {
  fs::path p(path);
  return OutputDir::open(p.has_parent_path() ? p.parent_path() : fs::path("."), false);
}
}  // namespace

AtomicFile::AtomicFile(std::string path)
    : AtomicFile(parent_of(path), fs::path(path).filename().string()) {
  path_ = path;
}

AtomicFile::~AtomicFile() {
  if (f_) std::fclose(f_);
  if (!committed_ && !tmp_.empty()) ::unlinkat(dir_fd_, tmp_.c_str(), 0);
  if (dir_fd_ >= 0) ::close(dir_fd_);
}

std::string AtomicFile::temp_path() const { return (fs::path(dir_path_) / tmp_).string(); }

void AtomicFile::write(const char* data, size_t n) {
  if (!f_) throw std::logic_error("AtomicFile: write after finish: " + path_);
  if (std::fwrite(data, 1, n, f_) != n) throw_output_fault(path_, "cannot be written", errno);
  bytes_ += n;
}

void AtomicFile::write(const std::string& s) { write(s.data(), s.size()); }

void AtomicFile::finish() {
  if (finished_) return;
  if (!f_) throw std::logic_error("AtomicFile: finishing a file that failed: " + path_);
  std::FILE* f = f_;
  f_ = nullptr;
  if (std::fflush(f) != 0 || ::fsync(::fileno(f)) != 0) {
    const int e = errno;
    std::fclose(f);
    throw_output_fault(path_, "cannot be written", e);
  }
  if (std::fclose(f) != 0) throw_output_fault(path_, "cannot be written", errno);
  finished_ = true;
}

void AtomicFile::commit() {
  if (committed_) return;
  finish();
  struct stat st {};
  if (::fstatat(dir_fd_, name_.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISLNK(st.st_mode)) throw UsageError(link_refusal(path_));
    throw UsageError(path_ + ": is " +
                     (S_ISDIR(st.st_mode) ? "a directory" : "not a regular file") +
                     ", where hunt writes a file; it was not replaced");
  }
  if (::renameat(dir_fd_, tmp_.c_str(), dir_fd_, name_.c_str()) != 0)
    throw_output_fault(path_, "cannot be renamed into place", errno);
  switched();
}

void write_file_atomic(const OutputDir& dir, const std::string& name, const std::string& content) {
  AtomicFile f(dir, name);
  f.write(content);
  f.commit();
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.write(content);
  f.commit();
}

}  // namespace hunt
