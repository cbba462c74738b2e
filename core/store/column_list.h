// Every named column of results.csv and frames.csv: OCCAM_COLUMN(constant, name, unit, kind), or
// OCCAM_COUNT_COLUMN for a whole number of things (written as an integer). Included only by
// store/columns.h, which defines both to make a constant of each line and the list of them all;
// a field a point writes that is not here (nor in a family of store/columns.h) stops the tables
// with its name (core/experiment/run/result_table.cpp).
// Units: "fraction" is a share 0..1 (shown as %), "rays" a count of the eye's secondary rays,
// "pixels" of eye pixels; an empty unit is a name or a label.

// What the row is: its point, whether it finished, and why not.
OCCAM_COLUMN(kPoint, "point", "", kRecord)
OCCAM_COLUMN(kStatus, "status", "", kRecord)
OCCAM_COLUMN(kError, "error", "", kRecord)
// What planning warned of for the point (Point::warnings): a JSON array of messages.
OCCAM_COLUMN(kWarnings, "warnings", "", kRecord)
// Where and when the point was computed (a rerun that computes nothing keeps them).
OCCAM_COLUMN(kProvenanceVulkanDevice, "provenance.vulkan_device", "", kProvenance)
OCCAM_COLUMN(kProvenanceMachine, "provenance.machine", "", kProvenance)
OCCAM_COLUMN(kProvenanceFinished, "provenance.finished", "", kProvenance)

// A point's (or a frame's) method against the ground truth, or without it its counts and time
// (core/metrics/metrics_json.cpp, docs/metrics.md).
OCCAM_COLUMN(kMetricsAngleErrorDegMean, "metrics.angle_error_deg_mean", "degrees", kMetric)
OCCAM_COLUMN(kMetricsAngleErrorAllDegMean, "metrics.angle_error_all_deg_mean", "degrees", kMetric)
OCCAM_COLUMN(kMetricsBandCoverage, "metrics.band_coverage", "fraction", kMetric)
OCCAM_COUNT_COLUMN(kMetricsBandCovered, "metrics.band_covered", "rays", kMetric)
OCCAM_COUNT_COLUMN(kMetricsBandTruthHits, "metrics.band_truth_hits", "rays", kMetric)
OCCAM_COUNT_COLUMN(kMetricsBothHit, "metrics.both_hit", "rays", kMetric)
OCCAM_COUNT_COLUMN(kMetricsCellsMax, "metrics.cells_max", "count per ray", kMetric)
OCCAM_COLUMN(kMetricsCellsMean, "metrics.cells_mean", "count per ray", kMetric)
OCCAM_COLUMN(kMetricsCellsP95, "metrics.cells_p95", "count per ray", kMetric)
OCCAM_COLUMN(kMetricsCoverage, "metrics.coverage", "fraction", kMetric)
OCCAM_COUNT_COLUMN(kMetricsCovered, "metrics.covered", "rays", kMetric)
OCCAM_COUNT_COLUMN(kMetricsEndReasonsHit, "metrics.end_reasons.hit", "rays", kMetric)
OCCAM_COUNT_COLUMN(kMetricsEndReasonsLeftImage, "metrics.end_reasons.left_image", "rays", kMetric)
OCCAM_COUNT_COLUMN(kMetricsEndReasonsMissedBounds, "metrics.end_reasons.missed_bounds", "rays",
                   kMetric)
OCCAM_COUNT_COLUMN(kMetricsEndReasonsOutOfSteps, "metrics.end_reasons.out_of_steps", "rays",
                   kMetric)
OCCAM_COUNT_COLUMN(kMetricsEndReasonsOutsideDomain, "metrics.end_reasons.outside_domain", "rays",
                   kMetric)
