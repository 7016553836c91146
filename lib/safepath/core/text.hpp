#pragma once
// Small text and clock helpers the studies' tables and progress share.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace safepath::core {

// v with a fixed number of decimals ("1.50"); "–" for NaN or infinity.
inline std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// "a, b, c" ("none" for an empty list).
inline std::string join(const std::vector<std::string>& items, const std::string& separator = ", ") {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? separator : "") + items[i];
  return s.empty() ? "none" : s;
}

// Wall seconds since t0 on the steady clock.
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace safepath::core
