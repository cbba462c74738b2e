#pragma once
// The camera registry: one explicit list in registry.cpp (static self-registration is dropped by
// linkers from static libraries). Everything that takes a camera by name goes through here.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cameras/camera.h"
#include "params/param.h"

namespace occam {

struct CameraEntry {
  std::string_view name;
  std::string_view summary;
  const ParamTable& (*parameters)();
  std::unique_ptr<Camera<double>> (*make_double)(const ResolvedParams&);
  std::unique_ptr<Camera<float>> (*make_float)(const ResolvedParams&);
};

// Builds the entry of a camera class template Model<T> with kName, kSummary and parameters().
template <template <typename> class Model>
CameraEntry camera_entry() {
  return {Model<double>::kName, Model<double>::kSummary, &Model<double>::parameters,
          [](const ResolvedParams& p) -> std::unique_ptr<Camera<double>> {
            return std::make_unique<Model<double>>(p);
          },
          [](const ResolvedParams& p) -> std::unique_ptr<Camera<float>> {
            return std::make_unique<Model<float>>(p);
          }};
}

const std::vector<CameraEntry>& camera_registry();

// The entry for `name`; an unknown name is an error at `where` listing the known cameras.
const CameraEntry& find_camera(std::string_view name, const SourceLocation& where = {"camera"});

// Checks `params` against the camera's table and builds it.
template <typename T>
std::unique_ptr<Camera<T>> make_camera(std::string_view name, const ParamSet& params,
                                       const SourceLocation& where = {"camera"}) {
  const CameraEntry& entry = find_camera(name, where);
  const ResolvedParams resolved =
      resolve(entry.parameters(), params, "camera '" + std::string(entry.name) + "'");
  if constexpr (std::is_same_v<T, double>)
    return entry.make_double(resolved);
  else
    return entry.make_float(resolved);
}

}  // namespace occam