OCCAM_COUNT_COLUMN(kMetricsEndReasonsRejected, "metrics.end_reasons.rejected", "rays", kMetric)
OCCAM_COLUMN(kMetricsFalseHitRate, "metrics.false_hit_rate", "fraction", kMetric)
OCCAM_COUNT_COLUMN(kMetricsFalseHits, "metrics.false_hits", "rays", kMetric)
OCCAM_COLUMN(kMetricsHiddenCoverage, "metrics.hidden_coverage", "fraction", kMetric)
OCCAM_COUNT_COLUMN(kMetricsHiddenCovered, "metrics.hidden_covered", "rays", kMetric)
OCCAM_COUNT_COLUMN(kMetricsHiddenTruthHits, "metrics.hidden_truth_hits", "rays", kMetric)
OCCAM_COLUMN(kMetricsHitRate, "metrics.hit_rate", "fraction", kMetric)
OCCAM_COLUMN(kMetricsHitToleranceWorld, "metrics.hit_tolerance_world", "world units", kMetric)
OCCAM_COUNT_COLUMN(kMetricsHits, "metrics.hits", "rays", kMetric)
OCCAM_COLUMN(kMetricsImagePsnrDb, "metrics.image_psnr_db", "dB", kMetric)
OCCAM_COLUMN(kMetricsImageRmse, "metrics.image_rmse", "colour (0..1)", kMetric)
OCCAM_COLUMN(kMetricsIntersectionWallMs, "metrics.intersection_wall_ms", "ms", kTiming)
OCCAM_COLUMN(kMetricsMethod, "metrics.method", "", kMetric)
OCCAM_COLUMN(kMetricsNormalErrorDegMean, "metrics.normal_error_deg_mean", "degrees", kMetric)
OCCAM_COLUMN(kMetricsNormalErrorAllDegMean, "metrics.normal_error_all_deg_mean", "degrees", kMetric)
OCCAM_COLUMN(kMetricsNsPerRay, "metrics.ns_per_ray", "ns", kTiming)
OCCAM_COLUMN(kMetricsPixelErrorMean, "metrics.pixel_error_mean", "reference pixels", kMetric)
OCCAM_COLUMN(kMetricsPixelErrorP95, "metrics.pixel_error_p95", "reference pixels", kMetric)
OCCAM_COLUMN(kMetricsPixelErrorAllMean, "metrics.pixel_error_all_mean", "reference pixels", kMetric)
OCCAM_COLUMN(kMetricsPixelErrorAllP95, "metrics.pixel_error_all_p95", "reference pixels", kMetric)
OCCAM_COLUMN(kMetricsPositionErrorMean, "metrics.position_error_mean", "bounding radii", kMetric)
OCCAM_COLUMN(kMetricsPositionErrorP95, "metrics.position_error_p95", "bounding radii", kMetric)
OCCAM_COLUMN(kMetricsPositionErrorAllMean, "metrics.position_error_all_mean", "bounding radii",
             kMetric)
OCCAM_COLUMN(kMetricsPositionErrorAllP95, "metrics.position_error_all_p95", "bounding radii",
             kMetric)
OCCAM_COUNT_COLUMN(kMetricsRays, "metrics.rays", "rays", kMetric)
OCCAM_COLUMN(kMetricsSpeedupVsExact, "metrics.speedup_vs_exact", "ratio of times", kTiming)
OCCAM_COUNT_COLUMN(kMetricsStepsMax, "metrics.steps_max", "count per ray", kMetric)
OCCAM_COLUMN(kMetricsStepsMean, "metrics.steps_mean", "count per ray", kMetric)
OCCAM_COLUMN(kMetricsStepsP95, "metrics.steps_p95", "count per ray", kMetric)
OCCAM_COLUMN(kMetricsSubmitMs, "metrics.submit_ms", "ms", kTiming)
OCCAM_COLUMN(kMetricsTErrorMean, "metrics.t_error_mean", "bounding radii", kMetric)
OCCAM_COLUMN(kMetricsTErrorAllMean, "metrics.t_error_all_mean", "bounding radii", kMetric)
OCCAM_COLUMN(kMetricsTimeMs, "metrics.time_ms", "ms", kTiming)
OCCAM_COUNT_COLUMN(kMetricsTimedRays, "metrics.timed_rays", "rays timed", kTiming)
OCCAM_COLUMN(kMetricsTimer, "metrics.timer", "", kMetric)
OCCAM_COUNT_COLUMN(kMetricsTruthHits, "metrics.truth_hits", "rays", kMetric)
OCCAM_COUNT_COLUMN(kMetricsTruthMisses, "metrics.truth_misses", "rays", kMetric)
OCCAM_COLUMN(kMetricsWrongSurfaceRate, "metrics.wrong_surface_rate", "fraction", kMetric)
OCCAM_COUNT_COLUMN(kMetricsWrongSurfaces, "metrics.wrong_surfaces", "rays", kMetric)

