#pragma once
// The world points the precision tables measure on: in an object's ball, on pixel rays at chosen
// depths, beside the planes where a polyline ray turns, beside a SPOC's pole, beside the seams
// between a camera's projective pieces. Each draws from the caller's generator, so a fixed seed
// gives the same points.
#include <optional>
#include <random>
#include <vector>

#include "cameras/camera.h"
#include "cameras/image_pole.h"
#include "precision/float_precision.h"

namespace occam {

glm::dvec3 random_unit_vector(std::mt19937_64& rng);

// Points uniform in the ball, with random directions.
std::vector<PrecisionSample> ball_points(const glm::dvec3& center, double radius, size_t n,
                                         std::mt19937_64& rng);

// Points on rays of pixels uniform in the image, at depths log-uniform in [lo, hi] (the camera's
// own range where lo and hi are 0).
std::vector<PrecisionSample> depth_points(const Camera<double>& cam, size_t n, std::mt19937_64& rng,
                                          double lo = 0, double hi = 0);

// Points `offset` depth units (relative to the depth past 1) before and after each plane where a
// pixel's polyline turns.
std::vector<PrecisionSample> plane_points(const Camera<double>& cam, double offset, size_t n,
                                          std::mt19937_64& rng);

// How far apart, in pixels, float32 can tell image points near the image of x seen from `eye`:
// half a unit in the last place of the coordinates of x and of the eye, carried into the image
// at the camera's fastest axis speed there, plus half of one of the pixel coordinates'. No float
// computation resolves a seam or pole more finely; 0 where x does not project.
double float_resolution_px(const Camera<double>& cam, const glm::dvec3& x, const glm::dvec3& eye);

// Points whose reference-pinhole pixel lies `offset` pixels from the camera's pole; with
// `in_threshold`, `offset` times the radius below which the linear profile's jump at the pole
// outweighs the pixel budget: |D| float_resolution_px / budget (D the displacement, px).
std::vector<PrecisionSample> pole_points(const HasImagePole<double>& camera, double offset,
                                         size_t n, std::mt19937_64& rng, bool in_threshold = false);

// The projective piece (Camera::capture_passes) whose bounds (capture_piece_bounds) hold x
// deepest, in world units; -1 where the camera has one piece or none holds it.
int deepest_piece(const Camera<double>& cam, const glm::dvec3& x);

// A point of a seam between two projective pieces in the image, and the unit direction across
// it it was found along.
struct Seam {
  glm::dvec2 at, across;
};
// Up to `n` seam points, each found by bisection between two random pixels whose rays end in
// different pieces; none for cameras of one piece.
std::vector<Seam> find_seams(const Camera<double>& cam, size_t n, std::mt19937_64& rng);

// Points on rays of pixels `offset` pixels to either side of each seam point, at depths uniform
// in the camera's range; with `in_resolution`, `offset` times float_resolution_px there (seen
// from `eye`).
std::vector<PrecisionSample> seam_points(const Camera<double>& cam, const std::vector<Seam>& seams,
                                         double offset, std::mt19937_64& rng,
                                         bool in_resolution = false,
                                         const glm::dvec3& eye = glm::dvec3(0.0));

}  // namespace occam
