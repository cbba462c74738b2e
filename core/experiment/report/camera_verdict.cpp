#include "experiment/report/camera_verdict.h"

#include <map>
#include <optional>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "experiment/plan/key_rules.h"
#include "metrics/reference_set.h"
#include "store/columns.h"
#include "store/store_layout.h"

namespace occam {
namespace {

// A share with its counts: covered of total.
struct Counted {
  size_t covered = 0, total = 0;
  double share() const { return total ? double(covered) / double(total) : 0.0; }
};

// The point that stands for one camera on one scene.
struct CameraPoint {
  std::string camera, method, point;
  Counted band, hidden;
  size_t truth_hits = 0;
};

size_t count_of(const nlohmann::json& row, const Column& c) {
  const auto it = row.find(c.name);
  return it != row.end() && it->is_number() ? it->get<size_t>() : 0;
}

std::string text_of(const nlohmann::json& row, const std::string& key) {
  const auto it = row.find(key);
  return it != row.end() && it->is_string() ? it->get<std::string>() : std::string();
}

bool is_impostor_camera(const std::string& name) {
  for (const CameraEntry& e : camera_registry())
    if (e.name == name) return true;
  return false;
}

// The scene a point answers (experiment/plan/key_rules.h), as the plots' fronts take it.
std::string scene_of(const nlohmann::json& row) {
  nlohmann::json key = nlohmann::json::object();
  for (auto it = row.begin(); it != row.end(); ++it) {
    if (!is_parameter_column(it.key())) continue;
    const std::string_view k = parameter_key(it.key());
    if (is_scene_key(k)) key[std::string(k)] = *it;
  }
  return key.dump();
}

// The scene's object, without its source or folders ("assimp:PLY/Wuson.ply" -> "Wuson.ply").
std::string scene_name(const nlohmann::json& row) {
  std::string object = text_of(row, "param.scene.object");
  object = object.substr(object.find_last_of(":/") + 1);
  return object.empty() ? "the scene" : object;
}

bool better(const CameraPoint& a, const CameraPoint& b) {
  if (a.band.share() != b.band.share()) return a.band.share() > b.band.share();
  return a.hidden.share() > b.hidden.share();
}

std::string counted(const Counted& c) {
  return fmt::format("{:.1f}% ({} of {})", 100.0 * c.share(), c.covered, c.total);
}

// How many more: "5.4 times as many", "fewer", "as many", "none for the baseline".
std::string ratio(const Counted& mine, const Counted& theirs) {
  if (mine.covered == theirs.covered) return "as many";
  if (mine.covered < theirs.covered) return "fewer";
  if (theirs.covered == 0) return "against none";
  return fmt::format("{:.1f} times as many", double(mine.covered) / double(theirs.covered));
}

// Who answers more, on the two counts.
std::string verdict(const CameraPoint& c, const CameraPoint& ref) {
  const auto more = [](size_t a, size_t b) { return a > b ? "more" : a < b ? "fewer" : "as many"; };
  return fmt::format(
      "the {} answers {} hidden points and {} rays of the silhouette band than the {}", c.camera,
      more(c.hidden.covered, ref.hidden.covered), more(c.band.covered, ref.band.covered),
      ref.camera);
}

std::string image_row(const CameraPoint& c, const std::filesystem::path& dir) {
  if (!std::filesystem::exists(store::point_dir(dir, c.point) / "reflection.png")) return "";
  return fmt::format(
      "| {0} ({1}, `{2}`) | ![]({2}/reflection.png) | ![]({2}/truth.png) | ![]({2}/error.png) |\n",
      c.camera, c.method, c.point);
}

}  // namespace

std::string camera_verdict_section(const std::vector<nlohmann::json>& rows,
                                   const std::filesystem::path& dir) {
  using namespace column;
  // Per scene, in the order of the rows: each camera's best point, and the reference camera.
  std::vector<std::string> order;
  std::map<std::string, std::map<std::string, CameraPoint>> best;
  std::map<std::string, std::string> name;
  for (const nlohmann::json& row : rows) {
    const std::string camera = text_of(row, "param.impostor.camera");
    if (text_of(row, kStatus.name) != "ok" || !is_impostor_camera(camera)) continue;
    const CameraPoint p{
        camera,
        text_of(row, "param.intersect.method"),
        text_of(row, kPoint.name),
        {count_of(row, kMetricsBandCovered), count_of(row, kMetricsBandTruthHits)},
        {count_of(row, kMetricsHiddenCovered), count_of(row, kMetricsHiddenTruthHits)},
        count_of(row, kMetricsTruthHits)};
    if (p.band.total == 0 && p.hidden.total == 0) continue;  // the eye sees nothing of it
    const std::string scene = scene_of(row);
    if (!best.contains(scene)) {
      order.push_back(scene);
      name[scene] = scene_name(row);
    }
    auto& cameras = best[scene];
    if (!cameras.contains(camera) || better(p, cameras[camera])) cameras[camera] = p;
  }

  std::string md;
  for (const std::string& scene : order) {
    const auto& cameras = best[scene];
    const auto ref = cameras.find(kReferenceCameraModel);
    if (cameras.size() < 2 || ref == cameras.end()) continue;
    const CameraPoint& r = ref->second;
    std::string images;
    for (const auto& [camera, c] : cameras) {
      if (camera == r.camera) continue;
      md += fmt::format(
          "- **{}**: {}. Hidden points ({} of the scene's {} true hits): {} ({}) {}, {} ({}) {}: "
          "{}. Silhouette band: {} {}, {} {}.\n",
          name[scene], verdict(c, r), r.hidden.total, r.truth_hits, c.camera, c.method,
          counted(c.hidden), r.camera, r.method, counted(r.hidden), ratio(c.hidden, r.hidden),
          c.camera, counted(c.band), r.camera, counted(r.band));
      images += image_row(c, dir);
    }
    if (const std::string row = image_row(r, dir); !row.empty() && !images.empty())
      md += fmt::format(
          "\n| {} | reflection | ground truth | position error |\n|---|---|---|---|\n{}{}\n",
          name[scene], row, images);
  }
  if (md.empty()) return "";
  return "## Which camera answers more\n\nEach camera by its point of highest band coverage on "
         "the scene (\"band\": rays near the reference's silhouettes; \"hidden\": rays whose true "
         "hit no pinhole at the impostor centre sees, which only a non-pinhole impostor can "
         "store).\n\n" +
         md + "\n";
}

}  // namespace occam
