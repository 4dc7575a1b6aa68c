// The output folder's own pieces (issue 29): OutputDir refuses links below the folder it holds,
// OutputSet undoes a half-switched set, temporaries carry their process's token, and a SIGTERM
// ends a process whose work reads no stop flag.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "hunt/errors.h"
#include "output/atomic_file.h"
#include "output/interrupts.h"
#include "output/output_dir.h"
#include "output/output_set.h"
#include "output/temp_names.h"
#include "test_helpers.h"

namespace fs = std::filesystem;
using namespace hunt_test;

TEST(OutputDir, ChildrenAreNeverFollowedThroughALink) {
  TempDir d;
  fs::create_directories(d / "o");
  fs::create_directories(d / "elsewhere");
  fs::create_directory_symlink(d / "elsewhere", d / "o/traces");
  spit(d / "victim", "precious");
  fs::create_symlink(d / "victim", d / "o/results.csv");
  const hunt::OutputDir o = hunt::OutputDir::open(d / "o", false);
  EXPECT_EQ(o.kind("traces"), hunt::OutputDir::Kind::Link);
  EXPECT_THROW(o.sub("traces", true), hunt::UsageError);
  EXPECT_THROW(o.read_file("results.csv", "results.csv"), hunt::UsageError);
  EXPECT_THROW(o.open_append("results.csv", "results.csv"), hunt::UsageError);
  EXPECT_THROW(o.truncate_file("results.csv", 0), hunt::UsageError);
  EXPECT_THROW(hunt::AtomicFile(o, "results.csv"), hunt::UsageError);
  EXPECT_THROW(o.sub("..", true), hunt::UsageError);
  EXPECT_EQ(slurp(d / "victim"), "precious");
  EXPECT_TRUE(fs::is_empty(d / "elsewhere"));
  // The folder the user names may itself be a link.
  fs::create_directory_symlink(d / "o", d / "via");
  EXPECT_NO_THROW(hunt::OutputDir::open(d / "via", false));
}

TEST(OutputSet, AFailedStepUndoesTheStepsBefore) {
  TempDir d;
  spit(d / "a.txt", "old a");
  spit(d / "b.txt", "old b");
  const hunt::OutputDir o = hunt::OutputDir::open(d.path(), false);
  hunt::AtomicFile a(o, "a.txt"), b(o, "b.txt"), c(o, "c.txt");
  a.write("new a");
  b.write("new b");
  c.write("new c");
  a.finish();
  b.finish();
  c.finish();
  // The third step cannot happen: its temporary is gone (as a rename that fails would be).
  ASSERT_EQ(::unlink(c.temp_path().c_str()), 0);
  hunt::OutputSet set(o);
  set.add(a);
  set.add(b);
  set.add(c);
  EXPECT_THROW(set.commit(), hunt::UsageError);
  EXPECT_EQ(slurp(d / "a.txt"), "old a");
  EXPECT_EQ(slurp(d / "b.txt"), "old b");
  EXPECT_FALSE(fs::exists(d / "c.txt"));
}

TEST(OutputSet, AllInAndTheEarlierFilesGone) {
  TempDir d;
  spit(d / "a.txt", "old a");
  spit(d / "gone.txt", "old");
  {
    const hunt::OutputDir o = hunt::OutputDir::open(d.path(), false);
    hunt::AtomicFile a(o, "a.txt"), b(o, "b.txt");
    a.write("new a");
    b.write("new b");
    a.finish();
    b.finish();
    hunt::OutputSet set(o);
    set.add(a);
    set.remove("gone.txt");
    set.add(b);
    set.commit();
  }
  EXPECT_EQ(slurp(d / "a.txt"), "new a");
  EXPECT_EQ(slurp(d / "b.txt"), "new b");
  EXPECT_FALSE(fs::exists(d / "gone.txt"));
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(d.path())) n += e.path().filename() != "" ? 1 : 0;
  EXPECT_EQ(n, 2u);  // no temporary left: the earlier a.txt and gone.txt are removed
}

TEST(TempNames, OnlyTheTokensOwnNamesMatch) {
  const std::string t = hunt::temp_token();
  ASSERT_EQ(t.size(), 16u);
  EXPECT_TRUE(hunt::is_temp_of(".trace.csv.tmp.hunt-" + t + "-aB3dE9", t));
  EXPECT_TRUE(hunt::is_temp_of(".frames.staging.hunt-" + t + "-aB3dE9", t));
  EXPECT_FALSE(hunt::is_temp_of(".notes.tmp.999999", t));
  EXPECT_FALSE(hunt::is_temp_of(".thesis.staging.999999", t));
  EXPECT_FALSE(hunt::is_temp_of(".r.tmp.999999", t));
  EXPECT_FALSE(hunt::is_temp_of(".trace.csv.tmp.hunt-" + t + "-aB3d", t));
  EXPECT_FALSE(hunt::is_temp_of(".tmp.hunt-" + t + "-aB3dE9", t));
  EXPECT_FALSE(hunt::is_temp_of(".x.tmp.hunt-0123456789abcdef-aB3dE9", t));
}

namespace {

// A child that holds a StopSignalScope, marks its work polled or not, raises SIGTERM, and
// exits 7 if it lives on.
int term_child(bool polled) {
  const pid_t pid = fork();
  if (pid == 0) {
    hunt::install_cleanup_handlers();
    static hunt::StopFlags flags;
    hunt::StopSignalScope scope(flags);
    hunt::PolledScope watching(polled ? &flags : nullptr);
    ::raise(SIGTERM);
    _exit(flags.abandon.load() ? 7 : 8);
  }
  int st = 0;
  ::waitpid(pid, &st, 0);
  return st;
}

}  // namespace

TEST(StopFlags, SigtermEndsWorkThatReadsNoFlag) {
  const int busy = term_child(false);
  ASSERT_TRUE(WIFSIGNALED(busy)) << busy;
  EXPECT_EQ(WTERMSIG(busy), SIGTERM);
  // Where the flags are read (episodes running), SIGTERM only asks them to stop.
  const int polled = term_child(true);
  ASSERT_TRUE(WIFEXITED(polled));
  EXPECT_EQ(WEXITSTATUS(polled), 7);
}
