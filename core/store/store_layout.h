#pragma once
// The files of a results store, results/<experiment>/:
//   manifest.json   what ran: descriptor, code, machine, stage runs, the schema version
//   plan.json       the points of the last run or submission (core/experiment/plan/plan_file.h)
//   results.csv, results.jsonl   one row per point (store/columns.h)
//   frames.csv, frames.jsonl     one row per frame of each point with several
//   columns.json    the columns of those tables, with unit and kind
//   shards/<I>-of-<N>.json       a shard's manifest until `occam merge`
//   writer.lock, points.lock, shards/<I>-of-<N>.lock   who writes it now (store/writer_lock.h)
//   runs/<plan key>/  every plan it was run with, and its runs (experiment/run/run_history.h)
//   report.md, report.html, report_all.md, report_all.html   the reports
//   <point id>/     params.json, metrics.json or error.json, images and ray records
// The schema version names this layout and the columns' meaning; a store written by another
// version is refused, never mixed with this one.
#include <filesystem>
#include <string>

namespace occam::store {

// Version 1 is the layout above; manifests written before the field existed are version 1.
inline constexpr int kSchemaVersion = 1;
inline constexpr const char* kSchemaVersionKey = "schema_version";

inline constexpr const char* kManifestFile = "manifest.json";
inline constexpr const char* kPlanFile = "plan.json";
inline constexpr const char* kResultsCsv = "results.csv";
inline constexpr const char* kResultsJsonl = "results.jsonl";
inline constexpr const char* kFramesCsv = "frames.csv";
inline constexpr const char* kFramesJsonl = "frames.jsonl";
inline constexpr const char* kColumnsFile = "columns.json";
inline constexpr const char* kShardsFolder = "shards";
inline constexpr const char* kWriterLock = "writer.lock";
inline constexpr const char* kPointsLock = "points.lock";

// A point's folder holds params.json once it started, then metrics.json (finished) or
// error.json (failed).
inline constexpr const char* kParamsFile = "params.json";
inline constexpr const char* kMetricsFile = "metrics.json";
inline constexpr const char* kErrorFile = "error.json";

// A point's status column: finished, failed, or neither.
inline constexpr const char* kStatusOk = "ok";
inline constexpr const char* kStatusFailed = "failed";
inline constexpr const char* kStatusMissing = "missing";

inline std::filesystem::path point_dir(const std::filesystem::path& store,
                                       const std::string& point_id) {
  return store / point_id;
}

// Throws an Error naming the manifest (manifest.json or a shard's) whose schema version is not
// kSchemaVersion, with the version found and the one expected; does nothing for a folder
// without manifests (a new store). Reads only.
void check_schema_version(const std::filesystem::path& store);

}  // namespace occam::store
