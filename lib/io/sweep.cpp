#include "safepath/io/sweep.hpp"

#include <cstdlib>

#include "safepath/io/error.hpp"

namespace safepath::io {

Sweep parse_shard(const std::string& text, const std::string& flag) {
  const std::string expected = "i/N with whole numbers 0 <= i < N, found '" + text + "'";
  const auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) throw InputError(flag, "shard", expected);
  auto whole = [&](const std::string& part) {
    char* end = nullptr;
    const long v = std::strtol(part.c_str(), &end, 10);
    if (part.empty() || end != part.c_str() + part.size() || part[0] == '-' || part[0] == '+' || v > 1000000000)
      throw InputError(flag, "shard", expected);
    return static_cast<int>(v);
  };
  Sweep s;
  s.shard = whole(text.substr(0, slash));
  s.shards = whole(text.substr(slash + 1));
  if (s.shards < 1 || s.shard >= s.shards) throw InputError(flag, "shard", expected);
  return s;
}

void check_shard_count(const Sweep& sweep, std::size_t units) {
  if (sweep.sharded() && static_cast<std::size_t>(sweep.shards) > units)
    throw InputError("--shard", std::to_string(sweep.shard) + "/" + std::to_string(sweep.shards),
                     "N at most the study's " + std::to_string(units) + " units (--list-units)");
}

void require_units(const UnitStore& store, const std::vector<std::string>& units) {
  int missing = 0;
  std::string first;
  for (const auto& u : units) {
    if (store.done(u)) continue;
    if (missing++ > 0) continue;
    const auto stale = store.stale_files(u);
    first = stale.empty() ? "unit " + u + " is missing"
                          : "unit " + u + " was computed under other settings (" + stale.front() + ")";
  }
  if (missing > 0)
    throw InputError(store.dir(), "merge",
                     "every unit of these settings, but " + first + " (" + std::to_string(missing) + " of " +
                         std::to_string(units.size()) + " units missing; run their shards first)");
}

}  // namespace safepath::io
