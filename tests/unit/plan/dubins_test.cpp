#include "safepath/plan/dubins.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "safepath/plan/rrtstar.hpp"

namespace safepath::plan {
namespace {

constexpr double kPi = M_PI;

double angle_gap(double a, double b) { return std::abs(wrap_pi(a - b)); }

// The curve's own end (integrated segment by segment) is the target pose.
void expect_reaches(const DubinsCurve& c, const Pose& to, double tol) {
  const Pose e = c.at(c.length());
  EXPECT_NEAR(e.x, to.x, tol);
  EXPECT_NEAR(e.y, to.y, tol);
  EXPECT_LT(angle_gap(e.heading, to.heading), 1e-7);
}

// wrap_2pi spares fmod inside (-2 pi, 2 pi); fmod is exact, so the result
// is fmod's to the bit everywhere: at and next to the boundaries, at +-0,
// far out, and at the non-finite values.
TEST(Dubins, Wrap2PiIsFmodsToTheBit) {
  const double two_pi = 2 * kPi;
  const auto by_fmod = [&](double angle) {
    double a = std::fmod(angle, two_pi);
    if (a < 0) a += two_pi;
    if (a >= two_pi - 1e-10) a = 0.0;
    return a;
  };
  std::vector<double> angles{0.0, -0.0, 1e-300, -1e-300, kPi, -kPi, 1e3, -1e3, 1e300, -1e300};
  for (double edge : {two_pi, -two_pi, two_pi - 1e-10, -(two_pi - 1e-10)})
    for (double a = edge, b = edge, i = 0; i < 4; ++i, a = std::nextafter(a, 0.0), b = std::nextafter(b, edge * 2))
      angles.push_back(a), angles.push_back(b);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-20, 20);
  for (int i = 0; i < 100000; ++i) angles.push_back(u(rng));
  for (double a : angles) {
    const double got = wrap_2pi(a), want = by_fmod(a);
    EXPECT_EQ(std::memcmp(&got, &want, sizeof got), 0) << a;
  }
  EXPECT_TRUE(std::isnan(wrap_2pi(std::nan(""))));
  EXPECT_TRUE(std::isnan(wrap_2pi(INFINITY)));
}

TEST(Dubins, StraightLineIsTheChord) {
  const DubinsCurve c = dubins_shortest({1, 2, 0.3}, {1 + 40 * std::cos(0.3), 2 + 40 * std::sin(0.3), 0.3}, 15);
  EXPECT_NEAR(c.length(), 40, 1e-9);
  EXPECT_NEAR(c.segment[0], 0, 1e-9);
  EXPECT_NEAR(c.segment[2], 0, 1e-9);
}

TEST(Dubins, HalfAndQuarterTurnsAreCircleArcs) {
  const double rho = 15;
  EXPECT_NEAR(dubins_shortest({0, 0, 0}, {0, 2 * rho, kPi}, rho).length(), kPi * rho, 1e-9);   // left half turn
  EXPECT_NEAR(dubins_shortest({0, 0, 0}, {0, -2 * rho, kPi}, rho).length(), kPi * rho, 1e-9);  // right half turn
  EXPECT_NEAR(dubins_shortest({0, 0, 0}, {rho, rho, kPi / 2}, rho).length(), kPi * rho / 2, 1e-9);
  // The half turns are ties between words (zero-length middle segments), so
  // check the geometry: half way along, the vessel is on the circle's far side.
  const DubinsCurve left = dubins_shortest({0, 0, 0}, {0, 2 * rho, kPi}, rho);
  const DubinsCurve right = dubins_shortest({0, 0, 0}, {0, -2 * rho, kPi}, rho);
  EXPECT_NEAR(left.at(left.length() / 2).x, rho, 1e-9);
  EXPECT_NEAR(left.at(left.length() / 2).y, rho, 1e-9);
  EXPECT_NEAR(right.at(right.length() / 2).x, rho, 1e-9);
  EXPECT_NEAR(right.at(right.length() / 2).y, -rho, 1e-9);
}

TEST(Dubins, SamePoseIsZeroLengthNotALoop) {
  for (double h : {0.0, 1e-13, -1e-13, kPi, -kPi, 2 * kPi - 1e-12, 3.0})
    EXPECT_NEAR(dubins_shortest({5, 5, h}, {5, 5, h}, 10).length(), 0, 1e-8) << h;
}

TEST(Dubins, TurnAroundOnTheSpotNeedsTheThreeArcWord) {
  // Reversing heading with no displacement: the shortest is a CCC word (a
  // known closed form is hard to state; check it reaches and beats CSC words).
  const Pose a{0, 0, 0}, b{0, 0, kPi};
  const DubinsCurve c = dubins_shortest(a, b, 1);
  EXPECT_TRUE(c.word == DubinsWord::RLR || c.word == DubinsWord::LRL) << to_string(c.word);
  expect_reaches(c, b, 1e-9);
}

TEST(Dubins, LengthScalesWithTheGeometry) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-50, 50), h(-kPi, kPi);
  for (int i = 0; i < 1000; ++i) {
    const Pose a{u(rng), u(rng), h(rng)}, b{u(rng), u(rng), h(rng)};
    const double l1 = dubins_shortest(a, b, 10).length();
    const double l3 = dubins_shortest({3 * a.x, 3 * a.y, a.heading}, {3 * b.x, 3 * b.y, b.heading}, 30).length();
    EXPECT_NEAR(l3, 3 * l1, 1e-8 * (1 + l3));
    EXPECT_GE(l1, std::hypot(b.x - a.x, b.y - a.y) - 1e-9);  // never shorter than the chord
  }
}

