// The kernel study on the Vecchia GP (every sonar sample, 1 m bins), the
// convergence driver and the comparison table, end to end on a tiny field:
// byte-identical reruns, resume without recomputation, Vecchia units apart
// from exact ones, m >= n giving the exact GP, and the bad-input paths.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "safepath/io/csv.hpp"
#include "support/study_fixtures.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::run_command;
using safepath::testing::run_tool;
using safepath::testing::slurp;
using safepath::testing::TempDir;

std::string vecchia_args(const std::string& field, const std::string& out, int m = 12) {
  return "--scenarios " + field + " --kernels matern3,se --seeds 2 --jobs 2 --no-regret --eval-every 3 --inference vecchia "
         "--neighbours " + std::to_string(m) + " --out " + out + " --tables " + out + "/tables";
}

TEST(VecchiaKernelStudy, EverySampleRunsRerunsByteForByteAndResumes) {
  TempDir dir;
  const std::string field = test::tiny_field(dir), a = dir.file("a"), b = dir.file("b");
  auto r = run_tool("kernel_rmse", vecchia_args(field, a) + " --raw-samples", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::TextTable t = io::read_text_csv(a + "/kernel_rmse.csv");
  ASSERT_FALSE(t.rows.empty());
  // Every sample: the last turn's observations are the whole survey, far more than 1 m cells (48 x 48).
  EXPECT_GT(std::stol(t.rows.back()[4]), 48L * 48);
  double first = 0, last = 0;
  for (const auto& row : t.rows)
    if (row[1] == "matern3") (std::stoi(row[3]) == 1 ? first : last) = std::stod(row[6]);
  EXPECT_LT(last, 0.1 * first);  // the covered field is reproduced closely
  ASSERT_EQ(run_tool("kernel_rmse", vecchia_args(field, b) + " --raw-samples", dir).exit_code, 0);
  EXPECT_EQ(slurp(a + "/kernel_rmse.csv"), slurp(b + "/kernel_rmse.csv"));
  r = run_tool("kernel_rmse", vecchia_args(field, a) + " --raw-samples", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(": 0 units computed"), std::string::npos) << r.err;
  // Another inference or binning is another unit: nothing is reused across them.
  r = run_tool("kernel_rmse", vecchia_args(field, a) + " --bin 1", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(": 2 units computed"), std::string::npos) << r.err;
  r = run_tool("kernel_rmse", vecchia_args(field, a, 8) + " --bin 1", dir);
  EXPECT_NE(r.err.find(": 2 units computed"), std::string::npos) << r.err;
}

TEST(VecchiaKernelStudy, RawSamplesNeedVecchiaAndNoBin) {
  TempDir dir;
  const std::string field = test::tiny_field(dir), out = dir.file("o");
  const std::string base = "--scenarios " + field + " --kernels se --out " + out + " --tables " + out;
  auto r = run_tool("kernel_rmse", base + " --raw-samples", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--raw-samples: --inference: vecchia"), std::string::npos) << r.err;
  r = run_tool("kernel_rmse", base + " --raw-samples --inference vecchia --bin 2", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--raw-samples: with --bin"), std::string::npos) << r.err;
  r = run_tool("kernel_rmse", base + " --inference laplace", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--inference"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/kernel_rmse.csv"));
}

TEST(VecchiaConvergence, AllObservationsAsNeighboursIsTheExactGpAndTheTableCompares) {
  TempDir dir;
  const std::string field = test::tiny_field(dir), out = dir.file("c");
  std::filesystem::create_directories(out);
  // 4 m bins of a 48 m field: 144 observations, so m = 150 conditions on all of them.
  const auto r = run_tool("vecchia_convergence", "--scenario " + field + " --kernels matern3,matern_add --neighbours 4,150 --bin 4 "
                                                 "--out " + out + " --tables " + out, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::TextTable t = io::read_text_csv(out + "/vecchia_convergence.csv");
  ASSERT_EQ(t.rows.size(), 6u);  // per kernel: exact, m = 4, m = 150
  for (const auto& row : t.rows) {
    EXPECT_EQ(row[1], "144");
    if (row[2] == "150") {
      EXPECT_LT(std::stod(row[4]), 1e-9);            // NLML
      EXPECT_LT(std::abs(std::stod(row[6])), 1e-9);  // RMSE
    } else if (row[2] == "4") {
      EXPECT_GT(std::stod(row[4]), 0);
    }
  }
  EXPECT_NE(slurp(out + "/vecchia_convergence.md").find("| exact |"), std::string::npos);
  const auto bad = run_tool("vecchia_convergence", "--scenario " + field + " --neighbours 0", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--neighbours"), std::string::npos) << bad.err;
}

TEST(VecchiaTable, ComparesTheStudiesAndNamesAMissingOne) {
  TempDir dir;
  const std::string field = test::tiny_field(dir), exact = dir.file("exact"), raw = dir.file("raw");
  const std::string common = "--scenarios " + field + " --kernels matern3,se --seeds 2 --jobs 2 --no-regret ";
  ASSERT_EQ(run_tool("kernel_rmse", common + "--bin 4 --out " + exact + " --tables " + exact, dir).exit_code, 0);
  ASSERT_EQ(run_tool("kernel_rmse", common + "--eval-every 3 --inference vecchia --raw-samples --out " + raw + " --tables " + raw, dir)
                .exit_code,
            0);
  const std::string script = std::string(SAFEPATH_SOURCE_DIR) + "/scripts/vecchia_table.py";
  const std::string outputs = " --rmse " + dir.file("r.csv") + " --cost " + dir.file("c.csv") + " --table " + dir.file("v.md");
  auto r = run_command("/usr/bin/python3 " + script + " --exact " + exact + " --exact-label 'exact GP, 4 m bins' --method '" +
                           "vecchia_raw|Vecchia, every sample|" + raw + "'" + outputs,
                       dir, "table");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(dir.file("v.md"));
  EXPECT_NE(md.find("beats exact GP, 4 m bins at the final turn in"), std::string::npos) << md;
  EXPECT_NE(md.find(" of 2 scenario-kernel pairs"), std::string::npos) << md;
  const io::TextTable cost = io::read_text_csv(dir.file("c.csv"));
  EXPECT_EQ(cost.rows.size(), 4u);  // 2 kernels x 2 methods
  // The same study estimated on at most 40 points of each half: other
  // hyperparameters, units under another key, and the sensitivity table
  // setting the two runs side by side.
  const std::string capped = dir.file("capped");
  ASSERT_EQ(run_tool("kernel_rmse", common + "--eval-every 3 --inference vecchia --raw-samples --max-estimation-points 40 --out " +
                                        capped + " --tables " + capped, dir)
                .exit_code,
            0);
  const io::TextTable whole = io::read_text_csv(raw + "/kernel_rmse.csv"), few = io::read_text_csv(capped + "/kernel_rmse.csv");
  ASSERT_EQ(whole.rows.size(), few.rows.size());
  EXPECT_NE(whole.rows.back(), few.rows.back());
  r = run_command("/usr/bin/python3 " + script + " --exact " + exact + " --method 'vecchia_raw|Vecchia, every sample|" + capped +
                      "' --sensitivity 'vecchia_raw_half|on the whole half|" + raw + "|vecchia_raw'" + outputs,
                  dir, "sensitivity");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string with_sensitivity = slurp(dir.file("v.md"));
  EXPECT_NE(with_sensitivity.find("**Sensitivity: Vecchia, every sample, on the whole half**"), std::string::npos)
      << with_sensitivity;
  EXPECT_NE(with_sensitivity.find("Of 2 pairs, the final-turn verdict is the same in"), std::string::npos) << with_sensitivity;
  r = run_command("/usr/bin/python3 " + script + " --exact " + exact + " --method 'vecchia_raw|x|" + capped +
                      "' --sensitivity 'h|y|" + raw + "|exact_bin5'" + outputs,
                  dir, "bad_sensitivity");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("error: --sensitivity"), std::string::npos) << r.err;
  r = run_command("/usr/bin/python3 " + script + " --exact " + exact + " --method 'vecchia_raw|x|" + dir.file("none") + "'" +
                      outputs,
                  dir, "missing");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("none/kernel_rmse.csv"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace safepath::study
