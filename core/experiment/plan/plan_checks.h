#pragma once
// The plan's checks before any work: what would otherwise fail only after the captures, or make
// a sweep too large for planning or a point too large for memory, each at its key's place.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cameras/camera.h"
#include "experiment/plan/plan.h"
#include "experiment/spec/descriptor.h"
#include "experiment/spec/point_settings.h"
#include "scene/shape_parameters.h"

namespace occam {

// A method the camera cannot run, and a camera (as placed, with the user's parameters) whose
// image holds no vertex of the object.
void check_method_and_view(const std::map<std::string, LocatedValue>& located,
                           const PointSettings& settings, const Camera<double>& camera,
                           const std::vector<glm::dvec3>& vertices);

// The sweep's size before any point is built: a product of axes that runs to millions would
// exhaust memory in planning alone.
void check_point_count(const Descriptor& d, size_t max_points);

// A swept camera key varies only points of that camera (or whose face maps it captures); with
// none, the axis does nothing.
void check_camera_axes_apply(const Descriptor& d, const Plan& plan);

// One impostor of `res` x `res` texels within the image memory budget (OCCAM_MEMORY_BUDGET_MIB).
void check_image_memory(const std::map<std::string, LocatedValue>& located, int64_t res);

// Analytic truth only where a closed form exists (a procedural object, or a smooth glass) and
// the object stays where it was made.
void check_truth(const std::map<std::string, LocatedValue>& located, const PointSettings& settings,
                 const ShapeParams& shape);

}  // namespace occam
