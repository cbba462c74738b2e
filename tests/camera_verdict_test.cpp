// The report's first section (core/experiment/report/camera_verdict.h): per scene, the non-pinhole
// camera's best point against the pinhole's, with the counts, whichever of them wins.
#include "experiment/report/camera_verdict.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/scratch_folder.h"

namespace occam {
namespace {

// A results.jsonl row with the counts the section reads.
nlohmann::json row(const std::string& object, const std::string& camera, const std::string& method,
                   const std::string& point, int band_covered, int hidden_covered,
                   const std::string& status = "ok") {
  return {{"point", point},
          {"status", status},
          {"param.scene.object", object},
          {"param.impostor.camera", camera},
          {"param.intersect.method", method},
          {"metrics.truth_hits", 1000},
          {"metrics.band_covered", band_covered},
          {"metrics.band_truth_hits", 200},
          {"metrics.hidden_covered", hidden_covered},
          {"metrics.hidden_truth_hits", 50}};
}

// A results folder without point images: the section has no image strips.
const std::filesystem::path kNoFolder = "no-such-results-folder";

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CameraVerdict, HowGlassIsAnsweredIsNoPartOfTheScene) {
  // Two exit methods through one glass (experiment/plan/key_rules.h): one scene, one sentence;
  // another glass index is another scene.
  std::vector<nlohmann::json> rows = {row("procedural:sphere", "pinhole", "curve", "p1", 160, 6),
                                      row("procedural:sphere", "spoc", "curve", "s1", 190, 30),
                                      row("procedural:sphere", "spoc", "curve", "s2", 170, 20)};
  rows[0]["param.scene.exit"] = "exact";
  rows[1]["param.scene.exit"] = "tir_k";
  rows[1]["param.scene.max_bounces"] = 3;
  rows[2]["param.scene.exit"] = "exact";
  for (nlohmann::json& r : rows) r["param.scene.eta"] = 1.5;
  const std::string one = camera_verdict_section(rows, kNoFolder);
  EXPECT_EQ(one.find("- **sphere**"), one.rfind("- **sphere**")) << one;
  EXPECT_TRUE(has(one, "spoc 95.0% (190 of 200), pinhole 80.0% (160 of 200)")) << one;
  rows[2]["param.scene.eta"] = 2.4;
  rows.push_back(rows[0]);
  rows.back()["param.scene.eta"] = 2.4;
  rows.back()["point"] = "p2";
  const std::string two = camera_verdict_section(rows, kNoFolder);
  EXPECT_NE(two.find("- **sphere**"), two.rfind("- **sphere**")) << two;
}

TEST(CameraVerdict, NamesTheWinnerPerSceneWithCounts) {
  const std::vector<nlohmann::json> rows = {
      // An occluder scene where the SPOC wins: its best point by band is the curve one.
      row("procedural:two_spheres", "pinhole", "curve", "p1", 160, 6),
      row("procedural:two_spheres", "pinhole", "hierarchical", "p2", 170, 7),
      row("procedural:two_spheres", "spoc", "hierarchical", "s1", 180, 20),
      row("procedural:two_spheres", "spoc", "curve", "s2", 190, 35),
      row("procedural:two_spheres", "spoc", "curve", "s3", 199, 49, "failed"),  // not counted
      row("procedural:two_spheres", "cube", "envmap", "e1", 0, 0),              // no depth impostor
      // A mesh where it loses.
      row("assimp:PLY/Wuson.ply", "pinhole", "curve", "p3", 150, 8),
      row("assimp:PLY/Wuson.ply", "spoc", "curve", "s4", 140, 3)};
  const std::string md = camera_verdict_section(rows, kNoFolder);
  EXPECT_TRUE(has(md,
                  "- **two_spheres**: the spoc answers more hidden points and more rays of "
                  "the silhouette band than the pinhole."))
      << md;
  EXPECT_TRUE(has(md,
                  "spoc (curve) 70.0% (35 of 50), pinhole (hierarchical) 14.0% (7 of 50): "
                  "5.0 times as many"))
      << md;
  EXPECT_TRUE(has(md, "Silhouette band: spoc 95.0% (190 of 200), pinhole 85.0% (170 of 200)"))
      << md;
  EXPECT_TRUE(has(md,
                  "- **Wuson.ply**: the spoc answers fewer hidden points and fewer rays of "
                  "the silhouette band than the pinhole."))
      << md;
  EXPECT_FALSE(has(md, "cube")) << md;
  EXPECT_FALSE(has(md, "49 of 50")) << md;
  // Scenes in the order of the rows.
  EXPECT_LT(md.find("two_spheres"), md.find("Wuson.ply"));
}

TEST(CameraVerdict, NothingToCompareWithoutAPinholeAndAnotherCamera) {
  EXPECT_EQ(
      camera_verdict_section({row("procedural:torus", "spoc", "curve", "s", 10, 1)}, kNoFolder),
      "");
  EXPECT_EQ(camera_verdict_section({row("procedural:torus", "pinhole", "curve", "p", 10, 1),
                                    row("procedural:sphere", "spoc", "curve", "s", 10, 1)},
                                   kNoFolder),
            "");
}

TEST(CameraVerdict, APinholeThatAnswersNoHiddenPointIsNoDivision) {
  const std::string md =
      camera_verdict_section({row("procedural:two_spheres", "pinhole", "curve", "p", 100, 0),
                              row("procedural:two_spheres", "spoc", "curve", "s", 100, 5)},
                             kNoFolder);
  EXPECT_TRUE(has(md,
                  "spoc (curve) 10.0% (5 of 50), pinhole (curve) 0.0% (0 of 50): against "
                  "none"))
      << md;
  EXPECT_TRUE(has(md, "the spoc answers more hidden points and as many rays")) << md;
}

class CameraVerdictImages : public testing::ScratchFolderTest {};

// The two points compared, side by side, where the run wrote their images.
TEST_F(CameraVerdictImages, ShowsTheComparedPointsImages) {
  for (const char* id : {"p", "s"}) {
    std::filesystem::create_directories(root_ / id);
    std::ofstream(root_ / id / "reflection.png") << "png";
  }
  const std::string md =
      camera_verdict_section({row("procedural:two_spheres", "pinhole", "curve", "p", 100, 1),
                              row("procedural:two_spheres", "spoc", "curve", "s", 120, 5)},
                             root_);
  EXPECT_TRUE(has(md,
                  "| pinhole (curve, `p`) | ![](p/reflection.png) | ![](p/truth.png) | "
                  "![](p/error.png) |"))
      << md;
  EXPECT_TRUE(has(md, "| spoc (curve, `s`) | ![](s/reflection.png)")) << md;
  EXPECT_LT(md.find("pinhole (curve, `p`)"), md.find("spoc (curve, `s`)"));
}

}  // namespace
}  // namespace occam
