// Provenance in the benchmark JSON's "context": the git commit (and whether the
// tree was dirty), build type, flags and GP thread count, so two timing files
// can always be traced to the builds that made them. benchmark_main owns
// main(), so this runs at static initialisation (AddCustomContext only fills
// a map that the reporter reads later).
#include <benchmark/benchmark.h>

#include <string>

#include "safepath/gp/parallel.hpp"
#include "safepath/app/manifest.hpp"

namespace {

int add_context() {
  const nlohmann::json m = safepath::app::environment_manifest(SAFEPATH_SOURCE_DIR);
  auto text = [](const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); };
  benchmark::AddCustomContext("safepath_git_commit", text(m["git"]["commit"]));
  benchmark::AddCustomContext("safepath_git_dirty", text(m["git"]["dirty"]));
  benchmark::AddCustomContext("safepath_build_type", text(m["build"]["build_type"]));
  benchmark::AddCustomContext("safepath_cxx_flags", text(m["build"]["flags"]));
  benchmark::AddCustomContext("safepath_compiler", text(m["build"]["compiler"]));
  benchmark::AddCustomContext("safepath_eigen", text(m["libraries"]["eigen"]));
  benchmark::AddCustomContext("safepath_gp_threads", std::to_string(safepath::gp::threads()));
  benchmark::AddCustomContext("safepath_blas", text(m["libraries"]["blas"]["library"]));
  benchmark::AddCustomContext("safepath_blas_kernel", text(m["libraries"]["blas"]["kernel"]));
  benchmark::AddCustomContext("safepath_blas_environment", m["libraries"]["blas"]["environment"].dump());
  return 0;
}
const int added = add_context();

}  // namespace
