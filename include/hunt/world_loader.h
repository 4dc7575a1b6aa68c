// Loads a world file (YAML; docs/worlds.md) into an immutable WorldSpec, applying
// `--set KEY=VALUE` overrides, filling the papers' defaults and rejecting every bad or
// physically impossible input with file:line:column and the key path, including values
// outside the engine's limits (include/hunt/limits.h: what Box2D's float32 holds, bounded work).
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hunt/errors.h"
#include "hunt/strategy_catalog.h"
#include "hunt/world_spec.h"

namespace hunt {

// overrides: "KEY=VALUE" strings as given to --set (VALUE is parsed as YAML).
WorldSpec load_world_file(const std::string& path, const std::vector<std::string>& overrides,
                          const StrategyCatalog& catalog);
// The same from text in memory; `source` names it in error messages.
WorldSpec load_world_text(const std::string& text, const std::string& source,
                          const std::vector<std::string>& overrides,
                          const StrategyCatalog& catalog);

// A world file read and parsed once (its text checked, its `randomize:` block read), from
// which templates with different overrides are made without parsing it again: a sweep's
// grid points. Copies share the parsed tree, which nothing changes. Throws InputError at a
// file that is not YAML or whose randomize block is malformed.
class WorldSource {
 public:
  static WorldSource read_file(const std::string& path);
  // `source` names the text in error messages.
  static WorldSource from_text(const std::string& text, const std::string& source);

 private:
  friend class WorldTemplate;
  struct Tree;
  std::shared_ptr<Tree> tree_;
  std::string source_;
};

// A world file with its overrides applied, read and validated once, from which the world of
// any seed is drawn (its `randomize:` block, and a sweep's). Copies share the read tree;
// draw() may be called from several threads.
class WorldTemplate {
 public:
  // `extra`: a sweep's randomize entries, drawn after the world's own; one with the same key
  // as a world entry replaces it. Throws InputError like load_world_file, and at an entry
  // that cannot apply to this world ([*] over something that is not a list, a jitter whose
  // arity differs from its value's, an overlap with the world's entries) or at an override
  // that a draw would replace.
  static WorldTemplate from_file(const std::string& path, const std::vector<std::string>& overrides,
                                 const StrategyCatalog& catalog,
                                 const std::vector<RandomizeEntry>& extra = {});
  static WorldTemplate from_text(const std::string& text, const std::string& source,
                                 const std::vector<std::string>& overrides,
                                 const StrategyCatalog& catalog,
                                 const std::vector<RandomizeEntry>& extra = {});
  // The same from a parsed file (from_file reads and parses it, then does this).
  static WorldTemplate from_source(const WorldSource& source,
                                   const std::vector<std::string>& overrides,
                                   const StrategyCatalog& catalog,
                                   const std::vector<RandomizeEntry>& extra = {});

  // The world before any draw (its `randomize` is the world file's block).
  const WorldSpec& base() const;
  // What draw() draws, in order: the world's entries not replaced, then the extra ones.
  const std::vector<RandomizeEntry>& entries() const;
  bool randomized() const { return !entries().empty(); }
  // The world of `seed`: every entry drawn after the overrides (a jitter adds to the value
  // there), spec.seed = seed, spec.drawn = the values in entry order, spec.randomize empty.
  // A drawn world that fails validation is an InputError at the responsible entry, naming
  // the seed and the reason.
  WorldSpec draw(uint64_t seed) const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace hunt
