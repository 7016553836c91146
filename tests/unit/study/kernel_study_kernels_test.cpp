// A kernel study on kernels beyond the paper's five, run through the library
// as a researcher would: a kernel registered in one file beside a baseline,
// and a kernel expression, whose rows and files carry its file-safe name.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/study/run/kernel_study.hpp"
#include "support/extra_kernel.hpp"
#include "support/gp_test_support.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

const bool registered = gp::testing::register_extra_kernel();

TEST(KernelStudyKernels, AnExtraKernelRunsBesideABaseline) {
  ASSERT_TRUE(registered);
  safepath::testing::TempDir dir;
  dir.write("step.asc", gp::testing::step_asc());
  KernelStudyConfig cfg;
  cfg.scenarios = {(dir.path() / "step.asc").string()};
  cfg.kernels = {gp::testing::kTestOnlyKernel, "se"};
  cfg.turns = 3;
  cfg.snapshot_kernels = {};
  cfg.out_dir = (dir.path() / "out").string();
  ASSERT_EQ(run_kernel_study(cfg), 2);
  const auto table = io::read_text_csv((dir.path() / "out" / "kernel_rmse.csv").string());
  int rows = 0;
  for (const auto& row : table.rows) rows += row.at(table.column_index("kernel")) == gp::testing::kTestOnlyKernel;
  EXPECT_EQ(rows, 3);  // turns 1, 2, 3
}

TEST(KernelStudyKernels, AKernelExpressionIsNamedByItsFileSafeSpelling) {
  safepath::testing::TempDir dir;
  dir.write("step.asc", gp::testing::step_asc());
  KernelStudyConfig cfg;
  cfg.scenarios = {(dir.path() / "step.asc").string()};
  cfg.kernels = {"prod(scale(se), matern1)", "se"};
  cfg.turns = 2;
  cfg.snapshot_turn = 2;
  cfg.snapshot_kernels = {"prod(scale(se),matern1)"};
  cfg.regret_enabled = false;
  cfg.out_dir = (dir.path() / "out").string();
  ASSERT_EQ(run_kernel_study(cfg), 2);
  const auto table = io::read_text_csv((dir.path() / "out" / "kernel_rmse.csv").string());
  int rows = 0;
  for (const auto& row : table.rows) rows += row.at(table.column_index("kernel")) == "prod-scale-se-matern1";
  EXPECT_EQ(rows, 2);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "fields" / "step_prod-scale-se-matern1_seed1_t2.asc"));
  EXPECT_EQ(core::read_file((dir.path() / "out" / "kernel_labels.csv").string()),
            "kernel,label\nprod-scale-se-matern1,squared exponential × Matérn 1/2\nse,squared exponential\n");
}

}  // namespace
}  // namespace safepath::study
