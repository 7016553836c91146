// scripts/compare-builds on two synthetic Google Benchmark JSONs: Google
// Benchmark's compare.py computes the U test, scripts/compare_builds_table.py
// must turn it into medians, the change, the p-values and a verdict that only
// calls a difference with enough repetitions; bad input is one line, exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "safepath/io/csv.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using safepath::testing::RunResult;
using safepath::testing::slurp;
using safepath::testing::TempDir;

const std::string kScripts = std::string(SAFEPATH_SOURCE_DIR) + "/scripts/";

RunResult run(const std::string& cmd, const TempDir& dir) { return safepath::testing::run_command(cmd, dir); }

// One benchmark's repetitions, as --benchmark_repetitions writes them.
std::string repetitions(const std::string& name, const std::vector<double>& ms) {
  std::ostringstream s;
  s.precision(17);
  for (std::size_t i = 0; i < ms.size(); ++i)
    s << (i ? "," : "") << R"({"name": ")" << name << R"(", "run_name": ")" << name
      << R"(", "run_type": "iteration", "repetitions": )" << ms.size() << R"(, "repetition_index": )" << i
      << R"(, "threads": 1, "iterations": 1, "real_time": )" << ms[i] << R"(, "cpu_time": )" << ms[i]
      << R"(, "time_unit": "ms"})";
  return s.str();
}

std::string document(const std::string& build_type, const std::string& entries) {
  return R"({"context": {"date": "then", "num_cpus": 2, "safepath_build_type": ")" + build_type +
         R"(", "safepath_git_commit": "0123456789abcdef", "safepath_cxx_flags": " -O3"}, "benchmarks": [)" + entries +
         "]}";
}

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> out;
  for (double x : v) out.push_back(x * k);
  return out;
}

// A on 10..(10+n-1) ms; B twice as fast on one case, three times slower on
// another, and the very same samples on a third.
void write_pair(const TempDir& dir, int n) {
  std::vector<double> base;
  for (int i = 0; i < n; ++i) base.push_back(10 + i);
  dir.write("a.json", document("Release", repetitions("x/fast/real_time", base) + "," +
                                              repetitions("x/slow/real_time", base) + "," +
                                              repetitions("x/same/real_time", base)));
  dir.write("b.json", document("Native", repetitions("x/fast/real_time", scaled(base, 0.5)) + "," +
                                             repetitions("x/slow/real_time", scaled(base, 3)) + "," +
                                             repetitions("x/same/real_time", base)));
}

std::string compare_cmd(const TempDir& dir) {
  return kScripts + "compare-builds --a " + dir.file("a.json") + " --b " + dir.file("b.json") + " --tables " +
         dir.file("t") + " --work " + dir.file("w");
}

const std::vector<std::string>* row(const safepath::io::TextTable& t, const std::string& name) {
  for (const auto& r : t.rows)
    if (r[0] == name) return &r;
  return nullptr;
}

