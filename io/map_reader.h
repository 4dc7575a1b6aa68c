// The maps of a world file, read with their keys checked: plain names, none twice, each among
// the keys the map may have (else "unknown key 'x', did you mean 'y'?"). Internal to io/.
#pragma once

#include <string>
#include <vector>

#include "engine/did_you_mean.h"
#include "io/located_value.h"

namespace hunt {

// A map whose keys have been checked: scalar, unique and among `allowed`.
class MapReader {
 public:
  MapReader(const Ctx& ctx, const Val& v, const std::vector<std::string>& allowed,
            const std::string& noun = "key", const std::string& owner = "");

  struct Entry {
    std::string key;
    Loc key_loc;
    Val val;
  };

  const Val& self() const { return self_; }
  const std::vector<Entry>& entries() const { return entries_; }
  const Val* find(const std::string& key) const {
    for (const auto& e : entries_)
      if (e.key == key) return &e.val;
    return nullptr;
  }
  // Optional sections may be written with no value (`events:`): same as absent.
  const Val* find_section(const std::string& key) const {
    const Val* v = find(key);
    return v && v->node.IsNull() ? nullptr : v;
  }
  const Val& require(const std::string& key) const {
    if (const Val* v = find(key)) return *v;
    ctx_.fail(self_.loc, key_path_join(self_.path, key), "missing required key '" + key + "'");
  }

 private:
  const Ctx& ctx_;
  Val self_;
  std::vector<Entry> entries_;
};

}  // namespace hunt
