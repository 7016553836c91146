#include "safepath/core/sweep.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"

namespace safepath::core {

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

namespace {

namespace fs = std::filesystem;

struct UnitCheck {
  bool started = false;
  std::string record;  // a manifest.json, or ""
};
UnitCheck& unit_check() {
  static UnitCheck check;
  return check;
}

// The unit files a check compares with: names, and the settings key of each
// settings hash where it is known.
struct Listing {
  std::set<std::string> files;
  std::map<std::string, std::string> settings;  // hash -> key
  std::string where;                            // said in the lines: "" (the folder) or " (as manifest.json records it)"
};

Listing folder_listing(const std::string& dir) {
  Listing l;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp.") != std::string::npos || settings_hash_of(name).empty()) continue;
    l.files.insert(name);
    if (const auto r = read_record(entry.path().string()); r && !r->settings.empty())
      l.settings.emplace(settings_hash_of(name), r->settings);
  }
  return l;
}

// The units a manifest records for the store in `dir` (its "units" entry
// whose "dir", relative to the manifest's folder, is this one).
Listing record_listing(const std::string& manifest, const std::string& dir) {
  std::ifstream in(manifest);
  if (!in) throw InputError(manifest, "units record", "a manifest.json that can be read");
  nlohmann::json m;
  try {
    in >> m;
  } catch (const std::exception& e) {
    throw InputError(manifest, "units record", std::string("JSON (") + e.what() + ")");
  }
  Listing l;
  l.where = " (as " + manifest + " records it)";
  const fs::path base = fs::absolute(fs::path(manifest)).parent_path().lexically_normal();
  const std::string rel = fs::absolute(fs::path(dir)).lexically_normal().lexically_relative(base).generic_string();
  if (!m.contains("units") || !m["units"].is_array()) {
    l.where = " (" + manifest + " records no units: it was written before unit records)";
    return l;
  }
  for (const auto& store : m["units"]) {
    if (store.value("dir", "") != rel) continue;
    if (store.contains("settings"))
      for (const auto& [hash, key] : store["settings"].items()) l.settings.emplace(hash, key.get<std::string>());
    if (store.contains("files"))
      for (const auto& [commit, names] : store["files"].items())
        for (const auto& n : names) l.files.insert(n.get<std::string>());
  }
  return l;
}

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace

void start_unit_check(const std::string& record) {
  unit_check().started = true;
  unit_check().record = record;
}
bool unit_check_started() { return unit_check().started; }

std::string settings_difference(const std::string& recorded, const std::string& current) {
  // Words "name=value" are compared by name (the k-th use of a name with the
  // k-th), other words by position among the other words.
  struct Words {
    std::vector<std::string> plain;
    std::vector<std::pair<std::string, std::string>> named;  // "name#k" -> value, in order
  };
  const auto parse = [](const std::string& key) {
    Words w;
    std::map<std::string, int> uses;
    for (const auto& word : split_words(key)) {
      const auto eq = word.find('=');
      if (eq == std::string::npos || eq == 0) {
        w.plain.push_back(word);
        continue;
      }
      const std::string name = word.substr(0, eq);
      w.named.push_back({name + "#" + std::to_string(uses[name]++), word.substr(eq + 1)});
    }
    return w;
  };
  const Words a = parse(recorded), b = parse(current);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < std::max(a.plain.size(), b.plain.size()); ++i) {
    const std::string x = i < a.plain.size() ? a.plain[i] : "", y = i < b.plain.size() ? b.plain[i] : "";
    if (x == y) continue;
    if (x.empty()) out.push_back(y + " only at HEAD");
    else if (y.empty()) out.push_back(x + " only in the unit");
    else out.push_back(x + " -> " + y);
  }
  const auto bare = [](const std::string& name) { return name.substr(0, name.rfind('#')); };
  std::map<std::string, std::string> bn(b.named.begin(), b.named.end()), an(a.named.begin(), a.named.end());
  for (const auto& [name, value] : a.named) {
    const auto it = bn.find(name);
    if (it == bn.end()) out.push_back(bare(name) + "=" + value + " only in the unit");
    else if (it->second != value) out.push_back(bare(name) + "=" + value + " -> " + it->second);
  }
  for (const auto& [name, value] : b.named)
    if (!an.count(name)) out.push_back(bare(name) + "=" + value + " only at HEAD");
  std::string s;
  for (const auto& o : out) s += (s.empty() ? "" : ", ") + o;
  return s;
}

namespace {

[[noreturn]] void check_units(const UnitStore& store, const std::vector<std::string>& units) {
  const std::string& record = unit_check().record;
  Listing listing = folder_listing(store.dir());
  if (listing.files.empty() && !record.empty()) listing = record_listing(record, store.dir());
  int stale = 0, missing = 0;
  std::ostringstream lines;
  for (const auto& u : units) {
    const std::string mine = fs::path(store.path(u)).filename().string();
    if (listing.files.count(mine)) continue;
    const std::string stem = mine.substr(0, mine.size() - store.settings_hash().size() - 4);  // keeps the '.'
    bool found = false;
    for (auto it = listing.files.lower_bound(stem); it != listing.files.end() && it->compare(0, stem.size(), stem) == 0;
         ++it) {
      const std::string hash = settings_hash_of(*it);
      if (it->size() != mine.size() || hash.empty()) continue;  // another unit whose name starts with this one's
      found = true;
      const auto key = listing.settings.find(hash);
      lines << store.dir() << "/" << *it << ": stale" << listing.where << ": "
            << (key == listing.settings.end()
                    ? "saved under settings " + hash + " with no record of them (before unit records); HEAD's are " +
                          store.settings_hash() + " (" + store.settings_key() + ")"
                    : "settings differ from HEAD's: " + settings_difference(key->second, store.settings_key()))
            << "\n";
    }
    if (found) {
      ++stale;
    } else {
      ++missing;
      lines << store.dir() << "/" << mine << ": missing" << listing.where << ": no unit " << u
            << " under any settings, so its results have nothing behind them\n";
    }
  }
  // One writer at a time: a study may check more than one store.
  static std::mutex out_mutex;
  std::lock_guard<std::mutex> lock(out_mutex);
  std::cout << lines.str() << std::flush;
  std::cerr << "unit check: " << store.dir() << listing.where << ": " << units.size() << " unit files, " << stale
            << " stale, " << missing << " missing\n";
  throw UnitCheckDone{stale + missing > 0 ? 1 : 0};
}

}  // namespace

void require_units(const UnitStore& store, const std::vector<std::string>& units) {
  if (unit_check().started) check_units(store, units);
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

}  // namespace safepath::core
