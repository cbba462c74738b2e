#pragma once
// What planning warns of in what a point's eyes see: a reflector that shows an eye nothing of the
// object, an eye inside the object. Such a point runs, but measures no view of the object; the
// warnings go to the point (Point::warnings, its metrics.json) and to the run's output.
#include <map>
#include <string>
#include <vector>

#include "experiment/plan/plan.h"
#include "groundtruth/embree_tracer.h"
#include "params/param.h"

namespace occam {

// Each eye of the point whose reflector shows it nothing of the object (unmoved) gets a warning.
void warn_blind_frames(const Point& p, const EmbreeTracer& object,
                       const std::map<std::string, LocatedValue>& located,
                       std::vector<std::string>& warnings);

// Each eye of the point inside the object (unmoved) gets a warning: its reflected rays start
// inside, and the coverage and errors measured there describe no view of the object.
void warn_eyes_inside(const Point& p, const EmbreeTracer& object,
                      const std::map<std::string, LocatedValue>& located,
                      std::vector<std::string>& warnings);

}  // namespace occam
