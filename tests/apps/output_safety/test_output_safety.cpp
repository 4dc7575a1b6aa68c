// Output safety of `hunt run`, `hunt render` and `--frames`: temporaries never follow a planted
// symlink and are removed on SIGTERM (and by the next run after SIGKILL), a locked output
// directory refuses a second writer, outputs are switched together so a failure or an
// interruption leaves the earlier set whole, and bad numbers and unusable directories exit 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "output/atomic_file.h"
#include "output/interrupts.h"
#include "apps/commands.h"
#include "engine/run_episode.h"
#include "engine/episode_parts.h"
#include "hunt/episode.h"
#include "render/frames_recorder.h"
#include "output/output_lock.h"
#include "output/output_path.h"
#include "output/staged_dir.h"
#include "output/temp_names.h"
#include "recording/trace_budget.h"
#include "recording/trace_writer.h"
#include "test_helpers.h"
#include "apps/output_safety/output_safety_helpers.h"

namespace fs = std::filesystem;
using namespace hunt_test;

// --- temporaries ------------------------------------------------------------------------------

TEST(OutputSafety, PlantedSymlinksAtPredictableTempNamesAreNotFollowed) {
  TempDir d;
  const fs::path out = d / "run";
  fs::create_directories(out / "frames");
  const fs::path victim = d / "victim.txt";
  spit(victim, "precious");
  const fs::path bin = d / "bin";
  fs::create_directories(bin);
  // A "successful" ffmpeg that writes through whatever path it is given, as the real one does.
  spit(bin / "ffmpeg", "#!/bin/sh\nfor a; do last=$a; done\necho video > \"$last\"\n");
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const int rc = run_hunt_in_child(
      {"run", kArena, "--out", out.string(), "--set", "max_steps=20", "-q", "--frames", "--every",
       "10", "--video"},
      [&](pid_t pid) {
        setenv("PATH", (bin.string() + ":" + getenv("PATH")).c_str(), 1);
        // Every name the outputs were prepared under before: .NAME.tmp.PID beside each output.
        const std::string s = ".tmp." + std::to_string(pid);
        for (const char* n : {"trace.csv", "world.yaml", "summary.json", "frames.mp4"})
          fs::create_symlink(victim, out / ("." + std::string(n) + s));
        for (const char* n : {"frame_000000.png", "frame_000010.png", "frame_000020.png"})
          fs::create_symlink(victim, out / "frames" / ("." + std::string(n) + s));
      });
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(slurp(victim), "precious");
  EXPECT_TRUE(fs::is_regular_file(out / "summary.json"));
  EXPECT_FALSE(fs::is_symlink(out / "trace.csv"));
  EXPECT_EQ(slurp(out / "frames.mp4"), "video\n");
}

TEST(OutputSafety, AtomicFileNeverFollowsASymlinkAtItsTemporary) {
  TempDir d;
  spit(d / "victim", "precious");
  // Whatever name the temporary gets, it is a new file: plant links at the old fixed name.
  fs::create_symlink(d / "victim", d / (".out.txt.tmp." + std::to_string(::getpid())));
  hunt::write_file_atomic((d / "out.txt").string(), "new");
  EXPECT_EQ(slurp(d / "victim"), "precious");
  EXPECT_EQ(slurp(d / "out.txt"), "new");
}

TEST(OutputSafety, SigtermRemovesTheLiveTemporary) {
  TempDir d;
  const std::string path = (d / "r.txt").string();
  spit(path, "old");
  const pid_t pid = fork();
  if (pid == 0) {
    hunt::install_cleanup_handlers();  // as hunt's main does: the library installs none
    hunt::AtomicFile f(path);
    f.write("half");
    ::raise(SIGTERM);
    _exit(0);  // not reached: the handler ends the process with the signal
  }
  const int st = wait_status(pid);
  ASSERT_TRUE(WIFSIGNALED(st));
  EXPECT_EQ(WTERMSIG(st), SIGTERM);
  EXPECT_TRUE(temporaries(d.path()).empty());
  EXPECT_EQ(slurp(path), "old");
}

