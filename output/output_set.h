// The outputs of one run switched into their folder as one set: either every earlier output is
// replaced, or none is. Each new output is first whole under its hidden name (AtomicFile,
// StagedDir); commit() then checks every name it will replace (a directory planted at
// summary.json, a link at trace.csv: refused, naming it, before anything moves), and switches
// each with renameat2 (RENAME_EXCHANGE where an earlier output is there, so the earlier one
// stays under the hidden name; RENAME_NOREPLACE where none is). If any step fails, the steps
// done are undone in reverse (the same exchanges again), so the folder holds the earlier set
// whole. SIGINT, SIGTERM and SIGHUP wait while the set is switched; only a SIGKILL in those few
// system calls can split it (docs/output-safety.md says what is left then).
#pragma once

#include <string>
#include <vector>

namespace hunt {

class AtomicFile;
class OutputDir;
class StagedDir;

class OutputSet {
 public:
  explicit OutputSet(const OutputDir& dir) : dir_(dir) {}
  // In the order given; put summary.json last.
  void add(AtomicFile& f);
  void add(StagedDir& d);  // switched whole: StagedDir::switchable_whole() must hold
  // An earlier output this set has no new one of (a trace a --no-trace run does not write).
  void remove(const std::string& name);
  // Throws UsageError / OutputFaultError, the folder as it was before.
  void commit();

 private:
  struct Member {
    AtomicFile* file = nullptr;
    StagedDir* staged = nullptr;
    std::string name, temp;  // for a removal, temp is where the earlier one waits
    bool directory = false;
    bool exchanged = false, done = false;
  };
  void undo(std::vector<Member>::reverse_iterator from);
  const OutputDir& dir_;
  std::vector<Member> members_;
};

}  // namespace hunt
