// Issue 29's output-folder items beside the planted links: a run's outputs switched as one set
// (a failure leaves the earlier set whole), temporaries removed only when a dead writer's
// manifest proves them hunt's, readers locked out of a folder a writer holds (and writers out
// of one a reader holds), faults named as what they are (a full disk, no inodes, a failing or
// lying ffmpeg) and odd things at output names refused with exit 2, never "internal error".
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "apps/hostile_files/hostile_files_helpers.h"
#include "apps/output_safety/output_safety_helpers.h"
#include "output/output_lock.h"

namespace fs = std::filesystem;
using namespace hunt_test;
using ::testing::HasSubstr;
using ::testing::Not;

// --- outputs switched as a set ----------------------------------------------------------------

TEST(OutputSet, ADirectoryAtSummaryOrWorldKeepsTheEarlierSetWhole) {
  for (const char* name : {"summary.json", "world.yaml"}) {
    TempDir d;
    const fs::path out = d / "run";
    earlier_run(out);
    fs::remove(out / name);
    fs::create_directories(out / name / "inside");
    const auto before = snapshot(out);
    const Proc p =
        guarded("run " + kArena + " --out " + q(out) + " --seed 2 --set max_steps=300 -q");
    EXPECT_EQ(p.status, 2) << name << ": " << p.out;
    EXPECT_THAT(p.out, HasSubstr((out / name).string() + ": is a directory")) << name;
    EXPECT_THAT(p.out, Not(HasSubstr("internal error")));
    EXPECT_EQ(snapshot(out), before) << name;  // the earlier trace.csv is still there
    EXPECT_TRUE(temporaries(out).empty()) << name;
  }
}

TEST(OutputSet, ADirectoryAtTraceCsvIsRefusedBeforeTheRun) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out);
  fs::remove(out / "trace.csv");
  fs::create_directories(out / "trace.csv");
  const auto before = snapshot(out);
  const Proc p = guarded("run " + kArena + " --out " + q(out) + " --seed 2 --set max_steps=300 -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((out / "trace.csv").string() + ": is a directory"));
  EXPECT_EQ(snapshot(out), before);
}

TEST(OutputSet, AFileAtFramesIsRefusedForRunAndRender) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out);
  spit(out / "frames", "not a folder");
  const auto before = snapshot(out);
  Proc p = guarded("run " + kArena + " --out " + q(out) + " --set max_steps=20 -q --frames");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((out / "frames").string() + ": is a file"));
  EXPECT_EQ(snapshot(out), before);
  p = guarded("render " + q(out) + " --every 100 -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((out / "frames").string() + ": is a file"));
  EXPECT_EQ(snapshot(out), before);
}

TEST(OutputSet, ViewOutAnExistingDirectoryIsRefused) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out);
  fs::create_directories(d / "page");
  const Proc p = guarded("view " + q(out) + " --out " + q(d / "page") + " -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "page").string()));
  EXPECT_THAT(p.out, Not(HasSubstr("internal error")));
  EXPECT_TRUE(fs::is_empty(d / "page"));
}

// --- temporaries that cannot be mistaken ------------------------------------------------------

TEST(Temporaries, NamesThatLookLikeOldTemporariesAreTheUsers) {
  TempDir d;
  spit(d / "s.yaml", small_sweep());
  const fs::path o = d / "o";
  fs::create_directories(o / "sub/.thesis.staging.999999");
  spit(o / ".notes.tmp.999999", "notes");
  spit(o / "sub/.thesis.staging.999999/ch1.tex", "chapter");
  // A run of a world legally named .r.tmp.999999, into o/.r.tmp.999999.
  ASSERT_EQ(run_hunt("run " + kArena + " --set 'name=.r.tmp.999999' --set max_steps=20 -q --out " +
                     q(o / ".r.tmp.999999"))
                .status,
            0);
  const auto before = snapshot(o);
  ASSERT_EQ(run_hunt("batch " + (d / "s.yaml").string() + " --quiet --traces --out " + q(o)).status,
            0);
  ASSERT_EQ(run_hunt("run " + kArena + " --set max_steps=20 -q --out " + q(o)).status, 0);
  ASSERT_EQ(run_hunt("view " + q(o) + " -q").status, 0);
  for (const auto& [name, content] : before)
    EXPECT_EQ(slurp(o / name), content) << name << " was removed or changed";
}

