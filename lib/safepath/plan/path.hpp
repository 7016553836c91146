#pragma once
// Plain value types handed from the planners to the vessel simulator and the
// metrics: a pose (position + heading, the scenarios' own type) and a path as
// a polyline of waypoints.
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/field/pose.hpp"

namespace safepath::plan {

// field/pose.hpp: metres and radians, counter-clockwise from east.
using Pose = field::Pose;

// A path is the polyline the vessel follows: waypoints in metres, first the
// start, last the end. Kept a bare vector so the simulator takes it as is.
using Path = std::vector<field::Point>;

}  // namespace safepath::plan
