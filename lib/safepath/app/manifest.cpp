#include "safepath/app/manifest.hpp"

#include "safepath/core/source_revision.hpp"
#include "safepath/core/unit_store.hpp"
#include "safepath/gp/linalg/lapack.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>

extern char** environ;

namespace safepath::app {

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

}  // namespace

nlohmann::json environment_manifest(const std::string& src) {
  nlohmann::json m;
  const core::SourceRevision rev = core::source_revision(src);
  m["git"] = {{"commit", rev.commit}, {"dirty", rev.dirty}};
  m["build"] = {{"compiler", std::string("g++ ") + __VERSION__},
                {"build_type", SAFEPATH_BUILD_TYPE},
                {"flags", SAFEPATH_CXX_FLAGS},
#ifdef NDEBUG
                {"asserts", false},
#else
                {"asserts", true},
#endif
                {"cplusplus", __cplusplus}};
  nlohmann::json libs;
  libs["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                  std::to_string(EIGEN_MINOR_VERSION);
  libs["ompl"] = SAFEPATH_OMPL_VERSION;
  for (const char* pkg : {"libompl-dev", "libeigen3-dev", "libbenchmark-dev", "libcli11-dev", "libgtest-dev",
                          "liblbfgspp-dev", "libnanoflann-dev", "nlohmann-json3-dev", "gnuplot-nox"}) {
    const std::string v = core::command_output(std::string("dpkg-query -W -f='${Version}' ") + pkg);
    libs["debian"][pkg] = v.empty() ? "unknown" : v;
  }
  libs["debian"]["libopenblas0-pthread"] = [] {
    const std::string v = core::command_output("dpkg-query -W -f='${Version}' libopenblas0-pthread");
    return v.empty() ? std::string("unknown") : v;
  }();
  // The dense linear algebra the GP ran on, as the process sees it: the kernel
  // family OpenBLAS picked for this CPU (or was told to use), its threads, and
  // the OPENBLAS_* variables that steer it.
  nlohmann::json env = nlohmann::json::object();
  for (char** e = environ; e && *e; ++e) {
    const std::string kv = *e;
    if (kv.rfind("OPENBLAS_", 0) == 0) env[kv.substr(0, kv.find('='))] = kv.substr(kv.find('=') + 1);
  }
  libs["blas"] = {{"library", gp::lapack::blas_config()},
                  {"kernel", gp::lapack::blas_kernel()},
                  {"threads", gp::lapack::blas_threads()},
                  {"environment", env}};
  m["libraries"] = libs;
  struct utsname u {};
  ::uname(&u);
  m["machine"] = {{"cpu", cpu_model()},
                  {"hardware_threads", std::thread::hardware_concurrency()},
                  {"memory_gib", static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGE_SIZE) / (1 << 30)},
                  {"system", std::string(u.sysname) + " " + u.release + " " + u.machine},
                  {"os", core::command_output("sh -c '. /etc/os-release && echo $PRETTY_NAME'")}};
  return m;
}

namespace {

namespace fs = std::filesystem;

// Unix seconds of a file's last write.
long long modified_unix(const fs::path& p) {
  const auto t = fs::last_write_time(p);
  const auto sys = std::chrono::time_point_cast<std::chrono::seconds>(t - fs::file_time_type::clock::now() +
                                                                      std::chrono::system_clock::now());
  return sys.time_since_epoch().count();
}

nlohmann::json store_manifest(const fs::path& dir, const std::string& rel, std::optional<long long> since) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.find(".tmp.") == std::string::npos && !core::settings_hash_of(name).empty())
      names.insert(name);
  }
  std::map<std::string, std::string> settings;
  std::map<std::string, std::vector<std::string>> files;
  std::map<std::string, int> commits, computed, reused;
  for (const auto& name : names) {
    const std::string path = (dir / name).string();
    const std::optional<core::UnitRecord> r = core::read_record(path);
    const std::string commit = r ? r->commit + (r->dirty ? "+dirty" : "") : "unknown";
    auto& key = settings[core::settings_hash_of(name)];
    if (r && key.empty()) key = r->settings;
    files[commit].push_back(name);
    ++commits[commit];
    if (since) ++(modified_unix(dir / name) >= *since ? computed : reused)[commit];
  }
  const auto total = [](const std::map<std::string, int>& by) {
    int n = 0;
    for (const auto& [c, k] : by) n += k;
    return n;
  };
  nlohmann::json j = {{"dir", rel}, {"settings", settings}, {"unit_files", names.size()}, {"commits", commits}};
  if (since) {
    j["computed"] = {{"unit_files", total(computed)}, {"commits", computed}};
    j["reused"] = {{"unit_files", total(reused)}, {"commits", reused}};
  }
  j["files"] = files;
  return j;
}

}  // namespace

nlohmann::json units_manifest(const std::string& reports_dir, std::optional<long long> since) {
  const fs::path data = fs::path(reports_dir) / "data";
  // Every ".../units" folder below data/, at any depth (data/units,
  // data/vecchia_raw/units, data/nn_sensitivity/centred/units, ...), not
  // descending into the units folders themselves.
  std::vector<fs::path> unit_dirs;
  std::error_code ec;
  if (fs::is_directory(data, ec))
    for (auto it = fs::recursive_directory_iterator(data, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec))
      if (it->is_directory() && it->path().filename() == "units") {
        unit_dirs.push_back(it->path());
        it.disable_recursion_pending();
      }
  std::vector<std::pair<std::string, fs::path>> stores;
  for (const auto& u : unit_dirs)
    for (const auto& entry : fs::directory_iterator(u, ec))
      if (entry.is_directory() && entry.path().filename() != "refits")
        stores.push_back({entry.path().lexically_relative(reports_dir).generic_string(), entry.path()});
  std::sort(stores.begin(), stores.end());
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [rel, path] : stores) out.push_back(store_manifest(path, rel, since));
  return out;
}

}  // namespace safepath::app