TEST(Temporaries, AHuntLikeNameWithoutAManifestIsKept) {
  TempDir d;
  const fs::path out = d / "run";
  fs::create_directories(out);
  // Today's form and the old form with a pid that is gone: neither proves it is hunt's.
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  wait_status(dead);
  const std::string forged = ".trace.csv.tmp.hunt-0123456789abcdef-abcdef";
  const std::string old_form = ".trace.csv.tmp." + std::to_string(dead) + ".abcdef";
  spit(out / forged, "not proven ours");
  spit(out / old_form, "not proven ours either");
  ASSERT_EQ(run_hunt("run " + kArena + " --set max_steps=20 -q --out " + q(out)).status, 0);
  EXPECT_EQ(slurp(out / forged), "not proven ours");
  EXPECT_EQ(slurp(out / old_form), "not proven ours either");
}

TEST(Temporaries, ADeadWritersManifestRemovesExactlyItsTemporaries) {
  TempDir d;
  const fs::path o = d / "o";
  fs::create_directories(o / "traces/p0_s1");
  fs::create_directories(o / "unlisted");
  const std::string token = "00112233445566ff";
  const std::string mine = ".trace.csv.tmp.hunt-" + token + "-Ab3dEf";
  const std::string other = ".trace.csv.tmp.hunt-ffeeddccbbaa9988-Ab3dEf";
  for (const char* dir : {"", "traces/p0_s1", "unlisted"}) {
    spit(o / dir / mine, "x");
    spit(o / dir / other, "x");
  }
  fs::create_directories(o / (".frames.staging.hunt-" + token + "-zzzzzz") / "inner");
  spit(o / (".frames.staging.hunt-" + token + "-zzzzzz") / "inner/frame_000000.png", "x");
  // What a writer killed with SIGKILL leaves: its lock file, naming its token and its folders.
  spit(o / hunt::OutputLock::kFileName, "token " + token + "\ndir .\ndir traces/p0_s1\n");
  const hunt::OutputLock lock = hunt::OutputLock::acquire(o.string());
  EXPECT_EQ(lock.stale_removed(), 3);
  EXPECT_FALSE(fs::exists(o / mine));
  EXPECT_FALSE(fs::exists(o / "traces/p0_s1" / mine));
  EXPECT_FALSE(fs::exists(o / (".frames.staging.hunt-" + token + "-zzzzzz")));
  EXPECT_TRUE(fs::exists(o / "unlisted" / mine));  // not named: no search of the tree
  for (const char* dir : {"", "traces/p0_s1", "unlisted"}) EXPECT_TRUE(fs::exists(o / dir / other));
}

TEST(Temporaries, AManifestNeverSendsTheCleanUpThroughALink) {
  TempDir d;
  const fs::path o = d / "o";
  fs::create_directories(o);
  fs::create_directories(d / "elsewhere");
  const std::string token = "00112233445566ff";
  const std::string name = ".x.tmp.hunt-" + token + "-Ab3dEf";
  spit(d / "elsewhere" / name, "x");
  fs::create_directory_symlink(d / "elsewhere", o / "traces");
  spit(o / hunt::OutputLock::kFileName, "token " + token + "\ndir traces\ndir ../elsewhere\n");
  const hunt::OutputLock lock = hunt::OutputLock::acquire(o.string());
  EXPECT_EQ(lock.stale_removed(), 0);
  EXPECT_TRUE(fs::exists(d / "elsewhere" / name));
}

// --- locks for readers ------------------------------------------------------------------------

TEST(ReaderLocks, ViewAndRenderElsewhereRefuseAFolderAWriterHolds) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_rendered_run(out);
  const hunt::OutputLock writer = hunt::OutputLock::acquire(out.string());
  Proc p = guarded("view " + q(out) + " --out " + q(d / "page.html") + " -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr(out.string() + ": another hunt command is writing"));
  EXPECT_FALSE(fs::exists(d / "page.html"));
  p = guarded("render " + q(out) + " --every 100 --out " + q(d / "f") + " -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr(out.string() + ": another hunt command is writing"));
  EXPECT_FALSE(fs::exists(d / "f"));
}

TEST(ReaderLocks, ReadersShareAndAWriterWaitsForThem) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out);
  {
    const hunt::OutputLock reader =
        hunt::OutputLock::acquire(out.string(), hunt::OutputLock::Mode::Read);
    // Another reader beside it: fine.
    EXPECT_EQ(guarded("view " + q(out) + " --out " + q(d / "page.html") + " -q").status, 0);
    // A writer: refused, naming the reader.
    const Proc p = guarded("run " + kArena + " --out " + q(out) + " --set max_steps=20 -q");
    EXPECT_EQ(p.status, 2) << p.out;
    EXPECT_THAT(p.out, HasSubstr(out.string() + ": another hunt command is reading"));
  }
  EXPECT_EQ(guarded("run " + kArena + " --out " + q(out) + " --set max_steps=20 -q").status, 0);
  EXPECT_FALSE(fs::exists(out / hunt::OutputLock::kFileName));
}

