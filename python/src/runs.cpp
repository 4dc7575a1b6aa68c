#include "python/src/runs.h"

#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "engine/episode_parts.h"
#include "engine/run_episode.h"
#include "experiments/batch.h"
#include "hunt/errors.h"
#include "output/byte_budget.h"
#include "output/interrupts.h"
#include "python/src/episode.h"
#include "python/src/summary_dict.h"
#include "python/src/world_handle.h"
#include "recording/run_outputs.h"
#include "strategies/factory.h"

namespace py = pybind11;

namespace hunt::python {

namespace {

// max_bytes as --max-bytes takes it: a whole number of bytes, or text with K, M, G or T.
std::optional<uint64_t> max_bytes_of(const py::object& v) {
  if (v.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::int_>(v) || py::isinstance<py::str>(v)))
    throw py::type_error("max_bytes: a whole number of bytes, or a size such as '50M'");
  const std::string text = py::str(v);
  try {
    return parse_byte_size(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("max_bytes: ") + e.what());
  }
}

py::dict run(const WorldHandle& w, std::optional<uint64_t> seed, py::object team,
             std::optional<std::string> out, bool trace, bool trace_sensors, py::object max_bytes,
             bool reproducible) {
  const std::optional<uint64_t> limit = max_bytes_of(max_bytes);
  if (!out && (limit || trace_sensors))
    throw UsageError(std::string(limit ? "max_bytes" : "trace_sensors") +
                     " bounds or widens the run directory: it needs out=DIR");
  if (trace_sensors && !trace) throw UsageError("trace_sensors needs trace=True");
  EpisodeSetup setup = episode_setup(w, seed, std::move(team));
  if (!out) {  // the bare loop: no recorder beside the episode's own
    std::unique_ptr<Episode> e = setup.make();
    run_interruptibly(*e);
    return summary_dict(e->summary_json(!reproducible));
  }
  // The extra columns of the strategies that run: a Python object's own, else the world's.
  EpisodeColumns columns;
  if (setup.team) {
    columns.team = setup.team->extra_columns();
    columns.evader = make_evader_strategy(*setup.spec)->extra_columns();
  } else {
    columns = episode_columns(*setup.spec);
  }
  RunOutputs outputs(*setup.spec, *out, TraceOptions{trace, trace_sensors}, limit,
                     std::move(columns));
  std::unique_ptr<Episode> e = setup.make();
  parts_of(*e).world.disable_snapshots();  // nobody snapshots it: memory stays flat in long runs
  if (trace_sensors) outputs.trace().set_physics(&parts_of(*e).world);
  e->set_recorder(&outputs.recorder());
  run_interruptibly(*e);
  const std::string summary = e->summary_json(!reproducible);
  outputs.finish(*setup.spec, summary);
  outputs.commit();
  return summary_dict(summary);
}

int batch(const std::string& sweep, const std::string& out, int jobs, bool resume, bool traces,
          std::optional<std::pair<int, int>> shard, py::object max_bytes, bool reproducible,
          bool quiet) {
  BatchOptions o;
  o.sweep = sweep;
  o.out = out;
  if (jobs < 0) throw UsageError("jobs: a number of threads >= 0 (0: all cores)");
  o.jobs = jobs;
  o.resume = resume;
  o.traces = traces;
  if (shard) {
    if (shard->second < 1 || shard->first < 0 || shard->first >= shard->second)
      throw UsageError("shard=(" + std::to_string(shard->first) + ", " +
                       std::to_string(shard->second) + "): need 0 <= i < n");
    o.shard_index = shard->first;
    o.shard_count = shard->second;
  }
  o.max_bytes = max_bytes_of(max_bytes);
  if (o.max_bytes && !o.traces)
    throw UsageError("max_bytes needs traces=True (it bounds the traces)");
  o.reproducible = reproducible;
  o.quiet = quiet;
  o.resume_hint = "call hunt.batch again with resume=True to finish";
  o.existing_hint = "pass resume=True to continue that sweep, or choose another out";
  // Ctrl-C stops the batch as it stops `hunt batch` (output/interrupts.h), for this call only:
  // the interpreter's own handlers are back when it returns.
  StopFlags stop;
  o.stop = &stop;
  const StopSignalScope signals(stop);
  py::gil_scoped_release nogil;  // worker threads take it for Python strategies
  return batch_command(o);
}

}  // namespace

void bind_runs(py::module_& m) {
  m.def("_run", &run, py::arg("world"), py::arg("seed") = py::none(), py::arg("team") = py::none(),
        py::arg("out") = py::none(), py::arg("trace") = true, py::arg("trace_sensors") = false,
        py::arg("max_bytes") = py::none(), py::arg("reproducible") = true);
  m.def("_batch", &batch, py::arg("sweep"), py::arg("out"), py::arg("jobs"), py::arg("resume"),
        py::arg("traces"), py::arg("shard"), py::arg("max_bytes"), py::arg("reproducible"),
        py::arg("quiet"));
  m.def(
      "_sweep_results_dir",
      [](const std::string& sweep) { return sweep_results_dir("out", sweep).string(); },
      py::arg("sweep"), "out/<the sweep's name>: where `hunt batch SWEEP` writes without --out");
}

}  // namespace hunt::python
