// The per-step side files of a run beside trace.csv (shapes.csv, fan.csv): CSV whose header
// goes with the first row, so the file exists only when some step had one; every row charged
// to the command's budget and held to a trace's cap (recording/trace_budget.h); written whole
// and renamed into place with the run's other files, and a run without a row takes an earlier
// run's file away (it would describe another episode). Read back checked: a FIFO or a device in
// its place, an unreadable file or another header is a TraceError naming it.
#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "output/atomic_file.h"
#include "output/byte_budget.h"

namespace hunt {

class StepCsvWriter {
 public:
  // `header` without its line end; `what` names the rows in the cap's message ("the shapes").
  StepCsvWriter(std::filesystem::path file, std::string header, std::string what,
                ByteBudget* budget);
  // Appends whole lines, making the temporary file (with its header) at the first.
  void append(const std::string& rows);
  void finish();
  void commit();

 private:
  std::filesystem::path path_;
  std::string header_, what_;
  ByteBudget* budget_;
  std::unique_ptr<AtomicFile> file_;
};

// Opens `path` (a run's `kind`, e.g. "shapes.csv") into `in` past its header: false when there
// is no such file. Throws TraceError as above.
bool open_step_csv(const std::string& path, const std::string& header, const std::string& kind,
                   std::ifstream& in);

}  // namespace hunt
