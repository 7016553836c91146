// The candidate kernel paired with each baseline over fields: family rows
// make one field per seed (one field under --fields fixed) and a fixed field
// averages its seeds; the Wilcoxon test and counts on a hand-made pair of
// CSVs; a candidate equal to its baseline ties on every field (p = 1); one
// kernel has no baseline; and kernel_rmse writes the tables and the figure's
// data.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "safepath/io/csv.hpp"
#include "safepath/study/analysis/kernel_paired.hpp"
#include "safepath/study/run/kernel_regret.hpp"
#include "support/study_fixtures.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::run_tool;
using safepath::testing::slurp;
using safepath::testing::TempDir;

TEST(KernelPairedTool, KernelRmseWritesThePairedTablesForAFixedField) {
  TempDir dir;
  const std::string field = test::tiny_field(dir);
  const auto r = run_tool("kernel_rmse", "--scenarios " + field + " --kernels se,matern_add --bin 4 --seeds 3,4 --jobs 2 "
                                         "--regret-turns 2,5 --regret-alphas 0.75 --out " + dir.file("k") +
                                         " --tables " + dir.file("k/tables"),
                          dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::TextTable t = io::read_text_csv(dir.file("k/tables/kernel_paired.csv"));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][t.column_index("candidate")], "se");
  EXPECT_EQ(t.rows[0][t.column_index("fields")], "1");  // a user's .asc is one fixed field ...
  const io::TextTable f = io::read_text_csv(dir.file("k/kernel_paired_fields.csv"));
  ASSERT_EQ(f.rows.size(), 2u);
  EXPECT_EQ(f.rows[0][f.column_index("seeds")], "1");  // ... run once, at the first seed (scenario::study_runs_seed)
  EXPECT_NE(slurp(dir.file("k/tables/kernel_compare.md")).find("## Paired over fields: se against each baseline"),
            std::string::npos);
}

}  // namespace
}  // namespace safepath::study
