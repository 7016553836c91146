// Kernels: analytic derivatives against central finite differences at several
// hyperparameter points, the generic contraction against explicit dK, the
// compositions, and the registry.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "safepath/gp/composite.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/core/error.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

using testing::random_points;

std::vector<Eigen::VectorXd> hyper_points(const Kernel& k) {
  // The initial point and a few others, including short and long length
  // scales relative to the 100 m domain.
  std::vector<Eigen::VectorXd> pts{k.hyper()};
  std::mt19937_64 rng(7);
  for (int s = 0; s < 3; ++s) {
    Eigen::VectorXd h = k.hyper();
    for (Eigen::Index i = 0; i < h.size(); ++i) h[i] += 1.5 * (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5) * 2;
    pts.push_back(h);
  }
  return pts;
}

class EveryKernel : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryKernel, DerivativeMatricesMatchCentralDifferences) {
  auto kernel = make_kernel(GetParam());
  const Eigen::MatrixXd X = random_points(15, 3);
  for (const auto& h : hyper_points(*kernel)) {
    for (int k = 0; k < kernel->num_hyper(); ++k) {
      kernel->set_hyper(h);
      const Eigen::MatrixXd analytic = kernel->dK(X, k);
      const double step = 1e-5;
      Eigen::VectorXd hp = h, hm = h;
      hp[k] += step;
      hm[k] -= step;
      kernel->set_hyper(hp);
      const Eigen::MatrixXd Kp = kernel->K(X);
      kernel->set_hyper(hm);
      const Eigen::MatrixXd Km = kernel->K(X);
      const Eigen::MatrixXd fd = (Kp - Km) / (2 * step);
      const double scale = std::max(analytic.cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((analytic - fd).cwiseAbs().maxCoeff() / scale, 1e-7)
          << GetParam() << " hyper " << k << " at " << h.transpose();
    }
  }
}

TEST_P(EveryKernel, ContractionEqualsExplicitDerivativeSum) {
  auto kernel = make_kernel(GetParam());
  const Eigen::MatrixXd X = random_points(40, 5);
  Eigen::MatrixXd W = Eigen::MatrixXd::Random(40, 40);
  W = (W + W.transpose()).eval();
  for (const auto& h : hyper_points(*kernel)) {
    kernel->set_hyper(h);
    const Eigen::VectorXd g = kernel->grad_contract(X, W);
    for (int k = 0; k < kernel->num_hyper(); ++k) {
      const double explicit_sum = W.cwiseProduct(kernel->dK(X, k)).sum();
      EXPECT_NEAR(g[k], explicit_sum, 1e-10 * (1.0 + std::abs(explicit_sum))) << GetParam() << " hyper " << k;
    }
  }
}

TEST_P(EveryKernel, MatricesAreConsistentAndSymmetric) {
  auto kernel = make_kernel(GetParam());
  const Eigen::MatrixXd X = random_points(30, 9), Z = random_points(7, 10);
  const Eigen::MatrixXd K = kernel->K(X);
  EXPECT_EQ(K, K.transpose());
  EXPECT_LT((K - kernel->K(X, X)).cwiseAbs().maxCoeff(), 1e-15);
  // The vectorised column equals the pair-level value up to round-off.
  Eigen::VectorXd col(X.rows());
  kernel->Kernel::column(X, Z.row(0).transpose(), col);
  EXPECT_LT((kernel->K(X, Z).col(0) - col).cwiseAbs().maxCoeff(), 4e-16);
  EXPECT_LT((K.diagonal() - kernel->diag(X)).cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::MatrixXd C = kernel->K(X, Z);
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    for (Eigen::Index j = 0; j < Z.rows(); ++j)
      EXPECT_NEAR(C(i, j), kernel->value(X.row(i).transpose(), Z.row(j).transpose()), 4e-16 * (1 + std::abs(C(i, j))));
  // Positive semi-definite: smallest eigenvalue not below round-off.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-10 * eig.eigenvalues().maxCoeff());
}

TEST_P(EveryKernel, InitialHyperparametersAreTheSuitesDefaults) {
  // The suite's start values for the hyperparameters it names (ell = 10 m,
  // sf = 1); a kernel may have others of its own (a shape parameter, say),
  // whose start values are its author's choice.
  auto kernel = make_kernel(GetParam());
  const auto names = kernel->hyper_names();
  ASSERT_EQ(static_cast<int>(names.size()), kernel->num_hyper());
  for (int i = 0; i < kernel->num_hyper(); ++i) {
    const auto& n = names[static_cast<std::size_t>(i)];
    EXPECT_TRUE(std::isfinite(kernel->hyper()[i])) << n;
    if (n.find("log_ell") != std::string::npos) {
      EXPECT_DOUBLE_EQ(kernel->hyper()[i], std::log(10.0)) << n;
    }
    if (n.find("log_sf") != std::string::npos) {
      EXPECT_DOUBLE_EQ(kernel->hyper()[i], 0.0) << n;
    }
  }
  EXPECT_EQ(kernel->name(), kernel_info(GetParam()).expression);
}

TEST_P(EveryKernel, HyperparameterNamesAreUnique) {
  auto names = make_kernel(GetParam())->hyper_names();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << GetParam();
}

TEST_P(EveryKernel, StationaryKernelsAreShiftInvariant) {
  auto kernel = make_kernel(GetParam());
  if (!kernel->stationary()) GTEST_SKIP() << GetParam() << " does not claim stationarity";
  const Eigen::MatrixXd X = random_points(12, 15), Z = random_points(6, 16);
  for (const auto& h : hyper_points(*kernel)) {
    kernel->set_hyper(h);
    for (const Eigen::RowVector2d& shift : {Eigen::RowVector2d(37.0, -12.0), Eigen::RowVector2d(-250.0, 1e3)}) {
      const Eigen::MatrixXd K = kernel->K(X, Z), Ks = kernel->K(X.rowwise() + shift, Z.rowwise() + shift);
      EXPECT_LT((K - Ks).cwiseAbs().maxCoeff(), 1e-11 * std::max(1.0, K.cwiseAbs().maxCoeff())) << GetParam();
    }
  }
}

TEST_P(EveryKernel, ItsExpressionAndFileNameRebuildIt) {
  // Kernel::expression() over unit leaves, and the file-safe spelling of the
  // spec, both give the same function with the same hyperparameter count.
  auto kernel = make_kernel(GetParam());
  const KernelInfo info = kernel_info(GetParam());
  const Eigen::MatrixXd X = random_points(15, 17);
  for (const std::string& spec : {kernel->expression(), info.name}) {
    auto again = make_kernel(spec);
    ASSERT_EQ(again->num_hyper(), kernel->num_hyper()) << spec;
    const Eigen::VectorXd h = hyper_points(*kernel).back();
    kernel->set_hyper(h);
    again->set_hyper(h);
    EXPECT_LT((again->K(X) - kernel->K(X)).cwiseAbs().maxCoeff(), 1e-15 * std::max(1.0, kernel->K(X).cwiseAbs().maxCoeff()))
        << GetParam() << " as " << spec;
    EXPECT_EQ(again->stationary(), kernel->stationary()) << spec;
  }
  EXPECT_EQ(kernel_info(info.name).name, info.name);
  EXPECT_EQ(info.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-"), std::string::npos) << info.name;
  EXPECT_FALSE(info.label.empty());
  EXPECT_EQ(info.label.find(','), std::string::npos) << info.label;
  EXPECT_GE(info.local_neighbours, 0);
}

TEST_P(EveryKernel, VectorisedGradientColumnEqualsThePairLevelOne) {
  auto kernel = make_kernel(GetParam());
  const Eigen::MatrixXd X = random_points(40, 12);
  const Point z(31.0, 57.0);
  const int h = kernel->num_hyper();
  for (const auto& hp : hyper_points(*kernel)) {
    kernel->set_hyper(hp);
    Eigen::VectorXd v(X.rows()), v_ref(X.rows());
    Eigen::MatrixXd G(X.rows(), h), G_ref(X.rows(), h);
    kernel->column_grad(X, z, v, G);
    kernel->Kernel::column_grad(X, z, v_ref, G_ref);  // value_grad row by row
    Eigen::VectorXd col(X.rows());
    kernel->column(X, z, col);
    EXPECT_LT((v - v_ref).cwiseAbs().maxCoeff(), 1e-15 * (1.0 + v_ref.cwiseAbs().maxCoeff())) << GetParam();
    EXPECT_LT((v - col).cwiseAbs().maxCoeff(), 1e-15 * (1.0 + col.cwiseAbs().maxCoeff())) << GetParam();
    EXPECT_LT((G - G_ref).cwiseAbs().maxCoeff(), 1e-14 * (1.0 + G_ref.cwiseAbs().maxCoeff())) << GetParam();
  }
}

TEST_P(EveryKernel, LowerTriangleBlocksMatchTheColumns) {
  // The Vecchia GP's block form: the lower triangle of K over a small set and
  // every pair's derivatives, pairs column by column, into a strided row-major
  // store (a wider one, as the Vecchia GP's is for a scaled kernel's inner part).
  auto kernel = make_kernel(GetParam());
  const Eigen::MatrixXd X = random_points(13, 21);
  const Eigen::Index q = X.rows(), pairs = q * (q + 1) / 2;
  const int h = kernel->num_hyper();
  for (const auto& hp : hyper_points(*kernel)) {
    kernel->set_hyper(hp);
    const Eigen::MatrixXd K = kernel->K(X);
    Eigen::MatrixXd C = Eigen::MatrixXd::Constant(q, q, -7.0), C_only = C;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> G =
        Eigen::MatrixXd::Constant(pairs, h + 2, -7.0);
    kernel->lower_triangle_grad(X, C, G.leftCols(h));
    kernel->lower_triangle(X, C_only);
    std::vector<double> g(static_cast<std::size_t>(h));
    for (Eigen::Index j = 0, pair = 0; j < q; ++j)
      for (Eigen::Index r = 0; r < q; ++r) {
        if (r < j) {  // the strict upper triangle is not written
          EXPECT_EQ(C(r, j), -7.0);
          EXPECT_EQ(C_only(r, j), -7.0);
          continue;
        }
        const double k = kernel->value_grad(X.row(r).transpose(), X.row(j).transpose(), g.data());
        EXPECT_EQ(C(r, j), K(r, j)) << GetParam() << " pair " << r << "," << j;
        EXPECT_EQ(C_only(r, j), K(r, j)) << GetParam() << " pair " << r << "," << j;
        EXPECT_NEAR(C(r, j), k, 1e-15 * (1.0 + std::abs(k)));
        for (int i = 0; i < h; ++i)
          EXPECT_NEAR(G(pair, i), g[static_cast<std::size_t>(i)], 1e-14 * (1.0 + std::abs(g[static_cast<std::size_t>(i)])))
              << GetParam() << " pair " << r << "," << j << " hyperparameter " << i;
        EXPECT_EQ(G(pair, h), -7.0);  // columns beyond the kernel's are left alone
        ++pair;
      }
  }
}

TEST_P(EveryKernel, CloneIsDeepAndIndependent) {
  auto kernel = make_kernel(GetParam());
  auto copy = kernel->clone();
  Eigen::VectorXd h = kernel->hyper();
  h.array() += 0.3;
  copy->set_hyper(h);
  EXPECT_NE(copy->hyper(), kernel->hyper());
  EXPECT_EQ(copy->hyper(), h);
}

TEST_P(EveryKernel, ResultsDoNotDependOnTheThreadCount) {
  auto kernel = make_kernel(GetParam());
  const Eigen::MatrixXd X = random_points(200, 11);
  Eigen::MatrixXd W = Eigen::MatrixXd::Random(200, 200);
  set_threads(1);
  const Eigen::VectorXd g1 = kernel->grad_contract(X, W);
  const Eigen::MatrixXd K1 = kernel->K(X);
  set_threads(3);
  const Eigen::VectorXd g3 = kernel->grad_contract(X, W);
  const Eigen::MatrixXd K3 = kernel->K(X);
  set_threads(0);
  EXPECT_EQ(g1, g3);
  EXPECT_EQ(K1, K3);
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryKernel, ::testing::ValuesIn(testing::kernel_specs_under_test()),
                         [](const auto& info) { return testing::spec_test_name(info.param); });

TEST(Kernel, WrongHyperparameterCountNamesTheKernel) {
  auto k = make_kernel("matern_add");
  try {
    k->set_hyper(Eigen::VectorXd::Zero(3));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("matern_add"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected 4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(k->set_hyper(Eigen::VectorXd::Constant(4, NAN)), std::invalid_argument);
  EXPECT_THROW(k->K(Eigen::MatrixXd::Zero(3, 3)), std::invalid_argument);
}

TEST(Registry, UnknownNameListsTheKnownKernels) {
  try {
    make_kernel("no_such_kernel");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'no_such_kernel'"), std::string::npos) << msg;
    for (const auto& name : kernel_names()) EXPECT_NE(msg.find(name), std::string::npos) << name << " in " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
  EXPECT_THROW(kernel_description("nope"), core::InputError);
}

TEST(Registry, HasTheFiveStudyKernelsAndTheExample) {
  const auto names = kernel_names();
  for (const char* n : {"se", "matern3", "matern5", "nn", "matern_add", "matern1"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(Composition, AdditiveMaternIsTheSumOfTwoScaledMaterns) {
  auto add = make_kernel("matern_add");
  auto m3 = make_kernel("matern3");
  auto m5 = make_kernel("matern5");
  Eigen::VectorXd h(4);
  h << std::log(7.0), std::log(0.4), std::log(25.0), std::log(0.3);
  add->set_hyper(h);
  m3->set_hyper(h.head(2));
  m5->set_hyper(h.tail(2));
  const Eigen::MatrixXd X = random_points(20, 4);
  EXPECT_LT((add->K(X) - m3->K(X) - m5->K(X)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(add->hyper_names(),
            (std::vector<std::string>{"matern3.log_ell", "matern3.log_sf", "matern5.log_ell", "matern5.log_sf"}));
}

TEST(Composition, ScalingMultipliesBySignalVariance) {
  auto leaf = make_leaf("se");
  Scaled scaled_se(leaf->clone(), std::log(2.0));  // sf^2 = 4
  const Eigen::MatrixXd X = random_points(10, 8);
  EXPECT_LT((scaled_se.K(X) - 4.0 * leaf->K(X)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(scaled_se.hyper_names(), (std::vector<std::string>{"log_ell", "log_sf"}));
  // A second signal variance on top of se's own could not be told apart from it.
  EXPECT_THROW(Scaled(make_kernel("se")), std::invalid_argument);
  EXPECT_THROW(make_leaf("matern_add"), core::InputError);
}

TEST(Kernel, Matern1IsTheExponentialKernel) {
  // No GPML file for it: check against the closed form sf^2 exp(-r / ell).
  auto k = make_kernel("matern1");
  k->set_hyper(Eigen::Vector2d(std::log(7.0), std::log(0.6)));
  const Eigen::MatrixXd X = random_points(12, 13), Z = random_points(5, 14);
  const Eigen::MatrixXd C = k->K(X, Z);
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    for (Eigen::Index j = 0; j < Z.rows(); ++j) {
      const double r = (X.row(i) - Z.row(j)).norm();
      EXPECT_NEAR(C(i, j), 0.36 * std::exp(-r / 7.0), 1e-15);
    }
}

TEST(Kernel, MaternsAndSeAreStationaryNnIsNot) {
  const Eigen::MatrixXd X = random_points(10, 12);
  const Eigen::MatrixXd shifted = X.rowwise() + Eigen::RowVector2d(37.0, -12.0);
  // What each claims (EveryKernel.StationaryKernelsAreShiftInvariant holds
  // the claims to it); nn uses raw coordinates, and really is not.
  for (const char* n : {"se", "matern1", "matern3", "matern5", "matern_add"}) EXPECT_TRUE(make_kernel(n)->stationary()) << n;
  auto nn = make_kernel("nn");
  EXPECT_FALSE(nn->stationary());
  EXPECT_GT((nn->K(X) - nn->K(shifted)).cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace safepath::gp
