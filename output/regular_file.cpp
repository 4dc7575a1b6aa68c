#include "output/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "hunt/errors.h"

namespace hunt {

namespace {

std::string size_text(uint64_t bytes) {
  return bytes >= (uint64_t{1} << 20) ? std::to_string(bytes >> 20) + " MiB"
                                      : std::to_string(bytes) + " bytes";
}

std::optional<std::string> kind_problem(const struct stat& st, uint64_t max_bytes) {
  if (S_ISDIR(st.st_mode)) return "is a directory";
  if (!S_ISREG(st.st_mode)) return "is not a regular file (a FIFO, device or socket)";
  if (static_cast<uint64_t>(st.st_size) > max_bytes)
    return "is " + std::to_string(st.st_size) + " bytes, over the " + size_text(max_bytes) +
           " limit";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> regular_file_problem(const std::filesystem::path& path,
                                                uint64_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "cannot be opened (missing or unreadable)";
  return kind_problem(st, max_bytes);
}

std::string read_regular_file(const std::filesystem::path& path, uint64_t max_bytes,
                              std::string& problem) {
  problem.clear();
  if (auto p = regular_file_problem(path, max_bytes)) {
    problem = *p;
    return {};
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    problem = "cannot be opened (missing or unreadable)";
    return {};
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    problem = "cannot be read";
    return {};
  }
  if (auto p = kind_problem(st, max_bytes)) {
    problem = *p;
    return {};
  }
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      problem = "cannot be read";
      return {};
    }
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
    // One byte past the cap is a file that grew after fstat.
    if (text.size() > max_bytes) {
      problem = "is over the " + size_text(max_bytes) + " limit";
      return {};
    }
  }
  return text;
}

std::string read_regular_file_or_throw(const std::filesystem::path& path, const std::string& what,
                                       uint64_t max_bytes) {
  std::string problem;
  std::string text = read_regular_file(path, max_bytes, problem);
  if (!problem.empty()) throw UsageError(path.string() + ": " + problem + ", not a " + what);
  return text;
}

void require_regular_file(const std::filesystem::path& path, const std::string& what,
                          uint64_t max_bytes) {
  if (auto p = regular_file_problem(path, max_bytes))
    throw UsageError(path.string() + ": " + *p + ", not a " + what);
}

}  // namespace hunt
