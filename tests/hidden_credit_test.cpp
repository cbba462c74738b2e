// Hidden coverage credits an answer only from behind the occluder (metrics/hidden_credit.h): an
// occluder hides a wall by less than the hit tolerance, so a pinhole's hits on the occluder lie
// within the tolerance of the hidden truth points, yet earn no hidden credit; answers that store
// the hidden wall do.
#include <memory>

#include <gtest/gtest.h>

#include "groundtruth/embree_tracer.h"
#include "metrics/reflection_metrics.h"
#include "metrics/visibility.h"

namespace occam {
namespace {

TriangleMesh quad(const std::string& name, double half, double z) {
  TriangleMesh m;
  m.name = name;
  const float h = float(half), zf = float(z);
  m.positions = {{-h, -h, zf}, {h, -h, zf}, {h, h, zf}, {-h, h, zf}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};  // y < x in the first, y > x in the second
  return m;
}

// A wall in z = 0, an occluder kGap in front of it, both one object (as a torus hides part of
// itself: a hit on the occluder is on the truth's object, so the hit tolerance alone would cover
// it), the impostor centre above both on the z axis; rays skim the wall from the side, under the
// occluder.
class HiddenCredit : public testing::Test {
 protected:
  static constexpr double kGap = 0.02;
  // Texels of the impostor the answers name: the occluder's first triangle, the wall's two.
  static constexpr uint32_t kOccluderTexel = 0, kWallTexel = 1;

  void SetUp() override {
    TriangleMesh both = quad("wall and occluder", 1.0, 0.0);
    const TriangleMesh occluder = quad("occluder", 0.2, kGap);
    for (const glm::uvec3& t : occluder.triangles) both.triangles.push_back(t + glm::uvec3(4));
    both.positions.insert(both.positions.end(), occluder.positions.begin(),
                          occluder.positions.end());
    scene_.objects.push_back({"wall and occluder", both});
    tracer_ = std::make_unique<EmbreeTracer>(scene_);
    bounds_ = scene_.bounding_sphere();
    // Hidden by more than the visibility eps and less than the tolerance: the case in question.
    ASSERT_GT(kGap * 0.99, kVisibilityEps * bounds_.radius);
    ASSERT_LT(kGap, tolerance());
    // Under the occluder (its shadow from the centre ends at x = 0.202), then beyond it.
    for (double x : {-0.15, -0.1, -0.05, 0.05, 0.1, 0.15, 0.19, 0.5, -0.5}) {
      const glm::dvec3 origin(1.5, 0.0, 0.01);
      rays_.rays.push_back({origin, glm::normalize(glm::dvec3(x, 0.0, 0.0) - origin)});
      rays_.pixel.push_back(uint32_t(rays_.pixel.size()));
    }
    rays_.width = int(rays_.rays.size());
    rays_.height = 1;
    truth_.resize(rays_.rays.size());
    tracer_->trace(rays_.rays, truth_);
    ReferenceOptions options;
    options.resolution = 128;
    reference_ = build_reference_set(scene_, *tracer_, bounds_, kCentre, rays_, truth_, options);
    ASSERT_EQ(reference_.hidden_truth_hits, 7u);

    image_ = ImpostorImage(3, 1);
    const uint32_t objects[] = {1, 1, 1}, triangles[] = {2, 0, 1};  // merged-mesh triangles
    for (uint32_t t = 0; t < 3; ++t) {
      image_.object[t] = objects[t];
      image_.triangle[t] = triangles[t];
      image_.depth[t] = 1.0f;
      image_.normal[t] = glm::vec4(0, 0, 1, 0);
    }
  }

  double tolerance() const { return 0.02 * bounds_.radius; }
  glm::dvec3 truth_point(size_t i) const {
    return rays_.rays[i].origin + truth_[i].t * rays_.rays[i].direction;
  }
  // The wall texel of the truth's own triangle, or of the other one.
  uint32_t wall_texel(size_t i, bool own) const {
    return kWallTexel + (own ? truth_[i].triangle : 1 - truth_[i].triangle);
  }
  static RayOutcome answer(const glm::dvec3& position, uint32_t texel) {
    RayOutcome o;
    o.position = glm::vec3(position);
    o.texel = texel;
    o.reason = EndReason::kHit;
    return o;
  }
  MethodMetrics score(const std::vector<RayOutcome>& outcomes, const TexelSource& texels) const {
    const ReferenceView view{rays_, truth_, scene_, reference_, bounds_.radius, tolerance()};
    return evaluate(view, "test", outcomes, texels);
  }
  // Every ray answered at its truth point, from the wall texel of its own triangle or the other.
  std::vector<RayOutcome> answers(bool own_triangle) const {
    std::vector<RayOutcome> out;
    for (size_t i = 0; i < truth_.size(); ++i)
      out.push_back(answer(truth_point(i), wall_texel(i, own_triangle)));
    return out;
  }

