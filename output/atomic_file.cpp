#include "output/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "hunt/errors.h"
#include "output/temp_names.h"

namespace hunt {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  std::string templ = temp_template(path_, "tmp");
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  const int fd = ::mkostemp(buf.data(), O_CLOEXEC);
  if (fd < 0) {
    std::string dir = std::filesystem::path(path_).parent_path().string();
    if (dir.empty()) dir = ".";
    throw UsageError(dir + ": cannot create a file in this output directory (for " + path_ + ": " +
                     std::strerror(errno) + ")");
  }
  tmp_ = buf.data();
  registration_ = TempRegistration(tmp_);
  ::fchmod(fd, 0666 & ~process_umask());  // mkostemp made it 0600
  f_ = ::fdopen(fd, "wb");
  if (!f_) {
    ::close(fd);
    ::unlink(tmp_.c_str());
    fail("cannot open", tmp_);
  }
}

AtomicFile::~AtomicFile() {
  if (f_) std::fclose(f_);
  if (!committed_) ::unlink(tmp_.c_str());
}

void AtomicFile::write(const char* data, size_t n) {
  if (!f_) throw std::logic_error("AtomicFile: write after finish: " + path_);
  if (std::fwrite(data, 1, n, f_) != n) fail("cannot write", tmp_);
  bytes_ += n;
}

void AtomicFile::write(const std::string& s) { write(s.data(), s.size()); }

void AtomicFile::finish() {
  if (finished_) return;
  if (!f_) throw std::logic_error("AtomicFile: finishing a file that failed: " + path_);
  std::FILE* f = f_;
  f_ = nullptr;
  if (std::fflush(f) != 0) {
    const int e = errno;
    std::fclose(f);
    errno = e;
    fail("cannot write", tmp_);
  }
  if (::fsync(::fileno(f)) != 0) {
    const int e = errno;
    std::fclose(f);
    errno = e;
    fail("cannot sync", tmp_);
  }
  if (std::fclose(f) != 0) fail("cannot close", tmp_);
  finished_ = true;
}

void AtomicFile::commit() {
  if (committed_) return;
  finish();
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail("cannot rename into", path_);
  committed_ = true;
  registration_ = TempRegistration();
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.write(content);
  f.commit();
}

}  // namespace hunt
