#include "io/located_value.h"

namespace hunt {

std::string clip(const std::string& s) {
  if (s.size() <= 40) return s;
  // Three dots appended as chars: GCC 12 warns falsely on `substr + "..."` (bug 105651).
  std::string out(s, 0, 37);
  out.append(3, '.');
  return out;
}

bool plain_untagged(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "?"; }

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) {
    const std::string& tag = n.Tag();
    const std::string text = "'" + clip(n.Scalar()) + "'";
    if (tag == "?") return text;
    if (tag == "!") return "the string " + text;
    const std::string core = "tag:yaml.org,2002:";  // the `!!` of YAML's own tags
    const std::string shown = tag.rfind(core, 0) == 0 ? "!!" + tag.substr(core.size()) : tag;
    return text + " tagged " + clip(shown) + " (a tag is refused where a value is read)";
  }
  if (n.IsSequence()) {
    const size_t k = n.size();
    return "a list of " + std::to_string(k) + (k == 1 ? " item" : " items");
  }
  return "a map";
}

int Ctx::read_order(const std::string& path) const {
  const auto it = reads_.find(path);
  return it == reads_.end() ? -1 : it->second;
}

const Problem* Ctx::first_read(const std::vector<CheckedProblem>& problems) const {
  const Problem* best = nullptr;
  int best_order = -1;
  for (const auto& p : problems) {
    const int order = read_order(p.after);
    if (order >= 0 && (!best || order < best_order)) best = &p.problem, best_order = order;
  }
  return best;
}

InputError Ctx::located(const Problem& p) const {
  std::vector<std::string> keys{p.key};
  keys.insert(keys.end(), p.also.begin(), p.also.end());
  std::string key = keys.back(), text = p.text;
  auto it = written_.end();
  for (const auto& k : keys)
    if ((it = written_.find(k)) != written_.end()) {
      key = k;
      break;
    }
  if (it == written_.end()) {
    // Not written (a default): at the map holding it.
    std::string holder = key;
    while (it == written_.end() && !holder.empty())
      it = written_.find(holder = key_path_parent(holder));
    if (it == written_.end()) return InputError(source_, 1, 1, key, text);
  } else if (key == p.key && it->second.scalar && !p.value.empty() &&
             text.size() >= p.value.size() &&
             text.compare(text.size() - p.value.size(), p.value.size(), p.value) == 0) {
    text = text.substr(0, text.size() - p.value.size()) + it->second.text;
  }
  const Loc& loc = it->second.loc;
  return InputError(file_of(loc), loc.line, loc.col, key, text);
}

}  // namespace hunt
