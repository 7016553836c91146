#include "safepath/gp/vecchia/ordering.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <nanoflann.hpp>
#include <queue>
#include <stdexcept>

#include "safepath/core/math.hpp"
#include "safepath/gp/parallel.hpp"

namespace safepath::gp {
namespace {

// The first `count` rows of X as a nanoflann data set (no copy).
struct RowPrefix {
  const Eigen::MatrixXd* X;
  std::size_t count;
  std::size_t kdtree_get_point_count() const { return count; }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return (*X)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(dim));
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using PrefixTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, RowPrefix>, RowPrefix, 2, std::size_t>;

double squared_distance(const Eigen::MatrixXd& X, Eigen::Index a, Eigen::Index b) {
  const double dx = X(a, 0) - X(b, 0), dy = X(a, 1) - X(b, 1);
  return dx * dx + dy * dy;
}

// (squared distance, position) pairs: nearest first, ties by the earlier position.
using Candidate = std::pair<double, std::int32_t>;

void keep_nearest(std::vector<Candidate>& c, std::size_t m) {
  if (c.size() > m) {
    std::nth_element(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(m), c.end());
    c.resize(m);
  }
}

}  // namespace

std::string to_string(VecchiaOrdering ordering) { return ordering == VecchiaOrdering::MaxMin ? "maxmin" : "random"; }

VecchiaOrdering parse_ordering(const std::string& text, const std::string& what) {
  if (text == "maxmin") return VecchiaOrdering::MaxMin;
  if (text == "random") return VecchiaOrdering::Random;
  throw std::invalid_argument(what + ": 'maxmin' or 'random', found '" + text + "'");
}

std::vector<Eigen::Index> maxmin_order(const Eigen::MatrixXd& X) {
  if (X.cols() != 2) throw std::invalid_argument("maxmin_order: points must be n x 2");
  const Eigen::Index n = X.rows();
  if (n > std::numeric_limits<std::int32_t>::max()) throw std::invalid_argument("maxmin_order: more than 2^31 - 1 points");
  std::vector<Eigen::Index> order;
  if (n == 0) return order;
  order.reserve(static_cast<std::size_t>(n));
  const Eigen::RowVector2d centroid = X.colwise().mean();
  Eigen::Index first = 0;
  double best = kInf;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = (X.row(i) - centroid).squaredNorm();
    if (d < best) best = d, first = i;
  }
  RowPrefix all{&X, static_cast<std::size_t>(n)};
  PrefixTree tree(2, all, nanoflann::KDTreeSingleIndexAdaptorParams(16));

  std::vector<double> d2(static_cast<std::size_t>(n));
  std::vector<char> chosen(static_cast<std::size_t>(n), 0);
  // Max-heap on distance, ties to the lowest row; stale entries are skipped.
  auto later = [](const Candidate& a, const Candidate& b) {
    return a.first != b.first ? a.first < b.first : a.second > b.second;
  };
  std::vector<Candidate> heap;
  heap.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    d2[static_cast<std::size_t>(i)] = squared_distance(X, i, first);
    if (i != first) heap.emplace_back(d2[static_cast<std::size_t>(i)], static_cast<std::int32_t>(i));
  }
  std::make_heap(heap.begin(), heap.end(), later);
  chosen[static_cast<std::size_t>(first)] = 1;
  order.push_back(first);
  std::vector<std::pair<std::size_t, double>> near;
  const nanoflann::SearchParams unsorted(32, 0.0f, false);
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const Candidate top = heap.back();
    heap.pop_back();
    const auto p = static_cast<std::size_t>(top.second);
    if (chosen[p] || top.first != d2[p]) continue;
    chosen[p] = 1;
    order.push_back(static_cast<Eigen::Index>(p));
    if (top.first <= 0.0) continue;  // a duplicate: it brings nobody closer
    const double q[2] = {X(top.second, 0), X(top.second, 1)};
    tree.radiusSearch(q, top.first, near, unsorted);
    for (const auto& [j, dj] : near) {
      if (!chosen[j] && dj < d2[j]) {
        d2[j] = dj;
        heap.emplace_back(dj, static_cast<std::int32_t>(j));
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
  }
  return order;
}

