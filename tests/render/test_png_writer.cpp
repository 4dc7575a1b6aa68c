// write_file_replace (every PNG and SVG the renderer writes): prepared under a random hidden
// name created with O_EXCL, so a symlink planted where a temp file would go is never
// followed, and renamed over the target only when complete.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "render/png_writer.h"

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Dir {
  fs::path path;
  Dir() {
    std::string t = (fs::temp_directory_path() / "hunt-png-XXXXXX").string();
    path = ::mkdtemp(t.data());
  }
  ~Dir() { fs::remove_all(path); }
};

}  // namespace

TEST(PngWriter, PlantedSymlinksAtTempNamesAreNeverFollowed) {
  Dir d;
  const fs::path victim = d.path / "victim.txt";
  { std::ofstream(victim) << "precious"; }
  // The names a predictable temp file would have had (this process's pid), all pointing at the
  // victim.
  const std::string pid = std::to_string(::getpid());
  for (const std::string& name :
       std::vector<std::string>{".out.png.tmp." + pid, ".out.png.tmp", ".out.png." + pid + ".tmp"})
    fs::create_symlink(victim, d.path / name);
  hunt::render::write_file_replace((d.path / "out.png").string(), std::string("new bytes"));
  EXPECT_EQ(read_text(victim), "precious");
  EXPECT_EQ(read_text(d.path / "out.png"), "new bytes");
  EXPECT_FALSE(fs::is_symlink(d.path / "out.png"));
  // Only the planted links, the victim and the output: no temporary left behind.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(d.path)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 3 + 2);
}

TEST(PngWriter, ReplacesWholeWithTheModeCreatWouldGive) {
  Dir d;
  const fs::path out = d.path / "f.svg";
  hunt::render::write_file_replace(out.string(), std::string("first"));
  hunt::render::write_file_replace(out.string(), std::string("second, longer"));
  EXPECT_EQ(read_text(out), "second, longer");
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  const mode_t mask = ::umask(022);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);  // not mkostemp's 0600
}

TEST(PngWriter, AMissingDirectoryIsAnErrorAndWritesNothing) {
  Dir d;
  EXPECT_THROW(
      hunt::render::write_file_replace((d.path / "no/such/f.png").string(), std::string("x")),
      std::runtime_error);
  EXPECT_TRUE(fs::is_empty(d.path));
}
