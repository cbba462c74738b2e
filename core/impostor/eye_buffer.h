#pragma once
// The eye's own depth and colour as screen-space reflections read them: a pinhole impostor at the
// eye, with the eye's aim, field of view and resolution, of the scene's objects and its solid
// reflector (which hides from the eye what lies behind it). Engines march reflected rays in this
// buffer; what the eye cannot see is not in it.
#include "impostor/impostor.h"
#include "scene/scene.h"

namespace occam {

// Captures the buffer on Vulkan. The search clips rays to `search_bounds` (the reflected
// object's); near and far enclose the whole scene, so the reflector is drawn even where it is
// nearer the eye than the object. A plane reflector is not drawn: it hides nothing a reflection
// off it can reach.
Impostor capture_eye_buffer(const Scene& scene, const Eye& eye, int resolution,
                            const BoundingSphere& search_bounds, const CaptureTools& tools,
                            CaptureTiming* timing = nullptr);

}  // namespace occam
