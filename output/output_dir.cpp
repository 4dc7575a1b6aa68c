#include "output/output_dir.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "hunt/errors.h"
#include "output/output_fault.h"
#include "output/output_lock.h"
#include "output/output_path.h"
#include "output/temp_file.h"

namespace hunt {

namespace fs = std::filesystem;

std::string link_refusal(const fs::path& where) {
  return where.string() +
         ": is a symbolic link; hunt follows no link inside an output directory (remove it, "
         "or choose another --out)";
}

bool dir_entries_at(int dir_fd, const std::string& name, std::vector<DirEntry>& out) {
  const int fd = ::openat(dir_fd, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  DIR* d = ::fdopendir(fd);
  if (!d) {
    ::close(fd);
    return false;
  }
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n == "." || n == "..") continue;
    struct stat st {};
    const bool regular =
        ::fstatat(::dirfd(d), n.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(st.st_mode);
    out.push_back({n, regular});
  }
  ::closedir(d);
  return true;
}

namespace {

std::string kind_text(OutputDir::Kind k) {
  switch (k) {
    case OutputDir::Kind::Directory:
      return "is a directory";
    case OutputDir::Kind::Other:
      return "is not a regular file (a FIFO, device or socket)";
    default:
      return "is a file";
  }
}

void require_plain(const std::string& name, const fs::path& dir) {
  if (!plain_path_name(name))
    throw UsageError((dir / name).string() + ": not one plain name inside " + dir.string());
}

}  // namespace

OutputDir OutputDir::open(const fs::path& dir_in, bool create) {
  const fs::path dir = dir_in.empty() ? fs::path(".") : dir_in;
  if (create) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec && !fs::is_directory(dir))
      throw_output_fault(dir, "cannot create the output directory", ec.value());
  }
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    if (e == ENOTDIR) throw UsageError(dir.string() + ": is not a directory");
    throw UsageError(dir.string() + ": cannot open the output directory: " + std::strerror(e));
  }
  return OutputDir(fd, dir_in, nullptr, "");
}

OutputDir OutputDir::sub(const std::string& name, bool create) const {
  require_plain(name, path_);
  const fs::path where = path_of(name);
  if (create && ::mkdirat(fd_, name.c_str(), 0777) != 0 && errno != EEXIST)
    throw_output_fault(where, "cannot create the directory", errno);
  const int fd = ::openat(fd_, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    const Kind k = kind(name);
    if (k == Kind::Link) throw UsageError(link_refusal(where));
    if (k == Kind::Missing) throw UsageError(where.string() + ": no such directory");
    if (k != Kind::Directory)
      throw UsageError(where.string() + ": " + kind_text(k) + ", not a directory hunt writes in");
    throw UsageError(where.string() + ": cannot open the directory: " + std::strerror(errno));
  }
  return OutputDir(fd, where, lock_, rel_.empty() ? name : rel_ + "/" + name);
}

OutputDir::OutputDir(OutputDir&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)),
      path_(std::move(o.path_)),
      lock_(o.lock_),
      rel_(std::move(o.rel_)) {}

OutputDir& OutputDir::operator=(OutputDir&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(o.fd_, -1);
    path_ = std::move(o.path_);
    lock_ = o.lock_;
    rel_ = std::move(o.rel_);
  }
  return *this;
}

OutputDir::~OutputDir() {
  if (fd_ >= 0) ::close(fd_);
}

