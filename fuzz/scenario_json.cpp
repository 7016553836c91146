// Fuzzes the scenario .json reader: any text either gives a scenario whose
// start and goal lie inside its field, or raises core::InputError. The grid a
// fuzzed file names is looked up in a scratch folder holding one valid and
// one truncated grid; names with a '/' are skipped so the fuzzer never reads
// files elsewhere on the machine (or /dev/zero).
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "safepath/core/error.hpp"
#include "safepath/scenario/scenario.hpp"

namespace {

std::string scratch_dir() {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("safepath_fuzz_scenario_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::ofstream(d / "g.asc") << "ncols 4\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 2\n"
                                  "0 0.1 0.2 0.3\n0.4 0.5 0.6 0.7\n0.8 0.9 1 0\n";
    std::ofstream(d / "bad.asc") << "ncols 4\nnrows 3\ncellsize 2\n0 0.1\n";
    return d.string();
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safepath;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const nlohmann::json probe = nlohmann::json::parse(text, nullptr, false);
  if (probe.is_object() && probe.contains("grid") && probe["grid"].is_string() &&
      probe["grid"].get<std::string>().find('/') != std::string::npos)
    return 0;
  try {
    const scenario::Scenario s = scenario::parse_scenario_json(text, scratch_dir() + "/fuzz.json");
    if (!s.truth.contains(s.start.x, s.start.y) || !s.truth.contains(s.goal.x, s.goal.y)) std::abort();
    if (!std::isfinite(s.start.heading) || !std::isfinite(s.goal.heading)) std::abort();
    if (!s.settings.is_object()) std::abort();
  } catch (const core::InputError&) {
  }
  return 0;
}
