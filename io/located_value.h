// A world file's YAML nodes as the world reader meets them: each with its key path and where it
// was written (the file, or the `--set KEY=VALUE` argument, or a draw's value, that wrote it last),
// so every error names file:line:col and the key. Internal to io/ (needs yaml-cpp).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "engine/key_path.h"
#include "engine/world_checks.h"
#include "hunt/errors.h"
#include "hunt/problem.h"
#include "hunt/strategy_catalog.h"
#include "hunt/world_spec.h"
#include "io/yaml_overrides.h"

namespace hunt {

// The file (ov < 0) or the ov-th override, and a 1-based line and column in it.
struct Loc {
  int ov = -1;
  int line = 1, col = 1;
};

// A node being converted, with its key path and location.
struct Val {
  YAML::Node node;
  std::string path;
  Loc loc;
};

// At most 40 characters of s, for a message.
std::string clip(const std::string& s);
// How a node reads in "expected X, got Y" (a quoted scalar as "the string '…'", a tagged one
// with its tag).
std::string describe(const YAML::Node& n);
// Whether `n` is a scalar written plain and untagged: only such a scalar is read as a number, a
// whole number, a seed or a bool. A quoted "200" and a tagged `!!str 200` are strings, and a
// `!!int 200` is refused too (one spelling for a number, whatever the YAML reader makes of tags).
bool plain_untagged(const YAML::Node& n);

// A value written over a read tree without changing it: the drawn values of one episode,
// so that the tree is read once per world and shared by every draw.
struct Patch {
  std::string path;      // where the value sits
  std::string parent;    // the path of the map holding it (for created keys)
  std::string key;       // its key there
  bool created = false;  // a key that map does not have
  YAML::Node node;
};

class Ctx {
 public:
  Ctx(std::string source, const StrategyCatalog& catalog)
      : source_(std::move(source)), catalog_(catalog) {}

  const StrategyCatalog& catalog() const { return catalog_; }
  // The strategy names the file itself writes (team.strategy, evader.strategy), before any
  // override: an override naming another one is a swap (read_strategy).
  std::map<std::string, std::string>& file_names() { return file_names_; }
  const std::string* file_name(const std::string& path) const {
    const auto it = file_names_.find(path);
    return it == file_names_.end() ? nullptr : &it->second;
  }
  std::vector<Override>& overrides() { return overrides_; }
  std::vector<Patch>& patches() { return patches_; }
  const std::vector<Patch>& patches() const { return patches_; }
  // The obstacles of a conversion of this tree that no patch touches (a draw whose values
  // all lie outside `obstacles`, a template whose overrides do): the conversion takes them
  // instead of reading the list again, which is most of a draw's time in a cluttered world.
  // Reading is a function of the tree, so they are what it would read.
  const std::vector<Obstacle>* same_obstacles = nullptr;

  [[noreturn]] void fail(const Loc& loc, const std::string& key, const std::string& problem) const {
    throw InputError(file_of(loc), loc.line, loc.col, key, problem);
  }
  [[noreturn]] void fail(const Val& v, const std::string& problem) const {
    fail(v.loc, v.path, problem);
  }

  // The file a location is in: the world file, or the `--set` argument that wrote it.
  std::string file_of(const Loc& loc) const {
    return loc.ov < 0 ? source_ : overrides_[loc.ov].origin();
  }

  Val root(const YAML::Node& node) const {
    return written({node, "", mark_loc(-1, node.Mark(), Loc{})});
  }

  // A map value; key_mark stands in for values without a useful mark (null values).
  Val child(const Val& parent, const std::string& key, const YAML::Node& tree_node,
            const YAML::Mark& key_mark) const {
    const std::string path = key_path_join(parent.path, key);
    const YAML::Node& node = patched(path, tree_node);
    const YAML::Mark m = node.IsNull() || node.Mark().is_null() ? key_mark : node.Mark();
    return written({node, path, resolve(parent.loc, path, m, false)});
  }
  Val element(const Val& parent, size_t i, const YAML::Node& tree_node) const {
    const std::string path = key_path_index(parent.path, i);
    const YAML::Node& node = patched(path, tree_node);
    return written({node, path, resolve(parent.loc, path, node.Mark(), false)});
  }
  Loc key_loc(const Val& parent, const std::string& key, const YAML::Mark& key_mark) const {
    return resolve(parent.loc, key_path_join(parent.path, key), key_mark, true);
  }

  // What the reading met, for check_world's problems (a record of it, hence mutable): where
  // every key path it met was written, and the order in which parts were read whole.
  // `v` is read: the checks of its part (engine/world_checks.h, CheckedProblem::after) are due.
  void read(const Val& v) const { reads_.emplace(v.path, static_cast<int>(reads_.size())); }
  // The first of `problems` the reading had reached: of those whose part was read, the one read
  // earliest (the first listed of those alike); nullptr when none.
  const Problem* first_read(const std::vector<CheckedProblem>& problems) const;
  // The problem at the file:line:col of the first of its keys (key, also...) that was written
  // there, else of the map holding the last; the value quoted as written.
  InputError located(const Problem& p) const;

 private:
  struct Written {
    Loc loc;
    bool scalar = false;
    std::string text;  // a scalar's text
  };
  Val written(Val v) const {
    Written& w = written_[v.path];
    w.loc = v.loc;
    w.scalar = v.node.IsScalar();
    w.text = w.scalar ? v.node.Scalar() : "";
    return v;
  }
  // The order in which `path` was read whole; -1 when it was not.
  int read_order(const std::string& path) const;

  Loc mark_loc(int ov, const YAML::Mark& m, const Loc& fallback) const {
    if (m.is_null()) return fallback;
    if (ov < 0) return {ov, m.line + 1, m.column + 1};
    // VALUE's first line sits after "KEY=" in the override text.
    const int col = m.line == 0 ? overrides_[ov].value_column + m.column : m.column + 1;
    return {ov, m.line + 1, col};
  }

  const YAML::Node& patched(const std::string& path, const YAML::Node& tree_node) const {
    for (const auto& p : patches_)
      if (p.path == path) return p.node;
    return tree_node;
  }

  // The latest writer of `path` wins: an override whose value sits exactly there, one
  // that created the key, or whoever wrote the parent.
  Loc resolve(const Loc& parent, const std::string& path, const YAML::Mark& m, bool for_key) const {
    enum { Inherit, Exact, Created } how = Inherit;
    int who = parent.ov, created_col = 1;
    for (int i = 0; i < static_cast<int>(overrides_.size()); ++i) {
      if (i < who) continue;  // replaced by a later writer of an ancestor
      const Override& ov = overrides_[i];
      if (ov.path == path) {
        how = Exact, who = i;
        continue;
      }
      for (const auto& [p, col] : ov.created)
        if (p == path) how = Created, who = i, created_col = col;
    }
    switch (how) {
      case Exact:
        if (for_key) return {who, 1, overrides_[who].key_column()};
        return mark_loc(who, m, Loc{who, 1, overrides_[who].value_column});
      case Created:
        return {who, 1, created_col};
      case Inherit:
        break;
    }
    return mark_loc(who, m, parent);
  }

  std::string source_;
  const StrategyCatalog& catalog_;
  std::map<std::string, std::string> file_names_;
  std::vector<Override> overrides_;
  std::vector<Patch> patches_;
  mutable std::map<std::string, Written> written_;
  mutable std::map<std::string, int> reads_;
};

}  // namespace hunt
