// The figure registry of `hunt figures`: each reproduced paper figure is an id, a caption and
// a function producing a DrawList (written as ID.png through the GL backend and ID.svg through
// the SVG backend). One file per paper (bcsla_figures.cpp, lilcs_figures.cpp,
// ddr_figures.cpp), one function per figure; a paper's add_*() registers its figures in
// paper order. Only figures that are really drawn are registered.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/world_spec.h"
#include "render/draw_list.h"

namespace hunt::figures {

struct Context {
  std::filesystem::path worlds;   // the shipped worlds/ directory
  std::filesystem::path sweeps;   // the shipped sweeps/ directory (bcsla-fig7a/b)
  std::filesystem::path results;  // where sweep results live: RESULTS/<sweep file stem>/
  int jobs = 0;                   // threads for a sweep that must be run (0: all cores)
  bool quiet = false;             // no batch progress on stderr
};

// A figure could not be made because the user interrupted the sweep it needs (exit 130).
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Figure {
  std::string id;       // e.g. "bcsla-fig3"
  std::string caption;  // one sentence or two, shown in index.html and by --list
  std::function<render::DrawList(const Context&)> make;
  std::vector<std::string> sweeps = {};  // stems of the shipped sweeps it plots (checked first)
};

class Registry {
 public:
  void add(Figure f) { figures_.push_back(std::move(f)); }
  const std::vector<Figure>& all() const { return figures_; }
  const Figure* find(const std::string& id) const {
    for (const auto& f : figures_)
      if (f.id == id) return &f;
    return nullptr;
  }

 private:
  std::vector<Figure> figures_;
};

// Every implemented figure: seed 000 (bcsla-*), seed 001 (lilcs-*), seed 002 (ddr-*).
const Registry& registry();

void add_bcsla_figures(Registry& r);
void add_lilcs_figures(Registry& r);
void add_ddr_figures(Registry& r);

// A shipped world by file name (e.g. "bcsla_sim2_env1.yaml"), loaded with the strategy
// catalog. Throws hunt::InputError / std::runtime_error.
WorldSpec load_shipped_world(const Context& ctx, const std::string& file);

// The aggregate.csv of a shipped sweep (sweeps/STEM.yaml) in ctx.results/STEM/. Episodes
// missing there are run first (`hunt batch --resume`: a complete result costs nothing, an
// interrupted one continues). Throws Interrupted on Ctrl-C, InputError / UsageError for a
// bad sweep or a results directory written by another sweep.
std::filesystem::path sweep_aggregate(const Context& ctx, const std::string& stem);

}  // namespace hunt::figures
