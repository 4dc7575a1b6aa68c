#include "io/map_reader.h"

#include <algorithm>

#include "engine/did_you_mean.h"

namespace hunt {

MapReader::MapReader(const Ctx& ctx, const Val& v, const std::vector<std::string>& allowed,
                     const std::string& noun, const std::string& owner)
    : ctx_(ctx), self_(v) {
  if (!v.node.IsMap()) ctx.fail(v, "expected a map, got " + describe(v.node));
  for (auto it = v.node.begin(); it != v.node.end(); ++it) {
    // Copies: the iterator hands out a temporary pair.
    const YAML::Node k = it->first;
    if (!k.IsScalar()) {
      ctx.fail(ctx.key_loc(v, "?", k.Mark()), v.path,
               "keys must be plain names, got " + describe(k) + " as a key");
    }
    const std::string key = k.Scalar();
    const Loc kloc = ctx.key_loc(v, key, k.Mark());
    const std::string path = key_path_join(v.path, key);
    for (const auto& e : entries_)
      if (e.key == key) {
        std::string where;
        if (e.key_loc.ov == kloc.ov)
          where = " (first at " + std::to_string(e.key_loc.line) + ":" +
                  std::to_string(e.key_loc.col) + ")";
        ctx.fail(kloc, path, "duplicate key '" + key + "'" + where);
      }
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      ctx.fail(kloc, path, unknown_problem(key, allowed, noun, owner));
    entries_.push_back({key, kloc, ctx.child(v, key, it->second, k.Mark())});
  }
  // Keys a draw adds to this map.
  for (const auto& p : ctx.patches()) {
    if (!p.created || p.parent != v.path) continue;
    const Loc kloc = ctx.key_loc(v, p.key, YAML::Mark::null_mark());
    if (std::find(allowed.begin(), allowed.end(), p.key) == allowed.end())
      ctx.fail(kloc, p.path, unknown_problem(p.key, allowed, noun, owner));
    entries_.push_back({p.key, kloc, ctx.child(v, p.key, p.node, YAML::Mark::null_mark())});
  }
}

}  // namespace hunt
