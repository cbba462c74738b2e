#include "groundtruth/embree_tracer.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "util/error.h"

namespace occam {

struct EmbreeTracer::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::atomic<int64_t> bytes{0};  // what Embree's monitor reports the device holds
};

namespace {

// Embree reports every allocation (bytes > 0) and release (< 0); the tracer keeps the sum.
bool count_embree_bytes(void* user, ssize_t bytes, bool /*post*/) {
  static_cast<std::atomic<int64_t>*>(user)->fetch_add(int64_t(bytes));
  return true;
}

void report_embree_error(void*, RTCError code, const char* message) {
  // Called on Embree's threads; an exception cannot cross its C frames, so print and carry on.
  fmt::print(stderr, "embree error {}: {}\n", int(code), message ? message : "");
}

}  // namespace

EmbreeTracer::EmbreeTracer(const Scene& scene, int threads) : impl_(std::make_unique<Impl>()) {
  const std::string config = threads > 0 ? fmt::format("threads={}", threads) : std::string();
  impl_->device = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (!impl_->device)
    throw Error(
        fmt::format("cannot create an Embree device (error {})", int(rtcGetDeviceError(nullptr))));
  rtcSetDeviceErrorFunction(impl_->device, report_embree_error, nullptr);
  rtcSetDeviceMemoryMonitorFunction(impl_->device, count_embree_bytes, &impl_->bytes);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_MEDIUM);
  // Ground truth must not lose hits to fast-math shortcuts near edges.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const TriangleMesh& mesh = scene.objects[i].mesh;
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.positions.size()));
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), mesh.triangles.size()));
    for (size_t v = 0; v < mesh.positions.size(); ++v)
      for (int k = 0; k < 3; ++k) vertices[3 * v + k] = mesh.positions[v][k];
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) indices[3 * t + k] = mesh.triangles[t][k];
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(impl_->scene, geom, unsigned(i));  // geomID == object index
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
}

size_t EmbreeTracer::device_bytes() const {
  return size_t(std::max<int64_t>(0, impl_->bytes));
}

EmbreeTracer::~EmbreeTracer() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

Hit EmbreeTracer::trace(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = float(ray.origin.x);
  rh.ray.org_y = float(ray.origin.y);
  rh.ray.org_z = float(ray.origin.z);
  rh.ray.dir_x = float(ray.direction.x);
  rh.ray.dir_y = float(ray.direction.y);
  rh.ray.dir_z = float(ray.direction.z);
  rh.ray.tnear = float(ray.t_min);
  rh.ray.tfar =
      std::isfinite(ray.t_max) ? float(ray.t_max) : std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);

  Hit hit;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.t = rh.ray.tfar;
  hit.object = rh.hit.geomID;
  hit.triangle = rh.hit.primID;
  const glm::vec3 n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  const float len = glm::length(n);
  hit.normal = len > 0.0f ? n / len : glm::vec3(0.0f);
  return hit;
}

void EmbreeTracer::trace(std::span<const Ray> rays, std::span<Hit> hits) const {
  if (hits.size() < rays.size()) throw Error("EmbreeTracer::trace: hit span shorter than ray span");
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 1024),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i) hits[i] = trace(rays[i]);
                    });
}

std::string EmbreeTracer::version() {
  return RTC_VERSION_STRING;
}

}  // namespace occam
