// The derived seeds must keep the values the old inline formulas gave (saved
// units, committed scenarios and the paper's numbers were made with them).
// Each expectation is the replaced formula written out again here, on
// SplitMix64 whose own output is pinned against the published reference.
#include <gtest/gtest.h>

#include <cstdint>

#include "safepath/core/hash.hpp"
#include "safepath/core/seeds.hpp"

namespace safepath {
namespace {

using core::splitmix64;

TEST(Seeds, SplitMix64MatchesTheReferenceSequence) {
  // Vigna's splitmix64.c seeded with 0: its first two outputs.
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(splitmix64(0x9E3779B97F4A7C15ull), 0x6E789E6AA1B965F4ull);
}

TEST(Seeds, RealisationIsNestedSplitMixOfFamilyAndRealisation) {
  const std::uint64_t family = 20240611, r = 3;
  EXPECT_EQ(seeds::realisation(family, r, 0), splitmix64(splitmix64(family ^ (r * 0x9E3779B97F4A7C15ull))));
  EXPECT_EQ(seeds::realisation(family, r, 2), splitmix64(splitmix64(family ^ (r * 0x9E3779B97F4A7C15ull)) + 2));
  EXPECT_NE(seeds::realisation(family, r, 0), seeds::realisation(family, r + 1, 0));
}

TEST(Seeds, StreamsInsideAUnitKeepTheirFormulas) {
  const std::uint64_t s = 7;
  EXPECT_EQ(seeds::parameter_draws(s), splitmix64(7 ^ 0x5CE9A410D1A5EEDull));
  EXPECT_EQ(seeds::noise_layer(s, 3), 10u);
  EXPECT_EQ(seeds::noise_octave(s, 0), 7u);
  EXPECT_EQ(seeds::noise_octave(s, 2), 7u + 1954u);
  EXPECT_EQ(seeds::sonar_leg(s, 4), splitmix64(7) ^ splitmix64(21));
  EXPECT_EQ(seeds::posterior_draws(s, 5), splitmix64(7) ^ splitmix64(5 + 0x5eed));
  EXPECT_EQ(seeds::refit_subsample(s, 12), 7 * 0x9E3779B97F4A7C15ull + 12);  // wraps mod 2^64, as it did
}

TEST(Seeds, PlannerStreamsAreTheLow32BitsOfSplitMixOfTheAdvancedSeed) {
  const std::uint64_t s = 42;
  for (std::uint64_t k : {0u, 1u, 2u, 3u, 99u}) {
    const std::uint64_t full = splitmix64(s + k * 0x9E3779B97F4A7C15ull);
    EXPECT_EQ(seeds::planner_stream(s, k), full & 0xFFFFFFFFull) << k;
  }
  // Stream 0 is SplitMix64 of the seed itself.
  EXPECT_EQ(seeds::planner_stream(0, 0), 0x7B1DCDAFu);
}

}  // namespace
}  // namespace safepath