ConditioningSets nearest_earlier(const Eigen::MatrixXd& Xo, int m) {
  if (Xo.cols() != 2) throw std::invalid_argument("nearest_earlier: points must be n x 2");
  if (m < 0) throw std::invalid_argument("nearest_earlier: neighbour count must be >= 0");
  const Eigen::Index n = Xo.rows();
  if (n > std::numeric_limits<std::int32_t>::max())
    throw std::invalid_argument("nearest_earlier: more than 2^31 - 1 points");
  ConditioningSets sets;
  sets.start.resize(static_cast<std::size_t>(n) + 1);
  sets.start[0] = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    sets.start[static_cast<std::size_t>(i) + 1] = sets.start[static_cast<std::size_t>(i)] + std::min<Eigen::Index>(i, m);
  sets.index.resize(static_cast<std::size_t>(sets.start.back()));

  // Below this many earlier points a scan beats a tree.
  const Eigen::Index scan_below = std::max<Eigen::Index>(256, 4 * static_cast<Eigen::Index>(m));
  std::vector<std::unique_ptr<RowPrefix>> prefixes;
  std::vector<std::unique_ptr<PrefixTree>> trees;  // trees[k] over positions 0..size_k - 1
  std::vector<Eigen::Index> sizes;
  for (Eigen::Index size = scan_below;; size *= 2) {  // the last one holds all n
    const Eigen::Index s = std::min(size, n);
    prefixes.push_back(std::make_unique<RowPrefix>(RowPrefix{&Xo, static_cast<std::size_t>(s)}));
    trees.push_back(std::make_unique<PrefixTree>(2, *prefixes.back(), nanoflann::KDTreeSingleIndexAdaptorParams(16)));
    sizes.push_back(s);
    if (s == n) break;
  }

  const Eigen::Index block = 2048;
  const Eigen::Index blocks = (n + block - 1) / block;
  parallel_blocks(static_cast<std::size_t>(blocks), [&](std::size_t b) {
    std::vector<Candidate> cand;
    std::vector<std::size_t> idx;
    std::vector<double> dist;
    const Eigen::Index i0 = static_cast<Eigen::Index>(b) * block, i1 = std::min(n, i0 + block);
    for (Eigen::Index i = i0; i < i1; ++i) {
      const auto want = static_cast<std::size_t>(std::min<Eigen::Index>(i, m));
      std::int32_t* out = sets.index.data() + sets.start[static_cast<std::size_t>(i)];
      cand.clear();
      if (static_cast<Eigen::Index>(want) == i) {  // all earlier points
        for (Eigen::Index j = 0; j < i; ++j) out[j] = static_cast<std::int32_t>(j);
        continue;
      }
      if (i <= scan_below) {
        for (Eigen::Index j = 0; j < i; ++j) cand.emplace_back(squared_distance(Xo, i, j), static_cast<std::int32_t>(j));
        keep_nearest(cand, want);
      } else {
        std::size_t t = 0;
        while (sizes[t] < i) ++t;
        const auto tree_size = static_cast<std::size_t>(sizes[t]);
        const double q[2] = {Xo(i, 0), Xo(i, 1)};
        // Ask for more until the want-th eligible point is strictly nearer
        // than the farthest one returned (so no tie is cut arbitrarily), or
        // the whole prefix was returned.
        for (std::size_t ask = 2 * want + 2;; ask *= 2) {
          ask = std::min(ask, tree_size);
          idx.resize(ask);
          dist.resize(ask);
          const std::size_t got = trees[t]->knnSearch(q, ask, idx.data(), dist.data());
          cand.clear();
          for (std::size_t r = 0; r < got; ++r)
            if (static_cast<Eigen::Index>(idx[r]) < i) cand.emplace_back(dist[r], static_cast<std::int32_t>(idx[r]));
          if (cand.size() >= want) {
            keep_nearest(cand, want);
            const double worst = std::max_element(cand.begin(), cand.end())->first;
            if (got == tree_size || worst < dist[got - 1]) break;
          }
          if (ask == tree_size) break;
        }
      }
      std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& c) { return a.second < c.second; });
      for (std::size_t r = 0; r < want; ++r) out[r] = cand[r].second;
    }
  });
  return sets;
}

}  // namespace safepath::gp
