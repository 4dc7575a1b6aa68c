// What the figure tests share: the context that finds the shipped worlds, and a figure by id.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "figures/figure.h"
#include "test_helpers.h"

namespace hunt_test {

inline hunt::figures::Context figure_context() {
  hunt::figures::Context c;
  c.worlds = std::filesystem::path(source_dir()) / "worlds";
  return c;
}

inline const hunt::figures::Figure& figure_by_id(const std::string& id) {
  const hunt::figures::Figure* f = hunt::figures::registry().find(id);
  if (!f) throw std::runtime_error("no figure " + id);
  return *f;
}

}  // namespace hunt_test
