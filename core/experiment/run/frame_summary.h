#pragma once
// A point's frames, recorded and summed up from their metrics (the `frames` of metrics.json), each
// key its column's (store/column_list.h), so the writer and the readers spell it once: error
// against eye angle for an eye path (docs/metrics.md, "Eye paths"), and for a moving object what
// its capture policy costs and how much error builds up between captures ("Capture budgets").
#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"

namespace occam {

// Frame `index`'s record in "frames": its `metrics` with where its eye was, which capture
// answered it, what that capture cost at this frame (0 between captures), what the exact method
// cost (its BVH built and its rays traced) and what the frame costs a renderer (frame_ms).
nlohmann::json frame_json(const Frame& frame, size_t index, nlohmann::json metrics,
                          double capture_ms, double exact_bvh_ms, double exact_trace_ms);

// Coverage at the smallest eye angle and the angles at which it first falls 1 and 5 points below
// it, with what Pasman's model of the error needs: the object's radius and its distance from the
// impostor centre.
nlohmann::json view_summary(const Point& p, const nlohmann::json& frames, double centre_distance,
                            double bounding_radius);

// What a frame (its metrics, capture_ms set) costs a renderer that recaptures when it did: its
// capture and one call of the search on its rays, the call's fixed part (submit_ms) once and
// ns_per_ray for each ray.
double frame_ms(const nlohmann::json& frame);

// The capture policy's captures, capture time per frame, coverage and position error over the
// frames (mean and worst), and the exact method's time per frame (BVH build and trace).
nlohmann::json budget_summary(const Point& p, const nlohmann::json& frames);

}  // namespace occam