TEST(Dubins, EveryFeasibleWordReachesTheTarget) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-60, 60), h(-4, 4);
  int feasible[6] = {0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 20000; ++i) {
    const Pose a{u(rng), u(rng), h(rng)}, b{u(rng) * (i % 3 == 0 ? 0.2 : 1), u(rng) * (i % 3 == 0 ? 0.2 : 1), h(rng)};
    for (int w = 0; w < 6; ++w) {
      const auto c = dubins_word(a, b, 15, static_cast<DubinsWord>(w));
      if (!c) continue;
      ++feasible[w];
      for (double s : c->segment) ASSERT_GE(s, 0);
      expect_reaches(*c, b, 1e-7);
    }
  }
  for (int w = 0; w < 6; ++w) EXPECT_GT(feasible[w], 100) << to_string(static_cast<DubinsWord>(w));
}

// A million random pairs, including degenerate ones (coincident positions,
// headings on the wrap boundary, collinear poses): never aborts, always
// finite, always reaches the target, and agrees with OMPL's own length.
TEST(Dubins, MillionRandomPairsAreRobustAndAgreeWithOmpl) {
#if defined(__SANITIZE_ADDRESS__)
  const int n = 100000;  // ASan build: same checks, fewer pairs
#else
  const int n = 1000000;
#endif
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-100, 100), h(-kPi, kPi), tiny(-1e-9, 1e-9);
  const double rho = 15;
  std::vector<std::pair<Pose, Pose>> sample;  // every 20th pair also goes to OMPL
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    Pose a{u(rng), u(rng), h(rng)}, b{u(rng), u(rng), h(rng)};
    switch (i % 8) {
      case 1: b.x = a.x + tiny(rng), b.y = a.y + tiny(rng); break;                 // coincident positions
      case 2: a.heading = kPi + tiny(rng), b.heading = -kPi + tiny(rng); break;    // across the wrap
      case 3: b = {a.x + 30 * std::cos(a.heading), a.y + 30 * std::sin(a.heading), a.heading + tiny(rng)}; break;
      case 4: b.heading = a.heading + tiny(rng); break;                           // parallel headings
      case 5: b = {a.x + tiny(rng), a.y, a.heading + kPi}; break;                 // U-turn on the spot
      default: break;
    }
    const DubinsCurve c = dubins_shortest(a, b, rho);
    ASSERT_TRUE(std::isfinite(c.length())) << i;
    const Pose e = c.at(c.length());
    worst = std::max(worst, std::hypot(e.x - b.x, e.y - b.y));
    if (i % 20 == 0) sample.push_back({a, b});
  }
  EXPECT_LT(worst, 1e-7);
  const std::vector<double> ompl = ompl_dubins_distances(sample, rho);
  int compared = 0;
  for (std::size_t i = 0; i < sample.size(); ++i) {
    const double mine = dubins_shortest(sample[i].first, sample[i].second, rho).length();
    // Rounding at the 2pi wrap may make OMPL add a full loop where we snap
    // to zero: then ours is shorter by 2 pi rho; otherwise they agree.
    if (std::abs(ompl[i] - mine) > 1e-6 * (1 + mine)) {
      EXPECT_NEAR(ompl[i] - mine, 2 * kPi * rho, 1e-5) << i;
      continue;
    }
    ++compared;
  }
  EXPECT_GT(compared, static_cast<int>(sample.size() * 0.99));
}

TEST(Dubins, SampledPointsAreAtMostTheSpacingApart) {
  const DubinsCurve c = dubins_shortest({0, 0, 0}, {-5, 3, 2.0}, 15);
  const auto pts = sample_dubins(c, 0.5);
  for (std::size_t i = 1; i < pts.size(); ++i)
    EXPECT_LE(std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y), 0.5 + 1e-12);
  EXPECT_NEAR(pts.back().x, -5, 1e-9);
  EXPECT_NEAR(pts.back().y, 3, 1e-9);
}

}  // namespace
}  // namespace safepath::plan

namespace safepath::plan {
namespace {

TEST(Dubins, WalkVisitsTheSamePointsAsAt) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-40, 40), h(-M_PI, M_PI);
  for (int n = 0; n < 2000; ++n) {
    const DubinsCurve c = dubins_shortest({u(rng), u(rng), h(rng)}, {u(rng), u(rng), h(rng)}, 12);
    const long steps = 1 + n % 97;
    long i = 0;
    c.walk(steps, [&](double x, double y) {
      const Pose p = c.at(c.length() * static_cast<double>(i) / steps);
      EXPECT_NEAR(x, p.x, 1e-8);
      EXPECT_NEAR(y, p.y, 1e-8);
      ++i;
      return true;
    });
    EXPECT_EQ(i, steps + 1);
  }
}

}  // namespace
}  // namespace safepath::plan
