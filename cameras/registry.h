#pragma once
// The camera registry: one explicit list in registry.cpp (static self-registration is dropped by
// linkers from static libraries). Everything that takes a camera by name goes through here.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cameras/camera.h"
#include "cameras/camera_hooks.h"
#include "intersect/kernel_search.h"
#include "params/param.h"
#include "shaders/block_layout.h"

namespace occam {

struct CameraEntry {
  std::string_view name;
  std::string_view summary;
  const ParamTable& (*parameters)();
  std::unique_ptr<Camera<double>> (*make_double)(const ResolvedParams&);
  std::unique_ptr<Camera<float>> (*make_float)(const ResolvedParams&);
  // The optional hooks of camera_hooks.h; null where the camera declares none.
  void (*fit_to_object)(const ObjectView&, ParamSet&) = nullptr;
  std::vector<NamedParams> (*contract_parameter_sets)() = nullptr;
  // The CPU search compiled for the camera's class over its own text, for classes that expose it
  // (math(), intersect/kernel_search.h); null where the search calls the contract instead.
  bool (*search_rays)(Method, const ImpostorTarget&, const IntersectParams&, std::span<const Ray>,
                      std::span<RayOutcome>) = nullptr;
  // The layouts of the camera's block and the blocks within it, as its class declares them
  // (TextCamera::block_layouts), which tests/layout holds to its kernels'; null where it has none.
  std::vector<device::BlockLayout> (*block_layouts)() = nullptr;
};

// Builds the entry of a camera class template Model<T> with kName, kSummary and parameters(),
// the hooks of camera_hooks.h it declares, and its compiled CPU search where it exposes math().
template <template <typename> class Model>
CameraEntry camera_entry() {
  using M = Model<double>;
  CameraEntry e{.name = M::kName,
                .summary = M::kSummary,
                .parameters = &M::parameters,
                .make_double = [](const ResolvedParams& p) -> std::unique_ptr<Camera<double>> {
                  return std::make_unique<Model<double>>(p);
                },
                .make_float = [](const ResolvedParams& p) -> std::unique_ptr<Camera<float>> {
                  return std::make_unique<Model<float>>(p);
                }};
  if constexpr (requires(const ObjectView& v, ParamSet& p) { M::fit_to_object(v, p); })
    e.fit_to_object = &M::fit_to_object;
  if constexpr (requires { M::contract_parameter_sets(); })
    e.contract_parameter_sets = &M::contract_parameter_sets;
  if constexpr (requires(const Model<float>& m) { m.math(); })
    e.search_rays = &search_with_kernel_text<Model<float>>;
  if constexpr (requires { M::block_layouts(); }) e.block_layouts = &M::block_layouts;
  return e;
}

const std::vector<CameraEntry>& camera_registry();
// The registered cameras' names, in the registry's order.
std::vector<std::string> camera_names();

// Adds a camera built outside the list in registry.cpp (a test's deliberately poor camera, a
// plugin under trial), so every command that takes a camera by name reaches it. Its kernels are
// found by Camera::name() (capture.vert.<name>, intersect.comp.<name>), so an entry may wrap a
// compiled model under another name and placement. A name already registered is an error. Call
// it before planning: a registration may move the entries that earlier lookups returned.
void register_camera(CameraEntry entry);
// Removes a camera register_camera added, so a test leaves the registry as it found it; the
// cameras of registry.cpp's list stay (removing one is an error).
void unregister_camera(std::string_view name);

// The entry for `name`; an unknown name is an error at `where` listing the known cameras.
const CameraEntry& find_camera(std::string_view name, const SourceLocation& where = {"camera"});

// Checks `params` against the camera's table and builds it.
template <typename T>
std::unique_ptr<Camera<T>> make_camera(const CameraEntry& entry, const ParamSet& params) {
  const ResolvedParams resolved =
      resolve(entry.parameters(), params, "camera '" + std::string(entry.name) + "'");
  if constexpr (std::is_same_v<T, double>)
    return entry.make_double(resolved);
  else
    return entry.make_float(resolved);
}

template <typename T>
std::unique_ptr<Camera<T>> make_camera(std::string_view name, const ParamSet& params,
                                       const SourceLocation& where = {"camera"}) {
  return make_camera<T>(find_camera(name, where), params);
}

}  // namespace occam
