#pragma once
// The wyman05 exit (Wyman 2005, "An approximate image-space approach for interactive
// refraction"): the refracted ray travels a distance blended from d_V, the glass's thickness
// along the eye ray (back-face map depth less the entry's), and d_N, its thickness along the
// inward normal: d = (r / i) d_V + (1 - r / i) d_N, with i and r the angles of incidence and
// refraction. The paper precomputes d_N per vertex; here it is traced exactly at the entry point,
// which leaves the blend as the method's only approximation. It leaves with the back-face map's
// normal where the estimated point projects (refract/image_space_exit.h).
#include "refract/glass_face_map.h"
#include "refract/refraction_rays.h"

namespace occam {

ExitRays wyman05_exit_rays(const GlassSurface& glass, const GlassFaceMap& back, const Eye& eye,
                           int resolution, double index);

}  // namespace occam