TEST(OutputSafety, SigtermDuringRunLeavesNoTempAndTheEarlierOutputsWhole) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out);
  const auto before = snapshot(out);
  std::vector<std::string> args = {"run", kArena, "--out", out.string(), "--seed", "2", "-q"};
  args.insert(args.end(), kLong.begin(), kLong.end());
  const pid_t pid = spawn_hunt(args);
  ASSERT_TRUE(wait_until(pid, [&] { return has_trace_temp(out); }));
  ::kill(pid, SIGTERM);
  const int st = wait_status(pid);
  ASSERT_TRUE(WIFSIGNALED(st));
  EXPECT_EQ(WTERMSIG(st), SIGTERM);
  EXPECT_TRUE(temporaries(out).empty());
  EXPECT_EQ(snapshot(out), before);
}

TEST(OutputSafety, StaleTempOfASigkilledRunIsRemovedByTheNextRun) {
  TempDir d;
  const fs::path out = d / "run";
  std::vector<std::string> args = {"run", kArena, "--out", out.string(), "-q"};
  args.insert(args.end(), kLong.begin(), kLong.end());
  const pid_t pid = spawn_hunt(args);
  ASSERT_TRUE(wait_until(pid, [&] { return has_trace_temp(out); }));
  ::kill(pid, SIGKILL);
  wait_status(pid);
  ASSERT_FALSE(temporaries(out).empty());  // SIGKILL cannot be cleaned up after by the process
  earlier_run(out);
  EXPECT_TRUE(temporaries(out).empty());
  EXPECT_TRUE(fs::is_regular_file(out / "summary.json"));
}

TEST(OutputSafety, StaleTempsOfLiveProcessesAndOtherFilesAreKept) {
  TempDir d;
  const std::string live = ".trace.csv.tmp." + std::to_string(::getppid()) + ".abcdef";
  spit(d / live, "x");
  spit(d / "notes.tmp.txt", "mine");
  spit(d / ".hidden", "mine");
  const hunt::OutputLock lock = hunt::OutputLock::acquire(d.path().string());
  EXPECT_EQ(lock.stale_removed(), 0);  // no dead writer's manifest: nothing is proven stale
  EXPECT_TRUE(fs::exists(d / live));
  EXPECT_TRUE(fs::exists(d / "notes.tmp.txt"));
  EXPECT_TRUE(fs::exists(d / ".hidden"));
}

// --- the lock ---------------------------------------------------------------------------------

TEST(OutputSafety, SecondRunIntoALockedDirectoryExits2AndWritesNothing) {
  TempDir d;
  const fs::path out = d / "run";
  fs::create_directories(out);
  const hunt::OutputLock lock = hunt::OutputLock::acquire(out.string());
  const Proc p = run_hunt("run " + kArena + " --out " + q(out) + " --set max_steps=20 -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find(out.string()), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(out / "trace.csv"));
  EXPECT_TRUE(temporaries(out).empty());
}

TEST(OutputSafety, RenderIntoALockedRunDirectoryExits2) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out);
  const hunt::OutputLock lock = hunt::OutputLock::acquire(out.string());
  const Proc p = run_hunt("render " + q(out) + " --every 100 -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_FALSE(fs::exists(out / "frames"));
}

TEST(OutputSafety, LockIsExclusiveAndReleasedWithItsOwner) {
  TempDir d;
  {
    const hunt::OutputLock a = hunt::OutputLock::acquire(d.path().string());
    EXPECT_THROW(hunt::OutputLock::acquire(d.path().string()), hunt::UsageError);
    hunt::OutputLock moved = std::move(const_cast<hunt::OutputLock&>(a));
    EXPECT_THROW(hunt::OutputLock::acquire(d.path().string()), hunt::UsageError);
  }
  EXPECT_NO_THROW(hunt::OutputLock::acquire(d.path().string()));
  // A symlink planted at the lock's name is refused, not followed.
  TempDir e;
  spit(e / "victim", "precious");
  fs::create_symlink(e / "victim", e / hunt::OutputLock::kFileName);
  EXPECT_THROW(hunt::OutputLock::acquire(e.path().string()), hunt::UsageError);
  EXPECT_EQ(slurp(e / "victim"), "precious");
}

// --- outputs switched together ----------------------------------------------------------------

