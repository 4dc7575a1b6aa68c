#include "io/yaml_overrides.h"

#include <cctype>
#include <charconv>

#include "hunt/errors.h"
#include "io/yaml_document.h"

namespace hunt {

namespace {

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

Override parse_override(const std::string& text) {
  Override ov;
  ov.text = text;
  const std::string origin = ov.origin();
  const size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError(origin, 1, 1, text, "expected KEY=VALUE (e.g. team.params.r_s=2.5)");
  const std::string key = text.substr(0, eq);
  if (key.empty()) throw InputError(origin, 1, 1, "", "expected a key path before '='");
  ov.steps = parse_key_path(key, origin, false);
  ov.path = key_path_text(ov.steps);
  ov.value_column = static_cast<int>(eq) + 2;
  // As a file's text is read: UTF-8 without control bytes, and one YAML document (a second,
  // after '---', would be dropped unread).
  try {
    ov.value = parse_yaml_value(text.substr(eq + 1), origin, "--set VALUE");
  } catch (const InputError& e) {
    const int col = e.line() == 1 ? ov.value_column + e.column() - 1 : e.column();
    const bool is_not = e.problem().rfind("not ", 0) == 0;  // "not valid YAML: ..."
    throw InputError(origin, e.line(), col, ov.path,
                     (is_not ? "VALUE is " : "VALUE: ") + e.problem());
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