// --- faults named as what they are ------------------------------------------------------------

TEST(OutputFaults, FfmpegThatWritesNothingOrFailsKeepsTheEarlierSet) {
  for (const std::string& script :
       {std::string("exit 0\n"), std::string("for a; do last=$a; done\nrm -f \"$last\"\nexit 0\n"),
        std::string("echo 'ffmpeg: simulated failure' >&2\nexit 1\n")}) {
    TempDir d;
    const fs::path out = d / "run";
    earlier_rendered_run(out);
    const auto before = snapshot(out);
    const fs::path bin = fake_ffmpeg(d, script);
    const Proc p = run_command(
        "PATH=" + bin.string() + ":$PATH timeout 120 " + HUNT_EXE + " run " + kArena + " --out " +
        q(out) + " --seed 2 --set max_steps=300 -q --frames --every 100 --video 2>&1");
    EXPECT_EQ(p.status, 2) << script << p.out;
    EXPECT_THAT(p.out, HasSubstr("ffmpeg")) << script;
    EXPECT_THAT(p.out, HasSubstr("the earlier outputs are kept")) << script;
    EXPECT_THAT(p.out, Not(HasSubstr("internal error"))) << script;
    EXPECT_EQ(snapshot(out), before) << script;
    EXPECT_FALSE(fs::exists(out / "frames.mp4")) << script;
    EXPECT_TRUE(temporaries(out).empty()) << script;
  }
}

namespace {

// A small tmpfs at DIR (root only; the test is skipped elsewhere, saying so).
struct SmallDisk {
  fs::path dir;
  bool mounted = false;
  SmallDisk(const fs::path& d, const std::string& options) : dir(d) {
    fs::create_directories(dir);
    mounted = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted) ::umount2(dir.c_str(), MNT_DETACH);
  }
};

}  // namespace

TEST(OutputFaults, DiskFullWhileABatchWritesIsNamed) {
  TempDir d;
  SmallDisk disk(d / "disk", "size=64k");
  if (!disk.mounted) GTEST_SKIP() << "cannot mount a tmpfs here (needs root): no ENOSPC test";
  spit(d / "s.yaml", small_sweep());
  // One page left: the lock file's manifest takes it, and sweep.json (not charged to any
  // budget: a batch without --traces has none) meets ENOSPC.
  run_command("dd if=/dev/zero of=" + (disk.dir / "filler").string() +
              " bs=1k count=60 2>/dev/null");
  const Proc p =
      guarded("batch " + (d / "s.yaml").string() + " --quiet --out " + (disk.dir / "o").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("the disk is full (No space left on device)"));
  EXPECT_THAT(p.out, Not(HasSubstr("internal error")));
  EXPECT_TRUE(temporaries(disk.dir / "o").empty());
}

TEST(OutputFaults, NoInodesLeftIsNamedAndTheEarlierRunKept) {
  TempDir d;
  SmallDisk disk(d / "disk", "size=4m,nr_inodes=12");
  if (!disk.mounted) GTEST_SKIP() << "cannot mount a tmpfs here (needs root): no inode test";
  const fs::path out = disk.dir / "run";
  earlier_run(out);
  const auto before = snapshot(out);
  // Every inode taken but by the earlier run.
  for (int i = 0; i < 20; ++i) spit(disk.dir / ("f" + std::to_string(i)), "");
  const Proc p = guarded("run " + kArena + " --out " + q(out) + " --seed 2 --set max_steps=300 -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("out of inodes"));
  EXPECT_THAT(p.out, Not(HasSubstr("internal error")));
  EXPECT_EQ(snapshot(out), before);
}
