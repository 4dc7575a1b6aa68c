// No library call leaves a signal handler behind (output/interrupts.h): a batch and a written
// run keep the process' dispositions; StopSignalScope sets its flags and restores on the way out.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>

#include "experiments/batch.h"
#include "hunt/write_run.h"
#include "hunt/world.h"
#include "output/interrupts.h"
#include "test_helpers.h"

namespace {

struct Dispositions {
  struct sigaction intr {
  }, term{}, hup{};
};

Dispositions now() {
  Dispositions d;
  sigaction(SIGINT, nullptr, &d.intr);
  sigaction(SIGTERM, nullptr, &d.term);
  sigaction(SIGHUP, nullptr, &d.hup);
  return d;
}

void expect_same(const Dispositions& a, const Dispositions& b) {
  EXPECT_EQ(a.intr.sa_handler, b.intr.sa_handler);
  EXPECT_EQ(a.term.sa_handler, b.term.sa_handler);
  EXPECT_EQ(a.hup.sa_handler, b.hup.sa_handler);
}

std::filesystem::path scratch(const char* name) {
  auto d = std::filesystem::temp_directory_path() /
           ("hunt_interrupts_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d.parent_path());
  return d;
}

}  // namespace

TEST(Interrupts, ABatchAndAWrittenRunLeaveTheDispositionsAsTheyWere) {
  const Dispositions before = now();
  const auto dir = scratch("batch");
  std::filesystem::create_directories(dir);
  const auto sweep = dir / "sweep.yaml";
  std::ofstream(sweep) << "name: signals\nworld: " << hunt_test::world("greedy_arena.yaml")
                       << "\nseeds: {from: 1, count: 2}\n";
  hunt::BatchOptions o;
  o.sweep = sweep.string();
  o.out = (dir / "out").string();
  o.quiet = true;
  o.traces = true;  // trace files register their temporaries for clean-up
  ASSERT_EQ(hunt::batch_command(o), 0);
  expect_same(before, now());
  hunt::write_run(hunt::load_world(hunt_test::world("greedy_arena.yaml")), (dir / "run").string(),
                  false);
  expect_same(before, now());
}

TEST(Interrupts, AScopeSetsItsFlagsAndRestoresTheHandlers) {
  const Dispositions before = now();
  hunt::StopFlags flags;
  {
    hunt::StopSignalScope scope(flags);
    raise(SIGINT);
    EXPECT_TRUE(flags.interrupted.load());
    EXPECT_FALSE(flags.abandon.load());
    raise(SIGINT);  // the second one abandons the running episodes too
    EXPECT_TRUE(flags.abandon.load());
    hunt::StopFlags other;
    EXPECT_THROW(hunt::StopSignalScope second(other), std::logic_error);
  }
  expect_same(before, now());
  hunt::StopFlags term;
  {
    hunt::StopSignalScope scope(term);
    const hunt::PolledScope watching(&term);  // work that reads the flags (episodes running)
    raise(SIGTERM);                           // stop now: both at once
    EXPECT_TRUE(term.interrupted.load() && term.abandon.load());
  }
  expect_same(before, now());
}
