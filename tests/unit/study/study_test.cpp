// The study drivers end to end on a tiny field: the rows and files they
// promise, RMSE that falls as the survey covers a learnable field, refits on
// the schedule, byte-identical reruns, and resuming without recomputation.
#include <gtest/gtest.h>

#include <sstream>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/gp/fit/refit_memo.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/study/analysis/kernel_ranking.hpp"
#include "safepath/study/run/kernel_study.hpp"
#include "safepath/study/analysis/path_summary.hpp"
#include "support/study_fixtures.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::slurp;
using safepath::testing::TempDir;

using test::tiny_field;

TEST(KernelClaims, AreJudgedFromTheScoresNotAssumed) {
  // Additive Matérn best everywhere but d; NN worst in a, c, e, f.
  std::vector<RmseRecord> records;
  const std::vector<std::string> kernels{"se", "matern3", "matern5", "nn", "matern_add"};
  for (const std::string s : {"a", "b", "c", "d", "e", "f"})
    for (std::size_t k = 0; k < kernels.size(); ++k)
      for (int turn : {1, 12}) {
        double rmse = 0.3 - 0.02 * static_cast<double>(k);  // matern_add lowest, se highest ...
        if (kernels[k] == "nn" && s != "b" && s != "d") rmse = 0.5;  // ... except where nn is worst
        if (s == "d" && kernels[k] == "se") rmse = 0.1;
        records.push_back({s, kernels[k], 1, turn, turn == 1 ? rmse : rmse / 2});
      }
  // The paper's exceptions (d for K1 and K2, b and d for K3) are exceptions here too.
  const auto claims = check_kernel_claims(records);
  ASSERT_EQ(claims.size(), 4u);
  EXPECT_EQ(claims[0].verdict, kHoldsAsStated) << claims[0].found;
  EXPECT_EQ(claims[1].verdict, kHoldsAsStated) << claims[1].found;
  EXPECT_EQ(claims[2].verdict, kHoldsAsStated) << claims[2].found;
  // Flip one scenario: additive Matérn no longer best in a.
  for (auto& r : records)
    if (r.scenario == "a" && r.kernel == "matern3") r.rmse /= 10;
  EXPECT_EQ(check_kernel_claims(records)[0].verdict, kDoesNotHold);
}

}  // namespace
}  // namespace safepath::study
