// Stopping `hunt batch`: a first SIGINT lets the running episodes finish (test_batch.cpp);
// a second SIGINT, or SIGTERM, abandons them at their next tick. The rows written stay whole
// and `--resume` ends with exactly the results of an uninterrupted run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include "test_helpers.h"
#include "experiments/batch.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

// Grid point 0: an episode of 200 steps; grid point 1: one of 10^6 steps (one robot that
// never moves, a static evader, nothing in the way: every episode runs to max_steps, cheaply). With
// -j 1 the short one is written first, then the long one runs for far longer than the signals take
// to arrive.
std::string long_sweep() {
  return "name: long\nworld: " + world("greedy_arena.yaml") +
         "\nset: [evader.strategy=static, robot_defaults.max_step=1e-9, "
         "robot_defaults.sensing_range=0.5,\n"
         "      \"robots=[{id: 1, pose: [-6, -6, 45]}]\", \"obstacles=[]\"]\n"
         "grid: {max_steps: [200, 1000000]}\nseeds: [1]\n";
}

// Every line ends in '\n' and has the header's field count.
void expect_whole_rows(const fs::path& results) {
  const std::string text = slurp(results);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const size_t fields = hunt::csv_split(line).size();
  while (std::getline(in, line)) EXPECT_EQ(hunt::csv_split(line).size(), fields) << line;
}

// Sends `sig` to pid until it exits (a signal that arrives while the previous one is still
// pending merges with it, so one more is sent every 50 ms); returns the wait status. Once
// the first is handled the next abandons the episodes; a batch that ignored it would end
// only after its long episode, with that episode's row written.
int signal_until_exit(pid_t pid, int sig) {
  int st = 0;
  kill(pid, sig);
  for (;;) {
    const pid_t r = waitpid(pid, &st, WNOHANG);
    if (r == pid) return st;
    if (r < 0) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    kill(pid, sig);
  }
}

}  // namespace

TEST(BatchSignals, SecondSigintAbandonsRunningEpisodesAndResumeCompletes) {
  TempDir d;
  spit(d / "s.yaml", long_sweep());
  const std::string s = (d / "s.yaml").string();
  const pid_t pid =
      spawn_hunt({"batch", s, "--reproducible", "-j", "1", "--out", (d / "k").string()});
  ASSERT_TRUE(wait_for_lines(d / "k/results.csv", 2));  // the header and the short episode
  const int st = signal_until_exit(pid, SIGINT);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130);
  // The long episode running at the signals was abandoned: no row for it, none torn.
  EXPECT_EQ(line_count(d / "k/results.csv"), 2u);
  expect_whole_rows(d / "k/results.csv");
  EXPECT_TRUE(fs::exists(d / "k/aggregate.csv"));

  ASSERT_EQ(
      run_hunt("batch " + s + " --quiet --reproducible --resume -j 1 --out " + (d / "k").string())
          .status,
      0);
  ASSERT_EQ(
      run_hunt("batch " + s + " --quiet --reproducible -j 1 --out " + (d / "full").string()).status,
      0);
  EXPECT_EQ(slurp(d / "k/results.csv"), slurp(d / "full/results.csv"));
  EXPECT_EQ(slurp(d / "k/aggregate.csv"), slurp(d / "full/aggregate.csv"));
  EXPECT_EQ(line_count(d / "k/results.csv"), 3u);
}

TEST(BatchSignals, SigtermAbandonsRunningEpisodes) {
  TempDir d;
  spit(d / "s.yaml", long_sweep());
  const pid_t pid = spawn_hunt(
      {"batch", (d / "s.yaml").string(), "--reproducible", "-j", "1", "--out", (d / "k").string()});
  ASSERT_TRUE(wait_for_lines(d / "k/results.csv", 2));
  // One SIGTERM, no second: a batch that only finished its episodes on it would write the
  // long episode's row before it exits.
  kill(pid, SIGTERM);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130);
  EXPECT_EQ(line_count(d / "k/results.csv"), 2u);
  expect_whole_rows(d / "k/results.csv");
}
