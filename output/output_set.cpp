#include "output/output_set.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "hunt/errors.h"
#include "output/atomic_file.h"
#include "output/output_dir.h"
#include "output/output_fault.h"
#include "output/staged_dir.h"
#include "output/temp_names.h"

namespace hunt {

void OutputSet::add(AtomicFile& f) {
  Member m;
  m.file = &f;
  m.name = f.name();
  m.temp = f.temp_name();
  members_.push_back(m);
}

void OutputSet::add(StagedDir& d) {
  Member m;
  m.staged = &d;
  m.name = d.name();
  m.temp = d.staging_name();
  m.directory = true;
  members_.push_back(m);
}

void OutputSet::remove(const std::string& name) {
  Member m;
  m.name = name;
  members_.push_back(m);
}

namespace {

// SIGINT, SIGTERM and SIGHUP held back while it lives (delivered after).
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t s;
    sigemptyset(&s);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&s, sig);
    ::pthread_sigmask(SIG_BLOCK, &s, &old_);
  }
  ~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

 private:
  sigset_t old_;
};

}  // namespace

void OutputSet::undo(std::vector<Member>::reverse_iterator from) {
  for (auto it = from; it != members_.rend(); ++it) {
    if (!it->done) continue;
    if (it->exchanged)
      ::renameat2(dir_.fd(), it->temp.c_str(), dir_.fd(), it->name.c_str(), RENAME_EXCHANGE);
    else if (it->file || it->staged)
      ::renameat2(dir_.fd(), it->name.c_str(), dir_.fd(), it->temp.c_str(), RENAME_NOREPLACE);
    else
      ::renameat2(dir_.fd(), it->temp.c_str(), dir_.fd(), it->name.c_str(), RENAME_NOREPLACE);
    it->done = false;
  }
}

void OutputSet::commit() {
  // Every name checked first: a refusal here has moved nothing.
  for (const Member& m : members_) {
    if (m.directory)
      dir_.require_dir_slot(m.name);
    else
      dir_.require_file_slot(m.name);
  }
  for (Member& m : members_)
    if (!m.file && !m.staged && dir_.kind(m.name) == OutputDir::Kind::File) {
      // Where the earlier output waits until the set is in: a hidden name of this process.
      // (A fresh name noted in the manifest: made, then removed, then renamed onto.)
      std::string t;
      const int fd = make_temp_file(dir_, m.name, t);
      ::close(fd);
      ::unlinkat(dir_.fd(), t.c_str(), 0);
      m.temp = t;
    }
  {
    const SignalsHeld held;
    for (auto it = members_.begin(); it != members_.end(); ++it) {
      Member& m = *it;
      const OutputDir::Kind was = dir_.kind(m.name);
      int rc = 0;
      if (m.file || m.staged) {
        m.exchanged = was != OutputDir::Kind::Missing;
        rc = ::renameat2(dir_.fd(), m.temp.c_str(), dir_.fd(), m.name.c_str(),
                         m.exchanged ? RENAME_EXCHANGE : RENAME_NOREPLACE);
      } else if (!m.temp.empty()) {
        // The earlier file waits under the hidden name.
        rc = ::renameat2(dir_.fd(), m.name.c_str(), dir_.fd(), m.temp.c_str(), RENAME_NOREPLACE);
      } else {
        continue;  // nothing there to remove
      }
      const int e = errno;
      if (rc == 0) m.done = true;
      // What came out must be what went in: an earlier file where a file goes, a directory
      // where the frames go (a directory planted since the check is put back, not removed).
      const OutputDir::Kind now = m.exchanged ? dir_.kind(m.temp) : OutputDir::Kind::Missing;
      const bool wrong =
          m.exchanged && now != (m.directory ? OutputDir::Kind::Directory : OutputDir::Kind::File);
      if (rc != 0 || wrong) {
        undo(std::make_reverse_iterator(it + 1));
        if (wrong)
          throw UsageError(dir_.path_of(m.name).string() +
                           ": changed while the outputs were switched; the earlier outputs are "
                           "kept as they were");
        throw_output_fault(dir_.path_of(m.name), "cannot be switched into place", e);
      }
    }
  }
  // All in: what the hidden names hold now is the earlier set.
  for (Member& m : members_) {
    if (m.file) {
      if (m.exchanged) ::unlinkat(dir_.fd(), m.temp.c_str(), 0);
      m.file->switched();
    } else if (m.staged) {
      m.staged->switched();
    } else if (!m.temp.empty()) {
      ::unlinkat(dir_.fd(), m.temp.c_str(), 0);
    }
  }
}

}  // namespace hunt