TEST(CompareBuilds, MediansChangesPValuesAndVerdicts) {
  if (!fs::exists("/usr/share/benchmark/compare.py")) GTEST_SKIP() << "libbenchmark-tools missing";
  TempDir dir;
  write_pair(dir, 9);
  const RunResult r = run(compare_cmd(dir), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = safepath::io::read_text_csv(dir.file("t/compare_builds.csv"));
  ASSERT_EQ(t.rows.size(), 3u);
  const auto col = [&](const std::string& c) { return t.column_index(c); };
  const auto* fast = row(t, "x/fast");
  const auto* slow = row(t, "x/slow");
  const auto* same = row(t, "x/same");
  ASSERT_TRUE(fast && slow && same);
  // Medians of 10..18 ms and of its half / triple; the change follows from them.
  EXPECT_DOUBLE_EQ(std::stod((*fast)[col("a_median_ms")]), 14.0);
  EXPECT_DOUBLE_EQ(std::stod((*fast)[col("b_median_ms")]), 7.0);
  EXPECT_DOUBLE_EQ(std::stod((*fast)[col("change_pct")]), -50.0);
  EXPECT_DOUBLE_EQ(std::stod((*slow)[col("change_pct")]), 200.0);
  // Samples that do not overlap at all are significant; identical samples have
  // a U statistic equal to its mean, p = 1.
  EXPECT_LT(std::stod((*fast)[col("p_real")]), 0.05);
  EXPECT_LT(std::stod((*slow)[col("p_cpu")]), 0.05);
  EXPECT_DOUBLE_EQ(std::stod((*same)[col("p_real")]), 1.0);
  EXPECT_EQ((*fast)[col("verdict")], "B faster");
  EXPECT_EQ((*slow)[col("verdict")], "B slower");
  EXPECT_EQ((*same)[col("verdict")], "no significant difference");
  EXPECT_EQ((*fast)[col("repetitions_a")], "9");
  const std::string md = slurp(dir.file("t/compare_builds.md"));
  EXPECT_NE(md.find("| `x/fast` | 14 ms | 7.00 ms | -50.0 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("Native build"), std::string::npos) << md;  // B's context
  EXPECT_NE(md.find("| 1.0000 | 1.0000 | 9 / 9 | no significant difference |"), std::string::npos) << md;
}

TEST(CompareBuilds, FewerThanNineRepetitionsGiveNoVerdict) {
  if (!fs::exists("/usr/share/benchmark/compare.py")) GTEST_SKIP() << "libbenchmark-tools missing";
  TempDir dir;
  write_pair(dir, 5);
  const RunResult r = run(compare_cmd(dir), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = safepath::io::read_text_csv(dir.file("t/compare_builds.csv"));
  const auto* fast = row(t, "x/fast");
  ASSERT_TRUE(fast);
  EXPECT_EQ((*fast)[t.column_index("verdict")], "too few repetitions (< 9)");
  EXPECT_FALSE((*fast)[t.column_index("p_real")].empty());  // the p-value is still shown
}

// A stand-in build folder: its bench/timing writes one repetition of one case
// whose time is `ms` plus the number of runs so far, and logs each call, so
// the order in which the two builds ran can be checked.
void fake_build(const TempDir& dir, const std::string& name, double ms) {
  fs::create_directories(dir.file(name + "/bench"));
  const std::string script = dir.write(
      name + "/bench/timing",
      "#!/bin/sh\n"
      "for arg; do case \"$arg\" in --benchmark_out=*) out=${arg#--benchmark_out=} ;; esac; done\n"
      "echo " + name + " >> " + dir.file("calls.log") + "\n"
      "n=$(wc -l < " + dir.file("calls.log") + ")\n"
      "t=$(( " + std::to_string(static_cast<int>(ms)) + " + n ))\n"
      "printf '%s' '{\"context\": {\"safepath_build_type\": \"" + name + "\"}, \"benchmarks\": [{\"name\": \"x/case/real_time\", "
      "\"run_name\": \"x/case/real_time\", \"run_type\": \"iteration\", \"repetitions\": 1, \"repetition_index\": 0, "
      "\"threads\": 1, \"iterations\": 1, \"time_unit\": \"ms\", \"real_time\": '$t', \"cpu_time\": '$t'}]}' > \"$out\"\n");
  fs::permissions(script, fs::perms::owner_all);
}

TEST(CompareBuilds, BuildsTakeTurnsAndTheirRunsAreMerged) {
  if (!fs::exists("/usr/share/benchmark/compare.py")) GTEST_SKIP() << "libbenchmark-tools missing";
  TempDir dir;
  fake_build(dir, "slow_build", 1000);
  fake_build(dir, "fast_build", 100);
  const RunResult r = run(kScripts + "compare-builds --a " + dir.file("slow_build") + " --b " + dir.file("fast_build") +
                              " --filter x --tables " + dir.file("t") + " --work " + dir.file("w"),
                          dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string expected;
  for (int i = 0; i < 9; ++i) expected += "slow_build\nfast_build\n";
  EXPECT_EQ(slurp(dir.file("calls.log")), expected);  // A, B, A, B, ...
  const auto t = safepath::io::read_text_csv(dir.file("t/compare_builds.csv"));
  ASSERT_EQ(t.rows.size(), 1u);
  // A's runs took 1001, 1003, ..., 1017 ms: median 1009; B's 102, ..., 118: median 110.
  EXPECT_DOUBLE_EQ(std::stod(t.rows[0][t.column_index("a_median_ms")]), 1009.0);
  EXPECT_DOUBLE_EQ(std::stod(t.rows[0][t.column_index("b_median_ms")]), 110.0);
  EXPECT_EQ(t.rows[0][t.column_index("repetitions_a")], "9");
  EXPECT_EQ(t.rows[0][t.column_index("verdict")], "B faster");
}

TEST(CompareBuilds, BadInputIsOneLineAndExit2) {
  TempDir dir;
  write_pair(dir, 9);
  fs::create_directories(dir.file("fake_build/bench"));
  const std::vector<std::pair<std::string, std::string>> cases{
      {kScripts + "compare-builds --a " + dir.file("a.json") + " --b " + dir.file("nope.json"), dir.file("nope.json")},
      {kScripts + "compare-builds --a " + dir.file("a.json"), "--b"},
      {kScripts + "compare-builds --a " + dir.file("a.json") + " --b " + dir.file("b.json") + " --bogus", "--bogus"},
      {kScripts + "compare-builds --a " + dir.file("fake_build") + " --b " + dir.file("b.json"), "bench/timing"},
      {kScripts + "compare-builds --a x --b y --repetitions nine", "--repetitions"},
      {"/usr/bin/python3 " + kScripts + "compare_builds_table.py --diff " + dir.write("d.json", "{\"not\": \"a list\"}") +
           " --a " + dir.file("a.json") + " --b " + dir.file("b.json") + " --table " + dir.file("t/x.md") + " --csv " +
           dir.file("t/x.csv"),
       dir.file("d.json")},
      {"/usr/bin/python3 " + kScripts + "compare_builds_table.py --diff " + dir.write("e.json", "[]") + " --a " +
           dir.write("other.json", "{\"rows\": []}") + " --b " + dir.file("b.json") + " --table " + dir.file("t/x.md") +
           " --csv " + dir.file("t/x.csv"),
       dir.file("other.json")},
  };
  for (const auto& [cmd, mention] : cases) {
    const RunResult r = run(cmd, dir);
    EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
  }
  EXPECT_FALSE(fs::exists(dir.file("t/x.md")));  // nothing half-written
}

}  // namespace
