#include "hunt/errors.h"

namespace hunt {

namespace {

std::string format_input_error(const std::string& file, int line, int column,
                               const std::string& key, const std::string& problem) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  if (!s.empty()) s += ": ";
  if (!key.empty()) s += key + ": ";
  return s + problem;
}

}  // namespace

InputError::InputError(std::string file, int line, int column, std::string key, std::string problem)
    : std::runtime_error(format_input_error(file, line, column, key, problem)),
      file_(std::move(file)),
      key_(std::move(key)),
      problem_(std::move(problem)),
      line_(line),
      column_(column) {}

}  // namespace hunt
