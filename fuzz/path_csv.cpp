// Fuzzes the path polyline reader used by the vessel follower: any text
// either gives at least two finite waypoints or raises core::InputError.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "safepath/core/error.hpp"
#include "safepath/plan/path_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safepath;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const plan::Path path = plan::parse_path_csv(text, "fuzz.csv");
    if (path.size() < 2) std::abort();
    for (const auto& p : path)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) std::abort();
  } catch (const core::InputError&) {
  }
  return 0;
}
