// The report's links (core/experiment/report/report.h): its heads link to the folder's own copy of
// docs/metrics.md, which links only to pages the folder carries too, so a copied results folder
// keeps them; without the docs the report has no links and says why.
#include "experiment/report/report.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "experiment/report/report_definitions.h"
#include "io/markdown_html.h"
#include "support/data_dir_override.h"
#include "support/scratch_folder.h"
#include "support/text_files.h"
#include "util/runtime_files.h"

namespace occam {
namespace {

using testing::DataDirOverride;

using testing::read_text;
using testing::write_text;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Every match of `pattern`'s first group in `text`.
std::set<std::string> matches(const std::string& text, const std::string& pattern) {
  std::set<std::string> found;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    found.insert((*it)[1]);
  return found;
}

// A results folder of two points and a data folder holding only what is copied into it (no plot
// script: the report says the plots failed).
class ReportTest : public testing::ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    results_ = root_ / "results/tiny";
    write_text(results_ / "manifest.json", R"({"schema_version": 1, "experiment": "tiny"})");
    write_text(results_ / "results.jsonl",
               "{\"point\": \"a1\", \"status\": \"ok\", \"param.impostor.camera\": \"pinhole\", "
               "\"metrics.coverage\": 0.5, \"metrics.covered\": 1, \"metrics.truth_hits\": 2}\n"
               "{\"point\": \"b2\", \"status\": \"ok\", \"param.impostor.camera\": \"spoc\", "
               "\"metrics.coverage\": 1.0, \"metrics.covered\": 2, \"metrics.truth_hits\": 2}\n");
    std::filesystem::create_directories(root_ / "data");
  }
  void copy_docs() {
    std::filesystem::create_directories(root_ / "data/docs");
    for (const char* page : kDefinitionPages)
      std::filesystem::copy_file(docs_ / page, root_ / "data/docs" / page);
  }
  const std::filesystem::path docs_ = data_directory() / "docs";  // the build's, before overrides
  std::filesystem::path results_;
};

TEST_F(ReportTest, HeadsLinkTheFoldersOwnCopyOfTheDefinitions) {
  copy_docs();
  const DataDirOverride data((root_ / "data").string());
  write_report(results_);
  const std::string md = read_text(results_ / "report.md");
  const std::string html = read_text(results_ / "report.html");
  for (const char* page : kDefinitionPages)
    EXPECT_EQ(read_text(results_ / page), read_text(docs_ / page)) << page;

  // Every anchor the report names is a heading of metrics.md, in the Markdown and in the HTML.
  const std::set<std::string> anchors = matches(md, R"(\]\(metrics\.md#([a-z0-9_-]+) ")");
  EXPECT_TRUE(anchors.contains("coverage")) << md;
  const std::vector<std::string> ids = heading_ids(read_text(results_ / "metrics.md"));
  const std::string metrics_html = read_text(results_ / "metrics.html");
  for (const std::string& anchor : anchors) {
    EXPECT_NE(std::find(ids.begin(), ids.end(), anchor), ids.end()) << anchor;
    EXPECT_TRUE(has(html, "href=\"metrics.html#" + anchor + "\" title=\"")) << anchor;
    EXPECT_TRUE(has(metrics_html, "id=\"" + anchor + "\"")) << anchor;
  }
  // Rendered, not pasted: no Markdown link or code span is left as text, and the table sorts.
  EXPECT_FALSE(has(html, "](")) << html;
  EXPECT_FALSE(has(html, "`")) << html;
  EXPECT_TRUE(has(html, "<th>impostor.camera</th>")) << html;
  EXPECT_TRUE(has(html, "<td>50.00% (1/2)</td>")) << html;
  EXPECT_TRUE(has(html, "button.className = 'sort'")) << html;
}

TEST_F(ReportTest, WithoutTheDocsTheHeadsAreNotLinkedAndTheReportSaysSo) {
  const DataDirOverride data((root_ / "data").string());
  write_report(results_);
  const std::string md = read_text(results_ / "report.md");
  const std::string html = read_text(results_ / "report.html");
  EXPECT_FALSE(has(md, "metrics.md#")) << md;
  EXPECT_FALSE(has(html, "<a ")) << html;
  EXPECT_TRUE(has(md, "The heads link to no definitions")) << md;
  EXPECT_TRUE(has(md, (root_ / "data/docs/metrics.md").string())) << md;
  EXPECT_FALSE(std::filesystem::exists(results_ / "metrics.html"));
  EXPECT_TRUE(has(html, "<td>50.00% (1/2)</td>")) << html;
}

// A carried page links only to itself and the other carried pages, at ids they have: a link from
// docs/metrics.md to a page the folder does not carry would break in every copied folder.
TEST(ReportDefinitions, CarriedPagesLinkOnlyWithinThemselves) {
  const std::filesystem::path docs = data_directory() / "docs";
  const std::set<std::string> pages(std::begin(kDefinitionPages), std::end(kDefinitionPages));
  std::map<std::string, std::vector<std::string>> ids;
  for (const std::string& page : pages) ids[page] = heading_ids(read_text(docs / page));
  for (const std::string& page : pages) {
    const std::string html = markdown_to_html(read_text(docs / page), pages);
    for (const std::string& href : matches(html, R"(href="([^"]*)\")")) {
      const size_t hash = href.find('#');
      std::string target = href.substr(0, hash);
      if (target.empty())
        target = page;
      else if (target.ends_with(".html"))
        target = target.substr(0, target.size() - 5) + ".md";
      ASSERT_TRUE(pages.contains(target)) << page << " links " << href;
      if (hash == std::string::npos) continue;
      const std::string fragment = href.substr(hash + 1);
      EXPECT_NE(std::find(ids[target].begin(), ids[target].end(), fragment), ids[target].end())
          << page << " links " << href;
    }
  }
}

// A point that answers no ray has no error: a dash in both error columns, not 0.0000; its
// false hits are over the rays the truth misses and its wrong surfaces over the truth hits.
TEST_F(ReportTest, AnUndefinedErrorIsADashAndSharesShowTheScenesDenominators) {
  write_text(results_ / "results.jsonl",
             "{\"point\": \"none\", \"status\": \"ok\", \"metrics.coverage\": 0.0, "
             "\"metrics.covered\": 0, \"metrics.truth_hits\": 198, \"metrics.truth_misses\": 2, "
             "\"metrics.hits\": 1, \"metrics.both_hit\": 0, \"metrics.false_hits\": 1, "
             "\"metrics.false_hit_rate\": 0.5, \"metrics.wrong_surfaces\": 0, "
             "\"metrics.wrong_surface_rate\": 0.0, \"metrics.position_error_mean\": null, "
             "\"metrics.position_error_all_mean\": 1.0}\n");
  const DataDirOverride data((root_ / "data").string());
  write_report(results_);
  const std::string md = read_text(results_ / "report.md");
  EXPECT_TRUE(has(md, "| 50.00% (1/2) | 0.00% (0/198) | 1.0000 | — |")) << md;
  EXPECT_FALSE(has(md, "0.0000")) << md;
}

}  // namespace
}  // namespace occam