// Only in frames.csv: where each frame's eye is and which capture answered it
// (core/experiment/run/runner.cpp, frame_json).
OCCAM_COUNT_COLUMN(kMetricsCaptureFrame, "metrics.capture_frame", "frame index", kMetric)
OCCAM_COLUMN(kMetricsCaptureMotionTexels, "metrics.capture_motion_texels", "texels", kMetric)
OCCAM_COLUMN(kMetricsCaptureMs, "metrics.capture_ms", "ms", kTiming)
OCCAM_COLUMN(kMetricsExactBvhMs, "metrics.exact_bvh_ms", "ms", kTiming)
OCCAM_COLUMN(kMetricsExactTraceMs, "metrics.exact_trace_ms", "ms", kTiming)
OCCAM_COLUMN(kMetricsEye, "metrics.eye", "world units (x, y, z)", kMetric)
OCCAM_COLUMN(kMetricsEyeAngleDeg, "metrics.eye_angle_deg", "degrees", kMetric)
OCCAM_COLUMN(kMetricsEyeDistanceRatio, "metrics.eye_distance_ratio", "ratio", kMetric)
OCCAM_COUNT_COLUMN(kMetricsFrame, "metrics.frame", "frame index", kMetric)
OCCAM_COLUMN(kMetricsFrameMs, "metrics.frame_ms", "ms", kTiming)
OCCAM_COLUMN(kMetricsRecaptured, "metrics.recaptured", "true/false", kMetric)

// The point's first capture (core/experiment/run/runner.cpp).
OCCAM_COLUMN(kCaptureCaptureMs, "capture.capture_ms", "ms", kTiming)
OCCAM_COLUMN(kCaptureCaptureNsPerRay, "capture.capture_ns_per_ray", "ns", kTiming)
OCCAM_COLUMN(kCaptureCaptureWallMs, "capture.capture_wall_ms", "ms", kTiming)
OCCAM_COLUMN(kCaptureExactMs, "capture.exact_ms", "ms", kTiming)
OCCAM_COLUMN(kCaptureRasterCoverageAgreement, "capture.raster_coverage_agreement", "fraction",
             kMetric)
OCCAM_COLUMN(kCaptureRasterDepthErrorMedian, "capture.raster_depth_error_median",
             "camera depth units", kMetric)
OCCAM_COLUMN(kCaptureRasterDepthErrorP99, "capture.raster_depth_error_p99", "camera depth units",
             kMetric)
OCCAM_COLUMN(kCaptureResolutionLost, "capture.resolution_lost", "fraction", kMetric)
OCCAM_COUNT_COLUMN(kCaptureSilhouetteSamples, "capture.silhouette_samples", "texels", kMetric)
OCCAM_COLUMN(kCaptureSilhouetteSamplesPer1kTexels, "capture.silhouette_samples_per_1k_texels",
             "texels per 1000 texels", kMetric)
OCCAM_COUNT_COLUMN(kCaptureSilhouetteSamplesUseful, "capture.silhouette_samples_useful", "texels",
                   kMetric)
OCCAM_COLUMN(kCaptureSubdivideMs, "capture.subdivide_ms", "ms", kTiming)
OCCAM_COUNT_COLUMN(kCaptureTrianglesDrawn, "capture.triangles_drawn", "triangles", kMetric)
OCCAM_COUNT_COLUMN(kCaptureTrianglesDropped, "capture.triangles_dropped", "triangles", kMetric)

// Tracing the point's rays exactly (Embree, every core), timed as its method is
// (core/experiment/run/runner.cpp, exact_json).
OCCAM_COLUMN(kExactNsPerRay, "exact.ns_per_ray", "ns", kTiming)
OCCAM_COLUMN(kExactSubmitMs, "exact.submit_ms", "ms", kTiming)
OCCAM_COUNT_COLUMN(kExactTimedRays, "exact.timed_rays", "rays timed", kTiming)
OCCAM_COLUMN(kExactTimer, "exact.timer", "", kMetric)

