// Kernels written as expressions (gp/registry.hpp): what they mean, how they
// are spelled in outputs, their derived traits, and the errors a bad one
// gives. The generic suites (kernel_test.cpp, gaussian_process_test.cpp) run
// over a few expressions too: gradients, symmetry, PSD-ness, shift invariance.
#include <gtest/gtest.h>

#include "safepath/gp/composite.hpp"
#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/core/error.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

using testing::random_points;
using testing::step_field;

TEST(KernelExpression, SumOfScaledMaternsIsTheAdditiveMatern) {
  // Same hyperparameters in the same order: the same NLML and gradient.
  const Eigen::MatrixXd X = random_points(70, 51);
  const Eigen::VectorXd y = step_field(X, 52);
  GaussianProcess add(make_kernel("matern_add"), std::log(0.1));
  GaussianProcess expr(make_kernel("sum(scale(matern3),scale(matern5))"), std::log(0.1));
  ASSERT_EQ(expr.num_hyper(), add.num_hyper());
  std::mt19937_64 rng(53);
  for (int s = 0; s < 4; ++s) {
    Eigen::VectorXd h = add.hyper();
    for (Eigen::Index i = 0; i < h.size(); ++i) h[i] += 2.0 * (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5);
    add.set_hyper(h);
    expr.set_hyper(h);
    add.fit(X, y);
    expr.fit(X, y);
    EXPECT_NEAR(expr.nlml(), add.nlml(), 1e-12 * std::abs(add.nlml())) << h.transpose();
    const Eigen::VectorXd ga = add.nlml_gradient(), ge = expr.nlml_gradient();
    EXPECT_LT((ga - ge).cwiseAbs().maxCoeff(), 1e-10 * std::max(1.0, ga.cwiseAbs().maxCoeff())) << h.transpose();
  }
  // Positional prefixes for the expression; matern_add keeps its leaves' names.
  EXPECT_EQ(expr.hyper_names(),
            (std::vector<std::string>{"k1.log_ell", "k1.log_sf", "k2.log_ell", "k2.log_sf", "log_sn"}));
  EXPECT_EQ(add.hyper_names().front(), "matern3.log_ell");
}

