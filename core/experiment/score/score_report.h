#pragma once
// What `occam score` writes: score.md (the ranking, then per scene each camera's best point with
// every measure), score.json (every point, the fronts and the ranking) and score_fronts.png
// (experiments/plot_score.py: coverage against ns per ray per scene, fronts marked).
#include <filesystem>
#include <string>

#include "experiment/score/score.h"

namespace occam {

// The ranking and per-scene tables as markdown, with the suite and code versions.
std::string score_markdown(const ScoreResult& result);

// Writes score.md, score.json and the plots into `out`; returns score.md's path.
std::filesystem::path write_score(const ScoreResult& result, const std::filesystem::path& out);

}  // namespace occam
