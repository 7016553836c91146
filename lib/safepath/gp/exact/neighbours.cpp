#include "safepath/gp/exact/neighbours.hpp"

#include <algorithm>
#include <nanoflann.hpp>
#include <utility>

namespace safepath::gp {

struct NearestNeighbours::Tree {
  struct Cloud {
    std::vector<Point> pts;
    std::size_t kdtree_get_point_count() const { return pts.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const { return pts[i][static_cast<Eigen::Index>(dim)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2, std::size_t>;

  explicit Tree(const Eigen::MatrixXd& X) : cloud{to_points(X, "training inputs")}, index(2, cloud) {}
  Cloud cloud;
  Index index;
};

NearestNeighbours::NearestNeighbours(const Eigen::MatrixXd& X) : tree_(std::make_unique<Tree>(X)) {}
NearestNeighbours::~NearestNeighbours() = default;

const std::vector<Point>& NearestNeighbours::points() const { return tree_->cloud.pts; }

std::vector<std::size_t> NearestNeighbours::nearest(const Point& q, std::size_t k) const {
  const auto& pts = tree_->cloud.pts;
  if (k == 0 || pts.empty()) return {};
  auto by_position = [&pts](std::size_t a, std::size_t b) {
    const Point &pa = pts[a], &pb = pts[b];
    return pa[0] != pb[0] ? pa[0] < pb[0] : pa[1] != pb[1] ? pa[1] < pb[1] : a < b;
  };
  // One more than needed: if the (k+1)-th is farther than the k-th, the k
  // nearest are one set whatever the order; only a tie across that edge
  // needs every point as near as the k-th (nanoflann's radius is squared).
  std::vector<std::size_t> idx(k + 1);
  std::vector<double> d2(k + 1);
  const double query[2] = {q[0], q[1]};
  idx.resize(tree_->index.knnSearch(query, k + 1, idx.data(), d2.data()));
  const std::size_t found = std::min(k, idx.size());
  const double edge = d2[found - 1] * (1.0 + 1e-12) + 1e-300;
  if (idx.size() > k && d2[k] <= edge) {
    std::vector<std::pair<std::size_t, double>> within;
    tree_->index.radiusSearch(query, edge, within, nanoflann::SearchParams(32, 0.0f, false));
    std::sort(within.begin(), within.end(), [&](const auto& a, const auto& b) {
      return a.second != b.second ? a.second < b.second : by_position(a.first, b.first);
    });
    idx.clear();
    for (std::size_t i = 0; i < within.size() && idx.size() < k; ++i) idx.push_back(within[i].first);
  } else {
    idx.resize(found);
  }
  std::sort(idx.begin(), idx.end(), by_position);
  return idx;
}

}  // namespace safepath::gp
