#include "experiment/plan_file.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "util/error.h"

namespace occam {

void write_plan_file(const std::filesystem::path& dir, const Plan& plan) {
  nlohmann::json points = nlohmann::json::array();
  for (const Point& p : plan.points)
    points.push_back({{"id", p.id},
                      {"params", nlohmann::json::parse(p.canonical)},
                      {"scene_key", p.scene_key},
                      {"truth_key", p.truth_key},
                      {"reference_key", p.reference_key},
                      {"capture_key", p.capture_key},
                      {"envmap_key", p.envmap_key}});
  // Concurrent shards write the same content; the rename keeps any reader from a torn file.
  write_text_atomically(dir / "plan.json", nlohmann::json{{"points", points}}.dump(1) + "\n");
}

Plan read_plan_file(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "plan.json";
  std::ifstream in(path);
  if (!in)
    throw Error(SourceLocation{path.string()},
                "no plan here: expected a results folder written by `occam run` or `occam submit`");
  Plan plan;
  try {
    const nlohmann::json file = nlohmann::json::parse(in);  // outlives the loop over it
    for (const nlohmann::json& j : file.at("points")) {
      Point p;
      p.id = j.at("id").get<std::string>();
      p.canonical = j.at("params").dump();
      p.scene_key = j.at("scene_key").get<std::string>();
      p.truth_key = j.at("truth_key").get<std::string>();
      p.reference_key = j.value("reference_key", "");  // plans written before the reference stage
      p.capture_key = j.at("capture_key").get<std::string>();
      p.envmap_key = j.at("envmap_key").get<std::string>();
      plan.points.push_back(std::move(p));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(SourceLocation{path.string()}, std::string("malformed plan file: ") + e.what());
  }
  return plan;
}

}  // namespace occam
