// `hunt batch --dry-run` checks every grid point one at a time: its memory does not grow with
// the number of points (a million points used to hold ~41 KB each, 41 GB, and died of
// std::bad_alloc), and a signal ends the checking, however many points are left.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

#include "hostile_files_helpers.h"

using namespace hunt_test;
using ::testing::HasSubstr;

namespace {

// 100 × `b` grid points of the open world.
std::string wide_sweep(int b_values) {
  std::string a = "[", b = "[";
  for (int i = 0; i < 100; ++i) a += (i ? ", " : "") + std::to_string(100 + i);
  for (int i = 0; i < b_values; ++i) b += (i ? ", " : "") + std::to_string(0.01 + 0.001 * i);
  return "name: wide\nworld: " + world("greedy_open.yaml") + "\ngrid:\n  max_steps: " + a +
         "]\n  evader.max_step: " + b + "]\nseeds: [1]\n";
}

}  // namespace

// AddressSanitizer reserves terabytes of address space for its shadow memory, so no `ulimit -v`
// bound can hold under it: the bound is checked by the release suite.
#if defined(__SANITIZE_ADDRESS__)
#define HUNT_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HUNT_TEST_ASAN 1
#endif
#endif

TEST(DryRunBounds, PointsAreNotHeldAtOnce) {
#ifdef HUNT_TEST_ASAN
  GTEST_SKIP() << "an address-space bound cannot hold under AddressSanitizer";
#endif
  TempDir d;
  spit(d / "s.yaml", wide_sweep(100));
  // 10^4 points in 200 MiB of address space (the command alone needs under 200 MB): the points
  // held at once used to need ~410 MB more.
  const Proc p = run_command("ulimit -v 204800; timeout 600 " + std::string(HUNT_EXE) + " batch " +
                             (d / "s.yaml").string() + " --dry-run 2>&1");
  EXPECT_EQ(p.status, 0) << p.out;
  EXPECT_THAT(p.out, HasSubstr("10000 grid points x 1 seeds = 10000 episodes"));
}

TEST(DryRunBounds, SigtermEndsTheCheckingOfThePoints) {
  TempDir d;
  spit(d / "s.yaml", wide_sweep(1000));  // 10^5 points: minutes to check
  const pid_t pid = spawn_hunt({"batch", (d / "s.yaml").string(), "--dry-run"});
  // Long after the handlers are in place (a guard, not a timing assertion), long before 10^5
  // points are checked.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  ::kill(pid, SIGTERM);
  int st = 0;
  ASSERT_EQ(::waitpid(pid, &st, 0), pid);
  ASSERT_TRUE(WIFEXITED(st)) << "ended by signal " << WTERMSIG(st);
  EXPECT_EQ(WEXITSTATUS(st), 130);
}
