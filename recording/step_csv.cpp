#include "recording/step_csv.h"

#include "hunt/errors.h"
#include "output/regular_file.h"
#include "recording/trace_budget.h"
#include "recording/trace_reader.h"

namespace hunt {

StepCsvWriter::StepCsvWriter(const OutputDir& dir, std::string name, std::string header,
                             std::string what, ByteBudget* budget)
    : dir_(dir),
      name_(std::move(name)),
      path_(dir.path_of(name_)),
      header_(std::move(header)),
      what_(std::move(what)),
      budget_(budget) {
  dir.require_file_slot(name_);
}

void StepCsvWriter::append(const std::string& rows) {
  if (!file_) {
    file_ = std::make_unique<AtomicFile>(dir_, name_);
    const std::string header = header_ + "\n";
    if (budget_) budget_->take(header.size(), path_.string());
    file_->write(header);
  }
  if (file_->bytes() + rows.size() > kMaxTraceBytes)
    throw UsageError(path_.string() + ": " + what_ + " reached the limit of " +
                     std::to_string(kMaxTraceBytes) + " bytes; the run was stopped");
  if (budget_) budget_->take(rows.size(), path_.string());
  file_->write(rows);
}

void StepCsvWriter::finish() {
  if (file_) file_->finish();
}

void StepCsvWriter::commit() {
  if (file_) {
    file_->commit();
    return;
  }
  dir_.remove_file(name_, "the earlier run's " + name_ + " (this run has no rows for it)");
}

void StepCsvWriter::add_to(OutputSet& set) {
  if (file_)
    set.add(*file_);
  else
    set.remove(name_);
}

bool open_step_csv(const std::string& path, const std::string& header, const std::string& kind,
                   std::ifstream& in) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return false;
  // A FIFO or device planted in its place would block the open or never end: refused first.
  if (auto p = regular_file_problem(path, kMaxReadBackBytes); p && p->rfind("cannot", 0) != 0)
    throw TraceError(path + ": " + *p + ", not a " + kind);
  in.open(path);
  std::string first;
  if (!in || !std::getline(in, first))
    throw TraceError(path + ": cannot read it (a run's " + kind + ")");
  if (!first.empty() && first.back() == '\r') first.pop_back();
  if (first != header)
    throw TraceError(path + ":1: not a " + kind + " header (expected " + header + ")");
  return true;
}

}  // namespace hunt