TEST(OutputSafety, FailureAfterTheTraceLeavesTheEarlierSetWholeAndConsistent) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out, "--frames --every 100");
  const auto before = snapshot(out);
  ASSERT_TRUE(before.count("frames/frame_000100.png"));
  const fs::path bin = failing_ffmpeg(d);
  // The trace, world, summary and frames are all made; the video fails last.
  const Proc p =
      run_command("PATH=" + q(bin) + ":\"$PATH\" " + HUNT_EXE + " run " + kArena + " --out " +
                  q(out) + " --seed 2 --set max_steps=200 -q --frames --every 50 --video 2>&1");
  EXPECT_NE(p.status, 0) << p.out;
  EXPECT_NE(p.out.find("ffmpeg"), std::string::npos) << p.out;
  EXPECT_EQ(snapshot(out), before);
  EXPECT_TRUE(temporaries(out).empty());
}

TEST(OutputSafety, FailingRenderLeavesTheEarlierFramesUntouched) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_rendered_run(out);
  const auto before = snapshot(out);
  const fs::path bin = failing_ffmpeg(d);
  const Proc p = run_command("PATH=" + q(bin) + ":\"$PATH\" " + HUNT_EXE + " render " + q(out) +
                             " --every 50 --video -q 2>&1");
  EXPECT_NE(p.status, 0) << p.out;
  EXPECT_EQ(snapshot(out), before);
  EXPECT_TRUE(temporaries(out).empty());
}

TEST(OutputSafety, InterruptedRenderLeavesTheEarlierFramesUntouched) {
  TempDir d;
  const fs::path out = d / "run";
  ASSERT_EQ(run_hunt("run " + kArena + " --out " + q(out) +
                     " --set max_steps=3000 --set robot_defaults.max_step=0.000001 -q")
                .status,
            0);
  ASSERT_EQ(run_hunt("render " + q(out) + " --every 1000 -q").status, 0);
  const auto before = snapshot(out);
  // Every step: frame_000001.png is a name only the new render writes.
  const pid_t pid = spawn_hunt({"render", out.string(), "--every", "1", "--size", "16x16", "-q"});
  auto started = [&] {
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(out, ec))
      if (e.path().filename() == "frame_000001.png") return true;
    return false;
  };
  ASSERT_TRUE(wait_until(pid, started));
  ::kill(pid, SIGTERM);
  const int st = wait_status(pid);
  ASSERT_TRUE(WIFSIGNALED(st));
  EXPECT_EQ(snapshot(out).at("frames/frame_001000.png"), before.at("frames/frame_001000.png"));
  auto now = snapshot(out);
  for (auto it = now.begin(); it != now.end();)  // what the killed render may leave in its staging
    it = it->first.find(".staging.") != std::string::npos ? now.erase(it) : std::next(it);
  EXPECT_EQ(now, before);
  // Whatever the handler could not remove, the next render into the directory does.
  ASSERT_EQ(run_hunt("render " + q(out) + " --every 1000 -q").status, 0);
  EXPECT_TRUE(temporaries(out).empty());
  EXPECT_EQ(snapshot(out), before);
}

TEST(OutputSafety, RenderReplacesOnlyFramesInADirectoryWithOtherFiles) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out);
  const fs::path frames = d / "mine";
  fs::create_directories(frames);
  spit(frames / "notes.txt", "keep me");
  spit(frames / "frame_999999.png", "an earlier frame");
  ASSERT_EQ(run_hunt("render " + q(out) + " --out " + q(frames) + " --every 100 -q").status, 0);
  EXPECT_EQ(slurp(frames / "notes.txt"), "keep me");
  EXPECT_FALSE(fs::exists(frames / "frame_999999.png"));
  EXPECT_TRUE(fs::exists(frames / "frame_000100.png"));
  EXPECT_TRUE(temporaries(d.path()).empty());
}

TEST(OutputSafety, StagedDirSwapsWholeOrLeavesTheTarget) {
  TempDir d;
  fs::create_directories(d / "frames");
  spit(d / "frames/frame_000000.png", "old");
  {
    hunt::StagedDir s((d / "frames").string());
    spit(fs::path(s.path()) / "frame_000000.png", "new");
  }  // not committed
  EXPECT_EQ(slurp(d / "frames/frame_000000.png"), "old");
  EXPECT_TRUE(temporaries(d.path()).empty());
  {
    hunt::StagedDir s((d / "frames").string());
    spit(fs::path(s.path()) / "frame_000001.png", "new");
    s.commit(R"(frame_\d{6,}\.png)");
  }
  EXPECT_FALSE(fs::exists(d / "frames/frame_000000.png"));
  EXPECT_EQ(slurp(d / "frames/frame_000001.png"), "new");
  EXPECT_TRUE(temporaries(d.path()).empty());
}

