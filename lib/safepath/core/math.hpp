#pragma once
// The library's mathematical constants, spelled once. π keeps the digits of
// M_PI (which is not standard C++) and log 2π the literal both likelihoods
// were written with: it is one ulp above std::log(2 * kPi), so deriving it
// would change every NLML's last bit.
#include <limits>

namespace safepath {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kLog2Pi = 1.8378770664093454836;
// "No value": a missing statistic, an unset option, an unsolved path's length.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// No bound yet, or no way through.
inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace safepath
