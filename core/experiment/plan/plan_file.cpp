#include "experiment/plan/plan_file.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "experiment/plan/stage_table.h"
#include "io/atomic_file.h"
#include "store/store_layout.h"
#include "util/error.h"

namespace occam {

void write_plan_file(const std::filesystem::path& dir, const Plan& plan) {
  nlohmann::json points = nlohmann::json::array();
  for (const Point& p : plan.points) {
    nlohmann::json frames = nlohmann::json::array();
    for (const Frame& f : p.frames) {
      nlohmann::json frame = {{"eye", {f.eye.x, f.eye.y, f.eye.z}},
                              {"angle_deg", f.angle_deg},
                              {"capture_frame", f.capture_frame}};
      for (const StageDef& stage : stage_table())
        if (stage.make_key) frame[stage.key_name] = f.key(stage.id);
      frames.push_back(std::move(frame));
    }
    points.push_back({{"id", p.id},
                      {"params", nlohmann::json::parse(p.canonical)},
                      {"scene_key", p.scene_key},
                      {"capture_key", p.capture_key},
                      {"envmap_key", p.envmap_key},
                      {"frames", frames}});
  }
  // Concurrent shards write the same content; the rename keeps any reader from a torn file.
  write_text_atomically(dir / store::kPlanFile, nlohmann::json{{"points", points}}.dump(1) + "\n");
}

Plan read_plan_file(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / store::kPlanFile;
  std::ifstream in(path);
  if (!in)
    throw Error(SourceLocation{path.string()},
                "no plan here: expected a results folder written by `occam run` or `occam submit`");
  Plan plan;
  try {
    const nlohmann::json file = nlohmann::json::parse(in);  // outlives the loop over it
    for (const nlohmann::json& j : file.at("points")) {
      Point p;
      p.id = j.at("id").get<std::string>();
      p.canonical = j.at("params").dump();
      p.scene_key = j.at("scene_key").get<std::string>();
      if (j.contains("frames")) {
        for (const nlohmann::json& f : j.at("frames")) {
          Frame frame;
          for (int k = 0; k < 3; ++k) frame.eye[k] = f.at("eye").at(k).get<double>();
          frame.angle_deg = f.at("angle_deg").get<double>();
          frame.capture_frame = f.at("capture_frame").get<size_t>();
          for (const StageDef& stage : stage_table()) {
            // Plans written before the rays and the eye buffer had keys of their own: the rays'
            // is the truth's, or the eye's; no point of theirs read an eye buffer.
            const bool added_since =
                stage.id == StageId::kRefraction || stage.id == StageId::kEyeBuffer;
            if (added_since && !f.contains(stage.key_name)) continue;
            if (stage.make_key) frame.key(stage.id) = f.at(stage.key_name).get<std::string>();
          }
          std::string& rays = frame.key(StageId::kRefraction);
          if (rays.empty()) {
            const std::string& truth = frame.key(StageId::kGroundTruth);
            rays = truth.empty() ? p.scene_key + "/rays/" + f.at("eye").dump() : truth;
          }
          p.frames.push_back(std::move(frame));
        }
      }
      p.capture_key = j.at("capture_key").get<std::string>();
      p.envmap_key = j.at("envmap_key").get<std::string>();
      if (!j.contains("frames")) {  // plans written before eye paths: one frame, the scene's
        Frame frame;
        using enum StageId;
        frame.key(kScene) = p.scene_key;
        frame.key(kGroundTruth) = j.at("truth_key").get<std::string>();
        frame.key(kRefraction) =
            frame.key(kGroundTruth).empty() ? p.scene_key + "/rays" : frame.key(kGroundTruth);
        frame.key(kReference) = j.value("reference_key", "");  // and before the reference stage
        frame.key(kCapture) = p.capture_key;
        frame.key(kEnvmapCapture) = p.envmap_key;
        p.frames.push_back(std::move(frame));
      }
      plan.points.push_back(std::move(p));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(SourceLocation{path.string()}, std::string("malformed plan file: ") + e.what());
  }
  return plan;
}

}  // namespace occam
