#include "apps/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace hunt {

namespace {
std::string temp_name_for(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string name = "." + p.filename().string() + ".tmp." + std::to_string(::getpid());
  return (p.parent_path() / name).string();
}
[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}
}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(temp_name_for(path_)) {
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) fail("cannot create", tmp_);
}

AtomicFile::~AtomicFile() {
  if (f_) std::fclose(f_);
  if (!committed_) std::remove(tmp_.c_str());
}

void AtomicFile::write(const char* data, size_t n) {
  if (std::fwrite(data, 1, n, f_) != n) fail("cannot write", tmp_);
}

void AtomicFile::write(const std::string& s) { write(s.data(), s.size()); }

void AtomicFile::commit() {
  if (std::fflush(f_) != 0) fail("cannot write", tmp_);
  if (::fsync(::fileno(f_)) != 0) fail("cannot sync", tmp_);
  if (std::fclose(f_) != 0) {
    f_ = nullptr;
    fail("cannot close", tmp_);
  }
  f_ = nullptr;
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail("cannot rename into", path_);
  committed_ = true;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.write(content);
  f.commit();
}

}  // namespace hunt
