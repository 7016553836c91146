// The nn kernel's arcsine and the kernel itself against long-double
// references (x86-64 long double: a 64-bit significand, 11 bits beyond double).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "safepath/gp/kernels/arcsine.hpp"
#include "safepath/gp/registry.hpp"

namespace safepath::gp {
namespace {

double ulp(double x) { return std::nextafter(std::abs(x), INFINITY) - std::abs(x); }

// c = sqrt(1 - s^2) for an exactly representable s, correctly rounded.
double cosine_of(double s) {
  const long double ls = s;
  return static_cast<double>(std::sqrt((1.0L - ls) * (1.0L + ls)));
}

TEST(Arcsine, IsWithinTwoUlpOfAsinEverywhere) {
  // A dense sweep of [-1, 1], plus values within a few ulp of +-1 and of the
  // region boundaries sin(pi/8) and cos(pi/8), where the formula switches.
  std::vector<double> s;
  for (int i = -20000; i <= 20000; ++i) s.push_back(i / 20000.0);
  for (double edge : {1.0, 0.3826834323650898, 0.9238795325112867, 0.7071067811865476})
    for (int k = -40; k <= 40; ++k) {
      double v = edge;
      for (int step = 0; step < std::abs(k); ++step) v = std::nextafter(v, k < 0 ? 0.0 : 2.0);
      if (v <= 1.0) s.push_back(v), s.push_back(-v);
    }
  for (int e = 1; e <= 52; ++e) s.push_back(1.0 - std::ldexp(1.0, -e));
  double worst = 0.0;
  for (double x : s) {
    const double got = arcsine(x, cosine_of(x));
    const double want = static_cast<double>(std::asin(static_cast<long double>(x)));
    const double err = std::abs(got - want) / ulp(want == 0.0 ? 1e-300 : want);
    worst = std::max(worst, err);
    ASSERT_LE(err, 2.0) << "s = " << x << ": " << got << " against " << want;
  }
  EXPECT_GT(worst, 0.0);  // the sweep reached places where rounding shows
}

TEST(Arcsine, IsOddAndExactAtTheEnds) {
  for (double x : {0.1, 0.3826834323650898, 0.5, 0.7071067811865476, 0.9, 1.0 - 1e-12})
    EXPECT_EQ(arcsine(-x, cosine_of(x)), -arcsine(x, cosine_of(x))) << x;
  EXPECT_EQ(arcsine(0.0, 1.0), 0.0);
  EXPECT_EQ(arcsine(1.0, 0.0), 1.5707963267948966);
  EXPECT_EQ(arcsine(-1.0, 0.0), -1.5707963267948966);
}

TEST(Arcsine, UsesTheCosineWhereTheSineHasLostTheAngle) {
  // s rounds to 1 but the angle is known from c: asin = pi/2 - asin(c).
  const double c = 1e-9;
  EXPECT_NEAR(arcsine(1.0, c), 1.5707963267948966 - 1e-9, 1e-16);
}

// covNNone in long double, as the GPML formula reads: asin of the ratio.
long double nn_reference(const Point& x, const Point& z, long double ell2, long double* dlog_ell) {
  const long double ax = ell2 + 1.0L + (long double)x[0] * x[0] + (long double)x[1] * x[1];
  const long double az = ell2 + 1.0L + (long double)z[0] * z[0] + (long double)z[1] * z[1];
  const long double a = (1.0L + (long double)x[0] * z[0] + (long double)x[1] * z[1]) / std::sqrt(ax * az);
  *dlog_ell = -a * ell2 * (1.0L / ax + 1.0L / az) / std::sqrt((1.0L - a) * (1.0L + a));
  return std::asin(a);
}

TEST(NeuralNetworkKernel, MatchesALongDoubleReferenceFarFromTheOrigin) {
  // Survey-like pairs: a few metres apart, up to 300 m from the origin, where
  // the ratio is within 1e-6 of 1 for short length scales. std::asin of the
  // ratio in double is off by up to 1.5e-13 (relative) there at ell = 0.3 m
  // and 7e-15 at 10 m, for these very pairs; this kernel stays within 1e-15.
  auto kernel = make_leaf("nn");
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> where(-300.0, 300.0), step(-6.0, 6.0);
  for (double log_ell : {std::log(0.3), std::log(10.0), std::log(200.0)}) {
    kernel->set_hyper(Eigen::VectorXd::Constant(1, log_ell));
    const long double ell2 = std::exp(2.0L * log_ell);
    double worst_k = 0.0, worst_g = 0.0, worst_naive = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const Point x(where(rng), where(rng));
      const Point z = i % 10 == 0 ? x : Point(x[0] + step(rng), x[1] + step(rng));
      double g = 0.0;
      const double k = kernel->value_grad(x, z, &g);
      long double g_ref = 0.0L;
      const long double k_ref = nn_reference(x, z, ell2, &g_ref);
      worst_k = std::max(worst_k, static_cast<double>(std::abs(k - k_ref) / std::abs(k_ref)));
      // The formula as GPML writes it, in double: what this kernel replaced.
      const double ax = std::exp(2.0 * log_ell) + 1.0 + x.squaredNorm(), az = std::exp(2.0 * log_ell) + 1.0 + z.squaredNorm();
      const double naive = std::asin((1.0 + x.dot(z)) / std::sqrt(ax * az));
      worst_naive = std::max(worst_naive, static_cast<double>(std::abs(naive - k_ref) / std::abs(k_ref)));
      worst_g = std::max(worst_g, static_cast<double>(std::abs(g - g_ref) / (std::abs(g_ref) + 1e-300L)));
      EXPECT_EQ(kernel->value(x, z), k);
    }
    EXPECT_LT(worst_k, 1e-15) << "log ell " << log_ell;
    if (log_ell < 0.0) {  // ell = 0.3 m: std::asin of the rounded ratio is off by 1.5e-13 here
      EXPECT_GT(worst_naive, 1e-13) << "the reference no longer separates the two formulas";
    }
    EXPECT_LT(worst_g, 1e-12) << "log ell " << log_ell;
  }
}

}  // namespace
}  // namespace safepath::gp
