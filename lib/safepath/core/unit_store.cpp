#include "safepath/core/unit_store.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/hash.hpp"
#include "safepath/core/source_revision.hpp"
#include "safepath/core/sweep.hpp"

#ifndef SAFEPATH_LIBRARY_SOURCE_DIR
#define SAFEPATH_LIBRARY_SOURCE_DIR ""
#endif

namespace safepath::core {

namespace {

const char* kRecordHeader = "safepath unit record v1";
const std::size_t kHashDigits = 12;

}  // namespace

const UnitRecord& build_revision() {
  static const UnitRecord revision = [] {
    UnitRecord r;
    const std::string source = SAFEPATH_LIBRARY_SOURCE_DIR;
    if (source.empty()) return r;
    const SourceRevision s = source_revision(source);
    r.commit = s.commit;
    r.dirty = s.dirty;
    return r;
  }();
  return revision;
}

std::string record_path(const std::string& unit_file) {
  const std::string csv = ".csv";
  if (unit_file.size() > csv.size() && unit_file.compare(unit_file.size() - csv.size(), csv.size(), csv) == 0)
    return unit_file.substr(0, unit_file.size() - csv.size()) + ".prov";
  return unit_file + ".prov";
}

std::optional<UnitRecord> read_record(const std::string& unit_file) {
  const std::string path = record_path(unit_file);
  if (!std::filesystem::exists(path)) return std::nullopt;
  const std::string text = read_file(path);
  UnitRecord r;
  std::size_t begin = 0;
  int line_no = 0;
  bool header = false;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_no;
    if (line_no == 1) {
      if (line != kRecordHeader) throw InputError(path, "line 1", std::string("'") + kRecordHeader + "'");
      header = true;
      continue;
    }
    const auto space = line.find(' ');
    const std::string field = line.substr(0, space), value = space == std::string::npos ? "" : line.substr(space + 1);
    if (field == "commit") r.commit = value;
    else if (field == "dirty") r.dirty = value == "true";
    else if (field == "settings") r.settings = value;
    // Other fields are a later version's: skipped, so old readers go on.
  }
  if (!header) throw InputError(path, "line 1", std::string("'") + kRecordHeader + "'");
  return r;
}

std::string settings_hash_of(const std::string& unit_file) {
  const std::string name = std::filesystem::path(unit_file).filename().string();
  const std::size_t tail = kHashDigits + 5;  // ".<hash>.csv"
  if (name.size() <= tail || name[name.size() - tail] != '.' || name.compare(name.size() - 4, 4, ".csv") != 0)
    return "";
  const std::string hash = name.substr(name.size() - tail + 1, kHashDigits);
  for (char c : hash)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return "";
  return hash;
}


UnitStore::UnitStore(std::string dir, std::string settings_key, bool keep_records)
    : dir_(std::move(dir)), settings_key_(std::move(settings_key)), keep_records_(keep_records) {
  if (unit_check_started()) return;  // a check writes nothing, not even a folder (core/sweep.hpp)
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError(dir_, "output folder", "a folder that can be created (" + ec.message() + ")");
}

std::string UnitStore::file(const std::string& unit) const {
  std::string safe;
  for (char c : unit) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  // The settings hash in the name keeps units of different settings apart.
  return dir_ + "/" + safe + "." + settings_hash() + ".csv";
}

std::string UnitStore::settings_hash() const { return hex64(fnv1a64(settings_key_)).substr(0, kHashDigits); }

bool UnitStore::done(const std::string& unit) const { return std::filesystem::exists(file(unit)); }

void UnitStore::save(const std::string& unit, const std::string& rows) const {
  // The record first: a unit is done once its rows exist, and then its record
  // does too (a record without rows is overwritten when the unit is redone).
  const UnitRecord& rev = build_revision();
  if (keep_records_)
    write_file_atomically(record_path(file(unit)), std::string(kRecordHeader) + "\ncommit " + rev.commit + "\ndirty " +
                                                     (rev.dirty ? "true" : "false") + "\nsettings " + settings_key_ +
                                                     "\n");
  write_file_atomically(file(unit), rows);
}

std::string UnitStore::load(const std::string& unit) const { return read_file(file(unit)); }

std::vector<std::string> UnitStore::stale_files(const std::string& unit) const {
  const std::string mine = std::filesystem::path(file(unit)).filename().string();
  // "<unit>.<12 hex>.csv": the same unit under another settings hash.
  const std::string stem = mine.substr(0, mine.size() - std::string("0123456789ab.csv").size());
  std::vector<std::string> stale;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    if (name != mine && name.size() == mine.size() && name.compare(0, stem.size(), stem) == 0 &&
        name.compare(name.size() - 4, 4, ".csv") == 0)
      stale.push_back(entry.path().string());
  }
  std::sort(stale.begin(), stale.end());
  return stale;
}

void UnitStore::assemble(const std::string& path, const std::string& header,
                         const std::vector<std::string>& units) const {
  std::string text = header;
  if (!text.empty() && text.back() != '\n') text += '\n';
  for (const auto& u : units) text += load(u);
  write_file_atomically(path, text);
}

}  // namespace safepath::core
