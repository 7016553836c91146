#pragma once
// Every seed the library derives from another, named by what it feeds. Each
// study unit has one seed (the study's seed k, or a scenario family's); the
// random streams inside the unit are these functions of it, so a unit's
// results depend on its seed alone, never on which thread or shard ran it.
// The formulas are frozen: saved units, the committed scenarios and the
// paper's numbers were made with them (tests/unit/core/seeds_test.cpp pins them).
#include <cstdint>

#include "safepath/core/hash.hpp"

namespace safepath::seeds {

// 2^64 / φ, odd: SplitMix64's own increment, used to spread consecutive
// integers over the whole 64-bit range before mixing.
inline constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ull;

// Realisation r ≥ 2 of a scenario family (attempt: the how-many-th try at a
// realisation that is a safe-path problem). Realisation 1 is the family's own
// seed; scenario/generator.cpp decides that.
inline std::uint64_t realisation(std::uint64_t family, std::uint64_t realisation, int attempt) {
  return core::splitmix64(core::splitmix64(family ^ (realisation * kGolden)) + static_cast<std::uint64_t>(attempt));
}

// The stream a realisation draws its parameters (feature counts, scales) from.
inline std::uint64_t parameter_draws(std::uint64_t realisation_seed) {
  return core::splitmix64(realisation_seed ^ 0x5CE9A410D1A5EEDull);
}

// Layer k of a generated field (sand, roughness, jitter, ...): its own noise.
inline std::uint64_t noise_layer(std::uint64_t seed, std::uint64_t k) { return seed + k; }

// Octave o of a fractal-noise sum.
inline std::uint64_t noise_octave(std::uint64_t seed, int octave) {
  return seed + static_cast<std::uint64_t>(977 * octave);
}

// The side-scan sonar's measurement noise on one survey leg.
inline std::uint64_t sonar_leg(std::uint64_t survey_seed, int leg) {
  return core::splitmix64(survey_seed) ^ core::splitmix64(static_cast<std::uint64_t>(leg) + 17);
}

// The random half of the observations a hyperparameter refit at `turn` fits on.
inline std::uint64_t refit_subsample(std::uint64_t unit_seed, int turn) {
  return unit_seed * kGolden + static_cast<std::uint64_t>(turn);
}

// The path-posterior draws after `legs` survey legs of an online run.
inline std::uint64_t posterior_draws(std::uint64_t unit_seed, int legs) {
  return core::splitmix64(unit_seed) ^ core::splitmix64(static_cast<std::uint64_t>(legs) + 0x5eed);
}

// Stream k of one planner run (sampler, goal region, planner, ...): 32 bits,
// as OMPL's RNGs take.
inline std::uint_fast32_t planner_stream(std::uint64_t run_seed, std::uint64_t stream) {
  return static_cast<std::uint_fast32_t>(core::splitmix64(run_seed + kGolden * stream) & 0xFFFFFFFFull);
}

}  // namespace safepath::seeds
