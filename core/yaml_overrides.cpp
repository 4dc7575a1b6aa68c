#include "core/yaml_overrides.h"

#include <cctype>
#include <charconv>

#include "hunt/world_loader.h"

namespace hunt {

std::string key_path_join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string key_path_index(const std::string& parent, size_t index) {
  return parent + "[" + std::to_string(index) + "]";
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
    path = s.any ? path + "[*]" : s.is_index ? key_path_index(path, s.index) : key_path_join(path, s.key);
  return path;
}

const char* kind_name(const YAML::Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  if (n.IsScalar()) return "a single value";
  return "nothing";
}

bool has_key(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  return false;
}

}  // namespace

std::vector<PathStep> parse_key_path(const std::string& key, const std::string& origin,
                                     bool wildcard) {
  if (key.empty()) throw InputError(origin, 1, 1, "", "expected a key path");
  return parse_key(key, origin, wildcard);
}

std::string key_path_text(const std::vector<PathStep>& steps) { return canonical_path(steps); }

Override parse_override(const std::string& text) {
  Override ov;
  ov.text = text;
  const std::string origin = ov.origin();
  const size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError(origin, 1, 1, text, "expected KEY=VALUE (e.g. team.params.r_s=2.5)");
  const std::string key = text.substr(0, eq);
  if (key.empty()) throw InputError(origin, 1, 1, "", "expected a key path before '='");
  ov.steps = parse_key(key, origin);
  ov.path = canonical_path(ov.steps);
  ov.value_column = static_cast<int>(eq) + 2;
  try {
    ov.value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
    const int col = e.mark.is_null() ? ov.value_column
                    : e.mark.line == 0 ? ov.value_column + e.mark.column
                                       : e.mark.column + 1;
    throw InputError(origin, line, col, ov.path, "VALUE is not valid YAML: " + e.msg);
  }
  return ov;
}

void apply_override(YAML::Node root, Override& ov) { apply_override_from(root, ov, 0, ""); }

void apply_override_from(YAML::Node cur, Override& ov, size_t from, std::string path) {
  const std::string origin = ov.origin();
  for (size_t i = from; i < ov.steps.size(); ++i) {
    const PathStep& step = ov.steps[i];
    const bool last = i + 1 == ov.steps.size();
    const std::string here = path.empty() ? "the top level" : "'" + path + "'";
    if (step.is_index) {
      const std::string next_path = key_path_index(path, step.index);
      if (!cur.IsSequence())
        throw InputError(origin, 1, step.column, next_path,
                         here + " is " + kind_name(cur) + ", not a list");
      if (step.index >= cur.size())
        throw InputError(origin, 1, step.column, next_path,
                         "index past the end: " + here + " has " + std::to_string(cur.size()) +
                             " element" + (cur.size() == 1 ? "" : "s"));
      if (last) {
        cur[step.index] = ov.value;
      } else {
        YAML::Node next = cur[step.index];
        cur.reset(next);
      }
      path = next_path;
      continue;
    }
    const std::string next_path = key_path_join(path, step.key);
    // A key with no value (`params:`) is an empty map waiting to be filled.
    if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Map);
    if (!cur.IsMap())
      throw InputError(origin, 1, step.column, next_path,
                       here + " is " + kind_name(cur) + ", not a map");
    bool existed = has_key(cur, step.key);
    if (last) {
      cur[step.key] = ov.value;
    } else {
      if (!existed) cur[step.key] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[step.key];
      if (next.IsNull()) existed = false;  // filled as a map by the next step
      cur.reset(next);
    }
    if (!existed) ov.created.emplace_back(next_path, step.column);
    path = next_path;
  }
}

}  // namespace hunt
