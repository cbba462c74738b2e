#pragma once
// The one reference every camera and method of a scene is scored against, so that the shares of
// one results table have the same denominators: the pinhole at the impostor centre fitted to the
// object's bounding sphere, its exact capture and silhouette band, and per ground-truth ray
// whether the truth point lies in that band and whether it is hidden from the centre.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "cameras/camera.h"
#include "groundtruth/embree_tracer.h"
#include "impostor/impostor_image.h"
#include "params/param.h"
#include "reflect/secondary_rays.h"
#include "scene/scene.h"

namespace occam {

// The reference's camera model: band and hidden coverage are measured against it, so it is also
// the camera every other impostor is compared with (experiment/report/camera_verdict.h).
inline constexpr const char* kReferenceCameraModel = "pinhole";

struct ReferenceOptions {
  // The reference's own (metrics.reference_resolution), not the impostor's: its band and hidden
  // set are then the same at every impostor resolution.
  int resolution = 512;
  double band_width = 0;    // the band's half width, world units (0: the edge texels alone)
  double depth_jump = 0.1;  // bounding radii: a larger step between neighbours is an edge
  // The truth's Hit::triangle names a triangle of the object's mesh (not so for analytic truth,
  // whose triangle is a primitive): hidden credit may then compare it with a texel's.
  bool truth_triangles = true;
};

struct ReferenceSet {
  ReferenceOptions options;
  glm::dvec3 centre{0.0};  // the impostor centre, the reference camera's eye
  BoundingSphere bounds;   // the object's, which the camera is fitted to
  // The scene's tracer, to test other points' visibility from the centre (hidden credit); the
  // run's caches hold it as long as the reference.
  const EmbreeTracer* tracer = nullptr;
  ParamSet camera_params;  // the pinhole's parameters, as placed
  std::unique_ptr<Camera<double>> camera;
  ImpostorImage image;        // exact capture through `camera`
  std::vector<uint8_t> band;  // per reference texel
  // Per secondary ray (0 where the truth misses): the truth point is in the band / hidden from
  // the centre; the distance from the centre to the first surface toward the truth point.
  std::vector<uint8_t> in_band, hidden;
  std::vector<double> first_surface;
  size_t band_truth_hits = 0, hidden_truth_hits = 0;
  double texel_footprint = 0;  // world size of one reference texel at the object centre's depth
  int band_texels = 0;         // the band's half width in reference texels (band_texels_for)
};

// World size of one texel, at the object centre's depth, of the reference's pinhole placed at
// `centre` with `resolution` texels a side: the unit of lengths given in texels.
double pinhole_texel_footprint(const glm::dvec3& centre, const BoundingSphere& bounds,
                               int resolution);

// A half width in world units as whole texels of `footprint`: rounded, at least 1 where the width
// is above 0.
int band_texels_for(double width, double footprint);

ReferenceSet build_reference_set(const Scene& scene, const EmbreeTracer& tracer,
                                 const BoundingSphere& bounds, const glm::dvec3& centre,
                                 const SecondaryRays& rays, std::span<const Hit> truth,
                                 const ReferenceOptions& options);

}  // namespace occam