// How the point's times per ray were taken (core/experiment/run/timing_record.h); absent: untimed.
OCCAM_COLUMN(kTimingMaxRays, "timing.max_rays", "rays", kRecord)
OCCAM_COLUMN(kTimingMinBatchMs, "timing.min_batch_ms", "ms", kRecord)
OCCAM_COLUMN(kTimingRepeats, "timing.repeats", "count", kRecord)

// What every point of the scene was scored against (docs/metrics.md, The reference).
OCCAM_COLUMN(kReferenceBandDepthJump, "reference.band_depth_jump", "bounding radii", kMetric)
OCCAM_COUNT_COLUMN(kReferenceBandTexels, "reference.band_texels", "reference texels", kMetric)
OCCAM_COUNT_COLUMN(kReferenceBandTruthHits, "reference.band_truth_hits", "rays", kMetric)
OCCAM_COLUMN(kReferenceBandUnit, "reference.band_unit", "", kMetric)
OCCAM_COLUMN(kReferenceBandWidth, "reference.band_width", "band_unit", kMetric)
OCCAM_COLUMN(kReferenceBandWidthBoundingRadii, "reference.band_width_bounding_radii",
             "bounding radii", kMetric)
OCCAM_COLUMN(kReferenceBandWidthWorld, "reference.band_width_world", "world units", kMetric)
OCCAM_COLUMN(kReferenceBoundingRadius, "reference.bounding_radius", "world units", kMetric)
OCCAM_COLUMN(kReferenceCamera, "reference.camera", "", kMetric)
OCCAM_COUNT_COLUMN(kReferenceHiddenTruthHits, "reference.hidden_truth_hits", "rays", kMetric)
OCCAM_COLUMN(kReferenceHitTolerance, "reference.hit_tolerance", "hit_tolerance_unit", kMetric)
OCCAM_COLUMN(kReferenceHitToleranceBoundingRadii, "reference.hit_tolerance_bounding_radii",
             "bounding radii", kMetric)
OCCAM_COLUMN(kReferenceHitToleranceUnit, "reference.hit_tolerance_unit", "", kMetric)
OCCAM_COLUMN(kReferenceImpostorTexelFootprint, "reference.impostor_texel_footprint", "world units",
             kMetric)
OCCAM_COUNT_COLUMN(kReferenceResolution, "reference.resolution", "texels", kMetric)
OCCAM_COLUMN(kReferenceTexelFootprint, "reference.texel_footprint", "world units", kMetric)
OCCAM_COLUMN(kReferenceVisibilityEps, "reference.visibility_eps", "bounding radii", kMetric)

