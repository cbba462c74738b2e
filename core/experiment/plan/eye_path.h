#pragma once
// Eye paths ([scene.eye_path]): the eyes of a point's frames. The impostor is placed and captured
// once, for scene.eye; every frame has its own secondary rays, ground truth and reference, and is
// scored on the one capture. Kinds: an orbit of scene.eye about the reflector centre, a dolly
// toward or away from it, a line from scene.eye to an end point, and a list of positions.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "experiment/plan/frame.h"
#include "experiment/spec/frame_sections.h"
#include "experiment/spec/point_settings.h"
#include "params/param.h"

namespace occam {

// The frames of one point from its values (schema defaults filled in; `located` gives their
// places, `settings` the same values typed); `given` holds the keys the
// descriptor or --set gave, so a key of another kind is an error at its place. Without a path:
// one frame at scene.eye. Each eye must have a specular point on the reflector.
std::vector<Frame> eye_path_frames(const std::map<std::string, LocatedValue>& located,
                                   const PointSettings& settings,
                                   const std::set<std::string>& given);

// Whether a path key is part of the point: kind always when there is a path, the others when they
// belong to the point's kind.
bool eye_path_key_applies(const std::string& key, const std::string& kind);

}  // namespace occam
