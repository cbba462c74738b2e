// The search knobs are defined once (intersect/intersect_params.h): the experiment schema's
// [intersect] keys are exactly the table's, with the struct's defaults as written, and the stages'
// IntersectParams is filled from a point through it, each key into its own member.
#include <map>
#include <set>
#include <type_traits>

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "experiment/spec/point_settings.h"
#include "experiment/spec/schema.h"
#include "intersect/cpu_intersect.h"
#include "intersect/intersect_params.h"
#include "jobs/compare_job.h"
#include "reflect/secondary_rays.h"
#include "scene/procedural.h"
#include "support/impostor_fixture.h"

namespace occam {
namespace {

// The struct's initialiser of the knob's member, as a double.
double struct_default(const IntersectKnob& knob) {
  static const IntersectParams defaults;
  return std::visit([](auto member) { return double(defaults.*member); }, knob.member);
}

double as_number(const ParamValue& v) {
  if (const auto* i = std::get_if<int64_t>(&v)) return double(*i);
  return std::get<double>(v);
}

TEST(IntersectKnobs, SchemaKeysAreTheTable) {
  const SchemaSection* section = find_section("intersect");
  ASSERT_NE(section, nullptr);
  std::vector<std::string> schema_knobs, table_knobs;
  for (const ParamSpec& s : section->table.specs())
    // Besides the method, the device and the cube-map methods' keys (which no search reads).
    if (s.name != "method" && s.name != "device" &&
        cube_probe_key_applies("intersect." + s.name, Method::kCurve))
      schema_knobs.push_back(s.name);
  for (const IntersectKnob& knob : kIntersectKnobs) table_knobs.push_back(knob.name);
  EXPECT_EQ(schema_knobs, table_knobs);

  for (const IntersectKnob& knob : kIntersectKnobs) {
    SCOPED_TRACE(knob.name);
    const ParamSpec* s = section->table.find(knob.name);
    ASSERT_NE(s, nullptr);
    const bool integer = std::holds_alternative<int IntersectParams::*>(knob.member);
    EXPECT_EQ(s->type, integer ? ParamType::kInt : ParamType::kFloat);
    EXPECT_EQ(s->min, knob.min);
    EXPECT_EQ(s->max, knob.max);
    EXPECT_FALSE(s->min_open || s->max_open);
    EXPECT_EQ(s->doc, knob.doc);
    // The schema's default is the struct's, reads back to it in the member's type, and is the
    // decimal the struct writes (0.05 for 0.05f), which point ids and results.csv show.
    const double d = struct_default(knob);
    EXPECT_EQ(integer ? as_number(s->default_value) : float(as_number(s->default_value)),
              integer ? d : float(d));
    EXPECT_EQ(to_string(s->default_value),
              integer ? fmt::format("{}", int64_t(d)) : fmt::format("{}", float(d)));
  }
}

TEST(IntersectKnobs, SchemaDefaultsFillTheStructsDefaults) {
  const SchemaSection* section = find_section("intersect");
  ASSERT_NE(section, nullptr);
  const IntersectParams p =
      intersect_params_from([&](const std::string& name) -> const ParamValue& {
        return section->table.find(name)->default_value;
      });
  const IntersectParams defaults;
  EXPECT_EQ(p.stride_px, defaults.stride_px);
  EXPECT_EQ(p.thickness, defaults.thickness);
  EXPECT_EQ(p.max_steps, defaults.max_steps);
  EXPECT_EQ(p.refine_steps, defaults.refine_steps);
}

TEST(IntersectKnobs, EachKeyFillsItsOwnMember) {
  // Distinct values, none a default, each inside its knob's range.
  const std::map<std::string, ParamValue> point = {{"stride_px", 2.5},
                                                   {"thickness", 0.25},
                                                   {"max_steps", int64_t(77)},
                                                   {"refine_steps", int64_t(3)}};
  ASSERT_EQ(point.size(), kIntersectKnobs.size());
  const IntersectParams p = intersect_params_from(
      [&](const std::string& name) -> const ParamValue& { return point.at(name); });
  EXPECT_EQ(p.stride_px, 2.5f);
  EXPECT_EQ(p.thickness, 0.25f);
  EXPECT_EQ(p.max_steps, 77);
  EXPECT_EQ(p.refine_steps, 3);
  // An integer given for a number key (as Point::number reads it) is taken as that number.
  auto integral = point;
  integral["stride_px"] = int64_t(4);
  EXPECT_EQ(intersect_params_from([&](const std::string& name) -> const ParamValue& {
              return integral.at(name);
            }).stride_px,
            4.0f);
}

TEST(IntersectKnobs, EveryMemberHasOneRow) {
  std::set<std::string> names;
  for (const IntersectKnob& knob : kIntersectKnobs) {
    EXPECT_TRUE(names.insert(knob.name).second) << knob.name;
    for (const IntersectKnob& other : kIntersectKnobs)
      EXPECT_TRUE(&other == &knob || !(other.member == knob.member)) << knob.name << other.name;
  }
}

// The knob set to a value other than its default, one that changes a search's answers.
IntersectParams changed(const IntersectKnob& knob) {
  IntersectParams p;
  std::visit(
      [&](auto member) {
        auto& field = p.*member;
        // Stride 4 px, thickness 0.2; 1 step, 1 bisection.
        if constexpr (std::is_same_v<std::decay_t<decltype(field)>, float>)
          field *= 4;
        else
          field = 1;
      },
      knob.member);
  return p;
}

// Which knobs each method reads, as observed: a method reads a knob where changing that knob
// alone changes some outcome, on some camera. The table (read_by) must say exactly that.
TEST(IntersectKnobs, OnlyTheSearchesReadThem) {
  CompareJob job;
  job.mesh = "procedural:sphere";
  const Scene scene = compare_scene(job);
  const SecondaryRays rays =
      make_secondary_rays(job.reflector, scene.eye, 48, SecondaryKind::kReflect);
  std::map<Method, std::set<std::string>> observed;
  for (const CameraEntry& camera : camera_registry()) {
    const testing::Fixture f(scene.objects[0].mesh, job.reflector.center, 96,
                             std::string(camera.name));
    for (Method m : kAllMethods) {
      // The cube-map methods take no IntersectParams (they answer from their own cube of faces);
      // ssr's search is hierarchical's, on whatever depth it is given.
      if (answers_from_cube(m) || !method_supports(m, f.impostor.camera_f().caps())) continue;
      std::vector<RayOutcome> base(rays.rays.size()), other(rays.rays.size());
      intersect_cpu(searched_as(m), f.impostor.target(), {}, rays.rays, base);
      for (const IntersectKnob& knob : kIntersectKnobs) {
        intersect_cpu(searched_as(m), f.impostor.target(), changed(knob), rays.rays, other);
        if (other != base) observed[m].insert(knob.name);
      }
    }
  }
  for (Method m : kAllMethods) {
    std::set<std::string> table;
    for (const IntersectKnob& knob : knobs_read_by(m)) table.insert(knob.name);
    EXPECT_EQ(observed[m], table) << method_name(m);
  }
  // The observation saw the searches read something, so equal sets say something.
  EXPECT_EQ(observed[Method::kCurve].size(), kIntersectKnobs.size());
}

}  // namespace
}  // namespace occam
