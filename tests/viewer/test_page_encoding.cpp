// The pages' one encoder (viewer/page_encoding.h) and the summary fields a page takes: what a
// file holds reaches a page as data, never as markup or script.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_helpers.h"
#include "viewer/view_page.h"

using namespace hunt_test;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

TEST(PageEncoding, JsonIslandHoldsNoMarkupCharacterAndReadsBack) {
  const nlohmann::json j = {
      {"v", "</script><!--<img src=x onerror=1>&amp;\xE2\x80\xA8\xE2\x80\xA9"}};
  const std::string island = hunt::json_island(j);
  for (const char* bad : {"<", ">", "&", "\xE2\x80\xA8", "\xE2\x80\xA9"})
    EXPECT_EQ(island.find(bad), std::string::npos) << bad << " in " << island;
  EXPECT_EQ(nlohmann::json::parse(island), j);
}

TEST(PageEncoding, HtmlEscapeCoversTextAndBothQuotes) {
  EXPECT_EQ(hunt::html_escape("<a href='x' title=\"y\">&</a>"),
            "&lt;a href=&#39;x&#39; title=&quot;y&quot;&gt;&amp;&lt;/a&gt;");
}

TEST(PageEncoding, CspAllowsOnlyTheScriptsGivenByTheirHash) {
  // sha256("x") in base64, as `python3 -c "import hashlib, base64; ..."` gives it.
  const std::string meta = hunt::page_csp_meta({"x"});
  EXPECT_THAT(meta, HasSubstr("script-src 'sha256-LXEWQrcmsEQBYnyp+6wy9chTD7GQPMTbAiWHF5IaSIE='"));
  EXPECT_THAT(meta, HasSubstr("default-src 'none'"));
  EXPECT_THAT(meta, ::testing::Not(HasSubstr("unsafe-eval")));
  EXPECT_THAT(hunt::page_csp_meta({}), HasSubstr("script-src 'none'"));
}

TEST(PageEncoding, IllTypedSummaryFieldsAreLeftOutOfThePageWithANote) {
  TempDir d;
  ASSERT_EQ(run_hunt("run " + world("greedy_arena.yaml") + " --set max_steps=20 --quiet --out " +
                     (d / "r").string())
                .status,
            0);
  nlohmann::json s = nlohmann::json::parse(slurp(d / "r/summary.json"));
  s["capture_step"] = "<img src=x onerror=alert(1)>";
  s["outcome"] = "pwned";
  spit(d / "r/summary.json", s.dump());
  const hunt::RunDir run = hunt::load_run_dir(d / "r");
  EXPECT_FALSE(run.summary.contains("capture_step"));
  EXPECT_FALSE(run.summary.contains("outcome"));
  std::string notes;
  for (const auto& n : run.notes) notes += n + "\n";
  EXPECT_THAT(notes, HasSubstr("capture_step is not a whole number or null"));
  EXPECT_THAT(notes, HasSubstr("outcome is not one of hunt's outcomes"));
  const std::string page = hunt::run_page_html(run, hunt::ViewSettings{});
  EXPECT_EQ(page.find("<img src=x"), std::string::npos);
  EXPECT_THAT(page, HasSubstr("http-equiv=\"Content-Security-Policy\""));
}
