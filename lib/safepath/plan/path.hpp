#pragma once
// Plain value types handed from the planners to the vessel simulator and the
// metrics: a pose (position + heading) and a path as a polyline of waypoints.
#include <vector>

#include "safepath/field/field.hpp"

namespace safepath::plan {

// Position in metres (field coordinates) and heading in radians,
// counter-clockwise from the +x (east) axis.
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;

  field::Point position() const { return {x, y}; }
};

// A path is the polyline the vessel follows: waypoints in metres, first the
// start, last the end. Kept a bare vector so the simulator takes it as is.
using Path = std::vector<field::Point>;

}  // namespace safepath::plan
