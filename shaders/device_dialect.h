// The dialect of the device math that both sides compile: the common subset of GLSL 4.50 and
// C++20 in which the search (shaders/common/impostor_search.glsl, pyramid_walk.glsl), every
// camera's math (shaders/cameras/<name>.glsl, common/view_frame.glsl, pinhole_math.glsl), the
// environment map's lookup (common/cube_lookup.glsl) and the shading (common/shading.glsl) are
// written once. glslang compiles them into the kernels; the C++ includes each inside a class
// whose `real` is float or double (core/intersect/search.h, the cameras' math classes).
//
// The subset: scalars are `real`, `int`, `uint`, `bool`; vectors `vec2`, `vec3`, `vec4`,
// `ivec2`; floating literals are written `real(0.5)` (a bare 0.5 is a double in C++); out and
// inout parameters are OUT(type) and INOUT(type), an out array OUT_ARRAY(type, name, size); structs
// are built field by field (no constructors); the built-ins are those below; what only the
// kernels run (bindings, clip positions) sits in #ifndef __cplusplus. A text reads buffers only
// through accessor functions (stored_depth, pyramid_cell, face_depth, ...), which each side
// defines over its own storage.
#ifndef OCCAM_DEVICE_DIALECT_H
#define OCCAM_DEVICE_DIALECT_H

#ifdef __cplusplus
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "shaders/device_interface.h"

#define OUT(type) type&
#define INOUT(type) type&
#define OUT_ARRAY(type, name, size) type name[size]  // decays to a pointer the callee writes
// The dialect's type names, in a class that includes a shared text with real = T.
#define OCCAM_DIALECT_TYPES(T) \
  using real = T;              \
  using uint = uint32_t;       \
  using vec2 = glm::vec<2, T>; \
  using vec3 = glm::vec<3, T>; \
  using vec4 = glm::vec<4, T>; \
  using ivec2 = glm::ivec2;

namespace occam::device_math {
using namespace occam::device;  // the constants the texts read (kHit, kWalkNudgePx, ...)
// The built-ins the shared text calls; GLM gives the GLSL forms for scalars and vectors.
using glm::abs;
using glm::any;
using glm::atan;
using glm::ceil;
using glm::clamp;
using glm::cos;
using glm::dot;
using glm::floor;
using glm::isinf;
using glm::isnan;
using glm::length;
using glm::max;
using glm::min;
using glm::mix;
using glm::normalize;
using glm::sin;
using std::sqrt;
}  // namespace occam::device_math
#else
#ifndef real
#define real float
#endif
#define OUT(type) out type
#define INOUT(type) inout type
#define OUT_ARRAY(type, name, size) out type name[size]
#endif

#endif
