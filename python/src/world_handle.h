// A loaded world as the Python module holds it (`hunt.World`): the resolved WorldSpec of the
// file and its overrides, and, for a world with a `randomize:` block, the template its
// episodes are drawn from, so that a seed gives the episode `hunt run --seed` gives. A
// registered strategy's factory receives the episode's world as one (WorldHandle::of).
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hunt/world_loader.h"
#include "hunt/world_spec.h"

namespace hunt::python {

struct WorldHandle {
  std::string path;
  std::vector<std::string> overrides;
  std::shared_ptr<const WorldSpec> base;
  std::optional<WorldTemplate> tmpl;  // set when the world randomizes

  // Throws InputError (the loader's file:line:col message).
  static WorldHandle load(const std::string& path, const std::vector<std::string>& overrides);
  // A world handle around a spec (what a registered strategy's factory receives).
  static WorldHandle of(const WorldSpec& spec);
  // The episode of `seed` (the world's own seed when none): drawn when the world randomizes.
  std::shared_ptr<const WorldSpec> spec_for(std::optional<uint64_t> seed) const;
};

void bind_world(pybind11::module_& m);

}  // namespace hunt::python
