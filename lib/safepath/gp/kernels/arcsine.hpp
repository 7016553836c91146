#pragma once
// safepath: internal (the nn kernel's arcsine; not installed)
// asin on all of [-1, 1] from a sine s and its cosine c = sqrt(1 - s^2) >= 0,
// for the neural-network kernel. Near |s| = 1, where that kernel spends its
// time (nearby points far from the origin), asin(s) is ill-conditioned and
// 1 - s^2 formed from a rounded s keeps few correct digits; the caller passes
// c computed without that cancellation, and the angle comes from whichever of
// s and c is small, so the result is as accurate as its inputs (within a few
// ulp, tests/unit/gp/arcsine_test.cpp). Branch-free and inline, so a loop over
// point pairs vectorises (nn.cpp is compiled for that), where std::asin,
// most of that kernel's former cost, is a call per pair.
#include <cmath>

namespace safepath::gp {

inline double arcsine(double s, double c) {
  // asin(x) = x + x u P(u), u = x^2, for |x| <= sin(pi/8): a degree-9
  // near-minimax fit of P, highest degree first (scripts/derive_arcsine_polynomial.py).
  constexpr double P[] = {1.6467470525355095e-2, 6.9252990973341159e-3, 1.2070112265966172e-2,
                          1.3908985887226101e-2, 1.7356444100706213e-2, 2.237201260782014e-2,
                          3.0381947777332134e-2, 4.4642857104487108e-2, 7.5000000000170839e-2,
                          1.6666666666666654e-1};
  constexpr double kSinPi8 = 0.3826834323650898, kSqrtHalf = 0.7071067811865476;
  constexpr double kPi2Hi = 1.5707963267948966, kPi2Lo = 6.1232339957367574e-17;  // pi/2 = hi + lo
  constexpr double kPi4Hi = 0.7853981633974483, kPi4Lo = 3.0616169978683787e-17;  // pi/4 = hi + lo
  // With theta = asin|s| in [0, pi/2]: theta = asin|s| below pi/8,
  // pi/2 - asin(c) above 3pi/8, and pi/4 + asin((|s| - c)/sqrt 2) between,
  // since sin(theta - pi/4) = (sin theta - cos theta)/sqrt 2. Each argument is
  // at most sin(pi/8) in size, and c and |s| are each accurate where used.
  const double abs_s = std::fabs(s);
  const bool low = abs_s <= kSinPi8, high = !low && c <= kSinPi8;
  const double x = low ? abs_s : high ? -c : (abs_s - c) * kSqrtHalf;
  const double base_hi = low ? 0.0 : high ? kPi2Hi : kPi4Hi;
  const double base_lo = low ? 0.0 : high ? kPi2Lo : kPi4Lo;
  // P(u) by Estrin's scheme: a quarter of Horner's dependency chain, which
  // bounds a pair's latency; all coefficients are positive and u >= 0, so
  // either order is accurate to about an ulp of P.
  const double u = x * x, u2 = u * u, u4 = u2 * u2, u8 = u4 * u4;
  const double p = ((P[9] + P[8] * u) + (P[7] + P[6] * u) * u2) + ((P[5] + P[4] * u) + (P[3] + P[2] * u) * u2) * u4 +
                   (P[1] + P[0] * u) * u8;
  return std::copysign((base_hi + (x + x * u * p)) + base_lo, s);
}

}  // namespace safepath::gp
