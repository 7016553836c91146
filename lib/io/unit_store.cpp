#include "safepath/io/unit_store.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "safepath/io/atomic_file.hpp"
#include "safepath/io/error.hpp"
#include "safepath/io/hash.hpp"

namespace safepath::io {


UnitStore::UnitStore(std::string dir, std::string settings_key)
    : dir_(std::move(dir)), settings_key_(std::move(settings_key)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError(dir_, "output folder", "a folder that can be created (" + ec.message() + ")");
}

std::string UnitStore::file(const std::string& unit) const {
  std::string safe;
  for (char c : unit) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  // The settings hash in the name keeps units of different settings apart.
  return dir_ + "/" + safe + "." + hex64(fnv1a64(settings_key_)).substr(0, 12) + ".csv";
}

bool UnitStore::done(const std::string& unit) const { return std::filesystem::exists(file(unit)); }

void UnitStore::save(const std::string& unit, const std::string& rows) const {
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

void parallel_for(int n, int jobs, const std::function<void(int)>& body) {
  if (jobs <= 1 || n <= 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (int i = next++; i < n; i = next++) {
      {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (error) return;
      }
      try {
        body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min(jobs, n); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace safepath::io
