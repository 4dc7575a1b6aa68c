#include "output/temp_names.h"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <mutex>
#include <vector>

#include "output/output_dir.h"
#include "output/output_fault.h"
#include "output/output_lock.h"
#include "output/temp_file.h"

namespace hunt {

namespace {

uint64_t random64() {
  uint64_t v = 0;
  if (::getrandom(&v, sizeof v, 0) != static_cast<ssize_t>(sizeof v))
    v = static_cast<uint64_t>(::getpid()) * 0x9E3779B97F4A7C15ull ^
        static_cast<uint64_t>(reinterpret_cast<uintptr_t>(&v));
  return v;
}

constexpr char kAlnum[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";

std::string random_suffix() {
  uint64_t v = random64();
  std::string s(6, 'a');
  for (char& c : s) {
    c = kAlnum[v % 62];
    v /= 62;
  }
  return s;
}

std::string temp_name_for(const std::string& name, const char* tag) {
  return "." + name + "." + tag + ".hunt-" + temp_token() + "-" + random_suffix();
}

void note(const OutputDir& dir) {
  if (dir.lock()) dir.lock()->note_temps_in(dir.below_lock());
}

}  // namespace

const std::string& temp_token() {
  static std::mutex mu;
  static pid_t owner = 0;
  static std::string token;
  std::lock_guard<std::mutex> lock(mu);
  if (owner != ::getpid()) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(random64()));
    token = buf;
    owner = ::getpid();
  }
  return token;
}

bool is_temp_of(const std::string& f, const std::string& token) {
  // .NAME.(tmp|staging).hunt-TOKEN-XXXXXX with a non-empty NAME.
  const std::string tail = ".hunt-" + token + "-";
  if (f.size() < 1 + 1 + 4 + tail.size() + 6 || f[0] != '.') return false;
  const size_t at = f.size() - 6 - tail.size();
  if (f.compare(at, tail.size(), tail) != 0) return false;
  for (size_t i = f.size() - 6; i < f.size(); ++i)
    if (!std::isalnum(static_cast<unsigned char>(f[i]))) return false;
  const std::string head = f.substr(0, at);
  for (const char* tag : {".tmp", ".staging"}) {
    const std::string t = tag;
    if (head.size() > t.size() + 1 && head.compare(head.size() - t.size(), t.size(), t) == 0)
      return true;
  }
  return false;
}

int make_temp_file(const OutputDir& dir, const std::string& name, std::string& temp_name) {
  note(dir);
  for (int attempt = 0; attempt < 100; ++attempt) {
    temp_name = temp_name_for(name, "tmp");
    const int fd =
        ::openat(dir.fd(), temp_name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                 0666 & ~process_umask());
    if (fd >= 0) {
      ::fchmod(fd, 0666 & ~process_umask());
      return fd;
    }
    if (errno != EEXIST)
      throw_output_fault(dir.path_of(name), "cannot create its temporary file", errno);
  }
  throw_output_fault(dir.path_of(name), "cannot create its temporary file", EEXIST);
}

std::string make_temp_dir(const OutputDir& dir, const std::string& name) {
  note(dir);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string t = temp_name_for(name, "staging");
    if (::mkdirat(dir.fd(), t.c_str(), 0777 & ~process_umask()) == 0) return t;
    if (errno != EEXIST)
      throw_output_fault(dir.path_of(name), "cannot create its staging directory", errno);
  }
  throw_output_fault(dir.path_of(name), "cannot create its staging directory", EEXIST);
}

bool remove_tree_at(int dir_fd, const std::string& name) {
  if (::unlinkat(dir_fd, name.c_str(), 0) == 0 || errno == ENOENT) return true;
  if (errno != EISDIR && errno != EPERM) return false;
  const int fd = ::openat(dir_fd, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  std::vector<DirEntry> entries;
  dir_entries_at(fd, ".", entries);
  for (const DirEntry& e : entries) remove_tree_at(fd, e.name);
  ::close(fd);
  return ::unlinkat(dir_fd, name.c_str(), AT_REMOVEDIR) == 0 || errno == ENOENT;
}

int remove_temps_of(int root_fd, const std::string& below, const std::string& token) {
  int fd = ::dup(root_fd);
  if (fd < 0) return 0;
  size_t start = 0;
  while (start < below.size()) {
    size_t slash = below.find('/', start);
    if (slash == std::string::npos) slash = below.size();
    const std::string part = below.substr(start, slash - start);
    start = slash + 1;
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      ::close(fd);
      return 0;
    }
    const int next = ::openat(fd, part.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    ::close(fd);
    if (next < 0) return 0;  // gone, or a link now: nothing of ours to remove there
    fd = next;
  }
  std::vector<DirEntry> entries;
  dir_entries_at(fd, ".", entries);
  int removed = 0;
  for (const DirEntry& e : entries)
    if (is_temp_of(e.name, token) && remove_tree_at(fd, e.name)) ++removed;
  ::close(fd);
  return removed;
}

}  // namespace hunt
