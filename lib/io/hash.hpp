#pragma once
// A stable 64-bit hash for naming things by their content (resume state,
// settings keys). FNV-1a: the same on every run and machine, which std::hash
// does not promise.
#include <cstddef>
#include <cstdint>
#include <string>

namespace safepath::io {

inline std::uint64_t fnv1a64(const void* data, std::size_t bytes, std::uint64_t h = 0xcbf29ce484222325ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}
inline std::uint64_t fnv1a64(const std::string& text) { return fnv1a64(text.data(), text.size()); }

inline std::string hex64(std::uint64_t v) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = digits[v & 15];
  return s;
}

}  // namespace safepath::io
