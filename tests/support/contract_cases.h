#pragma once
// The cases the camera contract runs (tests/camera_contract_test.cpp, and its GLSL twin in
// camera_contract_gpu_test.cpp): every registered and test-only camera, at its defaults and at
// each parameter set it declares, with the frame and image the suite sets.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "support/test_cameras.h"

namespace occam::testing {

// One camera at one parameter set: its defaults (set "") or one it declares.
struct ContractCase {
  CameraEntry entry;
  std::string set;
  ParamSet overrides;
};

inline std::string case_name(const ContractCase& c) {
  return c.set.empty() ? std::string(c.entry.name) : std::string(c.entry.name) + "_" + c.set;
}

// Test names and failure messages show the case's name, not its bytes.
inline void PrintTo(const ContractCase& c, std::ostream* os) {
  *os << case_name(c);
}

inline std::vector<ContractCase> contract_cases() {
  std::vector<ContractCase> cases;
  for (const CameraEntry& e : testing::suite_cameras()) {
    cases.push_back({e, "", {}});
    if (e.contract_parameter_sets)
      for (NamedParams& s : e.contract_parameter_sets())
        cases.push_back({e, std::move(s.name), std::move(s.params)});
  }
  return cases;
}

// The camera's defaults, the frame and image the suite sets where the table declares them, and
// the case's overrides.
inline ParamSet test_params(const ContractCase& c, double near_depth = 0.5,
                            double far_depth = 1000.0) {
  ParamSet p(SourceLocation{"camera_contract_test"});
  auto put = [&](const char* key, ParamValue v) {
    if (c.entry.parameters().find(key)) p.set(key, std::move(v));
  };
  put("position", glm::dvec3(0.3, -0.2, 5.0));
  put("look_at", glm::dvec3(0.0, 0.1, 0.0));
  put("width", int64_t(320));
  put("height", int64_t(240));
  put("near", near_depth);
  put("far", far_depth);
  for (const auto& [key, value] : c.overrides.values()) p.set(key, value.value, value.where);
  return p;
}

// A pixel whose ray starts at near: the image centre unless it is a hole (a SPOC's pole).
inline glm::dvec2 probe_pixel(const Camera<double>& cam) {
  const glm::dvec2 size(cam.width(), cam.height());
  for (const glm::dvec2 at : {glm::dvec2(0.5, 0.5), glm::dvec2(0.25, 0.5), glm::dvec2(0.75, 0.5),
                              glm::dvec2(0.5, 0.25), glm::dvec2(0.5, 0.75)}) {
    const glm::dvec2 pixel = at * size;
    if (cam.unproject(pixel, cam.near_depth()) && cam.unproject(pixel, cam.near_depth() + 1.0))
      return pixel;
  }
  ADD_FAILURE() << "no probe pixel has a ray from near";
  return 0.5 * size;
}

struct Sample {
  glm::dvec2 pixel;
  double depth;
};

inline std::vector<Sample> samples(const Camera<double>& cam, size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double lo = std::max(cam.near_depth(), 1e-6), hi = cam.far_depth();
  std::vector<Sample> out(n);
  for (Sample& s : out) {
    s.pixel = {u(rng) * cam.width(), u(rng) * cam.height()};
    s.depth = lo * std::pow(hi / lo, u(rng));  // log-uniform: every decade gets samples
  }
  return out;
}

inline std::string param_name(const ::testing::TestParamInfo<ContractCase>& info) {
  return case_name(info.param);
}

}  // namespace occam::testing
