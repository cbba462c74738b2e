#pragma once
// The on_error capture policy's cheap estimate: how far the object has moved in the impostor
// image since its last capture, measured on a few of its vertices projected by the impostor camera
// of that capture. No capture or trace is needed, so the plan decides every frame's capture
// before any work.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "cameras/camera.h"
#include "experiment/plan/frame.h"
#include "math/bounds.h"

namespace occam {

// The largest image displacement, in texels, of the vertices `then` (at the capture) and `now`
// (the same vertices at a later frame), both projected by `camera`; empty when a vertex leaves
// the camera's domain, which no estimate bounds.
std::optional<double> screen_motion_texels(const Camera<double>& camera,
                                           const std::vector<glm::dvec3>& then,
                                           const std::vector<glm::dvec3>& now);

// Sets each frame's capture_frame and capture_motion_texels under on_error: frame 0 captures, and
// a later frame captures again when the estimate against the last capture passes `threshold`
// texels (or cannot be made). `vertices_at(f)` gives the sample vertices where frame f has them,
// `camera_at(f)` the impostor camera a capture at frame f places.
void plan_on_error_captures(
    std::vector<Frame>& frames, double threshold,
    const std::function<std::vector<glm::dvec3>(size_t)>& vertices_at,
    const std::function<std::unique_ptr<Camera<double>>(size_t)>& camera_at);

// capture_policy = "on_error" over a point's frames: the estimate on up to 64 of the object's
// `vertices` (with their rest `normals`), moved and wobbled as each frame has them; a capture at
// frame f places its camera (`place`) on `bounds` moved by that frame's pose (a wobble's sphere is
// taken as the rest shape's).
void plan_on_error(
    std::vector<Frame>& frames, double threshold, const BoundingSphere& bounds,
    const std::vector<glm::dvec3>& vertices, const std::vector<glm::dvec3>& normals,
    const std::function<std::unique_ptr<Camera<double>>(const BoundingSphere&)>& place);

}  // namespace occam
