#pragma once
// The scene a point answers: its scene.* and shape.* keys, less those that choose how glass is
// answered (the exit method, its face maps and bounces) or what a mesh import may take. Points
// that differ only in those answer the same rays of the same scene, so they share a Pareto front,
// a plot panel and the report's camera verdict. One rule for all three: the report reads it here,
// the plots from columns.json ("not_scene_keys", experiments/plot_results.py).
#include <algorithm>
#include <array>
#include <string_view>

namespace occam {

inline constexpr std::array<std::string_view, 7> kNotSceneKeys = {"scene.exit",
                                                                  "scene.back_face_resolution",
                                                                  "scene.face_map_camera",
                                                                  "scene.face_map_capture",
                                                                  "scene.face_layer_pairs",
                                                                  "scene.max_bounces",
                                                                  "scene.import_memory"};

// `key` is a descriptor key ("scene.eta", not "param.scene.eta").
inline bool is_scene_key(std::string_view key) {
  return (key.starts_with("scene.") || key.starts_with("shape.")) &&
         std::find(kNotSceneKeys.begin(), kNotSceneKeys.end(), key) == kNotSceneKeys.end();
}

}  // namespace occam