// --- numbers and directories ------------------------------------------------------------------

TEST(OutputSafety, NegativeOrNonIntegerSeedExits2) {
  TempDir d;
  for (const char* seed : {"-1", "1.5", "18446744073709551616", "0x10", "+3", "", "1e3"}) {
    const Proc p = run_hunt("run " + kArena + " --out " + q(d / "run") +
                            " --set max_steps=5 -q --seed '" + seed + "'");
    EXPECT_EQ(p.status, 2) << seed << "\n" << p.out;
  }
  EXPECT_FALSE(fs::exists(d / "run"));
  const Proc probe = run_hunt("probe " + kArena + " --seed -1");
  EXPECT_EQ(probe.status, 2) << probe.out;
  const Proc top = run_hunt("run " + kArena + " --out " + q(d / "run") +
                            " --set max_steps=5 -q --seed 18446744073709551615");
  EXPECT_EQ(top.status, 0) << top.out;
}

TEST(OutputSafety, OutOfRangeSizeExits2) {
  TempDir d;
  for (const char* size : {"4294967312x800", "800x4294967312", "8193x800", "15x800", "-800x800",
                           "800x", "x800", "800x800x", "800 x800", "99999999999999999999x16"}) {
    const Proc p = run_hunt("run " + kArena + " --out " + q(d / "run") +
                            " --set max_steps=5 -q --frames --size '" + size + "'");
    EXPECT_EQ(p.status, 2) << size << "\n" << p.out;
    EXPECT_THROW(hunt::parse_size(size), hunt::UsageError) << size;
  }
  EXPECT_FALSE(fs::exists(d / "run"));
  EXPECT_EQ(hunt::parse_size("8192x16"), (std::pair<int, int>{8192, 16}));
  EXPECT_EQ(hunt::parse_size("16X8192"), (std::pair<int, int>{16, 8192}));
}

TEST(OutputSafety, ReadOnlyOutExits2NamingTheDirectory) {
  TempDir d;
  const fs::path out = d / "ro";
  fs::create_directories(out);
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                           fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(d.path(), fs::perms::all);  // the unprivileged user below reaches it
  // root writes anywhere: the command runs as nobody when this test runs as root.
  const bool root = ::geteuid() == 0;
  const Proc p =
      run_command((root ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : std::string()) +
                  HUNT_EXE + " run " + kArena + " --out " + q(out) + " --set max_steps=5 -q 2>&1");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find(out.string()), std::string::npos) << p.out;
  EXPECT_EQ(p.out.find("internal error"), std::string::npos) << p.out;
  fs::permissions(out, fs::perms::owner_all);
}

TEST(OutputSafety, TraceBoundRefusesARunWhoseTraceCannotFit) {
  TempDir d;
  const Proc p =
      run_hunt("run " + kArena + " --out " + q(d / "run") + " --set max_steps=10000000 -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("trace.csv"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("bytes"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(d / "run"));  // refused before anything is made

  // Free space is checked as well as the cap: a bound over the free space names both.
  const hunt::WorldSpec spec =
      hunt::load_world_for_run(kArena, {"max_steps=1000"}, "", std::nullopt);
  const hunt::TraceBound b = hunt::trace_size_bound(spec, 0, 0, false);
  EXPECT_EQ(b.rows, 1001u * 5u);
  try {
    hunt::check_trace_fits(b, b.bytes - 1, "DIR");
    ADD_FAILURE() << "a bound over the free space passed";
  } catch (const hunt::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("free in DIR"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::to_string(b.bytes)), std::string::npos) << e.what();
  }
  EXPECT_EQ(hunt::check_trace_fits(b, b.bytes, "DIR"), b.bytes);
  EXPECT_THROW(hunt::check_trace_fits(b, UINT64_MAX, "DIR", b.bytes - 1), hunt::UsageError);
}