  inline static const glm::dvec3 kCentre{0.0, 0.0, 2.0};
  Scene scene_;
  std::unique_ptr<EmbreeTracer> tracer_;
  BoundingSphere bounds_;
  SecondaryRays rays_;
  std::vector<Hit> truth_;
  ReferenceSet reference_;
  ImpostorImage image_;
};

TEST_F(HiddenCredit, APinholesHitsOnTheOccluderEarnNone) {
  // What a pinhole at the centre stores toward each hidden truth point: the occluder.
  std::vector<RayOutcome> outcomes = answers(true);
  for (size_t i = 0; i < truth_.size(); ++i) {
    if (!reference_.hidden[i]) continue;
    const glm::dvec3 d = glm::normalize(truth_point(i) - kCentre);
    const Hit front = tracer_->trace(Ray{kCentre, d});
    ASSERT_GE(front.triangle, 2u);  // the occluder's
    const glm::dvec3 on_occluder = kCentre + front.t * d;
    ASSERT_LE(glm::distance(on_occluder, truth_point(i)), tolerance());
    outcomes[i] = answer(on_occluder, kOccluderTexel);
  }
  const MethodMetrics m = score(outcomes, texel_source(image_));
  EXPECT_EQ(m.covered, truth_.size());  // within the tolerance, every one
  EXPECT_EQ(m.hidden_truth_hits, 7u);
  EXPECT_EQ(m.hidden_covered, 0u);
  for (size_t i = 0; i < truth_.size(); ++i)
    EXPECT_EQ(m.hidden_credit.answer_hidden[i], 0) << "ray " << i;
}

TEST_F(HiddenCredit, AnAnswerOnTheHiddenWallIsCredited) {
  const MethodMetrics m = score(answers(true), texel_source(image_));
  EXPECT_EQ(m.hidden_covered, 7u);
  EXPECT_DOUBLE_EQ(m.hidden_coverage, 1.0);
}

TEST_F(HiddenCredit, AHiddenAnswerCountsOnAnotherTriangleToo) {
  // Within the tolerance and hidden from the centre, though on the wall's other triangle.
  const MethodMetrics m = score(answers(false), texel_source(image_));
  EXPECT_EQ(m.hidden_covered, 7u);
  for (size_t i = 0; i < truth_.size(); ++i) {
    EXPECT_EQ(m.hidden_credit.same_surface[i], 0) << "ray " << i;
    EXPECT_EQ(m.hidden_credit.answer_hidden[i], reference_.hidden[i]) << "ray " << i;
  }
}

TEST_F(HiddenCredit, AVisibleAnswerCountsOnlyOnTheTruthsTriangle) {
  // The truth point at x = 0.19 lies just inside the occluder's shadow; x = 0.21 is seen.
  const size_t edge = 6;
  ASSERT_TRUE(reference_.hidden[edge]);
  const glm::dvec3 seen(0.21, 0.0, 0.0);
  ASSERT_LE(glm::distance(seen, truth_point(edge)), tolerance());
  std::vector<RayOutcome> outcomes = answers(true);
  outcomes[edge] = answer(seen, wall_texel(edge, true));
  EXPECT_EQ(score(outcomes, texel_source(image_)).hidden_covered, 7u);
  outcomes[edge] = answer(seen, wall_texel(edge, false));
  const MethodMetrics other = score(outcomes, texel_source(image_));
  EXPECT_EQ(other.covered, truth_.size());
  EXPECT_EQ(other.hidden_covered, 6u);
  EXPECT_EQ(other.hidden_credit.answer_hidden[edge], 0);
  // A source without triangles (an environment map's) is never on the truth's surface.
  TexelSource no_triangles = texel_source(image_);
  no_triangles.triangle = [](uint32_t) { return TexelSource::kNoTriangle; };
  outcomes[edge] = answer(seen, wall_texel(edge, true));
  EXPECT_EQ(score(outcomes, no_triangles).hidden_covered, 6u);
}

}  // namespace
}  // namespace occam
