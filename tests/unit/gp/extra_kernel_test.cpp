// The extra kernel of support/extra_kernel.hpp, registered in this
// executable: the registry holds it beside the suite's kernels, the generic
// suites cover it, a fit moves it, and bad registrations are refused (a
// kernel study on it: tests/unit/study/kernel_study_kernels_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "safepath/gp/composite.hpp"
#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/registry.hpp"
#include "support/extra_kernel.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

constexpr const char* kName = testing::kTestOnlyKernel;

const bool registered = testing::register_extra_kernel();

TEST(ExtraKernel, IsRegisteredBesideTheSuitesKernels) {
  ASSERT_TRUE(registered);
  const auto names = kernel_names();
  EXPECT_NE(std::find(names.begin(), names.end(), kName), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "matern_add"), names.end());
  auto k = make_kernel(kName);
  EXPECT_EQ(k->name(), kName);
  EXPECT_EQ(k->num_hyper(), 3);  // log_ell, log_alpha, log_sf
  EXPECT_EQ(kernel_description(kName), "rational quadratic (test-only)");
  EXPECT_EQ(kernel_info(kName).label, "rational quadratic");
  // In an expression beside the suite's kernels, with no rebuild of anything.
  auto mix = make_kernel(std::string("prod(scale(") + kName + "),matern3)");
  EXPECT_EQ(mix->hyper_names(), (std::vector<std::string>{"k1.log_ell", "k1.log_alpha", "k1.log_sf", "k2.log_ell"}));
  EXPECT_EQ(kernel_info(std::string("sum(") + kName + ",se)").label, "rational quadratic + squared exponential");
}

TEST(ExtraKernel, TheGenericSuitesCoverIt) {
  // Every parameterised suite over the registry has instances for the new
  // kernel: no test list was edited to get them.
  const auto* unit = ::testing::UnitTest::GetInstance();
  int covered = 0;
  for (int s = 0; s < unit->total_test_suite_count(); ++s) {
    const auto* suite = unit->GetTestSuite(s);
    const std::string suite_name = suite->name();
    if (suite_name != "Registry/EveryKernel" && suite_name != "Registry/EveryGpKernel") continue;
    for (int t = 0; t < suite->total_test_count(); ++t) {
      const std::string test = suite->GetTestInfo(t)->name();
      if (test.size() > std::string(kName).size() && test.compare(test.size() - std::string(kName).size(), std::string::npos, kName) == 0)
        ++covered;
    }
  }
  EXPECT_GE(covered, 8) << "instances of the generic kernel and GP tests for " << kName;
}

TEST(ExtraKernel, RegisteringATakenOrBadNameIsRefused) {
  const auto factory = [] { return make_kernel("se"); };
  EXPECT_THROW(register_kernel(kName, "again", factory), std::invalid_argument);
  EXPECT_THROW(register_kernel("se", "shadow", factory), std::invalid_argument);
  EXPECT_THROW(register_kernel("Has Space", "bad", factory), std::invalid_argument);
  EXPECT_THROW(register_kernel("a,b", "bad", factory), std::invalid_argument);
  EXPECT_THROW(register_kernel("no_factory", "bad", nullptr), std::invalid_argument);
  EXPECT_THROW(register_kernel("a-b", "bad", factory), std::invalid_argument);  // '-' joins file-safe names
  for (const char* reserved : {"sum", "prod", "scale"})
    EXPECT_THROW(register_kernel(reserved, "bad", factory), std::invalid_argument) << reserved;
  EXPECT_THROW(register_kernel("labelled", "bad", factory, {"a, b", 0}), std::invalid_argument);  // a CSV cell
  EXPECT_THROW(register_kernel("negative_k", "bad", factory, {"x", -1}), std::invalid_argument);
}

TEST(ExtraKernel, AFitMovesItOffItsStart) {
  // A hyperparameter fit moves it off its start and lowers the NLML.
  const Eigen::MatrixXd X = testing::random_points(120, 21);
  const Eigen::VectorXd y = testing::step_field(X, 22, 0.02);
  GaussianProcess gp(make_kernel(kName), std::log(0.1));
  const FitResult fit = fit_hyperparameters(gp, X, y, FitOptions{});
  EXPECT_LT(fit.nlml, fit.start_nlml);
}

}  // namespace
}  // namespace safepath::gp