TEST(OutputSafety, TraceBoundIsAnUpperBoundOfARealTrace) {
  TempDir d;
  for (bool sensors : {false, true}) {
    const hunt::WorldSpec spec =
        hunt::load_world_for_run(kArena, {"max_steps=400"}, "", std::nullopt);
    const hunt::EpisodeColumns cols = hunt::episode_columns(spec);
    const std::string path = (d / "trace.csv").string();
    hunt::AtomicFile f(path);
    hunt::TraceWriter w(f, cols.team, cols.evader, sensors);
    hunt::Episode ep(spec);
    if (sensors) w.set_physics(&hunt::parts_of(ep).world);
    ep.set_recorder(&w);
    ep.run();
    const hunt::TraceBound b =
        hunt::trace_size_bound(spec, cols.team.size(), cols.evader.size(), sensors);
    EXPECT_GT(f.bytes(), 1000u);
    EXPECT_LE(f.bytes(), b.bytes) << sensors;
  }
}

TEST(OutputSafety, TraceWriterStopsAtItsByteLimit) {
  TempDir d;
  const hunt::WorldSpec spec =
      hunt::load_world_for_run(kArena, {"max_steps=400"}, "", std::nullopt);
  hunt::AtomicFile f((d / "trace.csv").string());
  hunt::TraceWriter w(f, {}, {});
  w.set_byte_limit(4000);
  EXPECT_THROW(hunt::run_episode(spec, &w), hunt::UsageError);
  EXPECT_LE(f.bytes(), 4000u);
}

TEST(OutputSafety, OutputNamesStayInTheirDirectory) {
  for (const char* bad : {"", ".", "..", "../x", "a/b", "/etc"})
    EXPECT_THROW(hunt::output_child("out", bad, "the world's name"), hunt::UsageError) << bad;
  EXPECT_EQ(hunt::output_child("out", "greedy-arena", "the world's name"),
            fs::path("out/greedy-arena"));
  EXPECT_EQ(hunt::output_child("out", "..x", "n"), fs::path("out/..x"));
}

TEST(OutputSafety, WorldNamedOutsideTheOutputDirectoryExits2) {
  TempDir d;
  fs::create_directories(d / "cwd");
  spit(d / "w.yaml", slurp(kArena));
  const Proc p = run_command("cd " + q(d / "cwd") + " && " + HUNT_EXE + " run " + q(d / "w.yaml") +
                             " --set 'name=../../escaped' --set max_steps=5 -q 2>&1");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_FALSE(fs::exists(d / "escaped"));
  EXPECT_FALSE(fs::exists(d / "cwd/out"));
}

TEST(OutputSafety, BatchRemovesTheTempsOfAKilledBatchHereAndInItsTraces) {
  TempDir d;
  spit(d / "s.yaml",
       "name: t\nworld: " + world("greedy_arena.yaml") +
           "\nset: [max_steps=40]\ngrid: {team.params.tau_deg: [5]}\nseeds: [1, 2]\n");
  const std::string cmd =
      "batch " + (d / "s.yaml").string() + " --quiet --traces --out " + (d / "o").string();
  ASSERT_EQ(run_hunt(cmd).status, 0);
  // What a batch killed with SIGKILL mid-write leaves: a results.csv temp, an episode's
  // staging folder, and its lock file naming them (the manifest: its token and folders).
  const std::string token = "0123456789abcdef";
  const std::string tag = ".tmp.hunt-" + token + "-abcdef";
  spit(d / "o" / (".results.csv" + tag), "x");
  fs::create_directories(d / "o/traces" / (".p0_s2.staging.hunt-" + token + "-abcdef"));
  spit(d / "o/traces" / (".p0_s2.staging.hunt-" + token + "-abcdef") / "trace.csv", "x");
  spit(d / "o/.hunt.lock", "token " + token + "\ndir .\ndir traces\n");
  const Proc p = run_hunt(cmd + " --resume");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_FALSE(fs::exists(d / "o" / (".results.csv" + tag)));
  EXPECT_FALSE(fs::exists(d / "o/traces" / (".p0_s2.staging.hunt-" + token + "-abcdef")));
  EXPECT_TRUE(fs::exists(d / "o/traces/p0_s1/trace.csv"));
}
