#include "io/located_value.h"

#include <sstream>

namespace hunt {

std::string clip(const std::string& s) { return s.size() <= 40 ? s : s.substr(0, 37) + "..."; }

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return (n.Tag() == "!" ? "the string '" : "'") + clip(n.Scalar()) + "'";
  if (n.IsSequence()) {
    const size_t k = n.size();
    return "a list of " + std::to_string(k) + (k == 1 ? " item" : " items");
  }
  return "a map";
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
  return s;
}

std::string fmt(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace hunt
