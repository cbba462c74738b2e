#pragma once
// Mesh import in a child process. assimp reads files occam did not write; on some malformed ones
// it crashes, hangs or allocates without bound (the fuzz targets found each). In a child, those
// end as an Error naming the file, and occam goes on.
#include <functional>
#include <string>
#include <vector>

#include "scene/triangle_mesh.h"

namespace occam {

// Runs `import` (which may throw occam::Error) in a forked child, stopped past `time_limit_s` or
// past 3/4 of the machine's memory (OCCAM_MESH_TIME_LIMIT_S and OCCAM_MESH_MEMORY_MIB set other
// limits); returns its mesh,
// or throws an Error at `label` saying how the child ended. Its warnings reach `warnings`.
TriangleMesh import_isolated(const std::string& label,
                             const std::function<TriangleMesh(std::vector<std::string>&)>& import,
                             std::vector<std::string>* warnings, int time_limit_s = 300);

}  // namespace occam
