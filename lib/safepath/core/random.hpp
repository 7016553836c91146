#pragma once
// The suite's small sequential random generator: SplitMix64 over a counter
// (core/hash.hpp), seeded from a named derivation (core/seeds.hpp). It places
// the scenarios' features, draws the sonar's noise, a field's queries and the
// path posterior's standard normals: one definition, so a draw is the same
// bits wherever it is made.
#include <cstdint>

#include "safepath/core/hash.hpp"

namespace safepath::core {

class SplitMixRng {
 public:
  explicit SplitMixRng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() { return splitmix64(state_++); }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1), 53 bits
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t state_;
};

}  // namespace safepath::core
