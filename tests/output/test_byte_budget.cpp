// ByteBudget (output/byte_budget.h): charges what fits, refuses what does not without charging
// it, never passes its limit however many threads charge it; --max-bytes sizes.
#include <gtest/gtest.h>

#include <atomic>
#include <limits>
#include <thread>
#include <vector>

#include "output/byte_budget.h"

using hunt::ByteBudget;
using hunt::OutputBudgetError;
using hunt::parse_byte_size;

TEST(ByteBudget, ChargesWhatFitsAndRefusesWhatDoesNotWithoutChargingIt) {
  ByteBudget b(100, "out/x", "--max-bytes 100");
  b.take(60, "trace.csv");
  EXPECT_EQ(b.used(), 60u);
  EXPECT_EQ(b.left(), 40u);
  try {
    b.take(41, "frame_000010.png");
    FAIL() << "41 bytes past 40 left were taken";
  } catch (const OutputBudgetError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("frame_000010.png"), std::string::npos) << m;
    EXPECT_NE(m.find("100 bytes"), std::string::npos) << m;
    EXPECT_NE(m.find("--max-bytes 100"), std::string::npos) << m;
    EXPECT_NE(m.find("60 bytes written so far"), std::string::npos) << m;
  }
  EXPECT_EQ(b.used(), 60u);
  b.take(40, "summary.json");  // exactly to the limit
  EXPECT_EQ(b.left(), 0u);
  EXPECT_THROW(b.take(1, "world.yaml"), OutputBudgetError);
  b.take(0, "empty");
  // A charge larger than the whole limit cannot wrap around it.
  ByteBudget big(10, "d", "s");
  EXPECT_THROW(big.take(std::numeric_limits<uint64_t>::max(), "x"), OutputBudgetError);
  EXPECT_EQ(big.used(), 0u);
}

TEST(ByteBudget, ThreadsChargingTogetherNeverPassTheLimit) {
  ByteBudget b(100000, "d", "s");
  std::atomic<uint64_t> taken{0}, refused{0};
  std::vector<std::thread> ts;
  for (int t = 0; t < 4; ++t)
    ts.emplace_back([&] {
      for (int i = 0; i < 20000; ++i) {
        try {
          b.take(7, "x");
          taken += 7;
        } catch (const OutputBudgetError&) {
          ++refused;
        }
      }
    });
  for (auto& t : ts) t.join();
  EXPECT_EQ(b.used(), taken.load());
  EXPECT_LE(b.used(), 100000u);
  EXPECT_GT(b.used(), 100000u - 7);  // it was filled: 80000 charges of 7 would need 560000
  EXPECT_EQ(taken.load() / 7 + refused.load(), 80000u);
}

TEST(ByteBudget, SizesAreBytesOrPowersOf1024) {
  EXPECT_EQ(parse_byte_size("1"), 1u);
  EXPECT_EQ(parse_byte_size("4096"), 4096u);
  EXPECT_EQ(parse_byte_size("2k"), 2048u);
  EXPECT_EQ(parse_byte_size("500M"), 500ull << 20);
  EXPECT_EQ(parse_byte_size("3G"), 3ull << 30);
  EXPECT_EQ(parse_byte_size("16777215T"), 16777215ull << 40);
  EXPECT_EQ(parse_byte_size("18446744073709551615"), std::numeric_limits<uint64_t>::max());
  for (const char* bad : {"", "0", "0K", "-1", "+1", "1.5", "10MB", "M", "1 M", "x",
                          "18446744073709551616", "16777216T", "99999999999999999999999"})
    EXPECT_THROW(parse_byte_size(bad), std::invalid_argument) << bad;
}

TEST(ByteBudget, MessagesShowSizesInReadableUnits) {
  EXPECT_EQ(hunt::human_bytes(999), "999 bytes");
  EXPECT_EQ(hunt::human_bytes(43199), "43.2 kB (43199 bytes)");
  EXPECT_EQ(hunt::human_bytes(3145728), "3.1 MB (3145728 bytes)");
  EXPECT_EQ(hunt::human_bytes(4294967296), "4.3 GB (4294967296 bytes)");
}
