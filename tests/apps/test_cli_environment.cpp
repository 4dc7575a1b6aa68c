// The environment: every variable hunt reads is in `hunt --help` and in the --help of the
// subcommands that read it; a missing font ($HUNT_FONT_DIR) is bad input, exit 2, nothing
// written; $HUNT_RENDER_STATS names the primitive kinds it counts.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

// NAME of every getenv("NAME") in the program's sources.
std::set<std::string> variables_read() {
  std::set<std::string> names;
  const std::regex call("getenv\\(\"([A-Z_]+)\"\\)");
  for (const char* layer : {"apps", "engine", "physics", "strategies", "io", "output", "recording",
                            "experiments", "render", "viewer", "figures"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(source_dir()) / layer)) {
      if (!e.is_regular_file()) continue;
      const std::string text = slurp(e.path());
      for (std::sregex_iterator m(text.begin(), text.end(), call), end; m != end; ++m)
        names.insert((*m)[1]);
    }
  return names;
}

std::string help(const std::string& command) { return run_hunt(command + " --help").out; }

}  // namespace

TEST(CliEnvironment, EveryVariableReadIsInTheHelp) {
  const std::set<std::string> names = variables_read();
  ASSERT_GE(names.size(), 4u);  // HUNT_WORLDS, HUNT_FONT_DIR, HUNT_RENDER_STATS, PATH at least
  const std::string top = help("");
  for (const auto& n : names)
    EXPECT_NE(top.find("\n  " + n + " "), std::string::npos) << n << "\n" << top;
  // Each subcommand lists what it reads.
  const std::vector<std::pair<std::string, std::vector<std::string>>> reads = {
      {"figures", {"HUNT_WORLDS", "HUNT_FONT_DIR", "HUNT_RENDER_STATS"}},
      {"run", {"HUNT_FONT_DIR", "HUNT_RENDER_STATS", "PATH"}},
      {"render", {"HUNT_FONT_DIR", "HUNT_RENDER_STATS", "PATH"}},
      {"view", {"HUNT_FONT_DIR"}},
  };
  for (const auto& [command, vars] : reads) {
    const std::string h = help(command);
    EXPECT_NE(h.find("Environment:"), std::string::npos) << command << "\n" << h;
    for (const auto& v : vars)
      EXPECT_NE(h.find("\n  " + v + " "), std::string::npos) << command << ": " << v << "\n" << h;
  }
  EXPECT_EQ(help("check").find("Environment:"), std::string::npos);  // it reads none
  // probe keeps its own footer beside none of these.
  EXPECT_NE(help("probe").find("sees_evader"), std::string::npos);
}

TEST(CliEnvironment, MissingFontIsExit2NamingTheVariable) {
  TempDir d;
  const std::string env = "HUNT_FONT_DIR=" + (d / "none").string() + " ";
  // A run to view (made with the font found).
  ASSERT_EQ(run_hunt("run " + world("greedy_arena.yaml") + " --set max_steps=5 --quiet --out " +
                     (d / "done").string())
                .status,
            0);
  const std::vector<std::pair<std::string, fs::path>> cases = {
      {"figures --only bcsla-fig3 --out " + (d / "fig").string(), d / "fig"},
      {"run " + world("greedy_arena.yaml") + " --set max_steps=5 --frames --quiet --out " +
           (d / "run").string(),
       d / "run"},
      {"render " + (d / "done").string() + " --quiet", d / "done/frames"},
      {"view " + (d / "done").string() + " --out " + (d / "page/view.html").string(), d / "page"},
  };
  for (const auto& [args, out] : cases) {
    const Proc p = run_command(env + HUNT_EXE + " " + args + " 2>&1");
    EXPECT_EQ(p.status, 2) << args << "\n" << p.out;
    EXPECT_NE(p.out.find((d / "none/DejaVuSans.ttf").string() +
                         ": cannot load the font: set $HUNT_FONT_DIR"),
              std::string::npos)
        << args << "\n"
        << p.out;
    EXPECT_EQ(p.out.find("internal error"), std::string::npos) << p.out;
    EXPECT_FALSE(fs::exists(out)) << args;  // found before anything is written
  }
}

TEST(CliEnvironment, RenderStatsNameThePrimitiveKinds) {
  TempDir d;
  const Proc p = run_command("HUNT_RENDER_STATS=1 " + std::string(HUNT_EXE) +
                             " figures --only bcsla-fig3 --out " + (d / "fig").string() + " 2>&1");
  ASSERT_EQ(p.status, 0) << p.out;
  for (const char* kind :
       {" path=", " circle=", " polyline=", " wedge=", " polygon=", " text=", " rect="})
    EXPECT_NE(p.out.find(kind), std::string::npos) << kind << "\n" << p.out;
  EXPECT_EQ(p.out.find(" t0 "), std::string::npos) << p.out;
}
