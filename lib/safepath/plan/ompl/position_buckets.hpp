#pragma once
// safepath: internal (RRT*'s neighbour structure, behind neighbours.hpp; not installed)
// Exact nearest neighbours of elements placed in the plane, under any
// distance that is never shorter than the straight line between their
// positions (a Dubins curve's length, say): the sampling planners' tree
// search (neighbours.hpp wraps it as OMPL's NearestNeighbors). Elements are kept
// in square buckets over a field; a query visits rings of buckets outwards
// and stops once no farther ring can hold anything closer, since a bucket
// ring r away is at least (r - 1) bucket widths away in a straight line.
// Results are sorted by distance; equal distances keep no particular order.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

#include "safepath/field/field.hpp"

namespace safepath::plan {

template <class T>
class PositionBuckets {
 public:
  using PositionFn = std::function<field::Point(const T&)>;
  using DistanceFn = std::function<double(const T&, const T&)>;

  // Buckets of bucket_m square over `extent` (positions beyond it go to the
  // edge buckets); `distance` must be >= the chord between the positions.
  PositionBuckets(PositionFn position, DistanceFn distance, const field::Field& extent, double bucket_m)
      : position_(std::move(position)), distance_(std::move(distance)), x0_(extent.x0()), y0_(extent.y0()),
        b_(bucket_m) {
    nx_ = std::max(1, static_cast<int>(std::ceil(extent.width() / b_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(extent.height() / b_)));
    buckets_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  }
  void set_distance(DistanceFn distance) { distance_ = std::move(distance); }

  void clear() {
    for (auto& b : buckets_) b.clear();
    all_.clear();
  }
  void add(const T& data) {
    const field::Point p = position_(data);
    buckets_[bucket(bx(p.x), by(p.y))].push_back({data, p});
    all_.push_back(data);
  }
  bool remove(const T& data) {
    const field::Point p = position_(data);
    auto& v = buckets_[bucket(bx(p.x), by(p.y))];
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i].data == data) {
        v.erase(v.begin() + static_cast<long>(i));
        all_.erase(std::find(all_.begin(), all_.end(), data));
        return true;
      }
    return false;
  }
  // The k nearest to `data` (fewer if there are fewer), nearest first.
  void nearest_k(const T& data, std::size_t k, std::vector<T>& nbh) const {
    nbh.clear();
    if (k == 0 || all_.empty()) return;
    const field::Point q = position_(data);
    const int cx = bx(q.x), cy = by(q.y);
    std::vector<std::pair<double, T>> best;  // max-heap on distance, at most k
    const int rings = std::max(nx_, ny_);
    for (int ring = 0; ring <= rings; ++ring) {
      // Every element in this ring or beyond is at least (ring - 1) buckets away.
      const double lower = std::max(0, ring - 1) * b_;
      if (best.size() == k && best.front().first <= lower) break;
      for (int y = cy - ring; y <= cy + ring; ++y) {
        if (y < 0 || y >= ny_) continue;
        const bool edge_row = (y == cy - ring || y == cy + ring);
        for (int x = cx - ring; x <= cx + ring; x += (edge_row || ring == 0) ? 1 : 2 * ring) {
          if (x < 0 || x >= nx_) continue;
          for (const Entry& e : buckets_[bucket(x, y)]) {
            if (best.size() == k && beyond(e.p, q, best.front().first)) continue;
            const double d = distance_(e.data, data);
            if (best.size() < k) {
              best.push_back({d, e.data});
              std::push_heap(best.begin(), best.end(), by_distance);
            } else if (d < best.front().first) {
              std::pop_heap(best.begin(), best.end(), by_distance);
              best.back() = {d, e.data};
              std::push_heap(best.begin(), best.end(), by_distance);
            }
          }
        }
      }
    }
    std::sort_heap(best.begin(), best.end(), by_distance);
    for (const auto& e : best) nbh.push_back(e.second);
  }
  // Every element within `radius` of `data`, nearest first.
  void nearest_r(const T& data, double radius, std::vector<T>& nbh) const {
    nbh.clear();
    const field::Point q = position_(data);
    const int x_lo = bx(q.x - radius), x_hi = bx(q.x + radius);
    const int y_lo = by(q.y - radius), y_hi = by(q.y + radius);
    std::vector<std::pair<double, T>> found;
    for (int y = y_lo; y <= y_hi; ++y)
      for (int x = x_lo; x <= x_hi; ++x)
        for (const Entry& e : buckets_[bucket(x, y)]) {
          if (beyond(e.p, q, radius)) continue;
          const double d = distance_(e.data, data);
          if (d <= radius) found.push_back({d, e.data});
        }
    std::sort(found.begin(), found.end(), by_distance);
    for (const auto& e : found) nbh.push_back(e.second);
  }
  std::size_t size() const { return all_.size(); }
  const std::vector<T>& elements() const { return all_; }

 private:
  struct Entry {
    T data;
    field::Point p;
  };
  // Whether the chord from q to p is longer than `bound`, as std::hypot
  // says; the squared chord decides first where it is clear by far more than
  // hypot's rounding, so the answer is hypot's and the call is mostly spared.
  static bool beyond(const field::Point& p, const field::Point& q, double bound) {
    const double dx = p.x - q.x, dy = p.y - q.y, c2 = dx * dx + dy * dy, b2 = bound * bound;
    if (!(bound >= 0)) return std::hypot(dx, dy) > bound;
    if (c2 > b2 * (1 + 1e-9)) return true;
    if (c2 < b2 * (1 - 1e-9)) return false;
    return std::hypot(dx, dy) > bound;
  }
  static bool by_distance(const std::pair<double, T>& a, const std::pair<double, T>& b) { return a.first < b.first; }
  int bx(double x) const { return std::clamp(static_cast<int>(std::floor((x - x0_) / b_)), 0, nx_ - 1); }
  int by(double y) const { return std::clamp(static_cast<int>(std::floor((y - y0_) / b_)), 0, ny_ - 1); }
  std::size_t bucket(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x); }

  PositionFn position_;
  DistanceFn distance_;
  double x0_, y0_, b_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<Entry>> buckets_;
  std::vector<T> all_;
};

}  // namespace safepath::plan
