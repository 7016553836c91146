// The timing pipeline's scripts: scripts/timing_table.py must reduce
// repetitions to the fastest, fit the log-log exponent, turn flop counts into
// GFLOP/s, judge the speed goals, and reject bad input with one line and exit
// 2; scripts/timing and scripts/compare_sklearn.py must reject bad flags. The
// inputs are synthetic Google Benchmark JSON with known exact answers.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "support/temp_dir.hpp"

namespace {

using safepath::testing::RunResult;
using safepath::testing::slurp;
using safepath::testing::TempDir;

const std::string kScripts = std::string(SAFEPATH_SOURCE_DIR) + "/scripts/";

RunResult run(const std::string& cmd, const TempDir& dir) { return safepath::testing::run_command(cmd, dir); }

std::string entry(const std::string& name, double real_ms, const std::string& extra = "") {
  std::ostringstream s;
  s.precision(17);
  s << R"({"name": ")" << name << R"(", "run_name": ")" << name << R"(", "run_type": "iteration", "iterations": 1, )"
    << R"("real_time": )" << real_ms << R"(, "cpu_time": )" << real_ms << R"(, "time_unit": "ms")" << extra << "}";
  return s.str();
}

std::string document(const std::string& entries) {
  return R"({"context": {"date": "now", "num_cpus": 2, "mhz_per_cpu": 2000, "safepath_git_commit": "abc",
             "safepath_build_type": "Release", "safepath_gp_threads": "2"}, "benchmarks": [)" +
         entries + "]}";
}

// t = c n^p exactly, so the least-squares slope is p; a slower repetition of
// every point must be ignored.
TEST(TimingTable, ExponentsMinimaRatesAndGoals) {
  TempDir dir;
  std::string e;
  for (int n : {500, 1000, 2000, 4000}) {
    const double t3 = 2e-8 * std::pow(n, 3.0), t2 = 1e-5 * std::pow(n, 2.0);
    const std::string nlml = "gp/nlml_gradient/se/" + std::to_string(n) + "/real_time";
    const std::string kmat = "gp/kernel_matrix/se/" + std::to_string(n) + "/real_time";
    e += entry(nlml, 3 * t3) + "," + entry(nlml, t3) + "," + entry(kmat, t2) + ",";
    // Cholesky at exactly 10 GFLOP/s, GEMM at 25: 40 %, below the 50 % goal.
    const double flop = std::pow(n, 3.0) / 3, gflop = 2 * std::pow(n, 3.0);
    e += entry("gp/cholesky/" + std::to_string(n) + "/real_time", flop / 10e9 * 1e3, ", \"flop\": " + std::to_string(flop)) +
         ",";
    e += entry("gp/gemm_blas/" + std::to_string(n) + "/real_time", gflop / 25e9 * 1e3,
               ", \"flop\": " + std::to_string(gflop)) +
         ",";
  }
  // 4 s against a limit of 4000^3 flops at 25 GFLOP/s = 2.56 s: 1.56 x, within 2 x.
  e += entry("gp/nlml_gradient/matern_add/4000/real_time", 4000) + ",";
  e += entry("gp/hyper_fit/matern_add/real_time", 1500, R"(, "n": 1352, "evaluations": 30, "start_nlml": 5, "nlml": 1)");
  const std::string json = dir.write("t.json", document(e));
  const RunResult r = run("/usr/bin/python3 " + kScripts + "timing_table.py --json " + json + " --table " +
                              dir.file("t.md") + " --data " + dir.file("d"),
                          dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(dir.file("t.md"));
  EXPECT_NE(md.find("| 3.00 |"), std::string::npos) << md;  // NLML + gradient exponent
  EXPECT_NE(md.find("| 2.00 |"), std::string::npos) << md;  // kernel matrix exponent
  EXPECT_NE(md.find("(10.0)"), std::string::npos) << md;    // Cholesky GFLOP/s
  EXPECT_NE(md.find("(25.0)"), std::string::npos) << md;    // GEMM GFLOP/s
  EXPECT_NE(md.find("= 40 % | **no** |"), std::string::npos) << md;
  EXPECT_NE(md.find("(1.56 ×) | yes |"), std::string::npos) << md;
  EXPECT_NE(md.find("1.50 s at n = 1352 (30 evaluations) | yes |"), std::string::npos) << md;
  // The plotted NLML points are the fastest repetitions: 2e-8 * 1000^3 = 20 ms.
  const std::string dat = slurp(dir.file("d/timing_nlml.dat"));
  EXPECT_NE(dat.find("1000 20\n"), std::string::npos) << dat;
  EXPECT_NE(dat.find("n^{3.00}"), std::string::npos) << dat;
}

TEST(TimingTable, BadInputIsOneLineAndExit2) {
  TempDir dir;
  const std::string cmd = "/usr/bin/python3 " + kScripts + "timing_table.py --table " + dir.file("t.md") + " --data " +
                          dir.file("d") + " --json ";
  for (const std::string& json : {dir.file("missing.json"), dir.write("bad.json", "{\"benchmarks\": [ truncated"),
                                  dir.write("other.json", "{\"rows\": []}")}) {
    const RunResult r = run(cmd + json, dir);
    EXPECT_EQ(r.exit_code, 2) << json;
    EXPECT_NE(r.err.find(json), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("t.md")));  // nothing half-written
}

TEST(TimingScripts, BadFlagsAreRejected) {
  TempDir dir;
  RunResult r = run(kScripts + "timing --bogus", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
  r = run(kScripts + "timing --repetitions 0", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--repetitions"), std::string::npos) << r.err;
  r = run(kScripts + "timing --build " + dir.file("nowhere"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not found"), std::string::npos) << r.err;
  r = run("/usr/bin/python3 " + kScripts + "compare_sklearn.py --kernels se,bogus --tables " + dir.file("t"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--kernels"), std::string::npos) << r.err;
  r = run("/usr/bin/python3 " + kScripts + "compare_sklearn.py --kernels-large bogus --tables " + dir.file("t"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--kernels-large"), std::string::npos) << r.err;
  r = run("/usr/bin/python3 " + kScripts + "compare_sklearn.py --n-grad-large 4000,x --tables " + dir.file("t"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--n-grad-large"), std::string::npos) << r.err;
  r = run("/usr/bin/python3 " + kScripts + "compare_sklearn.py --gemm-n 0 --tables " + dir.file("t"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--gemm-n"), std::string::npos) << r.err;
  r = run("/usr/bin/python3 " + kScripts + "compare_sklearn.py --binary " + dir.file("nope") + " --tables " +
              dir.file("t"),
          dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--binary"), std::string::npos) << r.err;
}

}  // namespace
