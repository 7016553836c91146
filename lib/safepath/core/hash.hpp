#pragma once
// Stable 64-bit hashes: FNV-1a for naming things by their content (resume
// state, settings keys) and SplitMix64 for mixing seeds; the same on every run
// and machine, which std::hash does not promise.
#include <cstddef>
#include <cstdint>
#include <string>

namespace safepath::core {

inline std::uint64_t fnv1a64(const void* data, std::size_t bytes, std::uint64_t h = 0xcbf29ce484222325ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}
inline std::uint64_t fnv1a64(const std::string& text) { return fnv1a64(text.data(), text.size()); }

// SplitMix64 (Steele, Lea & Flood 2014): a well-mixed 64-bit function of z,
// for deriving independent seeds and procedural values from one seed.
inline std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline std::string hex64(std::uint64_t v) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = digits[v & 15];
  return s;
}

}  // namespace safepath::core
