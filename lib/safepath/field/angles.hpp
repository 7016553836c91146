#pragma once
// Degree conversions (π itself is in core/math.hpp).
#include "safepath/core/math.hpp"

namespace safepath {

inline constexpr double radians(double degrees) { return degrees * kPi / 180.0; }
inline constexpr double degrees(double radians) { return radians * 180.0 / kPi; }

}  // namespace safepath
