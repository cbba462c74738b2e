// The graph camera beyond the shared contract: its construction against an independent model,
// the plane crossings (continuity, points on planes, rays nearly parallel to a bend plane), the
// bad graphs it must refuse, and its capture against Embree.
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cameras/graph/graph.h"
#include "cameras/pinhole/pinhole.h"
#include "cameras/registry.h"
#include "capture/exact_capture.h"
#include "capture/raster_capture.h"
#include "impostor/placement.h"
#include "metrics/impostor_compare.h"
#include "scene/procedural.h"
#include "support/gpu.h"
#include "support/report.h"

namespace occam {
namespace {

// The independent model's set-up, turned to face its bend plane: a root
// eye at (0, 0, 10) looking down -z, a bend plane z = 2 and a child eye at (2, 0, 12).
ParamSet model_params(const std::string& ops, double far = 100.0) {
  ParamSet p(SourceLocation{"graph_test"});
  p.set("position", glm::dvec3(0, 0, 10));
  p.set("look_at", glm::dvec3(0, 0, 0));
  p.set("fov_y_deg", 40.0);
  p.set("width", int64_t(200));
  p.set("height", int64_t(200));
  p.set("near", 0.5);
  p.set("far", far);
  p.set("ops", ops);
  return p;
}
// In the anchor frame (origin at the world origin, z forward = world -z, y up).
const std::string kModelBend =
    "bend root point=[0, 0, -2] normal=[0, 0, 1] eye=[2, 0, -12] -> child";

template <typename T>
std::unique_ptr<GraphCamera<T>> graph(const ParamSet& p) {
  auto cam = make_camera<T>("graph", p);
  return std::unique_ptr<GraphCamera<T>>(dynamic_cast<GraphCamera<T>*>(cam.release()));
}

double line_deviation(const std::vector<glm::dvec2>& pts) {
  const glm::dvec2 a = pts.front(), b = pts.back(), d = glm::normalize(b - a);
  double worst = 0;
  for (const auto& p : pts)
    worst = std::max(worst, std::abs(d.x * (p.y - a.y) - d.y * (p.x - a.x)));
  return worst;
}

TEST(GraphCamera, WithoutOperationsIsThePinhole) {
  ParamSet p = model_params("");
  const auto g = graph<double>(p);
  const PinholeCamera<double> pin(resolve(GraphCamera<double>::parameters(), p, "graph"));
  for (const glm::dvec3 x :
       {glm::dvec3(0.3, -0.2, 1.0), glm::dvec3(-2, 1, -5), glm::dvec3(0, 0, 9)}) {
    const auto a = g->project(x), b = pin.project(x);
    ASSERT_TRUE(a && b);
    EXPECT_LT(glm::length(a->pixel - b->pixel), 1e-10);
    EXPECT_NEAR(a->depth, b->depth, 1e-12 * b->depth);
  }
}

TEST(GraphCamera, ABendTowardTheRootEyeChangesNothing) {
  // Rays continue from the plane away from the same eye: straight on, as the pinhole's.
  const auto g = graph<double>(
      model_params("bend root point=[0, 0, -2] normal=[0, 0.3, 1] eye=[0, 0, -10] -> same"));
  const auto pin = graph<double>(model_params(""));
  ASSERT_EQ(g->frusta().pieces.size(), 2u);
  for (const glm::dvec3 x :
       {glm::dvec3(0.3, -0.2, 1.0), glm::dvec3(-2, 1, -5), glm::dvec3(0, 0, -30)}) {
    const auto a = g->project(x), b = pin->project(x);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(g->frustum_of(x), 1);
    EXPECT_LT(glm::length(a->pixel - b->pixel), 1e-9);
    // Depth: z up to the plane, then length, which differs from z by the ray's obliquity.
    EXPECT_GE(a->depth, b->depth - 1e-9);
  }
}

TEST(GraphCamera, BendMatchesTheIndependentModel) {
  const auto g = graph<double>(model_params(kModelBend));
  ParamSet root_params = model_params("");
  const PinholeCamera<double> root(
      resolve(GraphCamera<double>::parameters(), root_params, "graph"));
  const glm::dvec3 c1(2, 0, 12);
  // Beyond the plane: centrally projected from the child eye onto z = 2, then by the root.
  const auto model = [&](const glm::dvec3& p) {
    const glm::dvec3 q = c1 + (p - c1) * ((2.0 - c1.z) / (p.z - c1.z));
    return root.project(q)->pixel;
  };
  std::vector<glm::dvec2> inside, crossing;
  for (int k = 0; k <= 20; ++k) {
    const double s = k / 20.0;
    const glm::dvec3 p = glm::mix(glm::dvec3(0.5, 0.4, 0.0), glm::dvec3(-0.8, -0.6, -3.0), s);
    const auto ip = g->project(p);
    ASSERT_TRUE(ip) << s;
    EXPECT_LT(glm::length(ip->pixel - model(p)), 1e-9) << s;
    inside.push_back(ip->pixel);
  }
  EXPECT_LT(line_deviation(inside), 1e-9) << "a segment inside one frustum images to a line";
  std::vector<glm::dvec2> before, after;
  for (int k = 0; k <= 40; ++k) {
    const glm::dvec3 p = glm::mix(glm::dvec3(-1.0, 0.5, 5.0), glm::dvec3(1.0, 0.5, -3.0), k / 40.0);
    const auto ip = g->project(p);
    ASSERT_TRUE(ip);
    (p.z >= 2.0 ? before : after).push_back(ip->pixel);
    crossing.push_back(ip->pixel);
  }
  EXPECT_LT(line_deviation(before), 1e-9);
  EXPECT_LT(line_deviation(after), 1e-9);
  EXPECT_GT(line_deviation(crossing), 0.5) << "a segment crossing the plane images to a polyline";
  RecordProperty("crossing_deviation_px", testing::sci(line_deviation(crossing)));
}

TEST(GraphCamera, ImageAndDepthAreContinuousAcrossEveryPlane) {
  const auto g = graph<double>(model_params(kModelBend));
  for (double x : {-1.0, 0.0, 0.7}) {
    const glm::dvec3 on(x, 0.3, 2.0);
    const glm::dvec3 n(0, 0, -1);  // the way rays go
    const auto mid = g->project(on);
    ASSERT_TRUE(mid) << "a point exactly on the plane has an image";
    for (double eps : {1e-6, 1e-9, 1e-12}) {
      const auto a = g->project(on - eps * n), b = g->project(on + eps * n);
      ASSERT_TRUE(a && b);
      EXPECT_NE(g->frustum_of(on - eps * n), g->frustum_of(on + eps * n));
      EXPECT_LT(glm::length(a->pixel - b->pixel), 1e3 * eps + 1e-9);
      EXPECT_LT(std::abs(a->depth - b->depth), 10 * eps + 1e-12);
    }
    // On the plane the point goes to the frustum in front of it, and its ray returns there.
    EXPECT_EQ(g->frustum_of(on), 0);
    const auto back = g->unproject(mid->pixel, mid->depth);
    ASSERT_TRUE(back);
    EXPECT_LT(glm::length(*back - on), 1e-12 * 10);
  }
}

TEST(GraphCamera, DefaultGraphReachesEveryFrustumAndPointsOnItsPlanesProject) {
  ParamSet p(SourceLocation{"graph_test"});
  p.set("position", glm::dvec3(0.3, -0.2, 5.0));
  p.set("look_at", glm::dvec3(0.0, 0.1, 0.0));
  const auto g = graph<double>(p);
  const auto& frusta = g->frusta();
  ASSERT_EQ(frusta.pieces.size(), 6u);  // right, left, both bent, the merge through each
  std::vector<int> hits(frusta.pieces.size(), 0);
  for (int i = 0; i < 64; ++i)
    for (double depth : {3.0, 5.0, 5.5, 7.0, 20.0}) {
      const glm::dvec2 px((i + 0.5) * g->width() / 64.0, 0.37 * g->height());
      const auto x = g->unproject(px, depth);
      ASSERT_TRUE(x);
      ++hits[size_t(g->frustum_of(*x))];
      // Every crossing vertex of the polyline lies on a plane and projects back to the pixel.
      const PixelRay<double> r = g->ray(px);
      for (int k = 1; k < r.segment_count; ++k) {
        const double d = r.segments[size_t(k)].depth_begin;
        const auto ip = g->project(r.segments[size_t(k)].at(d));
        ASSERT_TRUE(ip);
        EXPECT_LT(glm::length(ip->pixel - px), 1e-9);
        EXPECT_NEAR(ip->depth, d, 1e-9 * d);
      }
    }
  for (size_t i = 0; i < hits.size(); ++i) EXPECT_GT(hits[i], 0) << i;
  // The split plane itself: its pixels are deterministic (side 0) and round-trip.
  const glm::dvec2 on_split(0.5 * g->width(), 0.5 * g->height());
  for (double depth : {3.0, 6.0}) {
    const auto x = g->unproject(on_split, depth);
    ASSERT_TRUE(x);
    const auto ip = g->project(*x);
    ASSERT_TRUE(ip);
    EXPECT_LT(glm::length(ip->pixel - on_split), 1e-6);
  }
}

TEST(GraphCamera, RaysNearlyParallelToABendPlaneStayFiniteAndRoundTrip) {
  // The plane tilts until the rays of the image's left edge (guard band included, 20.2 degrees
  // off the axis) meet it at 0.1 degrees.
  for (double tilt_deg : {60.0, 69.0, 69.7}) {
    const double t = tilt_deg * 3.14159265358979 / 180.0;
    const std::string ops =
        fmt::format("bend root point=[0, 0, -3] normal=[{}, 0, {}] eye=[0, 0, -12] -> child",
                    std::sin(t), std::cos(t));
    const auto g = graph<double>(model_params(ops, 1e5));
    const auto gf = graph<float>(model_params(ops, 1e5));
    double worst = 0, worst_f = 0;
    for (int i = 0; i <= 40; ++i)
      for (double depth : {5.0, 9.0, 15.0, 60.0}) {
        const glm::dvec2 px(i * 5.0, 100.0);
        const auto x = g->unproject(px, depth);
        ASSERT_TRUE(x);
        const auto ip = g->project(*x);
        ASSERT_TRUE(ip) << tilt_deg << " " << i << " " << depth;
        worst = std::max(worst, glm::length(ip->pixel - px));
        const auto xf = gf->unproject(glm::vec2(px), float(depth));
        ASSERT_TRUE(xf && is_finite(*xf));
        const auto pf = gf->project(*xf);
        if (pf) worst_f = std::max(worst_f, double(glm::length(glm::dvec2(pf->pixel) - px)));
        const auto speed = g->ray_speed(*x, glm::dvec3(std::cos(t), 0, std::sin(t)));
        ASSERT_TRUE(speed && std::isfinite(*speed));
      }
    EXPECT_LT(worst, 1e-7) << tilt_deg;
    EXPECT_LT(worst_f, 0.05) << tilt_deg;
    RecordProperty(fmt::format("float_round_trip_px_at_{}", tilt_deg), testing::sci(worst_f));
  }
  // Exactly parallel to the image's edge rays: refused.
  const double t = 70.0 * 3.14159265358979 / 180.0 + 0.05;
  EXPECT_THROW(
      graph<double>(model_params(
          fmt::format("bend root point=[0, 0, -3] normal=[{}, 0, {}] eye=[0, 0, -12] -> child",
                      std::sin(t), std::cos(t)),
          1e5)),
      Error);
}

void expect_refused(const std::string& ops, const std::string& says) {
  try {
    graph<double>(model_params(ops));
    ADD_FAILURE() << "accepted: " << ops;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(says), std::string::npos) << what;
    EXPECT_NE(what.find("key 'ops'"), std::string::npos) << what;
    EXPECT_NE(what.find("graph_test"), std::string::npos) << what;
  }
}

TEST(GraphCamera, RefusesBadGraphsWithTheReason) {
  // A bend plane behind the eye, and one only some rays reach.
  expect_refused("bend root point=[0, 0, -12] normal=[0, 0, 1] eye=[0, 0, -20] -> c",
                 "does not cut its frustum");
  expect_refused("bend root point=[0, 0, 0] normal=[1, 0, 0] eye=[-5, 0, 0] -> c",
                 "does not cut its frustum");
  // The new eye beyond its plane.
  expect_refused("bend root point=[0, 0, 0] normal=[0, 0, 1] eye=[0, 0, 3] -> c",
                 "the new eye must lie before its plane");
  // Merging nodes that are not the two branches of one split.
  expect_refused(
      "split root normal=[1, 0, 0] -> a b\n"
      "split a normal=[0, 1, 0] -> a1 a2\n"
      "merge a1 b point=[0, 0, 2] normal=[0, 0, 1] eye=[0, 0, -5] -> m",
      "are not siblings");
  // Both halves bent toward eyes off the split plane: their frusta cross. (Order does not
  // matter: the finished graph is checked.)
  expect_refused(
      "split root normal=[1, 0, 0] -> right left\n"
      "bend right point=[0, 0, -1] normal=[0, 0, 1] eye=[3, 0, -6] -> r2\n"
      "bend left point=[0, 0, -1] normal=[0, 0, 1] eye=[-3, 0, -6] -> l2",
      "overlap");
  // And the plain mistakes.
  expect_refused("bend nowhere point=[0, 0, 0] normal=[0, 0, 1] eye=[0, 0, -5] -> c",
                 "unknown node 'nowhere'");
  expect_refused("twist root -> c", "unknown operation 'twist'");
  expect_refused("bend root point=[0, 0] normal=[0, 0, 1] eye=[0, 0, -5] -> c", "expects 3");
  expect_refused("split root normal=[0, 0, 1] -> a b", "does not divide");
}

// Whether piece `p` holds `x` strictly: in front of its image plane, inside the root image's
// rectangle (no guard band) and on the inner side of every clip plane. Written from the piece's
// data, not by the camera's own locate or bounds, so it checks them.
bool piece_holds(const GraphFrusta<double>& f, const GraphPiece<double>& p, const glm::dvec3& x) {
  const glm::dvec3 h(plane_value(p.rows[0], x), plane_value(p.rows[1], x),
                     plane_value(p.rows[2], x));
  if (!(h.z > 0)) return false;
  const glm::dvec2 pixel = glm::dvec2(h) / h.z;
  if (!(pixel.x > 0 && pixel.y > 0 && pixel.x < f.width && pixel.y < f.height)) return false;
  for (int k = 0; k < p.clip_count; ++k)
    if (!(plane_value(p.clips[size_t(k)], x) > 0)) return false;
  return true;
}

TEST(GraphCamera, SiblingsMergeAndStayFreeOfOverlap) {
  const auto g =
      graph<double>(model_params("split root normal=[1, 0, 0] -> a b\n"
                                 "merge a b point=[0, 0, 2] normal=[0, 0, 1] eye=[0, 0, -5] -> m"));
  const GraphFrusta<double>& f = g->frusta();
  // a, m through a, b, m through b.
  ASSERT_EQ(f.pieces.size(), 4u);
  // Points over a cone a little wider than the view volume (the eye at z = 10 looks down -z,
  // 40 degrees, far 100; the merge plane is z = -2).
  std::mt19937 rng(258);
  std::uniform_real_distribution<double> lateral(-1.0, 1.0), along(-90.0, 9.5);
  std::vector<size_t> held(f.pieces.size(), 0);
  std::vector<std::vector<size_t>> both(f.pieces.size(), std::vector<size_t>(f.pieces.size(), 0));
  for (int n = 0; n < 200000; ++n) {
    const double z = along(rng), half_width = 0.6 * (10.5 - z);
    const glm::dvec3 x(half_width * lateral(rng), half_width * lateral(rng), z);
    std::vector<size_t> in;
    for (size_t i = 0; i < f.pieces.size(); ++i)
      if (piece_holds(f, f.pieces[i], x)) in.push_back(i);
    for (size_t i : in) ++held[i];
    for (size_t a = 0; a < in.size(); ++a)
      for (size_t b = a + 1; b < in.size(); ++b) ++both[in[a]][in[b]];
  }
  // Every piece is seen, so a pair's zero says something.
  for (size_t i = 0; i < f.pieces.size(); ++i) EXPECT_GT(held[i], 1000u) << "piece " << i;
  for (size_t i = 0; i < f.pieces.size(); ++i)
    for (size_t j = i + 1; j < f.pieces.size(); ++j)
      EXPECT_EQ(both[i][j], 0u) << "pieces " << i << " and " << j << " share points";
}

TEST(GraphCamera, BuildsFarFromTheOrigin) {
  // Its frusta are built around the root eye: built in world coordinates, 1e4 out rounding alone
  // made the default graph's two merged halves overlap, and the graph was refused.
  const CameraEntry& entry = find_camera("graph");
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u;
  std::normal_distribution<double> n;
  const auto unit = [&] { return glm::normalize(glm::dvec3(n(rng), n(rng), n(rng))); };
  for (const auto& set : entry.contract_parameter_sets())
    for (const ParamSet& ops : {ParamSet(SourceLocation{"defaults"}), set.params})
      for (double offset : {1e4, 1e5, 1e6})
        for (int i = 0; i < 20; ++i) {
          const BoundingSphere sphere{offset * unit(), 1.0};
          ParamSet p = place_camera(entry, sphere, unit(), 256, 1.5 + 28.5 * u(rng));
          for (const auto& [key, v] : ops.values()) p.set(key, v.value, v.where);
          EXPECT_NO_THROW(make_camera<double>(entry, p)) << "offset " << offset;
        }
}

class GraphCapture : public testing::GpuTest {};

TEST_F(GraphCapture, RasterMatchesEmbreeInEveryFrustum) {
  Scene scene;
  scene.objects.push_back({"ball", make_sphere(1.0, 96, 48)});
  ParamSet p = place_camera("graph", scene.bounding_sphere(), {0.2, 0.3, 1.0}, 256);
  // Both halves bent at the front of the sphere, and merged inside it.
  p.set("ops", std::string("split root normal=[1, 0, 0] -> right left\n"
                           "bend right point=[0, 0, -0.95] normal=[0, 0, 1] eye=[0, 0, -6] -> r2\n"
                           "bend left point=[0, 0, -0.8] normal=[0, 0, 1] eye=[0, 0, -7] -> l2\n"
                           "merge r2 l2 point=[0, 0, 0] normal=[0, 0, 1] eye=[0, 0, -4] -> m"));
  const auto cam_f = make_camera<float>("graph", p);
  const auto cam_d = make_camera<double>("graph", p);
  const auto& g = dynamic_cast<const GraphCamera<double>&>(*cam_d);
  RasterCapture raster(context(), "graph", 256, 256);
  const ImpostorImage rastered = raster.capture(scene, *cam_f);
  // One instanced draw of every triangle through every frustum gives the same image as the
  // default draw per frustum of its own triangles.
  const ImpostorImage per_frustum = raster.capture(scene, *cam_f, nullptr, PieceDraws::kInstanced);
  size_t differ = 0;
  for (size_t t = 0; t < rastered.size(); ++t)
    differ += rastered.object[t] != per_frustum.object[t] ||
              (rastered.covered(t) && (rastered.depth[t] != per_frustum.depth[t] ||
                                       rastered.triangle[t] != per_frustum.triangle[t]));
  EXPECT_EQ(differ, 0u);
  const EmbreeTracer tracer(scene);
  const ImpostorImage exact = exact_capture(scene, tracer, *cam_d);
  const ImpostorAgreement a = compare(rastered, exact);
  EXPECT_GT(a.coverage_agreement, 0.999);
  EXPECT_LT(a.same_triangle_max, 2e-5);
  std::vector<int> texels(g.frusta().pieces.size(), 0);
  for (size_t t = 0; t < rastered.size(); ++t) {
    if (!rastered.covered(t)) continue;
    const glm::dvec2 px(double(t % 256) + 0.5, double(t / 256) + 0.5);
    ++texels[size_t(g.frustum_of(*g.unproject(px, rastered.depth[t])))];
  }
  // Pieces in order: right, r2, m through r2, left, l2, m through l2. The merged frusta start
  // inside the sphere and see nothing of it; the bent ones see its cap.
  ASSERT_EQ(texels.size(), 6u);
  for (size_t piece : {0, 1, 3, 4}) EXPECT_GT(texels[piece], 100) << piece;
  RecordProperty("coverage_agreement", testing::sci(a.coverage_agreement));
}

}  // namespace
}  // namespace occam
