#pragma once
// A pose: a position in metres (field coordinates) and a heading in radians,
// counter-clockwise from the +x (east) axis. One type for the scenarios'
// start and goal and the planners' endpoints and states (plan::Pose names
// it too), defined beside the field whose coordinates it is in.
#include <algorithm>
#include <cmath>

#include "safepath/field/field.hpp"

namespace safepath::field {

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;  // radians: 0 = east, counter-clockwise

  Point position() const { return {x, y}; }
};

struct Endpoints {
  Pose start, goal;
};

// The default start and goal of a field: `inset` metres in from its lower-left
// and upper-right corners, both heading along the diagonal between them. A
// grid narrower than two insets would put them outside it (or swap them):
// such a grid gets them a quarter of its shorter side in.
inline Endpoints default_endpoints(const Field& f, double inset = 10.0) {
  if (2 * inset > std::min(f.width(), f.height())) inset = std::min(f.width(), f.height()) / 4;
  const double heading = std::atan2(f.height() - 2 * inset, f.width() - 2 * inset);
  return {{f.x0() + inset, f.y0() + inset, heading}, {f.x0() + f.width() - inset, f.y0() + f.height() - inset, heading}};
}

}  // namespace safepath::field
