#include "safepath/gp/parallel.hpp"

#include "safepath/gp/linalg/lapack.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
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

void parallel_blocks(std::size_t blocks, const std::function<void(std::size_t)>& body) {
  const std::size_t workers = std::min<std::size_t>(static_cast<std::size_t>(threads()), blocks);
  if (workers <= 1) {
    for (std::size_t b = 0; b < blocks; ++b) body(b);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(blocks);
  auto run = [&] {
    for (std::size_t b = next++; b < blocks; b = next++) {
      try {
        body(b);
      } catch (...) {
        errors[b] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(run);
  run();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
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
