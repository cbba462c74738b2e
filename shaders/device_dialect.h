// The dialect of the device math that both sides compile: the common subset of GLSL 4.50 and
// C++20 in which shaders/common/impostor_search.glsl and pyramid_walk.glsl are written once.
// glslang compiles them into the kernels; the CPU reference includes them inside a class
// template over GLM (core/intersect/search.h), whose `real` is float or double.
//
// The subset: scalars are `real`, `int`, `uint`, `bool`; vectors `vec2`, `vec3`, `vec4`,
// `ivec2`; floating literals are written `real(0.5)` (a bare 0.5 is a double in C++); out and
// inout parameters are OUT(type) and INOUT(type); structs are built field by field (no
// constructors); the built-ins are those below. The kernel reads its buffers only through
// accessor functions (stored_depth, pyramid_width, pyramid_height, pyramid_cell), which each side
// defines over its own storage.
#ifndef OCCAM_DEVICE_DIALECT_H
#define OCCAM_DEVICE_DIALECT_H

#ifdef __cplusplus
#include <cmath>

#include <glm/glm.hpp>

#define OUT(type) type&
#define INOUT(type) type&

namespace occam::device_math {
// The built-ins the shared text calls; GLM gives the GLSL forms for scalars and vectors.
using glm::abs;
using glm::any;
using glm::ceil;
using glm::clamp;
using glm::dot;
using glm::floor;
using glm::isinf;
using glm::isnan;
using glm::length;
using glm::max;
using glm::min;
using glm::mix;
using std::sqrt;
}  // namespace occam::device_math
#else
#define real float
#define OUT(type) out type
#define INOUT(type) inout type
#endif

#endif
