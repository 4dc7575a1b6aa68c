// `hunt view DIR`: DIR/view.html, a page to debug a run (or browse a batch) in a browser. See
// viewer/view_page.h and docs/viewer.md.
#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>

#include "output/atomic_file.h"
#include "apps/commands.h"
#include "render/frames_recorder.h"
#include "render/text.h"
#include "output/output_lock.h"
#include "output/output_dir.h"
#include "viewer/view_batch.h"
#include "viewer/view_page.h"
#include "hunt/world_loader.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {

// A page's size as a reader takes it in: bytes, kB or MB (a 40 kB batch page is not "0.0 MB").
std::string size_text(size_t bytes) {
  char buf[32];
  if (bytes < 1000)
    std::snprintf(buf, sizeof buf, "%zu bytes", bytes);
  else if (bytes < 1000000)
    std::snprintf(buf, sizeof buf, "%.0f kB", bytes / 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.1f MB", bytes / 1e6);
  return buf;
}

// Every overlay a saved run can redraw (circles, a run's shapes.csv, and the fan, its fan.csv,
// are left out of the page of a run without one).
const char* const kReplayable = "trails,leader,ideal,sensors,circles,fan,rod";

ViewSettings view_settings(const ViewOptions& o) {
  ViewSettings s;
  std::tie(s.width, s.height) = parse_size(o.size);
  if (o.every < 0)
    throw UsageError("--every " + std::to_string(o.every) +
                     ": must be at least 1 (or 0: automatic)");
  s.every = o.every;
  try {
    if (o.overlay.empty()) {
      s.overlays = render::parse_overlays(kReplayable);
      s.shown_auto = true;
    } else {
      s.overlays = render::parse_overlays(o.overlay);
      s.shown = s.overlays;
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--overlay: ") + e.what());
  }
  return s;
}

}  // namespace

int view_command(const ViewOptions& o, std::ostream& out, std::ostream& err) {
  const fs::path dir(o.dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw UsageError(
        o.dir +
        ": no such directory (expected the output directory of `hunt run` or `hunt batch`)");
  const bool batch =
      fs::is_regular_file(dir / "results.csv") || fs::is_regular_file(dir / "aggregate.csv");
  if (!batch && !fs::is_regular_file(dir / "trace.csv"))
    throw UsageError(o.dir +
                     ": neither a run directory (trace.csv, from `hunt run`) nor a batch directory "
                     "(results.csv and aggregate.csv, from `hunt batch`)");
  const ViewSettings settings = view_settings(o);
  render::default_font();  // the plots' text is measured with it: a missing font is exit 2 before
                           // any work
  const fs::path page = o.out.empty() ? dir / "view.html" : fs::path(o.out);
  // Every folder is held by its descriptor (output/output_dir.h): a link planted at a file or
  // folder hunt reads or writes there is refused, naming it, before anything is written.
  OutputDir in = OutputDir::open(dir, false);
  for (const char* name :
       {"trace.csv", "shapes.csv", "fan.csv", "world.yaml", "summary.json", "frames", "results.csv",
        "aggregate.csv", "sweep.json", "traces", "view.html"})
    in.refuse_link(name);
  fs::path page_dir = page.parent_path();
  if (page_dir.empty()) page_dir = ".";
  OutputDir page_out = OutputDir::open(page_dir, false);
  const std::string page_name = page.filename().string();
  if (page_name.empty() || page_name == "." || page_name == "..")
    throw UsageError(page.string() + ": --out names the page's file, not a directory");
  page_out.require_file_slot(page_name);
  // The folders written into are locked as a writer (a run or batch still writing there is
  // refused): the page's, and for a batch DIR itself, where the episodes' pages go. DIR, when
  // only read, is locked as a reader.
  const bool writes_dir = batch && !o.no_episodes;
  const OutputLock page_lock = OutputLock::acquire(page_out);
  page_out.attach(page_lock);
  const bool apart = !page_out.same_as(in);
  std::optional<OutputLock> dir_lock;
  if (apart) {
    dir_lock.emplace(
        OutputLock::acquire(in, writes_dir ? OutputLock::Mode::Write : OutputLock::Mode::Read));
    if (writes_dir) in.attach(*dir_lock);
  }
  const OutputDir& episodes_root = apart ? in : page_out;

  if (!batch) {
    const RunDir run = load_run_dir(dir);
    if (!o.quiet)
      for (const auto& n : run.notes) err << "hunt: warning: " << n << "\n";
    RunPageStats st;
    const std::string html = run_page_html(run, settings, &st);
    write_file_atomic(page_out, page_name, html);
    if (!o.quiet)
      out << "hunt: " << page.string() << " (" << st.kept << " of " << st.steps << " steps"
          << (st.every > 1 ? ", every " + std::to_string(st.every) + "th" : std::string()) << ", "
          << size_text(st.bytes) << ")\n";
    return 0;
  }

  // A batch: its page, and the pages of the episodes whose traces it kept.
  BatchPageStats bs;
  const std::string html = batch_page_html(dir, &bs);
  int made = 0, failed = 0;
  if (!o.no_episodes) {
    const std::vector<BatchEpisode> eps = batch_episodes(dir);
    // A world file named relative to where the batch ran: tried as named, then from the batch
    // directory and the directories above it.
    std::vector<fs::path> search;
    for (fs::path p = fs::absolute(dir).lexically_normal(); !p.empty(); p = p.parent_path()) {
      search.push_back(p);
      if (p == p.root_path() || search.size() > 6) break;
    }
    // Each episode's folder opened below DIR without following a link: a link planted at
    // traces/p0_s1 is refused before any page is written.
    std::optional<OutputDir> traces;
    std::vector<OutputDir> ep_dirs;
    if (!eps.empty()) traces.emplace(episodes_root.sub("traces", false));
    for (const auto& e : eps) ep_dirs.push_back(traces->sub(e.dir.filename().string(), false));
    bool noted = false;
    for (size_t i = 0; i < eps.size(); ++i) {
      const BatchEpisode& e = eps[i];
      try {
        const RunDir run = load_run_dir(e.dir, e.sets, e.seed, search);
        if (!run.notes.empty() && !noted && !o.quiet) {
          err << "hunt: note: the episodes' directories have no world.yaml; each is drawn with the "
                 "world "
                 "summary.json names and its grid point's keys (the sweep's own `set:` is not "
                 "known), e.g. "
              << run.notes.front() << "\n";
          noted = true;
        }
        ViewSettings es = settings;
        RunPageStats st;
        write_file_atomic(ep_dirs[i], "view.html", run_page_html(run, es, &st));
        ++made;
        if (!o.quiet)
          err << "hunt: " << (e.dir / "view.html").string() << " (" << size_text(st.bytes) << ")\n";
      } catch (const std::exception& ex) {
        ++failed;
        err << "hunt: warning: no page for " << e.dir.string() << ": " << ex.what() << "\n";
      }
    }
  }
  write_file_atomic(page_out, page_name, html);
  if (!o.quiet) {
    out << "hunt: " << page.string() << " (" << bs.points << " grid points, "
        << size_text(html.size()) << ")";
    if (made || failed)
      out << "; " << made << " episode pages"
          << (failed ? ", " + std::to_string(failed) + " failed" : "");
    out << "\n";
  }
  return 0;
}

}  // namespace hunt
