#pragma once
// A pose: a position in metres (field coordinates) and a heading in radians,
// counter-clockwise from the +x (east) axis. One type for the scenarios'
// start and goal and the planners' endpoints and states (plan::Pose names it
// too), defined here, the lowest module that needs it.
#include "safepath/field/field.hpp"

namespace safepath::scenario {

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;  // radians: 0 = east, counter-clockwise

  field::Point position() const { return {x, y}; }
};

}  // namespace safepath::scenario
