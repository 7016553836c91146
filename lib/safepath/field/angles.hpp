#pragma once
// π and degree conversions, spelled once for the whole library.
namespace safepath {

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double radians(double degrees) { return degrees * kPi / 180.0; }
inline constexpr double degrees(double radians) { return radians * 180.0 / kPi; }

}  // namespace safepath
