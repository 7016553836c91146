#include "safepath/gp/parallel.hpp"

#include "safepath/core/parallel.hpp"
#include "safepath/gp/linalg/lapack.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace safepath::gp {
namespace {
std::atomic<int> configured_threads{0};
}

void set_threads(int threads) {
  configured_threads = std::max(0, threads);
  lapack::set_blas_threads(gp::threads());  // the BLAS pool follows, so the two never oversubscribe
}

int threads() {
  const int t = configured_threads.load();
  if (t > 0) return t;
  return std::max(1u, std::thread::hardware_concurrency());
}

void share_cores(int jobs, int gp_threads) {
  const int hw = std::max(1u, std::thread::hardware_concurrency());
  set_threads(gp_threads > 0 ? gp_threads : std::max(1, hw / std::max(1, jobs)));
}

void parallel_blocks(std::size_t blocks, const std::function<void(std::size_t)>& body) {
  core::parallel_for(static_cast<int>(blocks), threads(), [&](int b) { body(static_cast<std::size_t>(b)); });
}

std::vector<Eigen::Index> triangle_blocks(Eigen::Index n, Eigen::Index max_blocks) {
  const Eigen::Index blocks = std::clamp<Eigen::Index>(n / 16, 1, std::max<Eigen::Index>(1, max_blocks));
  const double total = 0.5 * static_cast<double>(n) * static_cast<double>(n + 1);
  std::vector<Eigen::Index> bounds{0};
  double done = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    done += static_cast<double>(n - i);
    const auto k = static_cast<Eigen::Index>(bounds.size());
    if (k < blocks && done >= total * static_cast<double>(k) / static_cast<double>(blocks)) bounds.push_back(i + 1);
  }
  if (bounds.back() != n) bounds.push_back(n);
  return bounds;
}

void mirror_lower_triangle(Eigen::Ref<Eigen::MatrixXd> m, const std::vector<Eigen::Index>& bounds) {
  const Eigen::Index n = m.rows();
  parallel_blocks(bounds.size() - 1, [&](std::size_t blk) {
    for (Eigen::Index j = bounds[blk]; j < bounds[blk + 1]; ++j)
      m.row(j).tail(n - j - 1) = m.col(j).tail(n - j - 1).transpose();
  });
}

}  // namespace safepath::gp
