// The two kinds of refusal every layer of hunt uses, so that a caller (the command line, Python,
// a program of its own) maps them to the same exit status 2 and the same text.
#pragma once

#include <stdexcept>
#include <string>

namespace hunt {

// A bad input. what() is the full message: "FILE:LINE:COL: KEY.PATH: problem" (the location
// left out when it is unknown, e.g. for a world built in code).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, int column, std::string key, std::string problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }      // 1-based; 0 when unknown
  int column() const { return column_; }  // 1-based; 0 when unknown
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, key_, problem_;
  int line_, column_;
};

// A bad option or an unusable output location.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hunt
