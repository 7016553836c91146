#include "safepath/io/manifest.hpp"

#include "safepath/gp/lapack.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

extern char** environ;

namespace safepath::io {

namespace {

// First line of a command's stdout, or "" if it failed.
std::string command_output(const std::string& cmd, bool first_line_only = true) {
  std::string out;
  if (FILE* p = ::popen((cmd + " 2>/dev/null").c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    if (::pclose(p) != 0) return "";
  }
  if (first_line_only) {
    const auto nl = out.find('\n');
    if (nl != std::string::npos) out.resize(nl);
  }
  return out;
}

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
  const std::string commit = command_output("git -C '" + src + "' rev-parse HEAD");
  m["git"] = {{"commit", commit.empty() ? "unknown" : commit},
              // reports/ is what a reproduction run rewrites; dirty means the code differed from the commit.
              {"dirty", !command_output("git -C '" + src + "' status --porcelain --untracked-files=no -- . "
                                        "':(exclude)reports'", false).empty()}};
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
    const std::string v = command_output(std::string("dpkg-query -W -f='${Version}' ") + pkg);
    libs["debian"][pkg] = v.empty() ? "unknown" : v;
  }
  libs["debian"]["libopenblas0-pthread"] = [] {
    const std::string v = command_output("dpkg-query -W -f='${Version}' libopenblas0-pthread");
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
                  {"os", command_output("sh -c '. /etc/os-release && echo $PRETTY_NAME'")}};
  return m;
}

}  // namespace safepath::io
