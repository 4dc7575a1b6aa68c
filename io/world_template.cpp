// WorldSource: a world file parsed once, shared by every template made from it; WorldTemplate:
// that tree with its overrides, and the world of any seed drawn from it (the overrides, its
// randomize entries and a sweep's, written over the shared tree as patches).
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include <yaml-cpp/yaml.h>

#include "engine/did_you_mean.h"
#include "hunt/world_loader.h"
#include "io/located_value.h"
#include "io/randomize_reader.h"
#include "io/scalar_reader.h"
#include "io/world_conversion.h"
#include "io/yaml_document.h"
#include "io/yaml_overrides.h"

namespace hunt {

namespace {

bool tree_has_key(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  return false;
}

const char* tree_kind(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "a single value";
}

// Writes ov.value at ov.path over `root` as patches, never changing the tree: a node that
// exists is replaced by a patch at its path; at the first missing map key (or an empty value
// to be filled) a node of our own starts, into which the rest is written like apply_override
// does. Created keys are recorded in ov.created, as apply_override records them.
void add_patch(const YAML::Node& root, std::vector<Patch>& patches, Override& ov) {
  const std::string origin = ov.origin();
  YAML::Node cur = root;
  std::string path;
  for (size_t i = 0; i < ov.steps.size(); ++i) {
    const PathStep& step = ov.steps[i];
    const bool last = i + 1 == ov.steps.size();
    const std::string next_path =
        step.is_index ? key_path_index(path, step.index) : key_path_join(path, step.key);
    for (auto& p : patches)
      if (p.path == next_path) {  // an earlier draw's node of our own: write into it
        if (last)
          p.node = ov.value;
        else
          apply_override_from(p.node, ov, i + 1, next_path);
        return;
      }
    const std::string here = path.empty() ? "the top level" : "'" + path + "'";
    const YAML::Node& c = cur;
    if (step.is_index) {
      if (!c.IsSequence())
        throw InputError(origin, 1, step.column, next_path,
                         here + " is " + tree_kind(c) + ", not a list");
      if (step.index >= c.size())
        throw InputError(origin, 1, step.column, next_path,
                         "index past the end: " + here + " has " + std::to_string(c.size()) +
                             " element" + (c.size() == 1 ? "" : "s"));
      if (last) {
        patches.push_back({next_path, path, "", false, ov.value});
        return;
      }
      const YAML::Node next = c[step.index];
      cur.reset(next);
      path = next_path;
      continue;
    }
    if (!c.IsMap())
      throw InputError(origin, 1, step.column, next_path,
                       here + " is " + tree_kind(c) + ", not a map");
    const bool has = tree_has_key(c, step.key);
    if (has) {
      const YAML::Node next = c[step.key];
      if (last) {
        patches.push_back({next_path, path, step.key, false, ov.value});
        return;
      }
      if (!next.IsNull()) {
        cur.reset(next);
        path = next_path;
        continue;
      }
    }
    patches.push_back(
        {next_path, path, step.key, !has, last ? ov.value : YAML::Node(YAML::NodeType::Map)});
    ov.created.emplace_back(next_path, step.column);
    if (!last) apply_override_from(patches.back().node, ov, i + 1, next_path);
    return;
  }
}

[[noreturn]] void entry_fail(const RandomizeEntry& e, const std::string& problem) {
  throw InputError(e.source, e.line, e.col, e.where(), problem);
}

// The patch at `path`, if any (the overrides and draws written over a tree, as Ctx sees them).
const Patch* patch_at(const std::vector<Patch>& patches, const std::string& path) {
  for (const auto& p : patches)
    if (p.path == path) return &p;
  return nullptr;
}

// The concrete keys of an entry's key path in the tree with its patches ([*] over every
// element).
void expand_key(const RandomizeEntry& e, const YAML::Node& cur, const std::vector<Patch>& patches,
                const std::vector<PathStep>& steps, size_t i, const std::string& path,
                std::vector<std::string>& out) {
  if (i == steps.size()) {
    out.push_back(path);
    return;
  }
  const PathStep& s = steps[i];
  if (s.any) {
    if (!cur.IsDefined() || !cur.IsSequence())
      entry_fail(e, "[*] needs a list, and '" + path + "' is " + tree_kind(cur));
    for (size_t k = 0; k < cur.size(); ++k) {
      const std::string next = key_path_index(path, k);
      const Patch* p = patch_at(patches, next);
      expand_key(e, p ? p->node : YAML::Node(cur[k]), patches, steps, i + 1, next, out);
    }
    return;
  }
  const std::string next = s.is_index ? key_path_index(path, s.index) : key_path_join(path, s.key);
  if (const Patch* p = patch_at(patches, next)) {
    expand_key(e, p->node, patches, steps, i + 1, next, out);
    return;
  }
  if (s.is_index ? cur.IsDefined() && cur.IsSequence() && s.index < cur.size()
                 : cur.IsDefined() && cur.IsMap() && tree_has_key(cur, s.key)) {
    expand_key(e, s.is_index ? cur[s.index] : cur[s.key], patches, steps, i + 1, next, out);
    return;
  }
  // Not in the tree: the draw writes it there (the loader then says whether the world has
  // such a key), but an index further on has no list to go into.
  std::string rest = next;
  for (size_t k = i + 1; k < steps.size(); ++k) {
    if (steps[k].is_index) {
      std::string problem = "unknown key path: the world has no '" + next + "'";
      if (!s.is_index && cur.IsDefined() && cur.IsMap()) {
        std::vector<std::string> names;
        for (auto it = cur.begin(); it != cur.end(); ++it)
          if (it->first.IsScalar()) names.push_back(it->first.Scalar());
        const std::string guess = did_you_mean(s.key, names);
        if (!guess.empty()) problem += ", did you mean '" + key_path_join(path, guess) + "'?";
      }
      entry_fail(e, problem);
    }
    rest = key_path_join(rest, steps[k].key);
  }
  out.push_back(rest);
}

// The node at a concrete key of the tree with its patches, or an undefined node when it
// does not have it.
YAML::Node tree_at(const YAML::Node& root, const std::vector<Patch>& patches,
                   const std::string& key) {
  YAML::Node cur = root;
  std::string path;
  for (const auto& s : parse_key_path(key, key, false)) {
    path = s.is_index ? key_path_index(path, s.index) : key_path_join(path, s.key);
    if (const Patch* p = patch_at(patches, path)) {
      cur.reset(p->node);
      continue;
    }
    const YAML::Node& c = cur;
    if (s.is_index ? !(c.IsSequence() && s.index < c.size())
                   : !(c.IsMap() && tree_has_key(c, s.key)))
      return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node next = s.is_index ? c[s.index] : c[s.key];
    cur.reset(next);
  }
  return cur;
}

double jitter_base(const RandomizeEntry& e, const YAML::Node& n, const std::string& key) {
  double x = 0.0;
  if (!plain_untagged(n) || parse_number(n.Scalar(), x) != NumberParse::Ok)
    entry_fail(e, "a jitter adds to numbers, and " + key + " is " + describe(n));
  return x;
}

[[noreturn]] void rethrow_yaml(const YAML::Exception& e, const std::string& name) {
  // Conversion never asks yaml-cpp to convert types, but no yaml-cpp exception may
  // escape the loader whatever happens.
  const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
  const int col = e.mark.is_null() ? 1 : e.mark.column + 1;
  throw InputError(name, line, col, "", "YAML error: " + e.msg);
}

// Whether key path `key` is `top` or lies inside it.
bool key_within(const std::string& key, const std::string& top) {
  return key.rfind(top, 0) == 0 &&
         (key.size() == top.size() || key[top.size()] == '.' || key[top.size()] == '[');
}

}  // namespace

// The parsed world file, shared by every template made from it and never changed: the
// overrides of each are patches over it (Ctx reads the tree through them), so a sweep's
// grid points parse the file once.
struct WorldSource::Tree {
  std::string name;                 // the source as errors name it
  YAML::Node doc;                   // without its randomize block
  std::vector<RandomizeEntry> own;  // the world's randomize block
  // The obstacles as read by a template whose overrides leave them alone: every such
  // template reads the same (Ctx::same_obstacles).
  std::optional<std::vector<Obstacle>> plain_obstacles;
  std::mutex mu;  // yaml-cpp promises nothing about concurrent reads of one tree
};

WorldSource WorldSource::from_text(const std::string& text, const std::string& source) {
  auto t = std::make_shared<Tree>();
  t->name = source.empty() ? "<text>" : source;
  try {
    t->doc = parse_yaml_text(text, t->name, "world file");
    if (t->doc.IsMap()) {
      // The world's randomize block is read before any override (its locations are the
      // file's) and taken out of the tree: it describes draws, not the world.
      for (auto it = t->doc.begin(); it != t->doc.end(); ++it)
        if (it->first.IsScalar() && it->first.Scalar() == "randomize") {
          const YAML::Mark km = it->first.Mark();
          t->own = read_randomize_block(it->second, t->name, km.line + 1, km.column + 1);
        }
      if (tree_has_key(t->doc, "randomize")) t->doc.remove("randomize");
    }
  } catch (const YAML::Exception& e) {
    rethrow_yaml(e, t->name);
  }
  WorldSource w;
  w.tree_ = std::move(t);
  w.source_ = source;
  return w;
}

WorldSource WorldSource::read_file(const std::string& path) {
  return from_text(read_text_file(path, "world file"), path);
}

struct WorldTemplate::Impl {
  std::shared_ptr<WorldSource::Tree> tree;
  const StrategyCatalog* catalog = nullptr;
  std::vector<Override> overrides;
  std::vector<Patch> patches;                     // the overrides written over tree->doc
  std::map<std::string, std::string> file_names;  // Ctx::file_names()
  WorldSpec base;
  std::vector<RandomizeEntry> entries;
  // What the entries draw in this tree (fixed by the tree, not the seed): per concrete key,
  // and for a jitter per component with a half-width > 0.
  struct Component {
    std::string key;
    double base = 0.0, half_width = 0.0;
  };
  struct Target {
    size_t entry = 0;
    std::string key;
    std::vector<Component> jitter;
  };
  std::vector<Target> targets;
};

WorldTemplate WorldTemplate::from_source(const WorldSource& src,
                                         const std::vector<std::string>& overrides,
                                         const StrategyCatalog& catalog,
                                         const std::vector<RandomizeEntry>& extra) {
  auto m = std::make_shared<Impl>();
  m->tree = src.tree_;
  m->catalog = &catalog;
  const std::string& name = m->tree->name;
  const YAML::Node& doc = m->tree->doc;
  std::lock_guard<std::mutex> lock(m->tree->mu);
  try {
    Ctx ctx(name, catalog);
    const Val root = ctx.root(doc);
    // Before the overrides, which would otherwise be blamed for a bad file.
    if (!doc.IsMap())
      ctx.fail(root,
               "the top level must be a map of world keys (name, robots, evader, team, "
               "...), got " +
                   describe(doc));
    const std::vector<RandomizeEntry>& own = m->tree->own;
    for (const char* who : {"team", "evader"})
      if (tree_has_key(doc, who) && doc[who].IsMap() && tree_has_key(doc[who], "strategy") &&
          doc[who]["strategy"].IsScalar())
        ctx.file_names()[std::string(who) + ".strategy"] = doc[who]["strategy"].Scalar();
    for (const auto& text_override : overrides) {
      Override ov = parse_override(text_override);
      if (!ov.steps.front().is_index && ov.steps.front().key == "randomize")
        throw InputError(ov.origin(), 1, 1, ov.path,
                         "randomize entries cannot be set with --set (write them in the world "
                         "file or in a sweep file's randomize)");
      add_patch(doc, ctx.patches(), ov);
      ctx.overrides().push_back(std::move(ov));
    }
    bool obstacles_set = false;
    for (const auto& ov : ctx.overrides())
      obstacles_set = obstacles_set || key_within(ov.path, "obstacles");
    if (!obstacles_set && m->tree->plain_obstacles) ctx.same_obstacles = &*m->tree->plain_obstacles;
    m->base = read_world(ctx, root);
    if (!obstacles_set && !m->tree->plain_obstacles) m->tree->plain_obstacles = m->base.obstacles;
    m->base.source = src.source_;
    m->base.randomize = own;
    m->overrides = ctx.overrides();
    m->patches = ctx.patches();
    m->file_names = ctx.file_names();

    // A sweep's entry replaces the world's entry with the same key; any other overlap
    // would draw one value twice.
    for (const auto& o : own) {
      bool replaced = false;
      for (const auto& x : extra) replaced = replaced || x.key == o.key;
      if (!replaced) m->entries.push_back(o);
    }
    const size_t n_own = m->entries.size();
    for (const auto& x : extra) {
      for (size_t i = 0; i < n_own; ++i) {
        const RandomizeEntry& o = m->entries[i];
        if (key_relation(x.key, o.key) != KeyRelation::Disjoint)
          entry_fail(x, "overlaps the world's randomize entry '" + o.key + "' (" + o.location() +
                            "): each value is drawn by one entry only (an entry with the same "
                            "key replaces the world's)");
      }
      m->entries.push_back(x);
    }
    // An override under a drawn key would be silently replaced by the draw.
    for (const auto& ov : m->overrides)
      for (const auto& e : m->entries) {
        if (e.dist == Distribution::Jitter) continue;  // a jitter adds to the overridden value
        const KeyRelation rel = key_relation(e.key, ov.path);
        if (rel == KeyRelation::Same || rel == KeyRelation::SecondInside)
          throw InputError(ov.origin(), 1, ov.key_column(), ov.path,
                           "is drawn by randomize entry '" + e.key + "' (" + e.location() +
                               "), which would replace this value");
      }
    for (size_t i = 0; i < m->entries.size(); ++i) {
      const RandomizeEntry& e = m->entries[i];
      std::vector<std::string> keys;
      expand_key(e, doc, m->patches, parse_key_path(e.key, e.key, true), 0, "", keys);
      for (const auto& key : keys) {
        Impl::Target t{i, key, {}};
        if (e.dist == Distribution::Jitter) {
          const YAML::Node n = tree_at(doc, m->patches, key);
          if (!n.IsDefined() || n.IsNull())
            entry_fail(e,
                       "a jitter adds to the value at " + key + ", which the world does not set");
          const size_t arity = n.IsSequence() ? n.size() : 1;
          if (n.IsSequence() && e.jitter_scalar)
            entry_fail(e, key + " has " + std::to_string(arity) +
                              " values: give one half-width per value, e.g. {jitter: [a1, ..., a" +
                              std::to_string(arity) + "]}");
          if (e.args.size() != arity)
            entry_fail(e, "jitter has " + std::to_string(e.args.size()) + " half-width" +
                              (e.args.size() == 1 ? "" : "s") + " but " + key + " has " +
                              std::to_string(arity) + " value" + (arity == 1 ? "" : "s"));
          for (size_t c = 0; c < arity; ++c) {
            if (e.args[c] == 0.0) continue;  // nothing drawn, nothing recorded
            const std::string ck = n.IsSequence() ? key_path_index(key, c) : key;
            const YAML::Node v = n.IsSequence() ? YAML::Node(n[c]) : n;
            t.jitter.push_back({ck, jitter_base(e, v, ck), e.args[c]});
          }
        }
        m->targets.push_back(std::move(t));
      }
    }
  } catch (const YAML::Exception& e) {
    rethrow_yaml(e, name);
  }
  WorldTemplate t;
  t.impl_ = std::move(m);
  return t;
}

WorldTemplate WorldTemplate::from_text(const std::string& text, const std::string& source,
                                       const std::vector<std::string>& overrides,
                                       const StrategyCatalog& catalog,
                                       const std::vector<RandomizeEntry>& extra) {
  return from_source(WorldSource::from_text(text, source), overrides, catalog, extra);
}

WorldTemplate WorldTemplate::from_file(const std::string& path,
                                       const std::vector<std::string>& overrides,
                                       const StrategyCatalog& catalog,
                                       const std::vector<RandomizeEntry>& extra) {
  return from_source(WorldSource::read_file(path), overrides, catalog, extra);
}

const WorldSpec& WorldTemplate::base() const { return impl_->base; }
const std::vector<RandomizeEntry>& WorldTemplate::entries() const { return impl_->entries; }

WorldSpec WorldTemplate::draw(uint64_t seed) const {
  Impl& m = *impl_;
  // The values first (pure functions of the seed and the keys), then the world they make.
  std::vector<DrawnValue> values;
  std::vector<std::string> sets;  // KEY=VALUE per value
  std::vector<size_t> entry_of;   // the entry of each value (non-decreasing)
  for (const auto& t : m.targets) {
    const RandomizeEntry& e = m.entries[t.entry];
    auto put = [&](DrawnValue v) {
      sets.push_back(v.key + "=" + v.text);
      entry_of.push_back(t.entry);
      values.push_back(std::move(v));
    };
    if (e.dist == Distribution::Jitter) {
      for (const auto& c : t.jitter) {
        const double x = randomize_number(e, seed, c.key, c.base, c.half_width);
        put({c.key, true, x, randomize_number_text(x)});
      }
    } else if (e.dist == Distribution::Choice) {
      DrawnValue v{t.key, false, 0.0, e.choices[randomize_choice(e, seed, t.key)]};
      v.numeric = plain_number(v.text, v.value);
      put(std::move(v));
    } else {
      const double x = randomize_number(e, seed, t.key);
      put({t.key, true, x, randomize_number_text(x)});
    }
  }
  // Whether a drawn value lies in the obstacles (a key `obstacles`, `obstacles[…]…`).
  bool obstacles_drawn = false;
  for (const auto& v : values) obstacles_drawn = obstacles_drawn || key_within(v.key, "obstacles");
  // A drawn value at or inside an override's patch is written into that patch's node
  // (add_patch): then the overrides are read again for each attempt, so that the template's
  // own nodes never change. Otherwise the draw's patches sit beside the template's.
  bool into_override = false;
  for (const auto& v : values)
    for (const auto& p : m.patches) into_override = into_override || key_within(v.key, p.path);
  const std::string& name = m.tree->name;
  const YAML::Node& doc = m.tree->doc;
  std::lock_guard<std::mutex> lock(m.tree->mu);
  auto attempt = [&](size_t count) {
    Ctx ctx(name, *m.catalog);
    if (!into_override) {
      ctx.overrides() = m.overrides;
      ctx.patches() = m.patches;
    } else {
      for (const auto& o : m.overrides) {
        Override ov = parse_override(o.text);
        add_patch(doc, ctx.patches(), ov);
        ctx.overrides().push_back(std::move(ov));
      }
    }
    if (!obstacles_drawn) ctx.same_obstacles = &m.base.obstacles;
    ctx.file_names() = m.file_names;
    for (size_t i = 0; i < count; ++i) {
      Override ov = parse_override(sets[i]);
      add_patch(doc, ctx.patches(), ov);
      ctx.overrides().push_back(std::move(ov));
    }
    return read_world(ctx, ctx.root(doc));
  };
  try {
    try {
      WorldSpec w = attempt(sets.size());
      w.source = m.base.source;
      w.seed = seed;
      w.drawn = std::move(values);
      return w;
    } catch (const InputError& err) {
      // The entry to blame: the one whose value the error names, else the first whose
      // values, added entry by entry, make the world fail (a robot jittered into an obstacle
      // is reported at the robot's pose in the world file).
      size_t blamed = m.entries.size();
      for (size_t i = 0; i < sets.size() && blamed == m.entries.size(); ++i)
        if (err.file() == "--set " + sets[i]) blamed = entry_of[i];
      for (size_t k = 0, count = 0; k < m.entries.size() && blamed == m.entries.size(); ++k) {
        while (count < sets.size() && entry_of[count] == k) ++count;
        try {
          (void)attempt(count);
        } catch (const InputError&) {
          blamed = k;
        }
      }
      if (blamed == m.entries.size()) throw;
      entry_fail(m.entries[blamed],
                 "with seed " + std::to_string(seed) + " the drawn world is invalid: " +
                     (err.key().empty() ? "" : err.key() + ": ") + err.problem());
    }
  } catch (const YAML::Exception& e) {
    rethrow_yaml(e, name);
  }
}

}  // namespace hunt
