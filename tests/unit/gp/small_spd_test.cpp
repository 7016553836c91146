// The small-block Cholesky and solves: the factor and solutions are right
// (against Eigen), the lanes form gives every lane the one-block form's bits
// exactly, and a pivot that is not positive is reported by both.
#include "safepath/gp/linalg/small_spd.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <array>
#include <cstring>
#include <random>
#include <vector>

namespace safepath::gp::small_spd {
namespace {

// A well-conditioned q x q SPD matrix, different for every seed.
Eigen::MatrixXd random_spd(Eigen::Index q, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd B(q, q);
  for (Eigen::Index i = 0; i < B.size(); ++i) B.data()[i] = u(rng);
  return B * B.transpose() + static_cast<double>(q) * Eigen::MatrixXd::Identity(q, q);
}

Eigen::VectorXd random_vector(Eigen::Index q, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z;
  Eigen::VectorXd x(q);
  for (Eigen::Index i = 0; i < q; ++i) x[i] = z(rng);
  return x;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// kLanes blocks into one lanes triangle, and lane l of it back.
std::vector<double> to_lanes(const std::array<Eigen::MatrixXd, kLanes>& blocks) {
  const Eigen::Index q = blocks[0].rows();
  std::vector<double> packed(static_cast<std::size_t>(lane_triangle_size(q)));
  for (int l = 0; l < kLanes; ++l)
    for (Eigen::Index j = 0; j < q; ++j)
      for (Eigen::Index i = j; i < q; ++i)
        packed[static_cast<std::size_t>(lane_entry(i, j, q) * kLanes + l)] = blocks[static_cast<std::size_t>(l)](i, j);
  return packed;
}

double lane_at(const std::vector<double>& packed, Eigen::Index i, Eigen::Index j, Eigen::Index q, int l) {
  return packed[static_cast<std::size_t>(lane_entry(i, j, q) * kLanes + l)];
}

const Eigen::Index kSizes[] = {1, 2, 3, 4, 5, 7, 8, 9, 16, 31, 40};

TEST(SmallSpd, FactorAndSolvesAgreeWithEigen) {
  for (const Eigen::Index q : kSizes) {
    const Eigen::MatrixXd A = random_spd(q, 11 + static_cast<unsigned>(q));
    // Stored with a leading dimension beyond q, as the Vecchia GP's early
    // terms are; the rows below q must be left alone.
    const Eigen::Index lda = q + 3;
    Eigen::MatrixXd S = Eigen::MatrixXd::Constant(lda, q, 7.0);
    S.topRows(q) = A;
    ASSERT_TRUE(cholesky(S.data(), q, lda));
    EXPECT_TRUE((S.bottomRows(lda - q).array() == 7.0).all()) << "q " << q;
    const Eigen::MatrixXd L = S.topRows(q);
    const Eigen::MatrixXd Lref = A.llt().matrixL();
    const Eigen::MatrixXd Lmine = L.triangularView<Eigen::Lower>();
    EXPECT_LT((Lmine - Lref).norm(), 1e-13 * Lref.norm()) << "q " << q;
    EXPECT_TRUE((L.triangularView<Eigen::StrictlyUpper>().toDenseMatrix() -
                 A.triangularView<Eigen::StrictlyUpper>().toDenseMatrix())
                    .isZero(0.0))
        << "the strict upper triangle is left alone, q " << q;
    const Eigen::VectorXd b = random_vector(q, 7);
    Eigen::VectorXd x = b;
    forward_solve(S.data(), q, lda, x.data());
    EXPECT_LT((Lref * x - b).norm(), 1e-12 * b.norm()) << "q " << q;
    const Eigen::Index rows = q > 1 ? q - 1 : q;  // the leading rows x rows of L too
    Eigen::VectorXd xb = b.head(rows);
    backward_solve(S.data(), rows, lda, xb.data());
    EXPECT_LT((Lref.topLeftCorner(rows, rows).transpose() * xb - b.head(rows)).norm(), 1e-12 * b.norm()) << "q " << q;
  }
}

TEST(SmallSpd, LanesGiveEveryLaneTheOneBlockBits) {
  for (const Eigen::Index q : kSizes) {
    std::array<Eigen::MatrixXd, kLanes> blocks, factors;
    std::vector<double> vx(static_cast<std::size_t>(q * kLanes)), wx(vx.size());
    std::array<Eigen::VectorXd, kLanes> v, w;
    const Eigen::Index rows = q > 1 ? q - 1 : q;
    for (int l = 0; l < kLanes; ++l) {
      const unsigned seed = 100 * static_cast<unsigned>(q) + static_cast<unsigned>(l);
      blocks[static_cast<std::size_t>(l)] = random_spd(q, seed) * (1.0 + l);  // other scales per lane
      v[static_cast<std::size_t>(l)] = random_vector(q, seed);
      w[static_cast<std::size_t>(l)] = random_vector(rows, seed + 50);
      for (Eigen::Index i = 0; i < q; ++i) vx[static_cast<std::size_t>(i * kLanes + l)] = v[static_cast<std::size_t>(l)][i];
      for (Eigen::Index i = 0; i < rows; ++i) wx[static_cast<std::size_t>(i * kLanes + l)] = w[static_cast<std::size_t>(l)][i];
    }
    std::vector<double> packed = to_lanes(blocks);
    ASSERT_TRUE(cholesky_lanes(packed.data(), q));
    forward_solve_lanes(packed.data(), q, vx.data());
    backward_solve_lanes(packed.data(), q, rows, wx.data());
    for (int l = 0; l < kLanes; ++l) {
      const auto k = static_cast<std::size_t>(l);
      factors[k] = blocks[k];
      ASSERT_TRUE(cholesky(factors[k].data(), q, q));
      forward_solve(factors[k].data(), q, q, v[k].data());
      backward_solve(factors[k].data(), rows, q, w[k].data());
      for (Eigen::Index j = 0; j < q; ++j) {
        for (Eigen::Index i = j; i < q; ++i)
          ASSERT_TRUE(same_bits(lane_at(packed, i, j, q, l), factors[k](i, j)))
              << "L(" << i << "," << j << ") lane " << l << " q " << q;
        ASSERT_TRUE(same_bits(vx[static_cast<std::size_t>(j * kLanes + l)], v[k][j])) << "forward, lane " << l;
        if (j < rows) {
          ASSERT_TRUE(same_bits(wx[static_cast<std::size_t>(j * kLanes + l)], w[k][j])) << "backward, lane " << l;
        }
      }
    }
  }
}

TEST(SmallSpd, APivotThatIsNotPositiveIsReportedByBothForms) {
  const Eigen::Index q = 9;
  // Indefinite (an eigenvalue -1 in the last rows), and exactly singular
  // (two equal rows give a zero pivot; LAPACK's dpotrf refuses it too).
  Eigen::MatrixXd indefinite = random_spd(q, 3);
  indefinite.bottomRightCorner(2, 2) << 1.0, 2.0, 2.0, 1.0;
  indefinite.block(q - 2, 0, 2, q - 2).setZero();
  indefinite.block(0, q - 2, q - 2, 2).setZero();
  Eigen::MatrixXd singular = Eigen::MatrixXd::Ones(q, q);
  for (const auto* bad : {&indefinite, &singular}) {
    Eigen::MatrixXd one = *bad;
    EXPECT_FALSE(cholesky(one.data(), q, q));
    for (int l = 0; l < kLanes; ++l) {
      std::array<Eigen::MatrixXd, kLanes> blocks;
      for (int k = 0; k < kLanes; ++k)
        blocks[static_cast<std::size_t>(k)] = k == l ? *bad : random_spd(q, 20 + static_cast<unsigned>(k));
      std::vector<double> packed = to_lanes(blocks);
      EXPECT_FALSE(cholesky_lanes(packed.data(), q)) << "bad block in lane " << l;
    }
  }
  std::array<Eigen::MatrixXd, kLanes> good;
  for (int k = 0; k < kLanes; ++k) good[static_cast<std::size_t>(k)] = random_spd(q, 30 + static_cast<unsigned>(k));
  std::vector<double> packed = to_lanes(good);
  EXPECT_TRUE(cholesky_lanes(packed.data(), q));
}

}  // namespace
}  // namespace safepath::gp::small_spd
