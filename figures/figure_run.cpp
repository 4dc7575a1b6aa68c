#include "figures/figure_run.h"

#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "render/frames_recorder.h"
#include "hunt/errors.h"
#include "hunt/world_loader.h"
#include "strategies/catalog.h"

namespace hunt::figures {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Keeps step 0, every `every`-th step and always the latest step (held back until the next
// record shows whether it is the last).
class CaptureRecorder final : public Recorder {
 public:
  CaptureRecorder(FigureRun& run, size_t team_columns, int every)
      : team_columns_(team_columns), run_(run), every_(every) {}

  void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) override {
    if (pending_ && (pending_->frame.step % every_ == 0))
      run_.steps.push_back(std::move(*pending_));
    FigureStep s;
    s.frame = scene_frame_from_state(spec, state, tick);
    const size_t nt = team_columns_, ne = run_.columns.size() - nt;
    const size_t n = spec.robots.size();
    s.extra.assign(n + 1, std::vector<double>(nt + ne, kNaN));
    for (size_t i = 0; i < n; ++i) {
      const AgentDecision* d = i < tick.robot.size() ? tick.robot[i] : nullptr;
      if (d)
        for (size_t c = 0; c < nt && c < d->extra.size(); ++c) s.extra[i][c] = d->extra[c];
    }
    if (tick.evader)
      for (size_t c = 0; c < ne && c < tick.evader->extra.size(); ++c)
        s.extra[n][nt + c] = tick.evader->extra[c];
    pending_ = std::move(s);
  }

  void finish() {
    if (pending_) run_.steps.push_back(std::move(*pending_));
    pending_.reset();
  }

 private:
  size_t team_columns_;  // run_.columns: the team's first, then the evader's
  FigureRun& run_;
  int every_;
  std::optional<FigureStep> pending_;
};

}  // namespace

namespace {

// A world a figure cannot plot is the --worlds folder's fault (a file of that name that is not
// the shipped world): bad input, named by its file.
[[noreturn]] void not_the_figure_world(const WorldSpec& spec, const std::string& problem) {
  throw UsageError((spec.source.empty() ? "world '" + spec.name + "'" : spec.source) +
                   ": not the world this figure plots (" + problem +
                   "); --worlds names a folder of the shipped worlds");
}

}  // namespace

int FigureRun::column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  not_the_figure_world(spec, "its strategies '" + spec.team.name + "' and '" +
                                 spec.evader_strategy.name + "' write no trace column '" + name +
                                 "'");
}

std::vector<Vec2> FigureRun::series(const std::string& name, int agent) const {
  const int c = column(name);
  if (agent < 0 || static_cast<size_t>(agent) > spec.robots.size())
    not_the_figure_world(spec, "it has no agent " + std::to_string(agent) + ", " +
                                   std::to_string(spec.robots.size()) + " robots and the evader");
  std::vector<Vec2> out;
  out.reserve(steps.size());
  for (const auto& s : steps) out.emplace_back(s.frame.time, s.extra.at(agent)[c]);
  return out;
}

const FigureStep& FigureRun::at_step(int step) const {
  if (steps.empty()) not_the_figure_world(spec, "its run recorded no step");
  for (const auto& s : steps)
    if (s.frame.step >= step) return s;
  return steps.back();
}

FigureRun run_for_figure(const WorldSpec& spec, int every) {
  FigureRun run;
  run.spec = spec;
  const EpisodeColumns cols = episode_columns(spec);
  run.columns = cols.team;
  run.columns.insert(run.columns.end(), cols.evader.begin(), cols.evader.end());
  CaptureRecorder rec(run, cols.team.size(), std::max(1, every));
  run.result = run_episode(run.spec, &rec);
  rec.finish();
  if (!run.steps.empty()) run.steps.back().frame.outcome = run.result.outcome;
  return run;
}

const FigureRun& shipped_run(const Context& ctx, const std::string& file,
                             const std::vector<std::string>& overrides, int every) {
  static std::mutex mu;
  static std::map<std::string, std::unique_ptr<FigureRun>> cache;
  std::string key = (ctx.worlds / file).string() + "|" + std::to_string(every);
  for (const auto& o : overrides) key += "|" + o;
  std::lock_guard<std::mutex> lock(mu);
  auto& slot = cache[key];
  if (!slot) {
    const WorldSpec spec =
        load_world_file((ctx.worlds / file).string(), overrides, strategy_catalog());
    slot = std::make_unique<FigureRun>(run_for_figure(spec, every));
  }
  return *slot;
}

}  // namespace hunt::figures
