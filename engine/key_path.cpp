#include "engine/key_path.h"

#include <cctype>
#include <charconv>

#include "hunt/errors.h"

namespace hunt {

std::string key_path_join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string key_path_index(const std::string& parent, size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::string key_path_parent(const std::string& path) {
  if (!path.empty() && path.back() == ']') {
    const size_t open = path.rfind('[');
    return open == std::string::npos ? "" : path.substr(0, open);
  }
  const size_t dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

namespace {

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

// KEY := name ('[' digits ']')* ('.' name ('[' digits ']')*)*, with '[*]' as an index when
// `wildcard`.
std::vector<PathStep> parse_key(const std::string& key, const std::string& origin,
                                bool wildcard = false) {
  auto fail = [&](size_t at, const std::string& problem) {
    throw InputError(origin, 1, static_cast<int>(at) + 1, key, problem);
  };
  std::vector<PathStep> steps;
  size_t i = 0;
  while (true) {
    const size_t start = i;
    while (i < key.size() && is_name_char(key[i])) ++i;
    if (i == start) {
      if (i < key.size() && key[i] != '.' && key[i] != '[')
        fail(i, std::string("unexpected character '") + key[i] + "' in key path");
      fail(i, "expected a key name (letters, digits, '_' or '-')");
    }
    steps.push_back({false, false, key.substr(start, i - start), 0, static_cast<int>(start) + 1});
    while (i < key.size() && key[i] == '[') {
      const size_t open = i++;
      if (wildcard && i < key.size() && key[i] == '*') {
        if (i + 1 == key.size() || key[i + 1] != ']') fail(i + 1, "expected ']' after '[*'");
        steps.push_back({true, true, "", 0, static_cast<int>(open) + 1});
        i += 2;
        continue;
      }
      const size_t digits = i;
      while (i < key.size() && std::isdigit(static_cast<unsigned char>(key[i]))) ++i;
      if (i == digits) fail(i, "expected a list index (digits) after '['");
      if (i == key.size() || key[i] != ']') fail(i, "expected ']' after the list index");
      PathStep step{true, false, "", 0, static_cast<int>(open) + 1};
      const auto res = std::from_chars(key.data() + digits, key.data() + i, step.index);
      if (res.ec != std::errc()) fail(digits, "list index is too large");
      steps.push_back(step);
      ++i;  // ']'
    }
    if (i == key.size()) return steps;
    if (key[i] != '.') fail(i, std::string("unexpected character '") + key[i] + "' in key path");
    ++i;
  }
}

std::string canonical_path(const std::vector<PathStep>& steps) {
  std::string path;
  for (const auto& s : steps)
    path = s.any        ? path + "[*]"
           : s.is_index ? key_path_index(path, s.index)
                        : key_path_join(path, s.key);
  return path;
}

}  // namespace

std::vector<PathStep> parse_key_path(const std::string& key, const std::string& origin,
                                     bool wildcard) {
  if (key.empty()) throw InputError(origin, 1, 1, "", "expected a key path");
  return parse_key(key, origin, wildcard);
}

std::string key_path_text(const std::vector<PathStep>& steps) { return canonical_path(steps); }

}  // namespace hunt