// Exit methods against the exact path through the glass (core/experiment/run/refraction_stage.cpp).
OCCAM_COUNT_COLUMN(kRefractionBounceAgree, "refraction.bounce_agree", "pixels", kMetric)
OCCAM_COUNT_COLUMN(kRefractionBounceCompared, "refraction.bounce_compared", "pixels", kMetric)
OCCAM_COUNT_COLUMN(kRefractionCompared, "refraction.compared", "pixels", kMetric)
OCCAM_COLUMN(kRefractionExactMs, "refraction.exact_ms", "ms", kTiming)
OCCAM_COLUMN(kRefractionExitCaptureMs, "refraction.exit_capture_ms", "ms", kTiming)
OCCAM_COLUMN(kRefractionExitDirRadP50, "refraction.exit_dir_rad_p50", "radians", kMetric)
OCCAM_COLUMN(kRefractionExitDirRadP99, "refraction.exit_dir_rad_p99", "radians", kMetric)
OCCAM_COLUMN(kRefractionExitMethodMs, "refraction.exit_method_ms", "ms", kTiming)
OCCAM_COLUMN(kRefractionExitPointP50, "refraction.exit_point_p50", "world units", kMetric)
OCCAM_COLUMN(kRefractionExitPointP99, "refraction.exit_point_p99", "world units", kMetric)
OCCAM_COUNT_COLUMN(kRefractionFinalHitAgree, "refraction.final_hit_agree", "pixels", kMetric)
OCCAM_COUNT_COLUMN(kRefractionFinalHitDisagree, "refraction.final_hit_disagree", "pixels", kMetric)
OCCAM_COLUMN(kRefractionFinalHitP50, "refraction.final_hit_p50", "world units", kMetric)
OCCAM_COLUMN(kRefractionFinalHitP99, "refraction.final_hit_p99", "world units", kMetric)
OCCAM_COUNT_COLUMN(kRefractionGlassPixels, "refraction.glass_pixels", "pixels", kMetric)
// The largest impact parameter of a glass pixel: closest approach over the glass's bounding radius.
OCCAM_COLUMN(kRefractionImpactMax, "refraction.impact_max", "bounding radii", kMetric)
OCCAM_COUNT_COLUMN(kRefractionMethodRays, "refraction.method_rays", "rays", kMetric)
OCCAM_COUNT_COLUMN(kRefractionNoRay, "refraction.no_ray", "pixels", kMetric)
OCCAM_COUNT_COLUMN(kRefractionTirAgree, "refraction.tir_agree", "pixels", kMetric)
OCCAM_COUNT_COLUMN(kRefractionTirMethod, "refraction.tir_method", "pixels", kMetric)
OCCAM_COUNT_COLUMN(kRefractionTirTruth, "refraction.tir_truth", "pixels", kMetric)
// The surface the exact path traced: "analytic sphere", "analytic torus" or "Embree mesh".
OCCAM_COLUMN(kRefractionTruth, "refraction.truth", "", kMetric)

// An eye path summed up (core/experiment/run/frame_summary.cpp, view_summary).
OCCAM_COLUMN(kViewBoundingRadius, "view.bounding_radius", "world units", kMetric)
OCCAM_COLUMN(kViewCentreDistance, "view.centre_distance", "world units", kMetric)
OCCAM_COLUMN(kViewCoverageAtPlacement, "view.coverage_at_placement", "fraction", kMetric)
OCCAM_COLUMN(kViewCoverageDrop1ptDeg, "view.coverage_drop_1pt_deg", "degrees", kMetric)
OCCAM_COLUMN(kViewCoverageDrop5ptDeg, "view.coverage_drop_5pt_deg", "degrees", kMetric)
OCCAM_COLUMN(kViewCoverageMin, "view.coverage_min", "fraction", kMetric)
OCCAM_COUNT_COLUMN(kViewFrames, "view.frames", "frames", kMetric)
OCCAM_COLUMN(kViewKind, "view.kind", "", kMetric)
OCCAM_COLUMN(kViewMaxAngleDeg, "view.max_angle_deg", "degrees", kMetric)

// A moving object's capture budget (core/experiment/run/frame_summary.cpp, budget_summary).
OCCAM_COLUMN(kBudgetCaptureMsPerFrame, "budget.capture_ms_per_frame", "ms", kTiming)
OCCAM_COUNT_COLUMN(kBudgetCaptures, "budget.captures", "frames", kMetric)
OCCAM_COLUMN(kBudgetCoverageMean, "budget.coverage_mean", "fraction", kMetric)
OCCAM_COLUMN(kBudgetCoverageWorst, "budget.coverage_worst", "fraction", kMetric)
OCCAM_COUNT_COLUMN(kBudgetEveryK, "budget.every_k", "frames", kMetric)
OCCAM_COLUMN(kBudgetExactMsPerFrame, "budget.exact_ms_per_frame", "ms", kTiming)
OCCAM_COUNT_COLUMN(kBudgetFrames, "budget.frames", "frames", kMetric)
OCCAM_COLUMN(kBudgetOnErrorTexels, "budget.on_error_texels", "texels", kMetric)
OCCAM_COLUMN(kBudgetPolicy, "budget.policy", "", kMetric)
OCCAM_COLUMN(kBudgetPositionErrorAllMean, "budget.position_error_all_mean", "bounding radii",
             kMetric)
OCCAM_COLUMN(kBudgetPositionErrorAllWorst, "budget.position_error_all_worst", "bounding radii",
             kMetric)
