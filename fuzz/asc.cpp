// Fuzzes the ESRI ASCII reader: any text either parses into a valid field or
// raises core::InputError; anything else (another exception, a crash, a hang,
// an allocation blown up by the header) is a bug. A parsed field must hold
// values in [0,1] and survive a write/read round trip.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safepath;
  const std::string text(reinterpret_cast<const char*>(data), size);
  field::Field f;
  try {
    f = field::parse_asc(text, "fuzz.asc");
  } catch (const core::InputError&) {
    return 0;
  }
  if (f.cols() < 1 || f.rows() < 1 || f.size() != static_cast<std::size_t>(f.cols()) * f.rows()) std::abort();
  for (double v : f.values())
    if (!(v >= 0.0 && v <= 1.0)) std::abort();
  // Formatting is the canonical form: parsing it back and formatting again
  // must give the same text.
  const std::string once = field::format_asc(f);
  const std::string twice = field::format_asc(field::parse_asc(once, "roundtrip.asc"));
  if (once != twice) std::abort();
  return 0;
}
