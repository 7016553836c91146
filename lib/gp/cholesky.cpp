#include "gp/cholesky.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "gp/parallel.hpp"

namespace safepath::gp {
namespace {

constexpr Eigen::Index kPanel = 128;  // block width of the factorisation and the inverse

}  // namespace

bool CholeskyFactor::compute(Eigen::MatrixXd A) {
  const Eigen::Index n = A.rows();
  L_ = std::move(A);
  // Right-looking blocked Cholesky: factor a diagonal block, solve the panel
  // below it, update the trailing matrix (parallel over column blocks).
  for (Eigen::Index k = 0; k < n; k += kPanel) {
    const Eigen::Index b = std::min(kPanel, n - k);
    const Eigen::Index m = n - k - b;
    Eigen::Ref<Eigen::MatrixXd> A11 = L_.block(k, k, b, b);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> diag(A11);  // in place
    if (diag.info() != Eigen::Success || !A11.diagonal().allFinite()) return false;
    if (m == 0) break;
    auto A21 = L_.block(k + b, k, m, b);
    const Eigen::Index row_blocks = (m + kPanel - 1) / kPanel;
    // L21 = A21 L11^-T, independent row blocks.
    parallel_blocks(static_cast<std::size_t>(row_blocks), [&](std::size_t rb) {
      const Eigen::Index r0 = static_cast<Eigen::Index>(rb) * kPanel;
      auto rows = A21.middleRows(r0, std::min(kPanel, m - r0));
      L_.block(k, k, b, b).triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(rows);
    });
    // A22 -= L21 L21' on the lower triangle, one column block at a time.
    parallel_blocks(static_cast<std::size_t>(row_blocks), [&](std::size_t cb) {
      const Eigen::Index c0 = static_cast<Eigen::Index>(cb) * kPanel;
      const Eigen::Index w = std::min(kPanel, m - c0);
      L_.block(k + b + c0, k + b + c0, m - c0, w).noalias() -=
          A21.middleRows(c0, m - c0) * A21.middleRows(c0, w).transpose();
    });
  }
  return true;
}

Eigen::VectorXd CholeskyFactor::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x = matrixL().solve(b);
  L_.transpose().triangularView<Eigen::Upper>().solveInPlace(x);
  return x;
}

double CholeskyFactor::log_det() const { return 2.0 * L_.diagonal().array().log().sum(); }

CholeskyResult robust_cholesky(Eigen::MatrixXd Ky, const std::string& what) {
  CholeskyResult out;
  if (!Ky.allFinite())
    throw CholeskyError(what + ": Cholesky of K + sn^2 I impossible, the covariance has non-finite entries "
                               "(overflowing hyperparameters?)");
  if (out.factor.compute(Ky)) return out;
  const double scale = Ky.diagonal().mean();
  const Eigen::VectorXd diagonal = Ky.diagonal();
  for (double j = 1e-10; j <= 1.5e-4; j *= 10.0) {
    out.jitter = j * scale;
    Ky.diagonal() = diagonal.array() + out.jitter;
    if (out.factor.compute(Ky)) return out;
  }
  throw CholeskyError(what + ": Cholesky of K + sn^2 I failed (not positive definite even with jitter up to 1e-4 "
                             "x mean diagonal); try a larger noise sd or other hyperparameters");
}

Eigen::MatrixXd inverse_from_factor_lower(const CholeskyFactor& factor) {
  const Eigen::MatrixXd& L = factor.matrix();
  const Eigen::Index n = L.rows();
  // Column block b of L^-1 is zero above its first column c0, so each block is
  // a triangular solve with the trailing factor only: n^3/3 flops in all.
  const Eigen::Index width = 64;
  const Eigen::Index blocks = (n + width - 1) / width;
  Eigen::MatrixXd Linv = Eigen::MatrixXd::Zero(n, n);
  parallel_blocks(static_cast<std::size_t>(blocks), [&](std::size_t b) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(b) * width;
    const Eigen::Index w = std::min(width, n - c0);
    const Eigen::Index m = n - c0;
    auto block = Linv.block(c0, c0, m, w);
    block.topRows(w).setIdentity();
    L.block(c0, c0, m, m).triangularView<Eigen::Lower>().solveInPlace(block);
  });
  // Ky^-1 = L^-T L^-1; its lower triangle in column block b only needs the
  // trailing part of L^-1 (a triangular times dense product, n^3/3 flops).
  Eigen::MatrixXd inv(n, n);
  parallel_blocks(static_cast<std::size_t>(blocks), [&](std::size_t b) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(b) * width;
    const Eigen::Index w = std::min(width, n - c0);
    const Eigen::Index m = n - c0;
    inv.block(c0, c0, m, w).noalias() =
        Linv.block(c0, c0, m, m).transpose().triangularView<Eigen::Upper>() * Linv.block(c0, c0, m, w);
  });
  return inv;
}

}  // namespace safepath::gp
