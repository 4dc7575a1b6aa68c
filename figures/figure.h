// The figure registry of `hunt figures`: each reproduced paper figure is an id, a caption and
// a function producing a DrawList (written as ID.png through the GL backend and ID.svg through
// the SVG backend). One file per paper (bcsla_figures.cpp, lilcs_figures.cpp,
// ddr_figures.cpp), one function per figure; a paper's add_*() registers its figures in
// paper order. Only figures that are really drawn are registered.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hunt/world_spec.h"
#include "render/draw_list.h"

namespace hunt {
struct StopFlags;
}

namespace hunt::figures {

struct Context {
  std::filesystem::path worlds;  // the shipped worlds/ directory
  std::filesystem::path sweeps;  // the shipped sweeps/ directory (bcsla-fig7a/b)
  std::filesystem::path
      results;         // where sweep results live: RESULTS/<sweep name>/ (experiments/batch.h)
  int jobs = 0;        // threads for a sweep that must be run (0: all cores)
  bool quiet = false;  // no batch progress on stderr
  // What the caller's signals asked of a sweep being run (output/interrupts.h); null: nothing.
  StopFlags* stop = nullptr;
};

// A figure could not be made because the user interrupted the sweep it needs (exit 130).
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The context figures were last made with (Figure::make records it), or, before any was
// made, the default one: the worlds found as `hunt figures` finds them ($HUNT_WORLDS,
// ./worlds, a worlds/ directory above the binary).
Context caption_context();

// A figure's caption: fixed text, or a fixed head ("LILCS paper, Fig. 4(a): ") followed by text
// written from the shipped runs the figure draws, so that every step number and every claim
// about what happens is the run's and cannot go stale when the engine changes. The written
// part is made from caption_context(): `hunt figures` makes its figures before it writes
// index.html, so the captions there describe the very runs drawn; `--list` (nothing made)
// uses the default worlds. When the run cannot be made the head says so instead.
class Caption {
 public:
  using Writer = std::function<std::string(const Context&)>;
  Caption(const char* text) : head_(text) {}
  Caption(std::string text) : head_(std::move(text)) {}
  Caption(std::string head, Writer body) : head_(std::move(head)), body_(std::move(body)) {}

  std::string text(const Context& ctx) const;
  operator std::string() const { return text(caption_context()); }
  bool written_from_runs() const { return static_cast<bool>(body_); }
  const std::string& head() const { return head_; }

 private:
  std::string head_;
  Writer body_;
};

std::ostream& operator<<(std::ostream& os, const Caption& c);

struct Figure {
  std::string id;   // e.g. "bcsla-fig3"
  Caption caption;  // one sentence or a few, shown in index.html and by --list
  std::function<render::DrawList(const Context&)> make;
  std::vector<std::string> sweeps = {};  // stems of the shipped sweeps it plots (checked first)
};

class Registry {
 public:
  // Registers f; its make() records the context it is called with (caption_context()).
  void add(Figure f);
  const std::vector<Figure>& all() const { return figures_; }
  const Figure* find(const std::string& id) const {
    for (const auto& f : figures_)
      if (f.id == id) return &f;
    return nullptr;
  }

 private:
  std::vector<Figure> figures_;
};

// Every implemented figure: bcsla (bcsla-*), lilcs (lilcs-*), ddr (ddr-*).
const Registry& registry();

void add_bcsla_figures(Registry& r);
void add_lilcs_figures(Registry& r);
void add_ddr_figures(Registry& r);

// A shipped world by file name (e.g. "bcsla_sim2_env1.yaml"), loaded with the strategy
// catalog. Throws hunt::InputError / std::runtime_error.
WorldSpec load_shipped_world(const Context& ctx, const std::string& file);

// The aggregate.csv of a shipped sweep (sweeps/STEM.yaml) in ctx.results/<its name>/
// (sweep_results_dir). Episodes missing there are run first (`hunt batch --resume`: a complete
// result costs nothing, an interrupted one continues), saying so on stderr
// (missing_results_note). Throws Interrupted on Ctrl-C, InputError / UsageError for a
// bad sweep or a results directory written by another sweep.
std::filesystem::path sweep_aggregate(const Context& ctx, const std::string& stem);
// What sweep_aggregate would run for sweeps/STEM.yaml, as one sentence ("" when its results
// are complete): no results.csv in the sweep's folder (and a folder named STEM that has one),
// or how many episodes one lacks.
std::string missing_results_note(const Context& ctx, const std::string& stem);

}  // namespace hunt::figures
