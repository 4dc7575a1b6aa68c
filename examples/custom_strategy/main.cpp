// ./custom WORLD OUTDIR: runs WORLD with the team strategy "chase", writing OUTDIR/summary.json,
// trace.csv and world.yaml as `hunt run --out OUTDIR` does.
// ./custom --sweep SWEEP OUTDIR: runs the sweep as `hunt batch SWEEP --resume --out OUTDIR` does
// (chase is known to it) and prints, per grid point, its runs, captures and median capture step.
#include <algorithm>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <hunt/hunt.h>
#include <hunt/sweep.h>

#include "chase.h"

namespace {

int run_world(const std::string& world, const std::string& out) {
  // The world file may name `team: {strategy: chase}` itself; the override makes any world do
  // (the parameters of the strategy it replaces are left out, with a note on stderr).
  const hunt::WorldSpec spec = hunt::load_world(world, {"team.strategy=chase"});
  hunt::write_run(spec, out, /*with_timing=*/true);
  std::cout << out << "/summary.json\n";
  return 0;
}

int run_sweep(const std::string& sweep, const std::string& out) {
  hunt::SweepOptions options;
  options.out = out;
  options.resume = true;  // a second call finishes an interrupted sweep
  if (!hunt::run_sweep(sweep, options).complete) return 130;
  const hunt::ResultsTable results = hunt::read_sweep_results(out);
  std::map<size_t, std::vector<double>> captured_at;  // grid point → capture steps
  std::map<size_t, int> runs;
  std::map<size_t, std::string> label;
  for (const auto& e : results.episodes) {
    ++runs[e.point];
    if (e.outcome == "captured") captured_at[e.point].push_back(e.steps);
    std::string l;
    for (size_t k = 0; k < e.keys.size(); ++k)
      l += (k ? ", " : "") + results.key_names[k] + "=" + e.keys[k];
    label[e.point] = l;
  }
  for (const auto& [point, n] : runs) {
    std::vector<double>& steps = captured_at[point];
    std::sort(steps.begin(), steps.end());
    std::cout << label[point] << ": " << steps.size() << " of " << n << " captured";
    if (!steps.empty()) std::cout << ", median step " << steps[steps.size() / 2];
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    register_chase();
    if (args.size() == 3 && args[0] == "--sweep") return run_sweep(args[1], args[2]);
    if (args.size() == 2) return run_world(args[0], args[1]);
    std::cerr << "usage: custom WORLD OUTDIR | custom --sweep SWEEP OUTDIR\n";
    return 2;
  } catch (const hunt::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const hunt::UsageError& e) {
    std::cerr << "custom: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "custom: " << e.what() << "\n";
    return 1;
  }
}
