#include "experiment/plan/stage_keys.h"

#include <fmt/format.h>

#include "experiment/plan/canonical.h"
#include "experiment/plan/plan.h"

namespace occam {

namespace {

bool answered_by_envmap(const Point& p) {
  return answers_from_cube(p.settings.intersect.method);
}

}  // namespace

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

std::string truth_key_of(const Point& p, const std::vector<Frame>& frames, size_t f) {
  if (!p.settings.metrics.ground_truth) return "";
  const Frame& frame = frames[f];
  const std::string base = p.settings.metrics.truth == Truth::kAnalytic
                               ? hash_hex(frame.scene_key + "/analytic")
                               : frame.scene_key;
  return p.has_eye_path() ? hash_hex(base + "/eye/" + value_json(frame.eye)) : base;
}

std::string reference_key_of(const Point& p, const std::vector<Frame>& frames, size_t f) {
  if (!p.settings.metrics.ground_truth) return "";
  // The reference has its own resolution: the impostor's matters only to a band in its texels.
  const MetricsSettings& m = p.settings.metrics;
  const std::string band_res =
      m.band_unit == LengthUnit::kTexels
          ? "/band_texels_of/" + std::to_string(p.settings.impostor.resolution)
          : "";
  return hash_hex(frames[f].truth_key + "/reference/" + std::to_string(m.reference_resolution) +
                  band_res + "/" + canonical_of(p.params, "metrics.band"));
}

std::string capture_key_of(const Point& p, const std::vector<Frame>& frames, size_t f) {
  if (answered_by_envmap(p)) return "";
  // Frames of one capture share its key: the parameters are the point's, filtered once.
  if (f > 0 && frames[f].capture_frame == frames[f - 1].capture_frame)
    return frames[f - 1].capture_key;
  const std::string& camera = p.settings.impostor.camera;
  std::map<std::string, ParamValue> capture;  // what a capture depends on besides the scene
  for (const auto& [k, v] : p.params)
    if ((k.rfind("impostor.", 0) == 0 && k.rfind("impostor.capture_", 0) != 0) ||
        k.rfind(camera + ".", 0) == 0 || k == "metrics.capture_error")
      capture[k] = v;
  return hash_hex(frames[frames[f].capture_frame].scene_key + canonical_of(capture));
}

std::string envmap_key_of(const Point& p, const std::vector<Frame>& frames, size_t f) {
  if (!answered_by_envmap(p)) return "";
  // A probe off the reflector's centre is another cube map; at the centre, envmap's.
  const glm::dvec3& offset = p.settings.intersect.probe.probe_offset;
  const std::string probe =
      offset == glm::dvec3(0.0)
          ? ""
          : fmt::format("/probe/{:.17g},{:.17g},{:.17g}", offset.x, offset.y, offset.z);
  return hash_hex(frames[frames[f].capture_frame].scene_key + "/envmap/" +
                  std::to_string(p.settings.impostor.resolution) + probe);
}

}  // namespace occam