OutputDir::Kind OutputDir::kind(const std::string& name) const {
  struct stat st {};
  if (::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return Kind::Missing;
  if (S_ISLNK(st.st_mode)) return Kind::Link;
  if (S_ISREG(st.st_mode)) return Kind::File;
  if (S_ISDIR(st.st_mode)) return Kind::Directory;
  return Kind::Other;
}

void OutputDir::require_file_slot(const std::string& name) const {
  require_plain(name, path_);
  const Kind k = kind(name);
  if (k == Kind::Link) throw UsageError(link_refusal(path_of(name)));
  if (k == Kind::Directory || k == Kind::Other)
    throw UsageError(path_of(name).string() + ": " + kind_text(k) +
                     ", where hunt writes a file; nothing was written (move it away, or "
                     "choose another --out)");
}

void OutputDir::refuse_link(const std::string& name) const {
  require_plain(name, path_);
  if (kind(name) == Kind::Link) throw UsageError(link_refusal(path_of(name)));
}

bool OutputDir::same_as(const OutputDir& other) const {
  struct stat a {
  }, b{};
  return ::fstat(fd_, &a) == 0 && ::fstat(other.fd_, &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

void OutputDir::require_dir_slot(const std::string& name) const {
  require_plain(name, path_);
  const Kind k = kind(name);
  if (k == Kind::Link) throw UsageError(link_refusal(path_of(name)));
  if (k == Kind::File || k == Kind::Other)
    throw UsageError(path_of(name).string() + ": " + kind_text(k) +
                     ", where hunt writes a directory; nothing was written (move it away, or "
                     "choose another --out)");
}

namespace {

int open_regular(const OutputDir& d, const std::string& name, const std::string& what, int flags,
                 uint64_t max_bytes) {
  const fs::path where = d.path_of(name);
  const int fd = ::openat(d.fd(), name.c_str(), flags | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    if (d.kind(name) == OutputDir::Kind::Link) throw UsageError(link_refusal(where));
    if (e == EISDIR) throw UsageError(where.string() + ": is a directory, not a " + what);
    throw UsageError(where.string() + ": cannot be opened (" + std::strerror(e) + "), not a " +
                     what);
  }
  struct stat st {};
  std::string problem;
  if (::fstat(fd, &st) != 0)
    problem = "cannot be read";
  else if (S_ISDIR(st.st_mode))
    problem = "is a directory";
  else if (!S_ISREG(st.st_mode))
    problem = "is not a regular file (a FIFO, device or socket)";
  else if (static_cast<uint64_t>(st.st_size) > max_bytes)
    problem = "is " + std::to_string(st.st_size) + " bytes, over the limit";
  if (!problem.empty()) {
    ::close(fd);
    throw UsageError(where.string() + ": " + problem + ", not a " + what);
  }
  return fd;
}

}  // namespace

std::string OutputDir::read_file(const std::string& name, const std::string& what,
                                 uint64_t max_bytes) const {
  require_plain(name, path_);
  const int fd = open_regular(*this, name, what, O_RDONLY, max_bytes);
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      throw UsageError(path_of(name).string() + ": cannot be read, not a " + what);
    }
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
    if (text.size() > max_bytes) {
      ::close(fd);
      throw UsageError(path_of(name).string() + ": grew over the limit while read, not a " + what);
    }
  }
  ::close(fd);
  return text;
}

int OutputDir::open_append(const std::string& name, const std::string& what) const {
  require_plain(name, path_);
  const int fd = open_regular(*this, name, what, O_WRONLY | O_APPEND, ~uint64_t{0});
  // Blocking writes from here on: O_NONBLOCK only kept the open from waiting on a FIFO.
  ::fcntl(fd, F_SETFL, O_APPEND);
  return fd;
}

void OutputDir::truncate_file(const std::string& name, uint64_t size) const {
  const int fd = open_regular(*this, name, name, O_WRONLY, ~uint64_t{0});
  const int rc = ::ftruncate(fd, static_cast<off_t>(size));
  const int e = errno;
  ::close(fd);
  if (rc != 0) throw_output_fault(path_of(name), "cannot cut the torn last row off", e);
}

void OutputDir::remove_file(const std::string& name, const std::string& why) const {
  require_plain(name, path_);
  if (::unlinkat(fd_, name.c_str(), 0) != 0 && errno != ENOENT)
    throw UsageError(path_of(name).string() + ": cannot remove " + why + ": " +
                     std::strerror(errno));
}

}  // namespace hunt
