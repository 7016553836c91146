#pragma once
// Deterministic procedural noise for the scenario generator. Everything is a
// pure function of (seed, coordinates) so regenerating a scenario reproduces
// it bit for bit, independent of call order.
#include <cstdint>

#include "safepath/core/hash.hpp"
#include "safepath/core/random.hpp"

namespace safepath::scenario {

// The SplitMix64 mixer the generator hashes with (core/hash.hpp).
using core::splitmix64;

// Uniform in [0,1) from a hash of the seed and two lattice indices.
double lattice_uniform(std::uint64_t seed, long i, long j);

// Smooth value noise in [0,1] with lattice spacing `scale` metres.
double value_noise(std::uint64_t seed, double x, double y, double scale);

// Fractal sum of value-noise octaves (each half the scale, `gain` the amplitude
// ratio), normalised to [0,1].
double fractal_noise(std::uint64_t seed, double x, double y, double scale, int octaves, double gain = 0.5);

// The generator that places features (discs, seeds of regions): core's.
using FeatureRng = core::SplitMixRng;

}  // namespace safepath::scenario
