#include "experiment/plan/stage_keys.h"

#include <fmt/format.h>

#include "experiment/plan/canonical.h"
#include "experiment/plan/plan.h"

namespace occam {

namespace {

bool answered_by_cube(const Point& p) {
  return answers_from_cube(p.settings.intersect.method);
}

bool answered_by_impostor(const Point& p) {
  return answers_from_impostor(p.settings.intersect.method);
}

}  // namespace

std::string key_from_upstream(StageId stage, const Point& p, const std::vector<Frame>& frames,
                              size_t f) {
  const StageDef& def = stage_def(stage);
  if (def.runs_for && !def.runs_for(p.settings)) return "";
  std::string inputs;
  for (StageId up : def.upstream) {
    const StageDef& input = stage_def(up);
    if (!input.make_key) continue;
    const std::string& key = stage_key(input, p.settings, frames[f]);
    if (key.empty() && !(input.runs_for && !input.runs_for(p.settings))) return "";
    inputs += key + "/";
  }
  return hash_hex(inputs + std::string(def.record_name) + "/" + p.parameters_of(stage));
}

std::string scene_key_of(const Point& p, const std::vector<Frame>& frames, size_t f) {
  const Frame& frame = frames[f];
  const std::string wobble =
      frame.wobble_frame == 0
          ? ""
          : fmt::format("/wobble/{:.17g},{:.17g},{:.17g}/{}", frame.wobble.amplitude,
                        frame.wobble.wavenumber, frame.wobble.rate, frame.wobble_frame);
  return frame.pose == glm::dmat4(1.0) && wobble.empty()
             ? p.scene_key
             : hash_hex(p.scene_key + "/pose/" + pose_json(frame.pose) + wobble);
}

std::string rays_key_of(const Point& p, const std::vector<Frame>& frames, size_t f) {
  const Frame& frame = frames[f];
  const std::string truth =
      p.settings.metrics.ground_truth ? "/truth/" + p.parameters_of(StageId::kGroundTruth) : "";
  return hash_hex(frame.key(StageId::kScene) + "/rays/" + p.parameters_of(StageId::kRefraction) +
                  "/eye/" + value_json(frame.eye) + truth);
}

std::string truth_key_of(const Point& p, const std::vector<Frame>& frames, size_t f) {
  return p.settings.metrics.ground_truth ? frames[f].key(StageId::kRefraction) : "";
}

std::string capture_key_of(const Point& p, const std::vector<Frame>& frames, size_t f) {
  if (!answered_by_impostor(p)) return "";
  // Frames of one capture share its key: the parameters are the point's, filtered once.
  if (f > 0 && frames[f].capture_frame == frames[f - 1].capture_frame)
    return frames[f - 1].key(StageId::kCapture);
  return hash_hex(frames[frames[f].capture_frame].key(StageId::kScene) +
                  p.parameters_of(StageId::kCapture));
}

std::string eye_buffer_key_of(const Point& p, const std::vector<Frame>& frames, size_t f) {
  if (p.settings.intersect.method != Method::kSsr) return "";
  return hash_hex(frames[f].key(StageId::kScene) + "/eye_buffer/" + value_json(frames[f].eye) +
                  p.parameters_of(StageId::kEyeBuffer));
}

std::string envmap_key_of(const Point& p, const std::vector<Frame>& frames, size_t f) {
  if (!answered_by_cube(p)) return "";
  return hash_hex(frames[frames[f].capture_frame].key(StageId::kScene) + "/envmap/" +
                  p.parameters_of(StageId::kEnvmapCapture));
}

}  // namespace occam
