#pragma once
// safepath: internal (an OMPL NearestNeighbors; not installed)
// Nearest neighbours for a Dubins space, exact. OMPL's default for a
// non-metric space is a linear scan (O(n) Dubins curves per rewire query,
// which dominates RRT* at a few thousand nodes). PositionBuckets
// (position_buckets.hpp, tested against brute force) buckets the elements by
// position; since a Dubins curve is never shorter than the chord, the
// Euclidean distance prunes whole buckets and most candidates before the
// curve is computed. This is its face as OMPL's NearestNeighbors.
#include <cstddef>
#include <utility>
#include <vector>

#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>

#include "safepath/field/field.hpp"
#include "safepath/plan/ompl/position_buckets.hpp"

namespace safepath::plan::ompl_adapters {

template <typename T>
class OmplPositionBuckets : public ompl::NearestNeighbors<T> {
 public:
  OmplPositionBuckets(typename PositionBuckets<T>::PositionFn position, const field::Field& f, double bucket_m)
      : buckets_(std::move(position), [this](const T& a, const T& b) { return this->distFun_(a, b); }, f, bucket_m) {}
  OmplPositionBuckets(const OmplPositionBuckets&) = delete;  // the distance refers to this object
  OmplPositionBuckets& operator=(const OmplPositionBuckets&) = delete;
  bool reportsSortedResults() const override { return true; }
  void clear() override { buckets_.clear(); }
  void add(const T& data) override { buckets_.add(data); }
  bool remove(const T& data) override { return buckets_.remove(data); }
  T nearest(const T& data) const override {
    std::vector<T> nbh;
    buckets_.nearest_k(data, 1, nbh);
    if (nbh.empty()) throw ompl::Exception("No elements found in nearest neighbors data structure");
    return nbh.front();
  }
  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override { buckets_.nearest_k(data, k, nbh); }
  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
    buckets_.nearest_r(data, radius, nbh);
  }
  std::size_t size() const override { return buckets_.size(); }
  void list(std::vector<T>& data) const override { data = buckets_.elements(); }

 private:
  PositionBuckets<T> buckets_;
};

}  // namespace safepath::plan::ompl_adapters