TEST(KernelExpression, ProductFollowsTheProductRule) {
  auto prod = make_kernel("prod(scale(se),matern1)");
  auto se = make_kernel("se");
  auto m1 = make_leaf("matern1");
  Eigen::VectorXd h(3);
  h << std::log(8.0), std::log(0.7), std::log(30.0);
  prod->set_hyper(h);
  se->set_hyper(h.head(2));
  m1->set_hyper(h.tail(1));
  const Eigen::MatrixXd X = random_points(20, 54);
  const Eigen::MatrixXd Kse = se->K(X), Km1 = m1->K(X);
  EXPECT_LT((prod->K(X) - Kse.cwiseProduct(Km1)).cwiseAbs().maxCoeff(), 1e-15);
  // d(ka kb) = dka kb for a's hyperparameters, ka dkb for b's.
  EXPECT_LT((prod->dK(X, 0) - se->dK(X, 0).cwiseProduct(Km1)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((prod->dK(X, 1) - se->dK(X, 1).cwiseProduct(Km1)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((prod->dK(X, 2) - Kse.cwiseProduct(m1->dK(X, 0))).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(prod->hyper_names(), (std::vector<std::string>{"k1.log_ell", "k1.log_sf", "k2.log_ell"}));
}

TEST(KernelExpression, LeavesInsideAnExpressionHaveUnitVariance) {
  auto bare = make_kernel("sum(matern3,matern5)");
  EXPECT_EQ(bare->num_hyper(), 2);  // two length scales, no sf
  const Eigen::MatrixXd X = random_points(5, 55);
  EXPECT_LT((bare->diag(X).array() - 2.0).abs().maxCoeff(), 1e-15);
  // The registered matern3 is scale(matern3), names and all.
  auto named = make_kernel("matern3"), spelled = make_kernel("scale(matern3)");
  EXPECT_EQ(named->hyper_names(), spelled->hyper_names());
  EXPECT_EQ(named->K(X), spelled->K(X));
  // A name without a unit form is the registered kernel, sf included.
  EXPECT_EQ(make_kernel("prod(matern_add,se)")->num_hyper(), 5);
}

TEST(KernelExpression, NestedNamesArePrefixedByPosition) {
  EXPECT_EQ(make_kernel("prod(sum(scale(se),matern3),matern5)")->hyper_names(),
            (std::vector<std::string>{"k1.k1.log_ell", "k1.k1.log_sf", "k1.k2.log_ell", "k2.log_ell"}));
  // In C++, a sum of two parts with one name falls back to positions too.
  EXPECT_EQ(sum(make_kernel("se"), make_kernel("se"))->hyper_names(),
            (std::vector<std::string>{"k1.log_ell", "k1.log_sf", "k2.log_ell", "k2.log_sf"}));
}

TEST(KernelExpression, SpellingsAreCanonicalAndFileSafe) {
  const KernelInfo a = kernel_info(" sum( scale(matern3) , scale( matern5 ) ) ");
  EXPECT_EQ(a.expression, "sum(scale(matern3),scale(matern5))");
  EXPECT_EQ(a.name, "sum-scale-matern3-scale-matern5");
  const KernelInfo b = kernel_info(a.name);  // the file-safe spelling reads back
  EXPECT_EQ(b.expression, a.expression);
  EXPECT_EQ(b.name, a.name);
  // Registered names are their own spellings, so existing outputs keep them.
  for (const auto& n : kernel_names()) {
    EXPECT_EQ(kernel_info(n).name, n);
    EXPECT_EQ(kernel_info(n).expression, n);
  }
}

TEST(KernelExpression, TraitsComeFromKernelsDefAndCompose) {
  EXPECT_EQ(kernel_info("nn").local_neighbours, 10);
  for (const char* n : {"se", "matern1", "matern3", "matern5", "matern_add"}) EXPECT_EQ(kernel_info(n).local_neighbours, 0) << n;
  EXPECT_EQ(kernel_info("matern_add").label, "additive Matérn");
  EXPECT_EQ(kernel_info("matern3").label, "Matérn 3/2");
  const KernelInfo mix = kernel_info("sum(scale(nn),scale(matern3))");
  EXPECT_EQ(mix.local_neighbours, 10);  // the nn part needs local prediction
  EXPECT_EQ(mix.label, "neural network + Matérn 3/2");
  EXPECT_EQ(kernel_info("prod(sum(se,matern3),matern5)").label, "(squared exponential + Matérn 3/2) × Matérn 5/2");
  EXPECT_EQ(kernel_info("scale(prod(se,matern1))").label, "squared exponential × Matérn 1/2");
}

TEST(KernelExpression, FlagListsSplitOutsideParentheses) {
  EXPECT_EQ(split_kernel_list("matern_add,sum(scale(matern3),scale(matern5)), prod(scale(se),matern1)", "--kernels"),
            (std::vector<std::string>{"matern_add", "sum(scale(matern3),scale(matern5))", "prod(scale(se),matern1)"}));
  EXPECT_TRUE(split_kernel_list("  ", "--kernels").empty());
  const auto infos = parse_kernel_list("se,sum-scale-se-matern1", "--kernels");
  ASSERT_EQ(infos.size(), 2u);
  EXPECT_EQ(infos[1].expression, "sum(scale(se),matern1)");
}

TEST(KernelExpression, BadSpecsAreOneLineErrorsWithPositionAndExpectation) {
  struct Bad {
    std::string spec;
    std::vector<std::string> mentions;
  };
  const std::vector<Bad> cases{
      {"sum(scale(matern3)", {"at character 19", "the end", "',' and the second kernel of 'sum('"}},
      {"sum(se)", {"at character 7", "(')')", "sum takes 2"}},
      {"sum(se,matern3,matern5)", {"at character 15", "(',')", "')' closing 'sum(' at character 1"}},
      {"prod(scale(se),matern7)", {"at character 16", "('matern7')", "one of the known kernels: se, matern1"}},
      {"matern3(se)", {"at character 1", "('matern3')", "sum, prod or scale before '('"}},
      {"scale", {"at character 6", "'(' after 'scale'"}},
      {"sum(,se)", {"at character 5", "(',')", "a kernel name"}},
      {"scale(scale(se))", {"at character 7", "without a signal variance of its own", "has log_sf"}},
      {"sum-se", {"at character 7", "another kernel name"}},
      {"se matern3", {"at character 4", "('matern3')", "the end of the kernel after 'se'"}},
      {"Matern3", {"at character 1", "('M')", "a kernel name ([a-z0-9_]+)"}},
      {"foo", {"'foo'", "one of the known kernels", "or an expression of them"}},
      {"se,,matern3", {"kernel 2 of 'se,,matern3'", "found nothing"}},
      {"se),matern3", {"at character 3", "a '(' before it"}},
  };
  for (const auto& c : cases) {
    try {
      parse_kernel_list(c.spec, "--kernels");
      ADD_FAILURE() << c.spec << ": no error";
    } catch (const core::InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind("--kernels: ", 0), 0u) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      for (const auto& m : c.mentions) EXPECT_NE(msg.find(m), std::string::npos) << "'" << m << "' not in: " << msg;
    }
  }
}

}  // namespace
}  // namespace safepath::gp
